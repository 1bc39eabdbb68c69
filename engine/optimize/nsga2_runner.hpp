// `felis optimize`'s engine: pagmo2's NSGA-II over an Objective, one generation at a time, with a
// deterministic parallel batch evaluator, per-generation outputs and checkpoints, and exact resume.
// (The only header of felis that stands in front of pagmo; pagmo itself is included only in
// nsga2_runner.cpp.) Files written into RunOptions::out_dir: docs/optimize.md.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/optimize/objective.hpp"

namespace felis::optimize {

/// NSGA-II settings (pagmo::nsga2 with simulated binary crossover and polynomial mutation).
struct Nsga2Settings {
  unsigned population = 128;   ///< Individuals; pagmo needs a multiple of 4, >= 8. Paper: 128.
  unsigned generations = 200;  ///< Generations evolved after the initial population. Paper: 200.
  unsigned seed = 1;           ///< Population seed; the algorithm uses seed + 1. Default 1.
  double crossover_probability = 0.3;  ///< SBX crossover probability, in [0, 1). Paper: 0.3.
  double crossover_distribution_index = 10.0;  ///< SBX eta_c, in [1, 100). pagmo's default 10.
  double mutation_probability = 0.3;  ///< Polynomial mutation probability, in [0, 1]. Paper: 0.3.
  double mutation_distribution_index = 50.0;  ///< Mutation eta_m, in [1, 100). pagmo's default 50.
  unsigned threads = 0;  ///< Evaluation threads, 0 = all hardware threads. Never changes results.
  /// Initial population: 0 (default) = uniform over each parameter's range (pagmo's own); > 0 =
  /// individual 0 at the parameter file's values and the others at value + initial_spread x
  /// (upper - lower) x U(-1, 1), clipped to the range (a search started from a known solution).
  double initial_spread = 0.0;
};

/// Evaluates the batches of a run (the initial population, then each generation's offspring).
/// run_nsga2 uses a thread evaluator of Nsga2Settings::threads unless RunOptions::evaluator
/// names another one (the MPI evaluator, engine/optimize/mpi_batch_evaluator.hpp).
class BatchEvaluator {
 public:
  /// Called with the (index, (F1, F2)) of each finished evaluation.
  using ResultSink = std::function<void(std::size_t, const std::array<double, 2>&)>;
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

/// Where and how a run writes.
struct RunOptions {
  std::filesystem::path out_dir;  ///< Output folder (created). Required.
  bool resume = false;            ///< Continue from out_dir/checkpoint.bin if there is one.
  std::ostream* progress =
      nullptr;  ///< One progress line per generation (e.g. &std::cerr); null = quiet.
  /// Describes the problem beyond the parameters (scenarios, duration, aggregate, ...). Stored in
  /// the checkpoint; a resume whose signature differs is refused. Default "".
  std::string signature;
  /// Evaluates the batches; null (default) = a thread evaluator of Nsga2Settings::threads.
  /// Results never depend on the evaluator. Not owned.
  BatchEvaluator* evaluator = nullptr;
};

/// The final population and its front.
struct OptimizationResult {
  std::vector<std::vector<double>> x;    ///< Decision vectors, population order.
  std::vector<std::array<double, 2>> f;  ///< (F1, F2) of each individual.
  std::vector<std::size_t> rank;         ///< Non-domination rank (0 = Pareto front).
  std::vector<std::size_t> pareto;       ///< Rank-0 indices ordered by F1, F2 (as pareto.csv).
  std::size_t compromise = 0;            ///< Index of the compromise (see compromise_index).
  unsigned generations_done = 0;         ///< Generations evolved in total (resumes included).
  unsigned long long evaluations = 0;    ///< Objective calls made by this process.
  double seconds = 0.0;                  ///< Wall time of this process's run [s].
};

/// "" if pagmo's NSGA-II accepts these settings and bounds; otherwise the reason, in our words
/// (e.g. "population must be a multiple of 4 and at least 8 (NSGA-II pairs parents in
/// tournaments of 4), got 10: use 8 or 12").
std::string settings_problem(const Nsga2Settings& settings,
                             const std::vector<FreeParameter>& parameters);

/// Runs (or, with options.resume, continues) the optimisation. Throws std::invalid_argument for
/// settings_problem() reasons and for a checkpoint made with different settings, and
/// std::runtime_error for file problems; exceptions from the objective propagate.
OptimizationResult run_nsga2(const Objective& objective,
                             const std::vector<FreeParameter>& parameters,
                             const Nsga2Settings& settings, const RunOptions& options);

}  // namespace felis::optimize
