#include "scenarios/optimize_loader.hpp"

#include <algorithm>

#include "engine/optimize/analytic_objectives.hpp"
#include "engine/optimize/output_files.hpp"
#include "scenarios/config/config_error.hpp"
#include "scenarios/config/config_reader.hpp"
#include "scenarios/config/file_snapshot.hpp"
#include "scenarios/optimize_terms_loader.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;

void read_operator(MapReader op, double& probability, double& distribution_index,
                   const Range& probability_range) {
  probability = op.number_in("probability", probability, probability_range);
  distribution_index =
      op.number_in("distribution_index", distribution_index, Range{1.0, 100.0, true, false});
}

void read_nsga2_settings(MapReader& root, optimize::Nsga2Settings& s) {
  s.population = static_cast<unsigned>(root.integer_in("population", 128, Range::at_least(1)));
  s.generations = static_cast<unsigned>(root.integer_in("generations", 200, Range::at_least(0)));
  s.seed = static_cast<unsigned>(root.integer_in("seed", 1, Range::at_least(0)));
  s.initial_spread = root.number_in("initial_spread", 0.0, Range::closed(0.0, 1.0));
  read_operator(root.optional_map("crossover"), s.crossover_probability,
                s.crossover_distribution_index, Range{0.0, 1.0, true, false});
  read_operator(root.optional_map("mutation"), s.mutation_probability,
                s.mutation_distribution_index, Range::closed(0.0, 1.0));
  MapReader compromise = root.optional_map("compromise");
  if (compromise.has("min_steady_speed")) {
    s.compromise_min_steady_speed =
        compromise.number_in("min_steady_speed", 0.0, Range::at_least(0.0));
  }
  root.ignore("cmaes");
}

void read_cmaes_settings(MapReader& root, optimize::CmaesSettings& s) {
  s.population = static_cast<unsigned>(root.integer_in("population", 0, Range::at_least(0)));
  s.generations = static_cast<unsigned>(root.integer_in("generations", 100, Range::at_least(0)));
  s.seed = static_cast<unsigned>(root.integer_in("seed", 1, Range::at_least(0)));
  MapReader c = root.optional_map("cmaes");
  s.sigma0 = c.number_in("sigma0", s.sigma0, Range{0.0, 1.0, false, true});
  s.restarts = c.choice("restarts", "none", {"none", "ipop"}) == "ipop"
                   ? optimize::CmaesRestarts::ipop
                   : optimize::CmaesRestarts::none;
  s.max_restarts = static_cast<unsigned>(c.integer_in("max_restarts", 9, Range::at_least(0)));
  s.ftol = c.number_in("ftol", s.ftol, Range::at_least(0.0));
  s.xtol = c.number_in("xtol", s.xtol, Range::at_least(0.0));
  for (const char* key : {"crossover", "mutation", "initial_spread", "compromise"}) {
    if (root.has(key))
      root.fail(key, std::string(key) + " is an NSGA-II setting (algorithm: cmaes)");
  }
}

// `scenarios: [walk.yaml, ...]`: resolved against the optimisation file's folder.
std::vector<std::filesystem::path> read_scenario_files(MapReader& root,
                                                       const std::filesystem::path& folder) {
  const std::vector<std::string> names = root.strings("scenarios");
  if (names.empty()) root.fail("scenarios", "expected at least one scenario file");
  std::vector<std::filesystem::path> files;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::filesystem::path file = names[i];
    if (file.is_relative()) file = folder / file;
    if (!std::filesystem::is_regular_file(file)) {
      root.fail_at_element("scenarios", i, "file not found: " + file.lexically_normal().string());
    }
    files.push_back(file.lexically_normal());
  }
  return files;
}

// The free parameters of the parameter file, starting at its values or at start_from's.
std::vector<optimize::FreeParameter> free_parameters_of(const ParameterFile& file,
                                                        const ParameterFile* start,
                                                        const MapReader& root) {
  std::vector<optimize::FreeParameter> result;
  for (const ParameterEntry& e : file.free_parameters()) {
    double value = e.value;
    if (start) {
      for (const ParameterEntry& s : start->entries) {
        if (s.name == e.name) value = s.value;
      }
      if (!(value >= e.lower && value <= e.upper)) {
        root.fail("start_from", e.name + " = " + optimize::format_number(value) +
                                    " lies outside its range [" + optimize::format_number(e.lower) +
                                    ", " + optimize::format_number(e.upper) + "] in " +
                                    file.file.string());
      }
    }
    result.push_back({e.name, e.lower, e.upper, value});
  }
  return result;
}

// Loads every scenario under every variant; an error names the variant that caused it. Every file
// read on the way (scenario, model, parameter and base files) is recorded in `files_read`.
std::vector<std::vector<ScenarioSpec>> load_all(const MapReader& root, const OptimizeSpec& spec,
                                                config::FileSnapshot& files_read) {
  const config::FileSnapshotScope record(files_read, /*record=*/true);
  std::vector<std::vector<ScenarioSpec>> loaded;
  for (const std::filesystem::path& file : spec.scenario_files) {
    std::vector<ScenarioSpec> per_variant;
    for (std::size_t v = 0; v < spec.variants.size(); ++v) {
      try {
        per_variant.push_back(load_scenario(file, spec.variants[v]));
      } catch (const config::ConfigError& e) {
        if (spec.variants[v].empty()) throw;
        root.fail_at_element("variants", v,
                             "this variant does not apply to " + file.string() + ": " + e.what());
      }
      if (per_variant.back().controller.type != "reflex") {
        root.fail("scenarios", "scenario '" + per_variant.back().name +
                                   "' cannot be optimised: its controller is not 'reflex'");
      }
    }
    loaded.push_back(std::move(per_variant));
  }
  return loaded;
}

void check_objective_fits_algorithm(const MapReader& root, const OptimizeSpec& spec) {
  if (spec.algorithm == SearchAlgorithm::cmaes) {
    if (spec.problem == OptimizeProblem::zdt1)
      root.fail("algorithm", "cmaes minimises one objective; problem: zdt1 has two");
    if (spec.objective == ObjectiveKind::paper) {
      root.fail("objective",
                "cmaes minimises one objective; objective: paper has two (F1, F2): "
                "use objective: gait, or algorithm: nsga2");
    }
    return;
  }
  // The steady speeds it reads are measures of objective: paper (one per scenario).
  if (spec.settings.compromise_min_steady_speed &&
      (spec.problem == OptimizeProblem::zdt1 || spec.objective == ObjectiveKind::gait)) {
    root.optional_map("compromise")
        .fail("min_steady_speed",
              "the compromise's speed floor reads the scenarios' steady speeds that objective: "
              "paper reports (problem: episodes)");
  }
  if (spec.objective == ObjectiveKind::gait) {
    const auto objectives = std::count_if(spec.terms.begin(), spec.terms.end(),
                                          [](const sim::GaitTerm& t) { return !t.constraint; });
    if (objectives < 2) {
      root.fail("terms", "nsga2 needs at least two terms with role: objective (got " +
                             std::to_string(objectives) + "); or use algorithm: cmaes");
    }
  }
}

}  // namespace

OptimizeSpec load_optimize_spec(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  config::Document document = config::Document::load(file);
  config::apply_overrides(document, overrides);
  MapReader root = document.root();

  OptimizeSpec spec;
  spec.file = file;
  spec.overrides = overrides;
  spec.name = root.string("name", file.stem().string());
  if (spec.name.empty() || spec.name.find('/') != std::string::npos) {
    root.fail("name", "expected a folder name (not empty, no '/'), got '" + spec.name + "'");
  }
  spec.problem = root.choice("problem", "episodes", {"episodes", "zdt1"}) == "zdt1"
                     ? OptimizeProblem::zdt1
                     : OptimizeProblem::episodes;
  spec.algorithm = root.choice("algorithm", "nsga2", {"nsga2", "cmaes"}) == "cmaes"
                       ? SearchAlgorithm::cmaes
                       : SearchAlgorithm::nsga2;
  if (spec.algorithm == SearchAlgorithm::nsga2) {
    read_nsga2_settings(root, spec.settings);
  } else {
    read_cmaes_settings(root, spec.cmaes);
  }
  spec.objective = root.choice("objective", "paper", {"paper", "gait"}) == "gait"
                       ? ObjectiveKind::gait
                       : ObjectiveKind::paper;
  spec.duration = root.number_in("duration", spec.duration, Range::above(0.0));
  spec.aggregate = optimize::parse_aggregate(root.choice("aggregate", "sum", {"sum", "worst"}));
  spec.variant_aggregate = root.choice("variant_aggregate", "worst", {"worst", "mean"}) == "mean"
                               ? VariantAggregate::mean
                               : VariantAggregate::worst;

  if (spec.problem == OptimizeProblem::episodes) {
    spec.scenario_files = read_scenario_files(root, document.directory());
    spec.parameter_path = root.path("parameters");
    spec.parameter_file = load_parameter_file(spec.parameter_path);
    std::optional<ParameterFile> start;
    if (root.has("start_from")) {
      spec.start_from = root.path("start_from");
      start = load_parameter_file(spec.start_from);
    }
    spec.free_parameters = free_parameters_of(spec.parameter_file, start ? &*start : nullptr, root);
    spec.variants = read_variants(root);
    config::FileSnapshot files_read;
    const std::vector<std::vector<ScenarioSpec>> loaded = load_all(root, spec, files_read);
    std::vector<std::string> names;
    for (const auto& per_variant : loaded) names.push_back(per_variant.front().name);
    for (std::size_t i = 0; i < names.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (names[i] == names[j])
          root.fail_at_element("scenarios", i, "two scenarios are named '" + names[i] + "'");
      }
    }
    if (spec.objective == ObjectiveKind::gait) {
      spec.terms = read_gait_terms(root, names);
    } else if (root.has("terms")) {
      root.fail("terms", "terms belong to objective: gait (this file's objective is paper)");
    }
    spec.free_keys = read_free_keys(root, names, spec.scenario_files);
    for (const FreeScenarioKey& key : spec.free_keys)
      spec.free_parameters.push_back({key.name, key.lower, key.upper, key.start});
    if (spec.free_parameters.empty()) {
      root.fail("parameters", "the parameter set has no free parameter (give some a `range`)");
    }
    for (const auto& per_variant : loaded) {
      ScenarioSpec scenario = per_variant.front();
      scenario.episode.duration = spec.duration;
      scenario.episode.stop_on_fall = true;
      spec.scenarios.push_back(std::move(scenario));
    }
    spec.instances = std::make_shared<const ScenarioInstances>(
        spec.scenario_files, spec.variants, loaded, spec.duration, spec.parameter_file,
        spec.free_keys, std::move(files_read));
    root.ignore("zdt1_dimension");
  } else {
    spec.zdt1_dimension = root.integer_in("zdt1_dimension", 30, Range::closed(2, 1000));
    spec.free_parameters = optimize::Zdt1Objective(spec.zdt1_dimension).parameters();
    for (const char* key : {"scenarios", "parameters", "terms", "variants", "free", "start_from"})
      root.ignore(key);
  }
  check_objective_fits_algorithm(root, spec);

  const std::string why = spec.algorithm == SearchAlgorithm::nsga2
                              ? optimize::settings_problem(spec.settings, spec.free_parameters)
                              : optimize::cmaes_settings_problem(spec.cmaes, spec.free_parameters);
  if (!why.empty()) {
    const bool about_population = why.rfind("population", 0) == 0;
    const bool about_crossover = why.find("crossover") != std::string::npos;
    const bool about_sigma = why.rfind("sigma0", 0) == 0;
    if (about_sigma) root.optional_map("cmaes").fail("sigma0", why);
    root.fail(about_population                 ? "population"
              : about_crossover                ? "crossover"
              : why.rfind("parameter", 0) == 0 ? "parameters"
                                               : "mutation",
              why);
  }
  root.finish();
  return spec;
}

}  // namespace felis::scenarios
