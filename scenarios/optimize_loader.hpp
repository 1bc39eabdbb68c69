// `felis optimize` configuration files (configs/optimize.yaml) -> OptimizeSpec, with
// `--set dotted.key=value` overrides applied first. Keys and defaults: docs/optimize.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/optimize/aggregate_objective.hpp"
#include "engine/optimize/nsga2_runner.hpp"
#include "scenarios/parameter_file.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

/// What is optimised.
enum class OptimizeProblem {
  episodes,  ///< The cat: each individual runs every scenario (default).
  zdt1       ///< The analytic ZDT1 problem (no simulator): for checking the machinery.
};

struct OptimizeSpec {
  std::filesystem::path file;  ///< The optimisation file itself.
  std::string name;  ///< `name`, default the file's stem; output results/optimization/<name>/.
  OptimizeProblem problem = OptimizeProblem::episodes;  ///< `problem: episodes | zdt1`.
  optimize::Nsga2Settings settings;  ///< population, generations, seed, crossover, mutation.
  double duration = 5.0;  ///< [s] `duration`: episode length, replaces each scenario's. Paper: 5.
  optimize::Aggregate aggregate = optimize::Aggregate::sum;  ///< `aggregate: sum | worst`.
  std::vector<std::filesystem::path> scenario_files;         ///< `scenarios`, resolved.
  std::vector<ScenarioSpec> scenarios;   ///< Loaded, with duration set and stop_on_fall on.
  std::filesystem::path parameter_path;  ///< `parameters`: the parameter set (free = has range).
  ParameterFile parameter_file;          ///< Loaded (problem: episodes).
  int zdt1_dimension = 30;               ///< `zdt1_dimension` (problem: zdt1), default 30.
  /// The free parameters in file order (problem: zdt1: x1..xn on [0, 1]).
  std::vector<optimize::FreeParameter> free_parameters;
};

/// Throws config::ConfigError (file:line:col) for any problem in the file or in the files it
/// names, including populations pagmo's NSGA-II refuses (explained in our words).
OptimizeSpec load_optimize_spec(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides = {});

}  // namespace felis::scenarios
