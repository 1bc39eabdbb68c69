#include "engine/common/csv.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "engine/common/number_text.hpp"

namespace felis {
namespace {

// Spaces and double quotes around a field go (a header written by a spreadsheet quotes names).
std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\"");
  if (begin == std::string::npos) return {};
  const auto end = text.find_last_not_of(" \t\r\"");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::ifstream open_with_header(const std::filesystem::path& file,
                               std::vector<std::string>& header) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read CSV file " + file.string());
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty())
    throw std::runtime_error("CSV file " + file.string() + " has no header row");
  header = split_fields(line);
  return in;
}

}  // namespace

void append_csv_row(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += fields[i];
  }
  out += '\n';
}

void append_csv_row(std::string& out, const double* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ',';
    append_number_text(out, values[i]);
  }
  out += '\n';
}

CsvTable CsvTable::read(const std::filesystem::path& file) {
  CsvTable table;
  table.file_ = file;
  std::ifstream in = open_with_header(file, table.header_);
  int line_number = 1;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (trimmed(line).empty()) continue;
    table.rows_.push_back(split_fields(line));
    table.line_numbers_.push_back(line_number);
  }
  return table;
}

std::vector<std::string> CsvTable::read_header(const std::filesystem::path& file) {
  std::vector<std::string> header;
  open_with_header(file, header);
  return header;
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto found = std::find(header_.begin(), header_.end(), name);
  if (found == header_.end())
    throw std::runtime_error("no column '" + name + "' in " + file_.string());
  return static_cast<std::size_t>(found - header_.begin());
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::vector<std::string>& fields = rows_.at(row);
  const std::string where = file_.string() + ":" + std::to_string(line_numbers_[row]);
  if (column >= fields.size())
    throw std::runtime_error(where + ": no field for column '" + header_[column] + "'");
  const std::string& field = fields[column];
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size())
    throw std::runtime_error(where + ": expected a number in column '" + header_[column] +
                             "', got '" + field + "'");
  return value;
}

}  // namespace felis
