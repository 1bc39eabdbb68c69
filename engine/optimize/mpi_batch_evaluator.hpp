// Rank 0's batch evaluator for `felis optimize --mpi`: a dynamic work queue over the worker
// ranks. Each worker rank holds as many jobs as it has threads; whenever a result comes back, its
// rank gets the next unsent individual, so a rank whose episodes stop early (the cat fell) simply
// takes more of them. Results are delivered by index, so the outcome is the thread evaluator's,
// bit for bit. No mpi.h here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/optimize/batch_evaluator.hpp"
#include "engine/optimize/mpi_world.hpp"

namespace felis::optimize {

class MpiBatchEvaluator final : public BatchEvaluator {
 public:
  /// Rank 0 of a job of at least 2 ranks. Waits for every worker's hello (serve_evaluations) and
  /// checks that it evaluates `dimension` variables. Throws std::runtime_error naming the rank if
  /// a worker cannot evaluate (e.g. "rank 2 cannot evaluate: <its error>"), MpiTornDown if the
  /// job is torn down meanwhile, std::invalid_argument if called on a worker rank or alone.
  MpiBatchEvaluator(MpiWorld& world, std::size_t dimension);
  /// Stops the workers (MpiWorld::stop_workers).
  ~MpiBatchEvaluator() override;

  /// The objective argument is not used here: each worker evaluates its own copy. If evaluations
  /// fail, no further job is sent, the jobs in flight are collected, and the failure of the
  /// lowest index is thrown as std::runtime_error("rank R: individual I: <what>"). Throws
  /// MpiTornDown (SIGTERM/SIGINT on rank 0) and MpiFailure (communication).
  void evaluate(const Objective& objective, const std::vector<std::vector<double>>& xs,
                const ResultSink& done) override;
  /// "MPI: 2 worker ranks x 1 thread" (or "..., 5 threads in all" when they differ).
  std::string description() const override;

  /// Evaluations done by each rank so far (index = rank; entry 0 is always 0).
  const std::vector<unsigned long long>& evaluations_per_rank() const { return evaluations_; }
  /// Threads (jobs in flight) of each rank (index = rank; entry 0 is 0).
  const std::vector<unsigned>& threads_per_rank() const { return capacity_; }
  /// Wall time spent in evaluate() [s], all batches (with a trivial objective: the
  /// communication cost).
  double batch_seconds() const { return batch_seconds_; }
  /// Batches evaluated (calls of evaluate()).
  unsigned long long batches() const { return batches_; }

 private:
  MpiWorld& world_;
  std::size_t dimension_;
  std::vector<unsigned> capacity_;
  std::vector<unsigned long long> evaluations_;
  double batch_seconds_ = 0.0;
  unsigned long long batches_ = 0;
};

}  // namespace felis::optimize
