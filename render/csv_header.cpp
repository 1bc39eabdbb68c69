#include "render/csv_header.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/common/csv.hpp"

namespace felis::render {

CsvHeader::CsvHeader(const std::string& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  if (columns_.empty()) columns_ = CsvTable::read_header(path);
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
