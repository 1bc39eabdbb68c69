// An append-only record of finished evaluations of the current generation, so that a run killed
// mid-generation loses no evaluation: on --resume, the generation is replayed from its checkpoint
// and every x already evaluated is answered from the journal (the objective is deterministic, so
// the answer is the one the evaluation would give again).
//
// File format: one record a line, `x_1 ... x_n | F1 F2 ;` with every number as a C99 hex float
// (exact). A line that does not end with ` ;` (a write torn by kill -9) is dropped on load.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

namespace felis::optimize {

class EvaluationJournal {
 public:
  /// Opens (creating if needed) the journal; with `keep_existing`, loads its complete records and
  /// rewrites the file without a torn tail; otherwise starts empty. Throws std::runtime_error if
  /// the file cannot be written.
  EvaluationJournal(std::filesystem::path file, std::size_t dimension, bool keep_existing);
  ~EvaluationJournal();
  EvaluationJournal(const EvaluationJournal&) = delete;
  EvaluationJournal& operator=(const EvaluationJournal&) = delete;

  /// The recorded result for exactly this x (bit for bit), if any. Thread-safe.
  std::optional<std::array<double, 2>> find(const std::vector<double>& x) const;
  /// Records a result and flushes it to the operating system. Thread-safe.
  void append(const std::vector<double>& x, const std::array<double, 2>& f);
  /// Forgets every record and empties the file (after a checkpoint made them redundant).
  void clear();
  /// Number of records held.
  std::size_t size() const;

 private:
  using Key = std::vector<std::uint64_t>;
  static Key key_of(const std::vector<double>& x);
  void open_for_append(const char* mode);

  std::filesystem::path file_;
  std::size_t dimension_;
  mutable std::mutex mutex_;
  std::map<Key, std::array<double, 2>> records_;
  std::FILE* stream_ = nullptr;
};

/// One journal line (with its newline) for x and f, in the format above.
std::string format_journal_record(const std::vector<double>& x, const std::array<double, 2>& f);
/// Parses one line (without newline); nullopt if it is incomplete or malformed.
std::optional<std::pair<std::vector<double>, std::array<double, 2>>> parse_journal_record(
    const std::string& line, std::size_t dimension);

}  // namespace felis::optimize
