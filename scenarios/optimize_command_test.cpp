#include "scenarios/optimize_command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scenarios/config/config_reader.hpp"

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
  EXPECT_EQ(result.f[result.compromise][0], x[0]);
}

TEST(OptimizeCommand, BestYamlForEpisodesIsALoadableParameterFile) {
  OptimizeSpec spec = load_optimize_spec(fs::path(FELIS_SOURCE_DIR) / "configs" / "optimize.yaml");
  optimize::OptimizationResult result;
  std::vector<double> x;
  for (const auto& p : spec.free_parameters) x.push_back(0.25 * p.lower + 0.75 * p.upper);
  result.x = {x};
  result.f = {{1.0, 2.0}};
  result.rank = {0};
  result.pareto = {0};
  const fs::path file = folder_for("episodes_best") / "best.yaml";
  std::ofstream(file) << format_best_parameters(spec, result);
  const ParameterFile loaded = load_parameter_file(file);
  const std::vector<ParameterEntry> free = loaded.free_parameters();
  ASSERT_EQ(free.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(free[i].name, spec.free_parameters[i].name);
    EXPECT_NEAR(free[i].value, x[i], 1e-12 * std::max(1.0, std::abs(x[i])));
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
