#include "scenarios/optimize_loader.hpp"

#include "engine/optimize/analytic_objectives.hpp"
#include "scenarios/config/config_reader.hpp"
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

void read_settings(MapReader& root, optimize::Nsga2Settings& s) {
  s.population = static_cast<unsigned>(root.integer_in("population", 128, Range::at_least(1)));
  s.generations = static_cast<unsigned>(root.integer_in("generations", 200, Range::at_least(0)));
  s.seed = static_cast<unsigned>(root.integer_in("seed", 1, Range::at_least(0)));
  s.initial_spread = root.number_in("initial_spread", 0.0, Range::closed(0.0, 1.0));
  read_operator(root.optional_map("crossover"), s.crossover_probability,
                s.crossover_distribution_index, Range{0.0, 1.0, true, false});
  read_operator(root.optional_map("mutation"), s.mutation_probability,
                s.mutation_distribution_index, Range::closed(0.0, 1.0));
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

std::vector<optimize::FreeParameter> free_parameters_of(const ParameterFile& file) {
  std::vector<optimize::FreeParameter> result;
  for (const ParameterEntry& e : file.free_parameters()) {
    result.push_back({e.name, e.lower, e.upper, e.value});
  }
  return result;
}

}  // namespace

OptimizeSpec load_optimize_spec(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  config::Document document = config::Document::load(file);
  config::apply_overrides(document, overrides);
  MapReader root = document.root();

  OptimizeSpec spec;
  spec.file = file;
  spec.name = root.string("name", file.stem().string());
  if (spec.name.empty() || spec.name.find('/') != std::string::npos) {
    root.fail("name", "expected a folder name (not empty, no '/'), got '" + spec.name + "'");
  }
  spec.problem = root.choice("problem", "episodes", {"episodes", "zdt1"}) == "zdt1"
                     ? OptimizeProblem::zdt1
                     : OptimizeProblem::episodes;
  read_settings(root, spec.settings);
  spec.duration = root.number_in("duration", spec.duration, Range::above(0.0));
  spec.aggregate = optimize::parse_aggregate(root.choice("aggregate", "sum", {"sum", "worst"}));

  if (spec.problem == OptimizeProblem::episodes) {
    spec.scenario_files = read_scenario_files(root, document.directory());
    spec.parameter_path = root.path("parameters");
    spec.parameter_file = load_parameter_file(spec.parameter_path);
    spec.free_parameters = free_parameters_of(spec.parameter_file);
    if (spec.free_parameters.empty()) {
      root.fail("parameters", "the parameter set has no free parameter (give some a `range`)");
    }
    root.ignore("zdt1_dimension");
  } else {
    spec.zdt1_dimension = root.integer_in("zdt1_dimension", 30, Range::closed(2, 1000));
    spec.free_parameters = optimize::Zdt1Objective(spec.zdt1_dimension).parameters();
    root.ignore("scenarios");
    root.ignore("parameters");
  }

  if (const std::string why = optimize::settings_problem(spec.settings, spec.free_parameters);
      !why.empty()) {
    const bool about_population = why.rfind("population", 0) == 0;
    const bool about_crossover = why.find("crossover") != std::string::npos;
    root.fail(about_population                 ? "population"
              : about_crossover                ? "crossover"
              : why.rfind("parameter", 0) == 0 ? "parameters"
                                               : "mutation",
              why);
  }
  root.finish();

  // The scenario files are read after this file is known to be sound, so their errors come second.
  for (const std::filesystem::path& scenario_file : spec.scenario_files) {
    ScenarioSpec scenario = load_scenario(scenario_file);
    scenario.episode.duration = spec.duration;
    scenario.episode.stop_on_fall = true;
    spec.scenarios.push_back(std::move(scenario));
  }
  return spec;
}

}  // namespace felis::scenarios
