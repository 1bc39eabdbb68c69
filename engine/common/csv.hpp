// The one CSV writer and reader of felis's tables (timeseries.csv, the figures' data, the
// optimiser's generations and Pareto fronts): comma-separated, one header row, numbers as
// number_text() (exact, shortest), no quoting (no field holds a comma).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace felis {

/// Appends `fields` as one row: "a,b,c\n".
void append_csv_row(std::string& out, const std::vector<std::string>& fields);
/// Appends `count` numbers as one row, each number_text().
void append_csv_row(std::string& out, const double* values, std::size_t count);

/// A CSV file read whole: its header and its rows of fields (spaces around a field trimmed;
/// blank lines skipped).
class CsvTable {
 public:
  /// Throws std::runtime_error naming the file if it cannot be read or has no header row.
  static CsvTable read(const std::filesystem::path& file);
  /// Only the header row (the rest of the file is not read).
  static std::vector<std::string> read_header(const std::filesystem::path& file);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  /// The 0-based index of a column; throws std::runtime_error naming it and the file if absent.
  std::size_t column(const std::string& name) const;
  /// The field of `row` in `column` as a number; throws std::runtime_error with file:line if the
  /// row is short or the field is not a number.
  double number(std::size_t row, std::size_t column) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> line_numbers_;  // of each row, 1-based, for messages
};

}  // namespace felis
