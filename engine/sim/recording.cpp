#include "engine/sim/recording.hpp"

#include <stdexcept>

#include "engine/common/csv.hpp"

namespace felis::sim {

Recording::Recording(std::vector<std::string> columns) : columns_(std::move(columns)) {}

int Recording::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

void Recording::append(const std::vector<double>& row) {
  if (row.size() != columns_.size()) throw std::logic_error("recording row has the wrong width");
  data_.insert(data_.end(), row.begin(), row.end());
}

std::vector<double> Recording::series(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw std::out_of_range("no recorded column '" + name + "'");
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = at(r, c);
  return out;
}

void Recording::write_csv(const std::filesystem::path& path, const std::vector<int>& picked) const {
  const std::size_t width = columns_.size();
  std::string text;
  text.reserve(data_.size() * 12 + 1024);
  if (picked.empty()) {
    append_csv_row(text, columns_);
    for (std::size_t r = 0; r < rows(); ++r) append_csv_row(text, &data_[r * width], width);
  } else {
    std::vector<std::string> names;
    for (int c : picked) names.push_back(columns_.at(static_cast<std::size_t>(c)));
    append_csv_row(text, names);
    std::vector<double> row(picked.size());
    for (std::size_t r = 0; r < rows(); ++r) {
      for (std::size_t i = 0; i < picked.size(); ++i) row[i] = at(r, picked[i]);
      append_csv_row(text, row.data(), row.size());
    }
  }
  write_file_atomically(path, text);
}

}  // namespace felis::sim
