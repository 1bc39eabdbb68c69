// A deterministic batch evaluator over std::thread: jobs 0..count-1 are handed out through an
// atomic counter (work stealing), each result is stored at its index, so the outcome never depends
// on the thread count or on the order in which jobs finish.
#pragma once

#include <cstddef>
#include <functional>

namespace felis::optimize {

/// Hardware threads (std::thread::hardware_concurrency(), at least 1).
unsigned default_thread_count();

class ParallelEvaluator {
 public:
  /// threads: worker threads per batch (0 = default_thread_count()).
  explicit ParallelEvaluator(unsigned threads = 0);

  /// Runs job(i) for every i in [0, count), each exactly once, on up to threads() threads
  /// (the calling thread is one of them). job must write its result by index. If jobs throw,
  /// the remaining jobs are skipped and the exception of the lowest failing index is rethrown.
  void run(std::size_t count, const std::function<void(std::size_t)>& job) const;

  unsigned threads() const { return threads_; }

 private:
  unsigned threads_;
};

}  // namespace felis::optimize
