// `felis optimize --algorithm nsga2`: pagmo2's NSGA-II over an Objective of two or more
// objectives, one generation at a time, with a deterministic parallel batch evaluator,
// per-generation outputs and checkpoints, and exact resume. pagmo itself is included only in
// nsga2_runner.cpp (and cmaes_runner.cpp). Files written into RunOptions::out_dir:
// docs/optimize.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/optimize/objective.hpp"
#include "engine/optimize/search_run.hpp"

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
  /// The compromise is chosen among the front members whose every "<scenario>.steady_speed"
  /// measure is at least this (m/s; `compromise.min_steady_speed`), or from the whole front if
  /// none is (a note in the log says so). Unset (default): the whole front. Never changes the
  /// evolution, only which member is the answer.
  std::optional<double> compromise_min_steady_speed;
};

/// The front members (indices into values) whose every measure named "<...>.steady_speed" is at
/// least min_speed: all of `front` if no measure has such a name.
std::vector<std::size_t> members_at_least_as_fast(const std::vector<std::size_t>& front,
                                                  const std::vector<Evaluation>& values,
                                                  const std::vector<std::string>& value_names,
                                                  double min_speed);

/// "" if pagmo's NSGA-II accepts these settings and bounds; otherwise the reason, in our words
/// (e.g. "population must be a multiple of 4 and at least 8 (NSGA-II pairs parents in
/// tournaments of 4), got 10: use 8 or 12").
std::string settings_problem(const Nsga2Settings& settings,
                             const std::vector<FreeParameter>& parameters);

/// Runs (or, with options.resume, continues) the optimisation. The answer (result.best_x) is the
/// compromise of the final front. Throws std::invalid_argument for settings_problem() reasons,
/// for an objective with fewer than two objectives and for a checkpoint made with different
/// settings, and
/// std::runtime_error for file problems; exceptions from the objective propagate.
OptimizationResult run_nsga2(const Objective& objective,
                             const std::vector<FreeParameter>& parameters,
                             const Nsga2Settings& settings, const RunOptions& options);

}  // namespace felis::optimize
