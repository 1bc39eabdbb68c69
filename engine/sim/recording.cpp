#include "engine/sim/recording.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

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

void Recording::write_csv(const std::filesystem::path& path) const {
  std::string text;
  text.reserve(data_.size() * 12 + 1024);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) text += ',';
    text += columns_[i];
  }
  text += '\n';
  char buffer[32];
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (c) text += ',';
      // The shortest text that reads back as the same double: the file holds the exact numbers.
      const auto end =
          std::to_chars(buffer, buffer + sizeof buffer, at(r, static_cast<int>(c))).ptr;
      text.append(buffer, end);
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

}  // namespace felis::sim
