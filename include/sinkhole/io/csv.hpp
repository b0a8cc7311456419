#pragma once
// CSV time series: a header line of column names, then one row of numbers per call, written
// with 10 significant digits ("nan" is written for a non-finite value so a plot shows a gap).
// The directory is created if missing; every failure is a sinkhole::Error naming the file.
//
//   io::CsvWriter csv("results/silo-3d/discharge.csv", {"time_s", "discharged_mass_kg"});
//   csv.row({t, m});
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <string>
#include <vector>

#include "../core/error.hpp"

namespace sinkhole::io {

class CsvWriter {
public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns) : path_(path), columns_(columns.size()) {
    require(!columns.empty(), "CsvWriter: '" + path + "' needs at least one column");
    const std::filesystem::path p(path);
    if (p.has_parent_path()) {
      std::error_code ec;
      std::filesystem::create_directories(p.parent_path(), ec);
      require(!ec, "CsvWriter: cannot create directory '" + p.parent_path().string() + "': " + ec.message());
    }
    out_.open(path);
    require(static_cast<bool>(out_), "CsvWriter: cannot open '" + path + "' for writing");
    out_ << std::setprecision(10);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      require(columns[k].find_first_of(",\n\"") == std::string::npos,
              "CsvWriter: column name '" + columns[k] + "' contains a comma, quote or newline");
      out_ << (k ? "," : "") << columns[k];
    }
    out_ << '\n';
  }

  void row(const std::vector<double>& values) {
    require(values.size() == columns_, "CsvWriter: row of " + std::to_string(values.size()) + " values for " +
                                           std::to_string(columns_) + " columns in '" + path_ + "'");
    for (std::size_t k = 0; k < values.size(); ++k) {
      out_ << (k ? "," : "");
      if (std::isfinite(values[k])) out_ << values[k];
      else out_ << "nan";
    }
    out_ << '\n';
    require(static_cast<bool>(out_), "CsvWriter: writing '" + path_ + "' failed");
  }
  void row(std::initializer_list<double> values) { row(std::vector<double>(values)); }
  void flush() { out_.flush(); }
  const std::string& path() const { return path_; }

private:
  std::string path_;
  std::size_t columns_;
  std::ofstream out_;
};

/// Writes a whole table at once.
inline void write_csv(const std::string& path, const std::vector<std::string>& columns,
                      const std::vector<std::vector<double>>& rows) {
  CsvWriter w(path, columns);
  for (const auto& r : rows) w.row(r);
}

}  // namespace sinkhole::io
