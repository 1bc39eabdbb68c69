#include "engine/optimize/cmaes_runner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "engine/optimize/analytic_objectives.hpp"
#include "engine/optimize/output_files.hpp"
#include "engine/optimize/run_test_support.hpp"

namespace felis::optimize {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  return fresh_test_folder("felis_cmaes_test", name);
}

OptimizationResult run_in(const fs::path& folder, const Objective& objective,
                          const std::vector<FreeParameter>& parameters,
                          const CmaesSettings& settings, bool resume = false) {
  RunOptions options;
  options.out_dir = folder;
  options.resume = resume;
  return run_cmaes(objective, parameters, settings, options);
}

// The sphere, slow enough per evaluation that a kill lands mid-run.
class SlowSphere final : public ScalarTestObjective {
 public:
  explicit SlowSphere(std::size_t dimension) : ScalarTestObjective(dimension, -5.0, 5.0) {}
  Evaluation evaluate(const std::vector<double>& x) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return SphereObjective(dimension_).evaluate(x);
  }
};

// A sphere that also reports a measure (its first coordinate), to check measures travel along.
class SphereWithMeasure final : public ScalarTestObjective {
 public:
  explicit SphereWithMeasure(std::size_t dimension) : ScalarTestObjective(dimension, -5.0, 5.0) {}
  std::vector<std::string> measure_names() const override { return {"first"}; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    return {SphereObjective(dimension_).evaluate(x)[0], x[0]};
  }
};

CmaesSettings small_settings(unsigned threads) {
  CmaesSettings settings;
  settings.population = 8;
  settings.generations = 5;
  settings.seed = 3;
  settings.sigma0 = 0.2;
  settings.threads = threads;
  return settings;
}

TEST(CmaesSettingsProblem, ExplainsWhatCannotRun) {
  const SphereObjective sphere(3);
  CmaesSettings settings;
  EXPECT_EQ(cmaes_settings_problem(settings, sphere.parameters(1.0)), "");
  EXPECT_EQ(cmaes_population(settings, 10), 10u);  // 4 + floor(3 ln 10) = 4 + 6
  EXPECT_EQ(cmaes_population(settings, 60), 16u);  // 4 + floor(12.28)
  settings.population = 4;
  EXPECT_NE(cmaes_settings_problem(settings, sphere.parameters(1.0)).find("at least 5"),
            std::string::npos);
  settings.population = 0;
  settings.sigma0 = 0.0;
  EXPECT_NE(cmaes_settings_problem(settings, sphere.parameters(1.0)).find("sigma0"),
            std::string::npos);
  settings.sigma0 = 0.1;
  EXPECT_NE(cmaes_settings_problem(settings, sphere.parameters(7.0)).find("outside its range"),
            std::string::npos);
  EXPECT_THROW(run_in(fresh_folder("two_objectives"), Zdt1Objective(3),
                      Zdt1Objective(3).parameters(), settings),
               std::invalid_argument);
}

// Budgets from the literature: CMA-ES with its default population needs about 1-2 x 10^3
// evaluations to reach 1e-8 on the 10-D sphere and about 6-8 x 10^3 on the 10-D Rosenbrock
// function (Hansen & Ostermeier 2001, Fig. 6; Hansen's tutorial 2016). We allow 3000 and 10000.
TEST(RunCmaes, ReachesOneEMinus8OnTheTenDimensionalSphere) {
  const SphereObjective sphere(10);
  CmaesSettings settings;      // population 10 (the default for n = 10)
  settings.generations = 300;  // 3000 evaluations
  settings.sigma0 = 0.3;
  settings.ftol = 1e-14;
  settings.xtol = 1e-14;
  settings.seed = 5;
  settings.threads = 2;
  const OptimizationResult result =
      run_in(fresh_folder("sphere10"), sphere, sphere.parameters(3.0), settings);
  EXPECT_LT(result.best_values[0], 1e-8) << "after " << result.generations_done << " generations";
  for (double x : result.best_x) EXPECT_LT(std::abs(x), 1e-3);
}

TEST(RunCmaes, ReachesTheRosenbrockMinimumWithinOneEMinus4) {
  const RosenbrockObjective rosenbrock(10);
  CmaesSettings settings;
  settings.generations = 1000;  // population 10: at most 10000 evaluations
  settings.sigma0 = 0.1;
  settings.ftol = 1e-12;
  settings.xtol = 1e-12;
  settings.seed = 2;
  settings.threads = 2;
  const OptimizationResult result =
      run_in(fresh_folder("rosenbrock10"), rosenbrock, rosenbrock.parameters(0.0), settings);
  EXPECT_LT(result.best_values[0], 1e-4);
  EXPECT_LE(result.evaluations, 10000u);
  for (double x : result.best_x) EXPECT_NEAR(x, 1.0, 1e-2);
}

TEST(RunCmaes, SameSeedSameFilesWhateverTheThreadCount) {
  const SphereWithMeasure objective(4);
  std::string reference_pareto, reference_last, reference_progress;
  for (unsigned threads : {1u, 2u, 3u}) {
    const fs::path folder = fresh_folder("threads_" + std::to_string(threads));
    run_in(folder, objective, objective.parameters(2.0), small_settings(threads));
    const std::string pareto = read(folder / "pareto.csv");
    const std::string last = read(folder / "generations" / generation_file_name(5));
    const std::string progress = read(folder / "progress.csv");
    if (threads == 1) {
      reference_pareto = pareto;
      reference_last = last;
      reference_progress = progress;
      ASSERT_EQ(pareto.rfind("index,x1,x2,x3,x4,cost,first,rank\n", 0), 0u) << pareto;
      ASSERT_EQ(progress.rfind("generation,evaluations,cost,first\n", 0), 0u) << progress;
    } else {
      EXPECT_EQ(pareto, reference_pareto) << threads << " threads";
      EXPECT_EQ(last, reference_last) << threads << " threads";
      EXPECT_EQ(progress, reference_progress) << threads << " threads";
    }
  }
}

TEST(RunCmaes, GenerationFilesHoldTheCandidatesAndTheirTrueCosts) {
  const SphereWithMeasure objective(3);
  const fs::path folder = fresh_folder("rows");
  const OptimizationResult result =
      run_in(folder, objective, objective.parameters(1.0), small_settings(2));
  EXPECT_EQ(result.generations_done, 5u);
  const auto first = read_rows(folder / "generations" / generation_file_name(0));
  ASSERT_EQ(first.size(), 8u);
  // Generation 0 starts at the start values, then scatters around them.
  for (std::size_t j = 1; j <= 3; ++j) EXPECT_EQ(first[0][j], 1.0);
  for (unsigned g = 0; g <= 5; ++g) {
    const auto rows = read_rows(folder / "generations" / generation_file_name(g));
    ASSERT_EQ(rows.size(), 8u) << g;
    std::vector<double> ranks;
    for (const auto& row : rows) {
      const double cost = row[1] * row[1] + row[2] * row[2] + row[3] * row[3];
      EXPECT_NEAR(row[4], cost, 1e-12 * (1.0 + cost));  // cost = sum x^2 of the row's x
      EXPECT_EQ(row[5], row[1]);                        // the measure
      ranks.push_back(row[6]);
    }
    std::sort(ranks.begin(), ranks.end());
    for (std::size_t r = 0; r < ranks.size(); ++r) EXPECT_EQ(ranks[r], static_cast<double>(r));
  }
  // The answer is the best row of all generations.
  double best = 1e300;
  for (unsigned g = 0; g <= 5; ++g)
    for (const auto& row : read_rows(folder / "generations" / generation_file_name(g)))
      best = std::min(best, row[4]);
  EXPECT_EQ(result.best_values[0], best);
}

TEST(RunCmaes, KilledMidRunResumesToTheSameFiles) {
  const SlowSphere objective(3);
  CmaesSettings settings = small_settings(2);
  settings.generations = 8;
  const fs::path reference = fresh_folder("kill_reference");
  run_in(reference, SphereObjective(3), objective.parameters(2.0), settings);

  const fs::path folder = fresh_folder("killed");
  for (int delay_ms : {70, 130, 55}) {
    const auto start = std::chrono::steady_clock::now();
    run_in_child_and_kill(
        [&] { run_in(folder, objective, objective.parameters(2.0), settings, true); },
        [&] {
          return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(delay_ms);
        });
  }
  EXPECT_FALSE(fs::exists(folder / "pareto.csv")) << "the kills came too late to test anything";
  run_in(folder, objective, objective.parameters(2.0), settings, /*resume=*/true);
  for (const char* file : {"pareto.csv", "progress.csv"})
    EXPECT_EQ(read(folder / file), read(reference / file)) << file;
  for (unsigned g = 0; g <= 8; ++g) {
    EXPECT_EQ(read(folder / "generations" / generation_file_name(g)),
              read(reference / "generations" / generation_file_name(g)))
        << g;
  }
}

TEST(RunCmaes, IpopRestartsWithADoubledPopulationAfterConvergence) {
  // A huge ftol makes every run "converge" after its first sampled generation.
  const SphereObjective sphere(3);
  CmaesSettings settings = small_settings(2);
  settings.population = 6;
  settings.generations = 6;
  settings.ftol = 1e6;
  settings.restarts = CmaesRestarts::ipop;
  settings.max_restarts = 2;
  const fs::path folder = fresh_folder("ipop");
  const OptimizationResult result = run_in(folder, sphere, sphere.parameters(2.0), settings);
  // gen 0: 6 (initial); convergence -> restart 1 at gen 1 (12); -> restart 2 at gen 2 (24);
  // then no restart is left and the run stops.
  EXPECT_EQ(read_rows(folder / "generations" / generation_file_name(0)).size(), 6u);
  EXPECT_EQ(read_rows(folder / "generations" / generation_file_name(1)).size(), 12u);
  EXPECT_EQ(read_rows(folder / "generations" / generation_file_name(2)).size(), 24u);
  EXPECT_FALSE(fs::exists(folder / "generations" / generation_file_name(3)));
  EXPECT_EQ(result.generations_done, 2u);
  // A restart starts at the best point so far: row 0 of generation 1 is the best of generation 0.
  const auto gen0 = read_rows(folder / "generations" / generation_file_name(0));
  const auto gen1 = read_rows(folder / "generations" / generation_file_name(1));
  double best0 = 1e300;
  std::size_t best_row = 0;
  for (std::size_t i = 0; i < gen0.size(); ++i) {
    if (gen0[i][4] < best0) {
      best0 = gen0[i][4];
      best_row = i;
    }
  }
  for (std::size_t j = 1; j <= 3; ++j) EXPECT_EQ(gen1[0][j], gen0[best_row][j]);
  EXPECT_NE(read(folder / "optimize.log").find("restart 2, population 24"), std::string::npos);
}

TEST(RunCmaes, ResumeRefusesDifferentSettings) {
  const SphereObjective sphere(3);
  const fs::path folder = fresh_folder("changed");
  run_in(folder, sphere, sphere.parameters(1.0), small_settings(2));
  CmaesSettings changed = small_settings(2);
  changed.sigma0 = 0.3;
  EXPECT_THROW(run_in(folder, sphere, sphere.parameters(1.0), changed, true),
               std::invalid_argument);
}

}  // namespace
}  // namespace felis::optimize
