// How a search evaluates a batch of candidates: on this process's threads, or on MPI worker
// ranks (engine/optimize/mpi_batch_evaluator.hpp). Results are stored by index, so they never
// depend on the evaluator or the thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "engine/optimize/objective.hpp"
#include "engine/optimize/parallel_evaluator.hpp"

namespace felis::optimize {

class BatchEvaluator {
 public:
  /// Called with the (index, values) of each finished evaluation.
  using ResultSink = std::function<void(std::size_t, const Evaluation&)>;
  virtual ~BatchEvaluator();
  /// Calls done(i, objective.evaluate(xs[i])) exactly once for every i, in any order, possibly
  /// from several threads at once (done is thread-safe). An evaluator may evaluate a copy of the
  /// objective elsewhere (another process). Throws if an evaluation failed (after the others
  /// have come back), and std::runtime_error for communication failures.
  virtual void evaluate(const Objective& objective, const std::vector<std::vector<double>>& xs,
                        const ResultSink& done) = 0;
  /// For the log, e.g. "threads 2" or "MPI: 2 worker ranks x 1 thread".
  virtual std::string description() const = 0;
};

/// The default batch evaluator: a ParallelEvaluator's threads on this process.
class ThreadBatchEvaluator final : public BatchEvaluator {
 public:
  /// threads: 0 = all hardware threads.
  explicit ThreadBatchEvaluator(unsigned threads) : evaluator_(threads) {}
  void evaluate(const Objective& objective, const std::vector<std::vector<double>>& xs,
                const ResultSink& done) override;
  std::string description() const override;

 private:
  ParallelEvaluator evaluator_;
};

}  // namespace felis::optimize
