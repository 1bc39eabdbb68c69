// A table of recorded samples: one row per recorded step, named columns (SI units).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/common/atomic_file.hpp"

namespace felis::sim {

class Recording {
 public:
  explicit Recording(std::vector<std::string> columns = {});
  const std::vector<std::string>& columns() const { return columns_; }
  // Index of a column by name, or -1.
  int column(const std::string& name) const;
  void append(const std::vector<double>& row);
  std::size_t rows() const { return data_.size() / (columns_.empty() ? 1 : columns_.size()); }
  double at(std::size_t row, int column) const { return data_[row * columns_.size() + column]; }
  std::vector<double> series(const std::string& name) const;
  // CSV with one header row, every number the shortest text that reads back as the same double
  // (engine/common/csv.hpp); written to a temporary file and renamed, so a reader never sees a
  // half-written file. `picked`: the column indices written, in that order (empty: all).
  void write_csv(const std::filesystem::path& path, const std::vector<int>& picked = {}) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

// Atomic text output (engine/common/atomic_file.hpp).
using felis::write_file_atomically;

}  // namespace felis::sim
