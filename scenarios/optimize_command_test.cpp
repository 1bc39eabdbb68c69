#include "scenarios/optimize_command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scenarios/config/config_reader.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path folder_for(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / "felis_optimize_command_test" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

fs::path zdt1_config(const fs::path& folder) {
  const fs::path file = folder / "tiny.yaml";
  std::ofstream(file) << "name: tiny\nproblem: zdt1\nzdt1_dimension: 3\npopulation: 8\n"
                         "generations: 3\nseed: 7\n";
  return file;
}

OptimizeCommandResult run_with_threads(const fs::path& config, const fs::path& out,
                                       unsigned threads) {
  OptimizeCommandOptions options;
  options.file = config;
  options.out_dir = out;
  options.threads = threads;
  return run_optimize_command(options);
}

TEST(OptimizeCommand, TinyRunIdenticalOnOneAndTwoThreads) {
  const fs::path folder = folder_for("threads");
  const fs::path config = zdt1_config(folder);
  run_with_threads(config, folder / "one", 1);
  run_with_threads(config, folder / "two", 2);
  for (const char* file :
       {"pareto.csv", "best.yaml", "generations/gen_0000.csv", "generations/gen_0003.csv"}) {
    const std::string one = read(folder / "one" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(one, read(folder / "two" / file)) << file;
  }
}

TEST(OptimizeCommand, BestYamlIsTheCompromiseInParameterFileFormat) {
  const fs::path folder = folder_for("best");
  const OptimizeCommandResult r = run_with_threads(zdt1_config(folder), folder / "out", 2);
  const optimize::OptimizationResult& result = r.result;
  // best.yaml reads back (as a parameters map with value and range) to the compromise's x.
  config::Document best = config::Document::load(folder / "out" / "best.yaml");
  config::MapReader parameters = best.root().map("parameters");
  const std::vector<double>& x = result.x[result.compromise];
  for (std::size_t i = 0; i < x.size(); ++i) {
    config::MapReader entry = parameters.map("x" + std::to_string(i + 1));
    EXPECT_EQ(entry.number("value"), x[i]);
    const auto range = entry.numbers<2>("range");
    EXPECT_EQ(range[0], 0.0);
    EXPECT_EQ(range[1], 1.0);
  }
  // The compromise is on the front and ZDT1's f1 is x1.
  EXPECT_EQ(result.rank[result.compromise], 0u);
  EXPECT_EQ(result.values[result.compromise][0], x[0]);
  EXPECT_EQ(result.best_x, x);
}

TEST(OptimizeCommand, BestYamlForEpisodesIsALoadableParameterFile) {
  OptimizeSpec spec = load_optimize_spec(fs::path(FELIS_SOURCE_DIR) / "configs" / "optimize.yaml");
  optimize::OptimizationResult result;
  std::vector<double> x;
  for (const auto& p : spec.free_parameters) x.push_back(0.25 * p.lower + 0.75 * p.upper);
  result.x = {x};
  result.values = {{1.0, 2.0}};
  result.rank = {0};
  result.pareto = {0};
  result.best_x = x;
  result.best_values = {1.0, 2.0};
  const fs::path file = folder_for("episodes_best") / "best.yaml";
  std::ofstream(file) << format_best_parameters(spec, *make_objective(spec), result);
  const ParameterFile loaded = load_parameter_file(file);
  const std::vector<ParameterEntry> free = loaded.free_parameters();
  ASSERT_EQ(free.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(free[i].name, spec.free_parameters[i].name);
    EXPECT_EQ(free[i].value, x[i]);  // exactly: best.yaml must run the candidate evaluated
  }
}

TEST(OptimizeCommand, ResumeWithOtherSettingsIsRefused) {
  const fs::path folder = folder_for("refuse");
  const fs::path config = zdt1_config(folder);
  run_with_threads(config, folder / "out", 2);
  OptimizeCommandOptions options;
  options.file = config;
  options.out_dir = folder / "out";
  options.resume = true;
  options.overrides = {"zdt1_dimension=4"};
  EXPECT_THROW(run_optimize_command(options), std::invalid_argument);
}

TEST(OptimizeCommand, SignatureCoversScenarioFilesAndDuration) {
  const OptimizeSpec a =
      load_optimize_spec(fs::path(FELIS_SOURCE_DIR) / "configs" / "optimize.yaml");
  const OptimizeSpec b =
      load_optimize_spec(fs::path(FELIS_SOURCE_DIR) / "configs" / "optimize.yaml", {"duration=1"});
  EXPECT_NE(problem_signature(a), problem_signature(b));
  EXPECT_NE(problem_signature(a).find("name: trot"), std::string::npos);
}

}  // namespace
}  // namespace felis::scenarios

namespace felis::scenarios {
namespace {

const fs::path kConfigs = fs::path(FELIS_SOURCE_DIR) / "configs";

fs::path gait_config(const fs::path& folder, const std::string& extra) {
  const fs::path file = folder / "gait.yaml";
  std::ofstream(file) << "name: gait_tiny\nalgorithm: cmaes\nobjective: gait\npopulation: 5\n"
                         "generations: 2\nseed: 3\nduration: 0.5\ncmaes: {sigma0: 0.02}\n"
                         // measured from 0.1 s: short episodes still tell candidates apart
                         "variants: [{measure_from: 0.1}]\n"
                         "scenarios: ["
                      << (kConfigs / "walk.yaml").string() << ", "
                      << (kConfigs / "trot.yaml").string()
                      << "]\nparameters: " << (kConfigs / "params" / "optimized.yaml").string()
                      << "\n"
                      << extra
                      << "terms:\n  - {measure: survival}\n"
                         "  - {measure: steady_speed, band: [0.3, 0.8]}\n"
                         "  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25}\n";
  return file;
}

TEST(OptimizeCommand, AFreeScenarioKeyReachesTheEpisode) {
  const fs::path folder = folder_for("free_key");
  const OptimizeSpec spec =
      load_optimize_spec(gait_config(folder, "free: {walk.controller.cpg.period: [0.6, 1.3]}\n"));
  std::vector<double> x;
  for (const auto& p : spec.free_parameters) x.push_back(p.value);
  x.back() = 0.9;  // the walk's period
  const ScenarioSpec walk = spec.instances->instance(0, 0, x);
  EXPECT_EQ(walk.controller.cpg.period, 0.9);
  // The period sets the RG's time scale (scenario_loader: time_scale_for_period), so a different
  // period must give a different controller.
  x.back() = 1.2;
  const ScenarioSpec slower = spec.instances->instance(0, 0, x);
  EXPECT_EQ(slower.controller.cpg.period, 1.2);
  EXPECT_NE(slower.controller.reflex.rhythm.time_scale, walk.controller.reflex.rhythm.time_scale);
  // The trot has no free key: its period stays as written.
  EXPECT_EQ(spec.instances->instance(1, 0, x).controller.cpg.period,
            spec.scenarios[1].controller.cpg.period);
}

TEST(OptimizeCommand, CmaesGaitRunIsTheSameOnOneAndTwoThreadsAndWritesTheAnswer) {
  const fs::path folder = folder_for("gait_threads");
  const fs::path config = gait_config(folder, "free: {walk.controller.cpg.period: [0.6, 1.3]}\n");
  run_with_threads(config, folder / "one", 1);
  const OptimizeCommandResult two = run_with_threads(config, folder / "two", 2);
  for (const char* file : {"best.yaml", "pareto.csv", "progress.csv", "generations/gen_0002.csv",
                           "best_scenarios/walk.yaml", "best_scenarios/trot.yaml"}) {
    const std::string one = read(folder / "one" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(one, read(folder / "two" / file)) << file;
  }
  // best.yaml names the command that made it; best_scenarios/walk.yaml runs the found period on
  // the found parameters.
  EXPECT_NE(read(folder / "two" / "best.yaml").find("Made by: felis optimize " + config.string()),
            std::string::npos);
  const ScenarioSpec walk = load_scenario(folder / "two" / "best_scenarios" / "walk.yaml");
  EXPECT_EQ(walk.controller.cpg.period, two.result.best_x.back());
  EXPECT_EQ(fs::canonical(walk.controller.params_file),
            fs::canonical(folder / "two" / "best.yaml"));
  // The progress record's columns: the cost, then each scenario's measures.
  EXPECT_EQ(read(folder / "two" / "progress.csv")
                .rfind("generation,evaluations,cost,walk.survival,trot.survival,walk.steady_speed,"
                       "trot.steady_speed,speed_order[trot>walk]\n",
                       0),
            0u);
  EXPECT_TRUE(fs::exists(folder / "two" / "run.yaml"));
}

// A scenario that takes its model from a `base:` file elsewhere: best_scenarios/ must name the
// model the loader found (relative to the base file), not the key's text read against the
// scenario's own folder.
TEST(OptimizeCommand, BestScenariosFindTheModelOfABaseFile) {
  const fs::path folder = folder_for("best_base");
  fs::create_directories(folder / "gaits");
  std::ofstream(folder / "gaits" / "walk.yaml")
      << "base: " << (kConfigs / "walk.yaml").string() << "\nname: walk\n";
  const fs::path config = folder / "gait.yaml";
  std::ofstream(config) << "name: gait_base\nalgorithm: cmaes\nobjective: gait\npopulation: 5\n"
                           "generations: 1\nseed: 3\nduration: 0.3\ncmaes: {sigma0: 0.02}\n"
                           "scenarios: [gaits/walk.yaml]\nparameters: "
                        << (kConfigs / "params" / "optimized.yaml").string()
                        << "\nfree: {walk.controller.cpg.period: [0.6, 1.3]}\n"
                           "terms:\n  - {measure: survival}\n";
  run_with_threads(config, folder / "out", 1);
  const ScenarioSpec walk = load_scenario(folder / "out" / "best_scenarios" / "walk.yaml");
  EXPECT_EQ(fs::canonical(walk.model_file),
            fs::canonical(kConfigs / "models" / "cat_walking_ef2.yaml"));
}

// Readings made by hand: costs per term follow the band rule, combined over variants.
TEST(GaitObjective, TermCostsCombineVariantsByWorstOrMean) {
  const fs::path folder = folder_for("term_costs");
  const OptimizeSpec spec = load_optimize_spec(gait_config(folder, ""));
  sim::GaitReading slow_walk, fast_walk, trot;
  slow_walk.steady_speed = 0.2;  // 0.1 below [0.3, 0.8]
  fast_walk.steady_speed = 0.4;  // inside
  trot.steady_speed = 0.45;      // trot / walk: 0.25 - 0.45 = -0.2 (ok); 0.5 - 0.45 = 0.05 short
  trot.not_survived = 0.5;
  // variant 0: walk 0.2, trot 0.45; variant 1: walk 0.4, trot 0.45.
  const std::vector<std::vector<sim::GaitReading>> readings{{slow_walk, trot}, {fast_walk, trot}};
  const GaitObjective worst(spec.instances, spec.terms, VariantAggregate::worst, true);
  const GaitObjective mean(spec.instances, spec.terms, VariantAggregate::mean, true);
  // survival (weight 100): trot 0.5 in both variants -> 50.
  // steady_speed (weight 200, both scenarios): v0: walk 0.1 short -> 20, trot inside; v1: 0.
  // speed_order (weight 200): v0: 1.25 x 0.2 - 0.45 < 0 -> 0; v1: 0.5 - 0.45 = 0.05 -> 10.
  const std::vector<double> w = worst.term_costs(readings), m = mean.term_costs(readings);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[0], 50.0, 1e-9);
  EXPECT_NEAR(w[1], 20.0, 1e-9);
  EXPECT_NEAR(w[2], 10.0, 1e-9);
  EXPECT_NEAR(m[0], 50.0, 1e-9);
  EXPECT_NEAR(m[1], 10.0, 1e-9);
  EXPECT_NEAR(m[2], 5.0, 1e-9);
}

}  // namespace
}  // namespace felis::scenarios
