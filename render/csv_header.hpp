// The header row of a CSV file: column names for plots to look up by name.
#pragma once

#include <string>
#include <vector>

namespace felis::render {

class CsvHeader {
 public:
  // `columns` when given (the header in memory), else the first line of `path` (read by
  // felis::CsvTable::read_header). Throws std::runtime_error if the file cannot be read or is
  // empty.
  explicit CsvHeader(const std::string& path, std::vector<std::string> columns = {});

  bool has(const std::string& column) const;
  // 1-based column number (gnuplot's convention); throws std::runtime_error naming the column,
  // the file and the available columns if it is absent.
  int require(const std::string& column) const;

  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> columns_;
};

}  // namespace felis::render
