#include "engine/optimize/evaluation_journal.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/common/atomic_file.hpp"

namespace felis::optimize {

namespace {

std::string hex_float(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", value);
  return buffer;
}

bool parse_hex_float(const std::string& token, double& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

}  // namespace

std::string format_journal_record(const std::vector<double>& x, const std::vector<double>& values) {
  std::string line;
  for (double value : x) line += hex_float(value) + " ";
  line += "|";
  for (double value : values) line += " " + hex_float(value);
  line += " ;\n";
  return line;
}

std::optional<std::pair<std::vector<double>, std::vector<double>>> parse_journal_record(
    const std::string& line, std::size_t dimension, std::size_t value_count) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string token; in >> token;) tokens.push_back(token);
  // x_1..x_n, "|", v_1..v_m, ";"
  if (tokens.size() != dimension + value_count + 2 || tokens[dimension] != "|" ||
      tokens.back() != ";") {
    return std::nullopt;
  }
  std::vector<double> x(dimension);
  std::vector<double> values(value_count);
  for (std::size_t i = 0; i < dimension; ++i) {
    if (!parse_hex_float(tokens[i], x[i])) return std::nullopt;
  }
  for (std::size_t k = 0; k < value_count; ++k) {
    if (!parse_hex_float(tokens[dimension + 1 + k], values[k])) return std::nullopt;
  }
  return std::make_pair(x, values);
}

EvaluationJournal::EvaluationJournal(std::filesystem::path file, std::size_t dimension,
                                     std::size_t value_count, bool keep_existing)
    : file_(std::move(file)), dimension_(dimension), value_count_(value_count) {
  std::string kept;
  if (keep_existing) {
    std::ifstream in(file_);
    for (std::string line; std::getline(in, line);) {
      // A torn last line has no newline: getline still returns it, but it fails to parse
      // (it lacks the closing ';') or, if only the newline is missing, is complete and kept.
      const auto record = parse_journal_record(line, dimension_, value_count_);
      if (!record) continue;
      records_[key_of(record->first)] = record->second;
      kept += format_journal_record(record->first, record->second);
    }
  }
  // Rewrite without the torn tail (atomically), then append from there.
  write_file_atomically(file_, kept);
  open_for_append("ab");
}

EvaluationJournal::~EvaluationJournal() {
  if (stream_) std::fclose(stream_);
}

void EvaluationJournal::open_for_append(const char* mode) {
  if (stream_) std::fclose(stream_);
  stream_ = std::fopen(file_.c_str(), mode);
  if (!stream_) throw std::runtime_error("cannot write " + file_.string());
}

EvaluationJournal::Key EvaluationJournal::key_of(const std::vector<double>& x) {
  Key key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) std::memcpy(&key[i], &x[i], sizeof(double));
  return key;
}

std::optional<std::vector<double>> EvaluationJournal::find(const std::vector<double>& x) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = records_.find(key_of(x));
  if (it == records_.end()) return std::nullopt;
  return it->second;
}

void EvaluationJournal::append(const std::vector<double>& x, const std::vector<double>& values) {
  const std::string line = format_journal_record(x, values);
  std::lock_guard<std::mutex> lock(mutex_);
  records_[key_of(x)] = values;
  std::fputs(line.c_str(), stream_);
  std::fflush(stream_);  // in the kernel's hands: survives kill -9 of this process
}

void EvaluationJournal::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  records_.clear();
  open_for_append("wb");
}

std::size_t EvaluationJournal::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_.size();
}

}  // namespace felis::optimize
