#pragma once
// CSV time series and result tables: a header line naming the columns, one row per call,
// flushed at once so that a run that dies keeps every row it finished.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dfsi/core/error.hpp"

namespace dfsi::io {

class CsvWriter {
 public:
  // append = true keeps an existing file with the same header (studies add one row per run).
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, bool append = false)
      : path_(path), columns_(std::move(columns)) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    const std::string header = fmt::format("{}", fmt::join(columns_, ","));
    bool write_header = true;
    if (append && std::filesystem::exists(path)) {
      std::ifstream in(path);
      std::string first;
      std::getline(in, first);
      if (first != header)
        fail("csv: {} has the header '{}', expected '{}'; remove the file or use another name", path.string(), first, header);
      write_header = false;
    }
    out_.open(path, append ? std::ios::app : std::ios::trunc);
    if (!out_) fail("csv: cannot open {} for writing", path.string());
    if (write_header) out_ << header << '\n' << std::flush;
  }

  void row(std::initializer_list<double> values) { row(std::vector<double>(values)); }
  void row(const std::vector<double>& values) {
    if (values.size() != columns_.size())
      fail("csv: {} expects {} columns, got {}", path_.string(), columns_.size(), values.size());
    std::string line;
    for (std::size_t m = 0; m < values.size(); ++m) line += fmt::format(m ? ",{:.{}g}" : "{:.{}g}", values[m], digits_);
    out_ << line << '\n' << std::flush;
  }
  // Significant digits of the numbers in a row: 10 by default, 17 to read back every bit.
  void set_digits(int digits) { digits_ = digits; }
  // A row of ready-formatted cells (names beside numbers).
  void row(const std::vector<std::string>& cells) {
    if (cells.size() != columns_.size())
      fail("csv: {} expects {} columns, got {}", path_.string(), columns_.size(), cells.size());
    for (const std::string& cell : cells)  // unquoted: such a cell would shift the columns after it
      if (cell.find_first_of(",\"\n") != std::string::npos)
        fail("csv: the cell '{}' for {} holds a comma, quote or line break", cell, path_.string());
    out_ << fmt::format("{}", fmt::join(cells, ",")) << '\n' << std::flush;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  int digits_ = 10;
};

// Reads a numeric table: lines starting with '#' and non-numeric header lines are skipped,
// values are separated by commas or white space (the format of the reference data).
inline std::vector<std::vector<double>> read_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) fail("table: cannot open {}", path.string());
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    std::istringstream fields(line);
    std::vector<double> row;
    double v;
    while (fields >> v) row.push_back(v);
    if (!row.empty() && fields.eof()) rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace dfsi::io
