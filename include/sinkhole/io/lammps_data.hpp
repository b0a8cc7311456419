#pragma once
// Reader of LAMMPS data files (`write_data`, `atom_style sphere`), so packings made in LAMMPS or
// LIGGGHTS can start a sinkhole run (benchmarks/peers uses it for the shared start states).
//
// Accepted layout (LAMMPS "data file" format, SI units assumed by the caller):
//   line 1            title (ignored)
//   header            "N atoms", "N atom types", "xlo xhi", "ylo yhi", "zlo zhi"; other counts
//                     ("0 bonds", ...) are accepted only when zero; "xy xz yz" (triclinic) is refused
//   Atoms [# sphere]  N lines: id type diameter density x y z [ix iy iz]
//   Velocities        optional, one line per atom: id vx vy vz wx wy wz (matched by id)
// '#' starts a comment; blank lines are skipped. Anything else (an unknown section, a wrong
// column count, a non-number, a duplicate or unknown id, a non-positive diameter or density, a
// count that does not match the header) throws sinkhole::Error naming the source and line.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sinkhole/core/error.hpp"

namespace sinkhole::io {

/// The contents of an `atom_style sphere` data file, as structure of arrays in file order.
struct LammpsData {
  std::string title;
  std::int64_t atom_types = 0;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;  // box bounds (m)

  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<double> diameter;  // m
  std::vector<double> density;   // kg/m^3
  std::vector<double> x, y, z;   // m
  std::vector<int> ix, iy, iz;   // image flags (0 when the file has none)

  bool has_velocities = false;
  std::vector<double> vx, vy, vz;  // m/s (0 when the file has no Velocities section)
  std::vector<double> wx, wy, wz;  // rad/s

  [[nodiscard]] std::size_t size() const { return id.size(); }
  /// Mass of atom i: the sphere of its diameter (LAMMPS does the same for 2D `sphere` atoms).
  [[nodiscard]] double mass(std::size_t i) const {
    const double d = diameter[i];
    return density[i] * std::numbers::pi / 6.0 * d * d * d;
  }
};

namespace detail {

inline std::string_view strip_comment(std::string_view line) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  return line;
}

inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

class LineError {
public:
  explicit LineError(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw Error(source_ + ":" + std::to_string(line) + ": " + what);
  }
  [[nodiscard]] const std::string& source() const { return source_; }

private:
  std::string source_;
};

inline double to_double(std::string_view word, std::size_t line, const char* field,
                        const LineError& err) {
  double value = 0;
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (!word.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || !std::isfinite(value))
    err.fail(line, std::string(field) + " '" + std::string(word) + "' is not a finite number");
  return value;
}

inline std::int64_t to_int(std::string_view word, std::size_t line, const char* field,
                           const LineError& err) {
  std::int64_t value = 0;
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (!word.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last)
    err.fail(line, std::string(field) + " '" + std::string(word) + "' is not an integer");
  return value;
}

}  // namespace detail

/// Parses a data file from `in`; `source` names it in error messages ("file.data:12: ...").
inline LammpsData read_lammps_data(std::istream& in, const std::string& source = "<stream>") {
  using detail::split_words;
  using detail::strip_comment;
  const detail::LineError err(source);
  LammpsData data;
  std::string raw;
  std::size_t line_no = 0;

  if (!std::getline(in, raw)) throw Error(source + ": empty input, expected a LAMMPS data file");
  ++line_no;
  data.title = raw;

  std::int64_t atom_count = -1;
  bool have_x = false, have_y = false, have_z = false;
  bool have_atoms = false;
  std::unordered_map<std::int64_t, std::size_t> index_of;

  // Reads the next non-blank line (comments stripped); false at end of input.
  auto next_words = [&](std::vector<std::string_view>& words, std::string& storage) {
    while (std::getline(in, storage)) {
      ++line_no;
      words = split_words(strip_comment(storage));
      if (!words.empty()) return true;
    }
    return false;
  };

  std::vector<std::string_view> words;
  std::string storage;
  bool pending = next_words(words, storage);

  // ---- header ----
  // A section keyword line starts with a capital letter ("Atoms", "Velocities", "Pair Coeffs");
  // header and data lines start with a number.
  auto is_section = [](const std::vector<std::string_view>& w) {
    return !w.empty() && std::isupper(static_cast<unsigned char>(w[0][0]));
  };
  while (pending && !is_section(words)) {
    const auto& w = words;
    if (w.size() == 2 && w[1] == "atoms") {
      atom_count = detail::to_int(w[0], line_no, "atom count", err);
      if (atom_count < 0) err.fail(line_no, "atom count must not be negative");
    } else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") {
      data.atom_types = detail::to_int(w[0], line_no, "atom type count", err);
      if (data.atom_types < 1) err.fail(line_no, "atom type count must be at least 1");
    } else if (w.size() == 4 && w[2] == "xlo" && w[3] == "xhi") {
      data.xlo = detail::to_double(w[0], line_no, "xlo", err);
      data.xhi = detail::to_double(w[1], line_no, "xhi", err);
      have_x = true;
    } else if (w.size() == 4 && w[2] == "ylo" && w[3] == "yhi") {
      data.ylo = detail::to_double(w[0], line_no, "ylo", err);
      data.yhi = detail::to_double(w[1], line_no, "yhi", err);
      have_y = true;
    } else if (w.size() == 4 && w[2] == "zlo" && w[3] == "zhi") {
      data.zlo = detail::to_double(w[0], line_no, "zlo", err);
      data.zhi = detail::to_double(w[1], line_no, "zhi", err);
      have_z = true;
    } else if (w.size() == 6 && w[3] == "xy" && w[4] == "xz" && w[5] == "yz") {
      err.fail(line_no, "triclinic boxes (xy xz yz) are not supported");
    } else if (w.size() >= 2 && (w[1] == "bonds" || w[1] == "angles" || w[1] == "dihedrals" ||
                                 w[1] == "impropers" || w[1] == "ellipsoids" || w[1] == "lines" ||
                                 w[1] == "triangles" || w[1] == "bodies" ||
                                 (w.size() == 3 && w[2] == "types") ||
                                 (w.size() == 3 && w[2] == "per"))) {
      // counts of things an atom_style sphere file does not use: accept them only when zero
      if (detail::to_int(w[0], line_no, "count", err) != 0)
        err.fail(line_no, "'" + std::string(storage) + "': only atom_style sphere data is supported");
    } else {
      err.fail(line_no, "unrecognised header line '" + storage + "'");
    }
    pending = next_words(words, storage);
  }
  if (atom_count < 0) throw Error(source + ": header has no 'N atoms' line");
  if (!have_x || !have_y || !have_z)
    throw Error(source + ": header lacks one of the 'xlo xhi', 'ylo yhi', 'zlo zhi' lines");
  if (data.xhi <= data.xlo || data.yhi <= data.ylo || data.zhi <= data.zlo)
    throw Error(source + ": box bounds must satisfy lo < hi in x, y and z");
  if (data.atom_types == 0) data.atom_types = 1;

  const auto n = static_cast<std::size_t>(atom_count);

  // ---- sections ----
  while (pending) {
    const std::size_t section_line = line_no;
    if (!is_section(words))
      err.fail(section_line, "unexpected line '" + storage + "', expected a section keyword");
    // "Atoms # sphere" arrives here as the one word "Atoms" (comment stripped)
    std::string keyword(words[0]);
    for (std::size_t k = 1; k < words.size(); ++k) {
      keyword += ' ';
      keyword.append(words[k]);
    }
    if (keyword == "Atoms") {
      if (have_atoms) err.fail(section_line, "second Atoms section");
      if (const auto hash = storage.find('#'); hash != std::string::npos) {
        const auto style = split_words(std::string_view(storage).substr(hash + 1));
        if (!style.empty() && style[0] != "sphere")
          err.fail(section_line, "Atoms section is atom_style '" + std::string(style[0]) +
                                     "', only 'sphere' (id type diameter density x y z) is supported");
      }
      have_atoms = true;
      data.id.reserve(n);
      for (auto* v : {&data.diameter, &data.density, &data.x, &data.y, &data.z}) v->reserve(n);
      for (std::size_t k = 0; k < n; ++k) {
        if (!next_words(words, storage) || is_section(words))
          throw Error(source + ":" + std::to_string(line_no) + ": Atoms section ends after " +
                      std::to_string(k) + " of the " + std::to_string(n) +
                      " atoms the header announces");
        if (words.size() != 7 && words.size() != 10)
          err.fail(line_no, "Atoms line has " + std::to_string(words.size()) +
                                " columns, expected 7 or 10 (id type diameter density x y z "
                                "[ix iy iz])");
        const auto id = detail::to_int(words[0], line_no, "atom id", err);
        if (id < 1) err.fail(line_no, "atom id must be positive");
        const auto type = detail::to_int(words[1], line_no, "atom type", err);
        if (type < 1 || type > data.atom_types)
          err.fail(line_no, "atom type " + std::to_string(type) + " outside 1.." +
                                std::to_string(data.atom_types));
        const double diameter = detail::to_double(words[2], line_no, "diameter", err);
        if (!(diameter > 0)) err.fail(line_no, "diameter must be positive");
        const double density = detail::to_double(words[3], line_no, "density", err);
        if (!(density > 0)) err.fail(line_no, "density must be positive");
        if (!index_of.emplace(id, data.id.size()).second)
          err.fail(line_no, "duplicate atom id " + std::to_string(id));
        data.id.push_back(id);
        data.type.push_back(static_cast<int>(type));
        data.diameter.push_back(diameter);
        data.density.push_back(density);
        data.x.push_back(detail::to_double(words[4], line_no, "x", err));
        data.y.push_back(detail::to_double(words[5], line_no, "y", err));
        data.z.push_back(detail::to_double(words[6], line_no, "z", err));
        if (words.size() == 10) {
          data.ix.push_back(static_cast<int>(detail::to_int(words[7], line_no, "image flag", err)));
          data.iy.push_back(static_cast<int>(detail::to_int(words[8], line_no, "image flag", err)));
          data.iz.push_back(static_cast<int>(detail::to_int(words[9], line_no, "image flag", err)));
        } else {
          data.ix.push_back(0);
          data.iy.push_back(0);
          data.iz.push_back(0);
        }
      }
      pending = next_words(words, storage);
      if (pending && !is_section(words))
        err.fail(line_no, "Atoms section has more lines than the " + std::to_string(n) +
                              " atoms the header announces");
    } else if (keyword == "Velocities") {
      if (!have_atoms) err.fail(section_line, "Velocities section before the Atoms section");
      if (data.has_velocities) err.fail(section_line, "second Velocities section");
      data.has_velocities = true;
      for (auto* v : {&data.vx, &data.vy, &data.vz, &data.wx, &data.wy, &data.wz}) v->assign(n, 0.0);
      std::vector<char> seen(n, 0);
      for (std::size_t k = 0; k < n; ++k) {
        if (!next_words(words, storage) || is_section(words))
          throw Error(source + ":" + std::to_string(line_no) + ": Velocities section ends after " +
                      std::to_string(k) + " of " + std::to_string(n) + " atoms");
        if (words.size() != 7)
          err.fail(line_no, "Velocities line has " + std::to_string(words.size()) +
                                " columns, expected 7 (id vx vy vz wx wy wz)");
        const auto id = detail::to_int(words[0], line_no, "atom id", err);
        const auto it = index_of.find(id);
        if (it == index_of.end())
          err.fail(line_no, "Velocities for atom id " + std::to_string(id) +
                                " that the Atoms section does not have");
        const std::size_t i = it->second;
        if (seen[i]) err.fail(line_no, "second velocity line for atom id " + std::to_string(id));
        seen[i] = 1;
        data.vx[i] = detail::to_double(words[1], line_no, "vx", err);
        data.vy[i] = detail::to_double(words[2], line_no, "vy", err);
        data.vz[i] = detail::to_double(words[3], line_no, "vz", err);
        data.wx[i] = detail::to_double(words[4], line_no, "wx", err);
        data.wy[i] = detail::to_double(words[5], line_no, "wy", err);
        data.wz[i] = detail::to_double(words[6], line_no, "wz", err);
      }
      pending = next_words(words, storage);
      if (pending && !is_section(words))
        err.fail(line_no, "Velocities section has more lines than the " + std::to_string(n) +
                              " atoms");
    } else {
      err.fail(section_line, "unsupported section '" + keyword +
                                 "' (an atom_style sphere file has Atoms and Velocities only)");
    }
  }
  if (!have_atoms && n > 0) throw Error(source + ": no Atoms section");
  if (!data.has_velocities)
    for (auto* v : {&data.vx, &data.vy, &data.vz, &data.wx, &data.wy, &data.wz}) v->assign(n, 0.0);
  return data;
}

/// Reads a data file from disk (plain text; decompress .gz files first).
inline LammpsData read_lammps_data_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open LAMMPS data file '" + path + "'");
  return read_lammps_data(in, path);
}

}  // namespace sinkhole::io
