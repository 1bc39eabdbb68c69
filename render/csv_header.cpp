#include "render/csv_header.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace felis::render {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\"");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\"");
  return text.substr(first, last - first + 1);
}

}  // namespace

CsvHeader::CsvHeader(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read CSV file " + path);
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty()) {
    throw std::runtime_error("CSV file " + path + " has no header row");
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    columns_.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

bool CsvHeader::has(const std::string& column) const {
  return std::find(columns_.begin(), columns_.end(), column) != columns_.end();
}

int CsvHeader::require(const std::string& column) const {
  const auto found = std::find(columns_.begin(), columns_.end(), column);
  if (found != columns_.end()) return static_cast<int>(found - columns_.begin()) + 1;
  std::string available;
  for (std::size_t i = 0; i < columns_.size() && i < 12; ++i) {
    available += (i ? ", " : "") + columns_[i];
  }
  if (columns_.size() > 12) available += ", ... (" + std::to_string(columns_.size()) + " in all)";
  throw std::runtime_error("column '" + column + "' not found in " + path_ +
                           " (columns: " + available + ")");
}

}  // namespace felis::render
