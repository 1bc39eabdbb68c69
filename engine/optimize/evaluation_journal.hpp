// An append-only record of finished evaluations of the current generation, so that a run killed
// mid-generation loses no evaluation: on --resume, the generation is replayed from its checkpoint
// and every x already evaluated is answered from the journal (the objective is deterministic, so
// the answer is the one the evaluation would give again).
//
// File format: one record a line, `x_1 ... x_n | v_1 ... v_m ;` (m values: the objectives, then
// the measures) with every number as a C99 hex float
// (exact). A line that does not end with ` ;` (a write torn by kill -9) is dropped on load.
#pragma once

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
  /// Opens (creating if needed) the journal of records with `dimension` decision variables and
  /// `value_count` values; with `keep_existing`, loads its complete records and rewrites the file
  /// without a torn tail; otherwise starts empty. Throws std::runtime_error if the file cannot be
  /// written.
  EvaluationJournal(std::filesystem::path file, std::size_t dimension, std::size_t value_count,
                    bool keep_existing);
  ~EvaluationJournal();
  EvaluationJournal(const EvaluationJournal&) = delete;
  EvaluationJournal& operator=(const EvaluationJournal&) = delete;

  /// The recorded result for exactly this x (bit for bit), if any. Thread-safe.
  std::optional<std::vector<double>> find(const std::vector<double>& x) const;
  /// Records a result and flushes it to the operating system. Thread-safe.
  void append(const std::vector<double>& x, const std::vector<double>& values);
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
  std::size_t value_count_;
  mutable std::mutex mutex_;
  std::map<Key, std::vector<double>> records_;
  std::FILE* stream_ = nullptr;
};

/// One journal line (with its newline) for x and its values, in the format above.
std::string format_journal_record(const std::vector<double>& x, const std::vector<double>& values);
/// Parses one line (without newline); nullopt if it is incomplete or malformed.
std::optional<std::pair<std::vector<double>, std::vector<double>>> parse_journal_record(
    const std::string& line, std::size_t dimension, std::size_t value_count);

}  // namespace felis::optimize
