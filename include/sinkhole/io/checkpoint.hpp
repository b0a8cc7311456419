#pragma once
// Checkpoint primitives: a versioned, checksummed binary archive and an atomic file write, so
// that a long coupled run can be saved, killed at any moment and resumed bit-identically.
//
// ## File format (version 1, little-endian as the machine writes it)
//   offset  size  field
//   0       8     magic "SNKCKPT\0"
//   8       4     format version (checkpoint_format_version)
//   12      4     byte-order mark 0x01020304 (a file from a machine of the other order is refused)
//   16      8     payload size P in bytes
//   24      P     payload: the values in the order they were written
//   24+P    8     checksum: FNV-1a 64 over bytes [0, 24+P) (header and payload)
// Values are stored raw (memcpy) without padding: PODs as their bytes, a std::vector<T> or a
// std::string as a u64 count followed by the elements, a std::mt19937_64 as the text its
// operator<< produces (a string), so the random stream continues exactly after a resume.
//
// ## Writing
//   sinkhole::io::ArchiveWriter out;
//   out.section("grains");                 // optional named marker, checked on reading
//   out.write(step);                       // any trivially copyable T (int, double, struct of PODs)
//   out.write(positions);                  // std::vector<T>, T trivially copyable
//   out.write(scene_name);                 // std::string
//   out.write(rng);                        // std::mt19937_64
//   sinkhole::io::save_checkpoint("results/x/checkpoint.bin", out);
// save_checkpoint = write_atomically(path, out.finish()): the bytes go to a temporary file
// `<path>.tmp.XXXXXX` in the same directory, which is fsynced and then renamed over `path`
// (rename is atomic on POSIX file systems), and the directory is fsynced. A kill at any moment
// leaves either the previous checkpoint or the new one, never a half-written file under `path`.
// A killed writer may leave its temporary file behind; discard_stale_temporaries(path) removes
// them (call it before or after a resume; it never touches `path` itself).
//
// ## Reading
//   auto in = sinkhole::io::load_checkpoint("results/x/checkpoint.bin");  // checks everything
//   in.section("grains");                  // Error if the next marker is not "grains"
//   in.read(step); in.read(positions); in.read(scene_name); in.read(rng);
//   in.expect_end();                       // Error if bytes are left over (a layout mismatch)
// Or by value: `auto step = in.read<std::uint64_t>(); auto xs = in.read_vector<double>();`.
// Every failure is a sinkhole::Error naming the file and the problem: missing file, too short to
// hold a header, wrong magic ("not a sinkhole checkpoint"), other format version ("written by
// format version N, this build reads version 1"), other byte order, truncated payload (the sizes
// are given), checksum mismatch (corrupt), reading past the end (names what was being read),
// a count larger than the bytes left, a random-state string that does not parse, a section
// marker that does not match.
//
// A struct written as a POD should have no padding (add explicit spare members): padding bytes
// are indeterminate, so two saves of the same state would differ byte for byte.
// Eigen vectors: store them as their coefficients (e.g. a std::vector<double> of x, y[, z] per
// grain), as the engine's structure-of-arrays storage already does.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "../core/error.hpp"

namespace sinkhole::io {

inline constexpr std::array<char, 8> checkpoint_magic{'S', 'N', 'K', 'C', 'K', 'P', 'T', '\0'};
inline constexpr std::uint32_t checkpoint_format_version = 1;
inline constexpr std::uint32_t checkpoint_byte_order_mark = 0x01020304u;
inline constexpr std::size_t checkpoint_header_size = 24;
inline constexpr std::size_t checkpoint_checksum_size = 8;

/// FNV-1a, 64 bit: a fast, dependency-free checksum that detects truncation and bit flips.
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

template <class T>
concept CheckpointPod = std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> && !std::is_array_v<T> &&
                        !std::is_same_v<std::remove_cv_t<T>, std::mt19937_64>;

/// The marker string ArchiveWriter::section writes before a section's name.
inline constexpr std::string_view checkpoint_section_mark = "sinkhole.section";

/// Collects values into a payload; finish() returns the complete file bytes.
class ArchiveWriter {
public:
  template <CheckpointPod T>
  void write(const T& value) {
    append(&value, sizeof(T));
  }
  template <CheckpointPod T>
  void write(std::span<const T> values) {
    write(static_cast<std::uint64_t>(values.size()));
    if (!values.empty()) append(values.data(), values.size() * sizeof(T));
  }
  template <CheckpointPod T>
  void write(const std::vector<T>& values) {
    write(std::span<const T>(values.data(), values.size()));
  }
  void write(const std::vector<bool>& values) {  // not contiguous: one byte per flag
    std::vector<std::uint8_t> bytes(values.begin(), values.end());
    write(bytes);
  }
  void write(std::string_view text) {
    write(static_cast<std::uint64_t>(text.size()));
    append(text.data(), text.size());
  }
  void write(const std::string& text) { write(std::string_view(text)); }
  void write(const char* text) { write(std::string_view(text)); }
  /// The engine's state as its operator<< prints it (the standard's portable text form).
  void write(const std::mt19937_64& rng) {
    std::ostringstream os;
    os << rng;
    write(os.str());
  }
  /// A named marker: the reader's section(name) checks it, so a layout mismatch between the
  /// writer and the reader is reported where it happens, by name.
  void section(std::string_view name) {
    write(checkpoint_section_mark);
    write(name);
  }

  std::size_t payload_size() const { return payload_.size(); }

  /// Header + payload + checksum: the bytes of a checkpoint file.
  std::string finish() const {
    std::string out;
    out.reserve(checkpoint_header_size + payload_.size() + checkpoint_checksum_size);
    out.append(checkpoint_magic.data(), checkpoint_magic.size());
    put(out, checkpoint_format_version);
    put(out, checkpoint_byte_order_mark);
    put(out, static_cast<std::uint64_t>(payload_.size()));
    out.append(payload_);
    put(out, fnv1a64(out));
    return out;
  }

private:
  std::string payload_;
  void append(const void* p, std::size_t n) { payload_.append(static_cast<const char*>(p), n); }
  template <class T>
  static void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
};

/// Reads values back in the order they were written; checks the file on construction.
class ArchiveReader {
public:
  /// `bytes` is the whole file; `source` names it in messages (the path).
  explicit ArchiveReader(std::string bytes, std::string source = "checkpoint")
      : bytes_(std::move(bytes)), source_(std::move(source)) {
    validate();
    pos_ = checkpoint_header_size;
    end_ = checkpoint_header_size + payload_size_;
  }

  template <CheckpointPod T>
  void read(T& value, std::string_view what = "a value") {
    take(&value, sizeof(T), what);
  }
  template <CheckpointPod T>
  T read(std::string_view what = "a value") {
    T value;
    read(value, what);
    return value;
  }
  template <CheckpointPod T>
  void read(std::vector<T>& values, std::string_view what = "an array") {
    std::uint64_t n = read_count(sizeof(T), what);
    values.resize(static_cast<std::size_t>(n));
    if (n) take(values.data(), static_cast<std::size_t>(n) * sizeof(T), what);
  }
  void read(std::vector<bool>& values, std::string_view what = "a flag array") {
    std::vector<std::uint8_t> bytes;
    read(bytes, what);
    values.assign(bytes.begin(), bytes.end());
  }
  template <CheckpointPod T>
  std::vector<T> read_vector(std::string_view what = "an array") {
    std::vector<T> v;
    read(v, what);
    return v;
  }
  void read(std::string& text, std::string_view what = "a string") {
    std::uint64_t n = read_count(1, what);
    text.assign(bytes_.data() + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
  }
  std::string read_string(std::string_view what = "a string") {
    std::string s;
    read(s, what);
    return s;
  }
  void read(std::mt19937_64& rng, std::string_view what = "the random-number state") {
    std::string text = read_string(what);
    std::istringstream is(text);
    std::mt19937_64 restored;
    is >> restored;
    if (is.fail()) fail("the stored " + std::string(what) + " does not parse as a std::mt19937_64 state");
    rng = restored;
  }
  /// Checks the next value is the marker written by ArchiveWriter::section(name).
  void section(std::string_view name) {
    std::string what = "section marker '" + std::string(name) + "'";
    std::string mark = read_string(what);
    std::string found = read_string(what);
    if (mark != checkpoint_section_mark || found != name)
      fail("expected section '" + std::string(name) + "' but found " +
           (mark == checkpoint_section_mark ? "section '" + found + "'" : std::string("other data")) +
           " (the checkpoint was written by a different layout)");
  }
  /// Error unless every payload byte has been read.
  void expect_end() const {
    if (pos_ != end_)
      fail(std::to_string(end_ - pos_) + " payload bytes left unread (the checkpoint was written by a different layout)");
  }
  std::size_t remaining() const { return end_ - pos_; }
  const std::string& source() const { return source_; }

private:
  std::string bytes_, source_;
  std::size_t pos_ = 0, end_ = 0;
  std::uint64_t payload_size_ = 0;

  [[noreturn]] void fail(const std::string& why) const {
    throw Error("checkpoint '" + source_ + "': " + why);
  }
  template <class T>
  T get_at(std::size_t offset) const {
    T v;
    std::memcpy(&v, bytes_.data() + offset, sizeof(T));
    return v;
  }
  void validate() {
    if (bytes_.size() < checkpoint_magic.size() ||
        std::memcmp(bytes_.data(), checkpoint_magic.data(), checkpoint_magic.size()) != 0)
      fail(bytes_.empty() ? "the file is empty" : "not a sinkhole checkpoint (wrong magic bytes)");
    if (bytes_.size() < checkpoint_header_size + checkpoint_checksum_size)
      fail("truncated: " + std::to_string(bytes_.size()) + " bytes, shorter than the " +
           std::to_string(checkpoint_header_size + checkpoint_checksum_size) + "-byte header and checksum");
    auto version = get_at<std::uint32_t>(8);
    if (version != checkpoint_format_version)
      fail("written by checkpoint format version " + std::to_string(version) + ", this build reads version " +
           std::to_string(checkpoint_format_version));
    if (get_at<std::uint32_t>(12) != checkpoint_byte_order_mark)
      fail("written on a machine of the other byte order");
    payload_size_ = get_at<std::uint64_t>(16);
    std::size_t available = bytes_.size() - checkpoint_header_size - checkpoint_checksum_size;
    if (payload_size_ != available)
      fail((payload_size_ > available ? "truncated: the header announces " : "corrupt: the header announces ") +
           std::to_string(payload_size_) + " payload bytes but the file holds " + std::to_string(available));
    std::size_t sum_at = checkpoint_header_size + static_cast<std::size_t>(payload_size_);
    auto stored = get_at<std::uint64_t>(sum_at);
    auto actual = fnv1a64(std::string_view(bytes_.data(), sum_at));
    if (stored != actual) fail("corrupt: the checksum does not match the contents");
  }
  void take(void* out, std::size_t n, std::string_view what) {
    if (n > end_ - pos_)
      fail("ends early while reading " + std::string(what) + " (" + std::to_string(n) + " bytes needed, " +
           std::to_string(end_ - pos_) + " left)");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::uint64_t read_count(std::size_t element_size, std::string_view what) {
    auto n = read<std::uint64_t>(what);
    if (element_size != 0 && n > (end_ - pos_) / element_size)
      fail("ends early while reading " + std::string(what) + " (" + std::to_string(n) + " elements of " +
           std::to_string(element_size) + " bytes announced, " + std::to_string(end_ - pos_) + " bytes left)");
    return n;
  }
};

namespace detail {
[[noreturn]] inline void io_fail(const std::string& what, const std::filesystem::path& path, int err) {
  throw Error(what + " '" + path.string() + "': " + std::strerror(err));
}
}  // namespace detail

/// Writes `bytes` to `path` so that `path` holds either its previous contents or all of `bytes`,
/// whatever happens (kill, power loss after fsync): temporary file in the same directory, write,
/// fsync, rename over `path`, fsync the directory. Throws Error naming the path on failure (the
/// temporary is removed then).
inline void write_atomically(const std::filesystem::path& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::string tmpl = (dir / (path.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) detail::io_fail("cannot create a temporary file next to", path, errno);
  fs::path tmp(name.data());
  auto cleanup_fail = [&](const char* what) {
    int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    detail::io_fail(what, path, err);
  };
  ::fchmod(fd, 0644);
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      cleanup_fail("cannot write the checkpoint");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) cleanup_fail("cannot flush the checkpoint");
  if (::close(fd) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    detail::io_fail("cannot close the checkpoint", path, err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    detail::io_fail("cannot rename the temporary file onto", path, err);
  }
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: makes the rename itself durable
    ::close(dfd);
  }
}

/// The whole file as bytes; Error naming the path if it cannot be read.
inline std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open checkpoint '" + path.string() + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("cannot read checkpoint '" + path.string() + "'");
  return ss.str();
}

/// write_atomically(path, archive.finish()).
inline void save_checkpoint(const std::filesystem::path& path, const ArchiveWriter& archive) {
  write_atomically(path, archive.finish());
}

/// Reads and validates a checkpoint file (magic, version, size, checksum).
inline ArchiveReader load_checkpoint(const std::filesystem::path& path) {
  return ArchiveReader(read_file_bytes(path), path.string());
}

/// Removes temporaries `<path>.tmp.*` that a killed write_atomically left; returns how many.
inline std::size_t discard_stale_temporaries(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::string prefix = path.filename().string() + ".tmp.";
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string name = entry.path().filename().string();
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
        fs::remove(entry.path(), ec))
      ++removed;
  }
  return removed;
}

}  // namespace sinkhole::io
