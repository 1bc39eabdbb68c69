#include "engine/optimize/nsga2_runner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/optimize/analytic_objectives.hpp"
#include "engine/optimize/output_files.hpp"
#include "engine/optimize/run_test_support.hpp"

namespace felis::optimize {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  return fresh_test_folder("felis_nsga2_test", name);
}

// ZDT1 that takes a while per evaluation, so that a kill lands mid-run.
class SlowZdt1 : public Zdt1Objective {
 public:
  explicit SlowZdt1(std::size_t dimension) : Zdt1Objective(dimension) {}
  Evaluation evaluate(const std::vector<double>& x) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    return Zdt1Objective::evaluate(x);
  }
};

Nsga2Settings tiny_settings(unsigned threads) {
  Nsga2Settings settings;
  settings.population = 8;
  settings.generations = 3;
  settings.seed = 7;
  settings.threads = threads;
  return settings;
}

OptimizationResult run_in(const fs::path& folder, const Objective& objective,
                          const std::vector<FreeParameter>& parameters,
                          const Nsga2Settings& settings, bool resume = false) {
  RunOptions options;
  options.out_dir = folder;
  options.resume = resume;
  return run_nsga2(objective, parameters, settings, options);
}

// Runs a resumable run in a child process and SIGKILLs it once `trigger` returns true.
template <typename Trigger>
void run_child_and_kill(const fs::path& folder, const Objective& objective,
                        const std::vector<FreeParameter>& parameters, const Nsga2Settings& settings,
                        Trigger trigger) {
  run_in_child_and_kill([&] { run_in(folder, objective, parameters, settings, true); }, trigger);
}

TEST(SettingsProblem, ExplainsPopulationsPagmoRefuses) {
  const auto parameters = Zdt1Objective(2).parameters();
  Nsga2Settings settings;
  settings.population = 10;
  EXPECT_NE(settings_problem(settings, parameters).find("multiple of 4 and at least 8"),
            std::string::npos);
  EXPECT_NE(settings_problem(settings, parameters).find("use 8 or 12"), std::string::npos);
  settings.population = 4;
  EXPECT_NE(settings_problem(settings, parameters).find("use 8"), std::string::npos);
  settings.population = 8;
  EXPECT_EQ(settings_problem(settings, parameters), "");
  settings.crossover_probability = 1.0;
  EXPECT_NE(settings_problem(settings, parameters).find("crossover probability"),
            std::string::npos);
  settings.crossover_probability = 0.3;
  std::vector<FreeParameter> empty_range{{"k", 2.0, 2.0, 2.0}};
  EXPECT_NE(settings_problem(settings, empty_range).find("parameter k"), std::string::npos);
  EXPECT_THROW(
      run_in(fresh_folder("refused"), SchafferObjective(), {{"x", 1.0, 0.0, 0.0}}, settings),
      std::invalid_argument);
}

TEST(RunNsga2, WritesEveryGenerationParetoAndCheckpoint) {
  const Zdt1Objective zdt1(3);
  const fs::path folder = fresh_folder("outputs");
  const OptimizationResult result = run_in(folder, zdt1, zdt1.parameters(), tiny_settings(2));
  EXPECT_EQ(result.generations_done, 3u);
  // Initial population + 3 generations of 8 offspring each; an offspring identical to one
  // already evaluated in its generation (no crossover, no mutation) is answered from the journal.
  EXPECT_LE(result.evaluations, 8u * 4u);
  EXPECT_GE(result.evaluations, 8u);
  for (unsigned g = 0; g <= 3; ++g) {
    const std::string csv = read(folder / "generations" / generation_file_name(g));
    EXPECT_EQ(csv.rfind("index,x1,x2,x3,F1,F2,rank\n", 0), 0u) << g;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9) << g;
  }
  EXPECT_FALSE(fs::exists(folder / "generations" / generation_file_name(4)));
  EXPECT_TRUE(fs::exists(folder / "checkpoint.bin"));
  EXPECT_TRUE(fs::exists(folder / "optimize.log"));
  const std::string pareto = read(folder / "pareto.csv");
  EXPECT_EQ(std::count(pareto.begin(), pareto.end(), '\n'),
            static_cast<long>(result.pareto.size()) + 1);
  // Every front member is within the bounds and its F matches ZDT1 recomputed from its x.
  for (std::size_t i : result.pareto) {
    EXPECT_EQ(result.rank[i], 0u);
    const auto f = zdt1.evaluate(result.x[i]);
    EXPECT_EQ(f[0], result.values[i][0]);
    EXPECT_EQ(f[1], result.values[i][1]);
  }
}

// One decision value x in [0, 1] on a front where every point is optimal: F1 = x,
// F2 = (1 - x)^2, with the measure "walk.steady_speed" = 1 - x (the faster, the dearer in F1).
class SpeedTradeOff : public Objective {
 public:
  std::size_t dimension() const override { return 1; }
  std::vector<std::string> measure_names() const override { return {"walk.steady_speed"}; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    return {x[0], (1.0 - x[0]) * (1.0 - x[0]), 1.0 - x[0]};
  }
};

TEST(MembersAtLeastAsFast, KeepsTheMembersFastEnoughInEveryScenario) {
  const std::vector<Evaluation> values{
      {1, 1, 0.3, 0.2}, {1, 1, 0.1, 0.4}, {1, 1, 0.25, 0.15}, {1, 1, 0.5, 0.5}};
  const std::vector<std::string> names{"F1", "F2", "walk.steady_speed", "slow.steady_speed"};
  EXPECT_EQ(members_at_least_as_fast({0, 1, 2, 3}, values, names, 0.15),
            (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(members_at_least_as_fast({1, 2}, values, names, 0.6), std::vector<std::size_t>{});
  // Without speed measures (ZDT1) every member stays.
  EXPECT_EQ(members_at_least_as_fast({0, 1}, values, {"F1", "F2", "a", "b"}, 9.0),
            (std::vector<std::size_t>{0, 1}));
}

TEST(RunNsga2, CompromiseSpeedFloorPicksAmongTheFastMembers) {
  const SpeedTradeOff objective;
  const std::vector<FreeParameter> parameters{{"x", 0.0, 1.0}};
  Nsga2Settings settings = tiny_settings(2);
  settings.population = 16;
  settings.generations = 10;
  // Without the floor, the point nearest the ideal on the normalised front (x, (1 - x)^2) has
  // x near 0.41 (the minimum of x^2 + (1 - x)^4), so a speed near 0.59.
  const OptimizationResult plain = run_in(fresh_folder("plain"), objective, parameters, settings);
  EXPECT_LT(plain.best_values[2], 0.8);
  settings.compromise_min_steady_speed = 0.8;
  const OptimizationResult floored =
      run_in(fresh_folder("floored"), objective, parameters, settings);
  EXPECT_GE(floored.best_values[2], 0.8);
  // The floor only chooses: the same evolution, the same front.
  EXPECT_EQ(floored.pareto, plain.pareto);
  EXPECT_EQ(floored.x, plain.x);
  // Nobody that fast: the whole front, as without a floor.
  settings.compromise_min_steady_speed = 2.0;
  EXPECT_EQ(run_in(fresh_folder("none"), objective, parameters, settings).best_x, plain.best_x);
}

TEST(RunNsga2, SameSeedSameFilesWhateverTheThreadCount) {
  const Zdt1Objective zdt1(4);
  std::string reference_pareto, reference_last;
  for (unsigned threads : {1u, 2u, 3u}) {
    const fs::path folder = fresh_folder("threads_" + std::to_string(threads));
    run_in(folder, zdt1, zdt1.parameters(), tiny_settings(threads));
    const std::string pareto = read(folder / "pareto.csv");
    const std::string last = read(folder / "generations" / generation_file_name(3));
    if (threads == 1) {
      reference_pareto = pareto;
      reference_last = last;
      ASSERT_FALSE(pareto.empty());
    } else {
      EXPECT_EQ(pareto, reference_pareto) << threads << " threads";
      EXPECT_EQ(last, reference_last) << threads << " threads";
    }
  }
}

TEST(RunNsga2, DifferentSeedDifferentRun) {
  const Zdt1Objective zdt1(4);
  Nsga2Settings other = tiny_settings(2);
  other.seed = 8;
  const fs::path seed7 = fresh_folder("seed7"), seed8 = fresh_folder("seed8");
  run_in(seed7, zdt1, zdt1.parameters(), tiny_settings(2));
  run_in(seed8, zdt1, zdt1.parameters(), other);
  EXPECT_NE(read(seed7 / "pareto.csv"), read(seed8 / "pareto.csv"));
}

TEST(RunNsga2, ResumeExtendsARunExactly) {
  const Zdt1Objective zdt1(3);
  Nsga2Settings six = tiny_settings(2);
  six.generations = 6;
  const fs::path straight = fresh_folder("straight6");
  run_in(straight, zdt1, zdt1.parameters(), six);

  const fs::path extended = fresh_folder("extended");
  run_in(extended, zdt1, zdt1.parameters(), tiny_settings(1));
  const OptimizationResult resumed = run_in(extended, zdt1, zdt1.parameters(), six, true);
  EXPECT_EQ(resumed.generations_done, 6u);
  EXPECT_LE(resumed.evaluations, 8u * 3u);  // only the three new generations
  EXPECT_GT(resumed.evaluations, 0u);
  EXPECT_EQ(read(extended / "pareto.csv"), read(straight / "pareto.csv"));
  for (unsigned g = 0; g <= 6; ++g) {
    EXPECT_EQ(read(extended / "generations" / generation_file_name(g)),
              read(straight / "generations" / generation_file_name(g)))
        << g;
  }
}

TEST(RunNsga2, ResumeRefusesDifferentSettings) {
  const Zdt1Objective zdt1(3);
  const fs::path folder = fresh_folder("changed");
  run_in(folder, zdt1, zdt1.parameters(), tiny_settings(2));
  Nsga2Settings changed = tiny_settings(2);
  changed.seed = 99;
  EXPECT_THROW(run_in(folder, zdt1, zdt1.parameters(), changed, true), std::invalid_argument);
}

TEST(RunNsga2, KilledAfterThirdGenerationResumesToTheSameFront) {
  const SlowZdt1 objective(3);
  Nsga2Settings settings = tiny_settings(2);
  settings.generations = 6;
  const fs::path reference = fresh_folder("kill_reference");
  run_in(reference, Zdt1Objective(3), objective.parameters(), settings);

  const fs::path folder = fresh_folder("killed_after_3");
  const fs::path third = folder / "generations" / generation_file_name(3);
  run_child_and_kill(folder, objective, objective.parameters(), settings,
                     [&] { return fs::exists(third); });
  EXPECT_FALSE(fs::exists(folder / "pareto.csv")) << "the kill came too late to test anything";
  run_in(folder, objective, objective.parameters(), settings, /*resume=*/true);
  EXPECT_EQ(read(folder / "pareto.csv"), read(reference / "pareto.csv"));
  for (unsigned g = 0; g <= 6; ++g) {
    EXPECT_EQ(read(folder / "generations" / generation_file_name(g)),
              read(reference / "generations" / generation_file_name(g)))
        << g;
  }
}

TEST(RunNsga2, KilledRepeatedlyAtArbitraryMomentsLosesNothing) {
  const SlowZdt1 objective(3);
  Nsga2Settings settings = tiny_settings(2);
  settings.generations = 5;
  const fs::path reference = fresh_folder("arbitrary_reference");
  run_in(reference, Zdt1Objective(3), objective.parameters(), settings);

  const fs::path folder = fresh_folder("killed_arbitrarily");
  // Kill at moments that fall mid-generation (each run spends ~15 ms per 2 evaluations): the
  // journal must carry the evaluations already made, so every restart makes progress.
  for (int delay_ms : {40, 95, 150, 65}) {
    const auto start = std::chrono::steady_clock::now();
    run_child_and_kill(folder, objective, objective.parameters(), settings, [&] {
      return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(delay_ms);
    });
  }
  const OptimizationResult last =
      run_in(folder, objective, objective.parameters(), settings, /*resume=*/true);
  EXPECT_EQ(last.generations_done, 5u);
  EXPECT_EQ(read(folder / "pareto.csv"), read(reference / "pareto.csv"));
  EXPECT_EQ(read(folder / "generations" / generation_file_name(5)),
            read(reference / "generations" / generation_file_name(5)));
}

TEST(RunNsga2, FindsTheKnownZdt1Front) {
  // ZDT1's front is g = 1, f2 = 1 - sqrt(f1). After enough generations every front member should
  // lie close to it, and the front should span most of f1 in [0, 1].
  const Zdt1Objective zdt1(4);
  Nsga2Settings settings;
  settings.population = 48;
  settings.generations = 150;
  settings.seed = 3;
  settings.crossover_probability = 0.9;
  settings.mutation_probability = 0.25;  // ~1 / dimension
  settings.threads = 2;
  const OptimizationResult result =
      run_in(fresh_folder("zdt1_front"), zdt1, zdt1.parameters(), settings);
  double f1_min = 1.0, f1_max = 0.0;
  for (std::size_t i : result.pareto) {
    const double f1 = result.values[i][0];
    EXPECT_LT(result.values[i][1] - (1.0 - std::sqrt(f1)), 0.05) << "f1 = " << f1;
    f1_min = std::min(f1_min, f1);
    f1_max = std::max(f1_max, f1);
  }
  EXPECT_GT(result.pareto.size(), 20u);
  EXPECT_GT(f1_max - f1_min, 0.8);
}

// A batch evaluator that finishes the jobs in reverse order on the calling thread (as a remote
// evaluator may): results by index must make it indistinguishable from the thread evaluator.
class ReverseOrderEvaluator : public BatchEvaluator {
 public:
  void evaluate(const Objective& objective, const std::vector<std::vector<double>>& xs,
                const ResultSink& done) override {
    for (std::size_t i = xs.size(); i-- > 0;) done(i, objective.evaluate(xs[i]));
    batches += 1;
  }
  std::string description() const override { return "reverse order"; }
  int batches = 0;
};

TEST(RunNsga2, AnotherBatchEvaluatorGivesTheSameFiles) {
  const Zdt1Objective zdt1(3);
  const fs::path threads = fresh_folder("evaluator_threads"), other = fresh_folder("evaluator_rev");
  run_in(threads, zdt1, zdt1.parameters(), tiny_settings(2));
  ReverseOrderEvaluator reverse;
  RunOptions options;
  options.out_dir = other;
  options.evaluator = &reverse;
  run_nsga2(zdt1, zdt1.parameters(), tiny_settings(2), options);
  EXPECT_EQ(reverse.batches, 4);  // the initial population and 3 generations
  for (const char* file : {"pareto.csv", "generations/gen_0003.csv", "checkpoint.bin"})
    EXPECT_EQ(read(other / file), read(threads / file)) << file;
  EXPECT_NE(read(other / "optimize.log").find("reverse order"), std::string::npos);
}

TEST(RunNsga2, TemporariesOfAKilledWriteAreRemoved) {
  // A kill -9 during write_file_atomically leaves .NAME.tmp-<pid>-<n>.EXT (older builds:
  // NAME.tmp) behind; the next run (resumed or not) must not leave it lying around as if it
  // were an output.
  const Zdt1Objective zdt1(3);
  const fs::path folder = fresh_folder("torn_temporaries");
  run_in(folder, zdt1, zdt1.parameters(), tiny_settings(2));
  for (const fs::path& torn :
       {folder / "checkpoint.bin.tmp", folder / "best.yaml.tmp",
        folder / "generations" / "gen_0002.csv.tmp", folder / ".checkpoint.tmp-4242-0.bin",
        folder / "generations" / ".gen_0003.tmp-4242-7.csv"})
    std::ofstream(torn) << "half a fi";
  Nsga2Settings longer = tiny_settings(2);
  longer.generations = 4;
  run_in(folder, zdt1, zdt1.parameters(), longer, /*resume=*/true);
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    EXPECT_FALSE(is_temporary_sibling(entry.path())) << entry.path();
}

}  // namespace
}  // namespace felis::optimize

namespace felis::optimize {
namespace {

TEST(RunNsga2, InitialSpreadStartsAtTheFileValues) {
  const Zdt1Objective zdt1(4);
  std::vector<FreeParameter> parameters = zdt1.parameters();  // each in [0, 1]
  const std::vector<double> values{0.5, 0.1, 0.95, 0.3};
  for (std::size_t i = 0; i < parameters.size(); ++i) parameters[i].value = values[i];
  Nsga2Settings settings = tiny_settings(2);
  settings.generations = 0;
  settings.initial_spread = 0.1;
  const fs::path folder = fresh_folder("initial_spread");
  run_in(folder, zdt1, parameters, settings);
  const auto rows = read_rows(folder / "generations" / generation_file_name(0));
  ASSERT_EQ(rows.size(), settings.population);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(rows[0][1 + i], values[i], 1e-9);
  bool any_moved = false;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double x = row[1 + i];
      EXPECT_LE(std::abs(x - values[i]), 0.1 + 1e-9);  // spread x (upper - lower) = 0.1
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);  // 0.95 + 0.1 is clipped
      any_moved = any_moved || std::abs(x - values[i]) > 1e-6;
    }
  }
  EXPECT_TRUE(any_moved);
  // The same start at another thread count.
  settings.threads = 1;
  const fs::path again = fresh_folder("initial_spread_1");
  run_in(again, zdt1, parameters, settings);
  EXPECT_EQ(read(again / "generations" / generation_file_name(0)),
            read(folder / "generations" / generation_file_name(0)));
}

}  // namespace
}  // namespace felis::optimize
