// `felis optimize` configuration files (configs/optimize.yaml, configs/optimize/*.yaml) ->
// OptimizeSpec, with `--set dotted.key=value` overrides applied first. Every key and its default:
// docs/optimize.md.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/optimize/aggregate_objective.hpp"
#include "engine/optimize/cmaes_runner.hpp"
#include "engine/optimize/nsga2_runner.hpp"
#include "engine/sim/gait_terms.hpp"
#include "scenarios/episode_objective.hpp"
#include "scenarios/parameter_file.hpp"
#include "scenarios/scenario_instances.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

/// What is optimised.
enum class OptimizeProblem {
  episodes,  ///< The cat: each individual runs every scenario (default).
  zdt1       ///< The analytic ZDT1 problem (no simulator): for checking the machinery.
};

/// `algorithm`.
enum class SearchAlgorithm {
  nsga2,  ///< pagmo's NSGA-II over two or more objectives (default, as in the paper)
  cmaes   ///< pagmo's CMA-ES over one (summed) cost
};

/// `objective`.
enum class ObjectiveKind {
  paper,  ///< F1, F2 of eqs 28-33 (default)
  gait    ///< the terms of `terms:` (engine/sim/gait_terms.hpp)
};

struct OptimizeSpec {
  std::filesystem::path file;          ///< The optimisation file itself.
  std::vector<std::string> overrides;  ///< The --set arguments it was loaded with.
  std::string name;  ///< `name`, default the file's stem; output results/optimization/<name>/.
  OptimizeProblem problem = OptimizeProblem::episodes;  ///< `problem: episodes | zdt1`.
  SearchAlgorithm algorithm = SearchAlgorithm::nsga2;   ///< `algorithm: nsga2 | cmaes`.
  optimize::Nsga2Settings settings;  ///< NSGA-II: population, generations, seed, operators.
  optimize::CmaesSettings cmaes;     ///< CMA-ES: population, generations, seed, `cmaes:` keys.
  ObjectiveKind objective = ObjectiveKind::paper;  ///< `objective: paper | gait`.
  std::vector<sim::GaitTerm> terms;                ///< `terms` (objective: gait).
  double duration = 5.0;  ///< [s] `duration`: episode length, replaces each scenario's. Paper: 5.
  optimize::Aggregate aggregate = optimize::Aggregate::sum;  ///< `aggregate: sum | worst` (paper).
  VariantAggregate variant_aggregate = VariantAggregate::worst;  ///< `variant_aggregate`.
  std::vector<std::vector<std::string>> variants;     ///< `variants`: overrides of each (>= 1).
  std::vector<std::filesystem::path> scenario_files;  ///< `scenarios`, resolved.
  std::vector<ScenarioSpec> scenarios;     ///< Loaded as written (first variant), duration set.
  std::filesystem::path parameter_path;    ///< `parameters`: the parameter set (free = has range).
  ParameterFile parameter_file;            ///< Loaded (problem: episodes).
  std::filesystem::path start_from;        ///< `start_from`: start values (empty: the parameters').
  std::vector<FreeScenarioKey> free_keys;  ///< `free`: free scalars of the scenarios.
  /// Every (scenario, variant) episode a candidate runs (problem: episodes).
  std::shared_ptr<const ScenarioInstances> instances;
  int zdt1_dimension = 30;  ///< `zdt1_dimension` (problem: zdt1), default 30.
  /// The free parameters in file order, then the free scenario keys (problem: zdt1: x1..xn on
  /// [0, 1]); `value` is the start.
  std::vector<optimize::FreeParameter> free_parameters;
};

/// Throws config::ConfigError (file:line:col) for any problem in the file or in the files it
/// names, including populations pagmo refuses (explained in our words).
OptimizeSpec load_optimize_spec(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides = {});

}  // namespace felis::scenarios
