#include "scenarios/optimize_loader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "scenarios/config/config_error.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(FELIS_SOURCE_DIR) / "configs";

// Writes `text` as a file inside configs/ (so that walk.yaml etc. resolve) and returns its path.
fs::path write_config(const std::string& name, const std::string& text) {
  const fs::path folder = fs::temp_directory_path() / "felis_optimize_loader_test";
  fs::create_directories(folder);
  const fs::path file = folder / name;
  std::ofstream(file) << text;
  return file;
}

std::string error_of(const fs::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    load_optimize_spec(file, overrides);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kZdt1 =
    "name: tiny\nproblem: zdt1\nzdt1_dimension: 4\npopulation: 8\ngenerations: 3\nseed: 7\n";

TEST(LoadOptimizeSpec, ReadsThePaperFile) {
  const OptimizeSpec spec = load_optimize_spec(kConfigs / "optimize.yaml");
  EXPECT_EQ(spec.name, "paper");
  EXPECT_EQ(spec.problem, OptimizeProblem::episodes);
  // The paper's settings (section IV).
  EXPECT_EQ(spec.settings.population, 128u);
  EXPECT_EQ(spec.settings.generations, 200u);
  EXPECT_DOUBLE_EQ(spec.settings.crossover_probability, 0.3);
  EXPECT_DOUBLE_EQ(spec.settings.mutation_probability, 0.3);
  EXPECT_DOUBLE_EQ(spec.duration, 5.0);
  EXPECT_EQ(spec.aggregate, optimize::Aggregate::sum);
  ASSERT_EQ(spec.scenarios.size(), 3u);
  for (const ScenarioSpec& scenario : spec.scenarios) {
    EXPECT_TRUE(scenario.episode.stop_on_fall);
    EXPECT_DOUBLE_EQ(scenario.episode.duration, 5.0);
  }
  // The paper counts 32 free parameters (8 PF + 24 reflex); configs/params/paper.yaml frees 32.
  EXPECT_EQ(spec.free_parameters.size(), 32u);
  EXPECT_EQ(spec.free_parameters.front().name, "phi_1_H");
  EXPECT_DOUBLE_EQ(spec.free_parameters.front().lower, -2.0);
  EXPECT_DOUBLE_EQ(spec.free_parameters.front().upper, 10.0);
}

TEST(LoadOptimizeSpec, OverridesChangeSettingsAndDuration) {
  const OptimizeSpec spec = load_optimize_spec(
      kConfigs / "optimize.yaml", {"population=8", "generations=6", "seed=7", "duration=1",
                                   "aggregate=worst", "crossover.probability=0.5"});
  EXPECT_EQ(spec.settings.population, 8u);
  EXPECT_EQ(spec.settings.generations, 6u);
  EXPECT_EQ(spec.settings.seed, 7u);
  EXPECT_DOUBLE_EQ(spec.settings.crossover_probability, 0.5);
  EXPECT_EQ(spec.aggregate, optimize::Aggregate::worst);
  for (const ScenarioSpec& scenario : spec.scenarios) {
    EXPECT_DOUBLE_EQ(scenario.episode.duration, 1.0);
  }
}

TEST(LoadOptimizeSpec, AnalyticProblemNeedsNoScenarios) {
  const OptimizeSpec spec = load_optimize_spec(write_config("zdt1.yaml", kZdt1));
  EXPECT_EQ(spec.problem, OptimizeProblem::zdt1);
  EXPECT_EQ(spec.free_parameters.size(), 4u);
  EXPECT_TRUE(spec.scenarios.empty());
  // Defaults: crossover and mutation 0.3 as in the paper, pagmo's distribution indices.
  EXPECT_DOUBLE_EQ(spec.settings.mutation_probability, 0.3);
  EXPECT_DOUBLE_EQ(spec.settings.crossover_distribution_index, 10.0);
  EXPECT_DOUBLE_EQ(spec.settings.mutation_distribution_index, 50.0);
}

TEST(LoadOptimizeSpec, CompromiseSpeedFloorBelongsToThePaperObjective) {
  EXPECT_FALSE(load_optimize_spec(kConfigs / "optimize.yaml").settings.compromise_min_steady_speed);
  const OptimizeSpec spec = load_optimize_spec(write_config(
      "paper_compromise.yaml", "population: 8\nscenarios: [" + (kConfigs / "walk.yaml").string() +
                                   "]\nparameters: " + (kConfigs / "params/paper.yaml").string() +
                                   "\ncompromise:\n  min_steady_speed: 0.15\n"));
  ASSERT_TRUE(spec.settings.compromise_min_steady_speed);
  EXPECT_DOUBLE_EQ(*spec.settings.compromise_min_steady_speed, 0.15);
  const fs::path zdt1 =
      write_config("zdt1_compromise.yaml", kZdt1 + "compromise:\n  min_steady_speed: 0.1\n");
  EXPECT_NE(error_of(zdt1).find("zdt1_compromise.yaml:8:21: error: the compromise's speed floor "
                                "reads the scenarios' steady speeds"),
            std::string::npos)
      << error_of(zdt1);
  const fs::path negative =
      write_config("negative_compromise.yaml", kZdt1 + "compromise:\n  min_steady_speed: -1\n");
  EXPECT_NE(error_of(negative).find("negative_compromise.yaml:8:21: error:"), std::string::npos)
      << error_of(negative);
}

TEST(LoadOptimizeSpec, PopulationPagmoRefusesIsExplainedAtTheValue) {
  const fs::path file = write_config("pop10.yaml", kZdt1);
  EXPECT_EQ(error_of(file, {"population=10"}),
            file.string() +
                ":4:13: error: population must be a multiple of 4 and at least 8 (NSGA-II "
                "selects parents in tournaments over groups of 4), got 10: use 8 or 12 (from "
                "--set population=10)");
  const fs::path six = write_config("pop6.yaml", "problem: zdt1\npopulation: 6\n");
  EXPECT_NE(error_of(six).find("pop6.yaml:2:13: error: population must be a multiple of 4"),
            std::string::npos);
}

TEST(LoadOptimizeSpec, ConfigErrorsCarryFileLineColumn) {
  const fs::path typo = write_config("typo.yaml", kZdt1 + "generatoins: 4\n");
  EXPECT_NE(error_of(typo).find("typo.yaml:7:1: error: unknown key 'generatoins' (did you mean "
                                "'generations'?)"),
            std::string::npos);
  const fs::path aggregate =
      write_config("aggregate.yaml", "problem: zdt1\npopulation: 8\naggregate: mean\n");
  EXPECT_NE(error_of(aggregate).find("aggregate.yaml:3:12: error:"), std::string::npos);
  const fs::path probability =
      write_config("cr.yaml", "problem: zdt1\npopulation: 8\ncrossover: {probability: 1}\n");
  EXPECT_NE(error_of(probability).find("cr.yaml:3:26: error: expected"), std::string::npos);
  const fs::path missing = write_config(
      "missing.yaml", "population: 8\nscenarios: [nowhere.yaml]\nparameters: x.yaml\n");
  EXPECT_NE(error_of(missing).find("missing.yaml:2:13: error: file not found:"), std::string::npos);
}

}  // namespace
}  // namespace felis::scenarios

namespace felis::scenarios {
namespace {

// A gait search over the committed gait scenarios (absolute paths: the file lives in /tmp).
std::string gait_file(const std::string& extra, const std::string& algorithm = "cmaes") {
  const std::string configs = kConfigs.string();
  return "name: gait_test\nalgorithm: " + algorithm +
         "\nobjective: gait\npopulation: 8\ngenerations: 2\nseed: 3\nduration: 0.3\n"
         "scenarios: [" +
         configs + "/walk.yaml, " + configs +
         "/trot.yaml]\n"
         "parameters: " +
         configs + "/params/optimized.yaml\n" + extra;
}

const std::string kTerms =
    "terms:\n"
    "  - {measure: survival}\n"
    "  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], tolerance: 0.01}\n"
    "  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 50}\n";

// A CMA-ES gait search of one scenario file with the given `free:` block and a survival term.
std::string one_scenario_search(const std::string& name, const fs::path& scenario,
                                const std::string& free_block) {
  return "name: " + name +
         "\nalgorithm: cmaes\nobjective: gait\npopulation: 8\ngenerations: 2\nseed: 3\n"
         "duration: 0.3\nscenarios: [" +
         scenario.string() + "]\nparameters: " + kConfigs.string() + "/params/optimized.yaml\n" +
         free_block + "terms:\n  - {measure: survival}\n";
}

TEST(LoadOptimizeSpec, ReadsACmaesGaitSearch) {
  const fs::path file = write_config(
      "gait.yaml", gait_file("cmaes: {sigma0: 0.05, restarts: ipop, max_restarts: 3}\n"
                             "variants: [{start.drop_height: 0.005}, {terrain.friction: 0.7}]\n"
                             "variant_aggregate: mean\n"
                             "free: {walk.controller.cpg.period: [0.6, 1.3]}\n" +
                             kTerms));
  const OptimizeSpec spec = load_optimize_spec(file);
  EXPECT_EQ(spec.algorithm, SearchAlgorithm::cmaes);
  EXPECT_EQ(spec.objective, ObjectiveKind::gait);
  EXPECT_EQ(spec.cmaes.population, 8u);
  EXPECT_DOUBLE_EQ(spec.cmaes.sigma0, 0.05);
  EXPECT_EQ(spec.cmaes.restarts, optimize::CmaesRestarts::ipop);
  EXPECT_EQ(spec.cmaes.max_restarts, 3u);
  EXPECT_EQ(spec.variant_aggregate, VariantAggregate::mean);
  ASSERT_EQ(spec.variants.size(), 2u);
  EXPECT_EQ(spec.variants[1], std::vector<std::string>{"terrain.friction=0.7"});
  ASSERT_EQ(spec.terms.size(), 3u);
  // survival's defaults: band [0, 0], weight 100.
  EXPECT_EQ(spec.terms[0].measure, sim::GaitMeasure::survival);
  EXPECT_DOUBLE_EQ(spec.terms[0].weight, 100.0);
  EXPECT_EQ(spec.terms[1].scenarios, std::vector<std::size_t>{0});
  EXPECT_DOUBLE_EQ(spec.terms[1].lower, 0.3);
  EXPECT_DOUBLE_EQ(spec.terms[1].upper, 0.8);
  EXPECT_DOUBLE_EQ(spec.terms[1].tolerance, 0.01);
  EXPECT_EQ(spec.terms[2].faster, 1u);
  EXPECT_EQ(spec.terms[2].slower, 0u);
  EXPECT_EQ(spec.terms[2].label, "speed_order[trot>walk]");
  // The free key comes after the parameter file's free parameters, starting at walk.yaml's value.
  ASSERT_EQ(spec.free_keys.size(), 1u);
  const optimize::FreeParameter& period = spec.free_parameters.back();
  EXPECT_EQ(period.name, "walk.controller.cpg.period");
  EXPECT_DOUBLE_EQ(period.lower, 0.6);
  EXPECT_DOUBLE_EQ(period.upper, 1.3);
  EXPECT_DOUBLE_EQ(period.value, spec.scenarios[0].controller.cpg.period);
  EXPECT_EQ(spec.instances->dimension(), spec.free_parameters.size());
}

// A free key starts at the value the scenario file gives it, also when a `base:` file writes it:
// here the stage file sets only the period, and drive and stance fraction come from walk.yaml.
// The expected starts are what the scenario loader reads from the same file.
TEST(LoadOptimizeSpec, AFreeKeyStartsAtTheValueOfTheScenariosBaseFile) {
  const fs::path scenario =
      write_config("based_walk.yaml", "base: " + (kConfigs / "walk.yaml").string() +
                                          "\ncontroller:\n  cpg:\n    period: 0.9\n");
  const fs::path file = write_config(
      "based.yaml", one_scenario_search("based", scenario,
                                        "free:\n  walk.controller.cpg.period: [0.6, 1.3]\n"
                                        "  walk.controller.cpg.drive: [0.7, 1.6]\n"
                                        "  walk.controller.cpg.stance_fraction: [0.45, 0.65]\n"));
  const OptimizeSpec spec = load_optimize_spec(file);
  const std::size_t n = spec.free_parameters.size();
  ASSERT_GE(n, 3u);
  const auto& cpg = spec.scenarios[0].controller.cpg;
  EXPECT_DOUBLE_EQ(spec.free_parameters[n - 3].value, 0.9);
  EXPECT_DOUBLE_EQ(spec.free_parameters[n - 2].value, cpg.drive);
  EXPECT_DOUBLE_EQ(spec.free_parameters[n - 1].value, cpg.stance_fraction);
  // walk.yaml's own values, not the middles of the ranges (1.15 and 0.55).
  EXPECT_NE(cpg.drive, 1.15);
  EXPECT_NE(cpg.stance_fraction, 0.55);
}

TEST(LoadOptimizeSpec, GaitSearchMistakesAreRefusedAtTheirPlace) {
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases{
      {"algorithm", gait_file(kTerms, "cmaess"), ":2:12: error: "},
      {"cmaes_paper",
       gait_file("").substr(0, gait_file("").find("objective: gait")) + "objective: paper\n" +
           gait_file("").substr(gait_file("").find("objective: gait") + 16),
       "error: cmaes minimises one objective; objective: paper has two (F1, F2)"},
      {"free_key", gait_file("free: {walk.controller.cpg.periodd: [0.8, 1.3]}\n" + kTerms),
       ":10:37: error: free key 'walk.controller.cpg.periodd' does not apply to"},
      {"free_scenario", gait_file("free: {gallop.controller.cpg.period: [0.8, 1.3]}\n" + kTerms),
       ":10:38: error: no scenario named 'gallop'"},
      {"inverted_band", gait_file("terms:\n  - {measure: steady_speed, band: [0.8, 0.3]}\n"),
       ":11:35: error: inverted band [0.8, 0.3]"},
      {"negative_weight", gait_file("terms:\n  - {measure: survival, weight: -1}\n"),
       ":11:33: error: expected a weight >= 0, got -1"},
      {"band_needed", gait_file("terms:\n  - {measure: steady_speed}\n"),
       "error: measure steady_speed needs a target"},
      {"nsga2_one_objective", gait_file("terms:\n  - {measure: survival}\n", "nsga2"),
       "error: nsga2 needs at least two terms with role: objective"},
  };
  for (const Case& c : cases) {
    const fs::path file = write_config(c.name + ".yaml", c.text);
    const std::string error = error_of(file);
    EXPECT_EQ(error.rfind(file.string(), 0), 0u) << c.name << ": " << error;
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.name << ": " << error;
  }
}

}  // namespace
}  // namespace felis::scenarios

namespace felis::scenarios {
namespace {

// The files of a scenario with free keys are read once: a search whose files change while it
// runs keeps evaluating what it started with (the candidates' results would otherwise change).
TEST(LoadOptimizeSpec, ScenarioFilesEditedDuringTheSearchChangeNothing) {
  const std::string configs = kConfigs.string();
  const fs::path walk = write_config("edited_walk.yaml", "base: " + configs +
                                                             "/walk.yaml\n"
                                                             "name: walk\n"
                                                             "terrain: {friction: 0.8}\n");
  const fs::path file = write_config(
      "edited.yaml",
      one_scenario_search("edited", walk, "free: {walk.controller.cpg.period: [0.6, 1.3]}\n"));
  const OptimizeSpec spec = load_optimize_spec(file);
  std::vector<double> x;
  for (const auto& p : spec.free_parameters) x.push_back(p.value);
  EXPECT_DOUBLE_EQ(spec.instances->instance(0, 0, x).episode.world.friction, 0.8);
  write_config("edited_walk.yaml",
               "base: " + configs + "/walk.yaml\nname: walk\nterrain: {friction: 0.5}\n");
  EXPECT_DOUBLE_EQ(spec.instances->instance(0, 0, x).episode.world.friction, 0.8);
  // The free key still applies (it is an override of the recorded text).
  x.back() = 1.2;
  EXPECT_DOUBLE_EQ(spec.instances->instance(0, 0, x).controller.cpg.period, 1.2);
}

}  // namespace
}  // namespace felis::scenarios
