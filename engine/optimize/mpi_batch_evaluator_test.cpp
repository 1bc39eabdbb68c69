// Runs under `mpirun -n 3` (mpi_launch.sh): rank 0 runs the tests, ranks 1 and 2 serve
// evaluations of MixedObjective with 1 and 2 threads.
#include "engine/optimize/mpi_batch_evaluator.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/optimize/analytic_objectives.hpp"
#include "engine/optimize/mpi_worker.hpp"
#include "engine/optimize/nsga2_runner.hpp"
#include "engine/optimize/search_run.hpp"

namespace felis::optimize {
namespace {

namespace fs = std::filesystem;

MpiBatchEvaluator* g_evaluator = nullptr;

// x = (mode, a, b). mode < 1: ZDT1 on (mode, a, b); 1 <= mode < 2: sleeps `a` seconds and
// returns (a, b); mode >= 2: throws "boom <a>".
class MixedObjective : public Objective {
 public:
  std::size_t dimension() const override { return 3; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    if (x[0] < 1.0) return zdt1_.evaluate(x);
    if (x[0] < 2.0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(x[1]));
      return {x[1], x[2]};
    }
    throw std::runtime_error("boom " + std::to_string(x[1]));
  }

 private:
  Zdt1Objective zdt1_{3};
};

// Collects done(i, f) calls, checking each index comes once.
struct Collected {
  std::vector<Evaluation> f;
  std::vector<int> calls;
  explicit Collected(std::size_t n) : f(n), calls(n, 0) {}
  BatchEvaluator::ResultSink sink() {
    return [this](std::size_t i, const Evaluation& value) {
      std::lock_guard<std::mutex> lock(mutex);
      f.at(i) = value;
      ++calls.at(i);
    };
  }
  std::mutex mutex;
};

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MpiBatchEvaluator, DescribesTheWorkers) {
  // Rank 1 serves with 1 thread, rank 2 with 2 (main below).
  EXPECT_EQ(g_evaluator->description(), "MPI: 2 worker ranks x threads, 3 threads in all");
  EXPECT_EQ(g_evaluator->threads_per_rank(), (std::vector<unsigned>{0, 1, 2}));
}

TEST(MpiBatchEvaluator, EveryResultArrivesOnceAtItsIndex) {
  // ZDT1 with n = 3 and x2 = x3 = 0: g = 1, f1 = x1, f2 = 1 - sqrt(x1).
  // With x2 = x3 = 1: g = 1 + 9 (2 / 2) = 10, f2 = 10 (1 - sqrt(x1 / 10)).
  const std::size_t n = 40;
  std::vector<std::vector<double>> xs;
  for (std::size_t i = 0; i < n; ++i) {
    const double x1 = static_cast<double>(i) / n;
    xs.push_back(i % 2 == 0 ? std::vector<double>{x1, 0.0, 0.0} : std::vector<double>{x1, 1, 1});
  }
  Collected collected(n);
  const MixedObjective unused;
  g_evaluator->evaluate(unused, xs, collected.sink());
  for (std::size_t i = 0; i < n; ++i) {
    const double x1 = xs[i][0];
    EXPECT_EQ(collected.calls[i], 1) << i;
    EXPECT_DOUBLE_EQ(collected.f[i][0], x1) << i;
    const double f2 = i % 2 == 0 ? 1.0 - std::sqrt(x1) : 10.0 * (1.0 - std::sqrt(x1 / 10.0));
    EXPECT_NEAR(collected.f[i][1], f2, 1e-12) << i;
  }
}

TEST(MpiBatchEvaluator, AnEmptyBatchReturnsAtOnce) {
  Collected collected(0);
  g_evaluator->evaluate(MixedObjective(), {}, collected.sink());
  EXPECT_TRUE(collected.calls.empty());
}

TEST(MpiBatchEvaluator, ASlowEvaluationDoesNotHoldUpTheOthers) {
  // Job 0 sleeps 0.5 s on rank 1 (its only thread: jobs go out rank by rank, lowest index
  // first); the 30 instant ones go wherever a thread is free: rank 2 takes nearly all.
  // A static split (one third to rank 1) would give rank 1 about 10.
  std::vector<std::vector<double>> xs{{1.5, 0.5, 7.0}};
  for (int i = 0; i < 30; ++i) xs.push_back({0.5, 0.0, 0.0});
  const auto before = g_evaluator->evaluations_per_rank();
  Collected collected(xs.size());
  g_evaluator->evaluate(MixedObjective(), xs, collected.sink());
  const auto after = g_evaluator->evaluations_per_rank();
  EXPECT_EQ(collected.f[0], (Evaluation{0.5, 7.0}));
  EXPECT_EQ(after[1] - before[1] + after[2] - before[2], xs.size());
  EXPECT_LE(after[1] - before[1], 3u);
}

TEST(MpiBatchEvaluator, AFailedEvaluationIsReportedByIndexAndTheNextBatchWorks) {
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < 10; ++i) xs.push_back({0.25, 0.0, 0.0});
  xs[7] = {2.5, 7.0, 0.0};
  xs[3] = {2.5, 3.0, 0.0};
  Collected collected(xs.size());
  try {
    g_evaluator->evaluate(MixedObjective(), xs, collected.sink());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("individual 3: boom 3"), std::string::npos) << what;
  }
  // The jobs in flight were collected: a new batch gets only its own results.
  Collected again(4);
  g_evaluator->evaluate(MixedObjective(), std::vector<std::vector<double>>(4, {0.25, 0, 0}),
                        again.sink());
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(again.calls[i], 1);
    EXPECT_DOUBLE_EQ(again.f[i][1], 0.5);  // 1 - sqrt(0.25)
  }
}

TEST(MpiBatchEvaluator, Nsga2GivesTheThreadRunsFilesByteForByte) {
  const fs::path root = fs::temp_directory_path() / "felis_mpi_batch_evaluator_test";
  fs::remove_all(root);
  std::vector<FreeParameter> parameters{{"x1", 0.0, 0.9}, {"x2", 0.0, 1.0}, {"x3", 0.0, 1.0}};
  Nsga2Settings settings;
  settings.population = 12;
  settings.generations = 5;
  settings.seed = 3;
  settings.threads = 2;
  const MixedObjective objective;
  RunOptions threads_run;
  threads_run.out_dir = root / "threads";
  const OptimizationResult by_threads = run_nsga2(objective, parameters, settings, threads_run);
  RunOptions mpi_run = threads_run;
  mpi_run.out_dir = root / "mpi";
  mpi_run.evaluator = g_evaluator;
  const OptimizationResult by_mpi = run_nsga2(objective, parameters, settings, mpi_run);

  EXPECT_EQ(by_mpi.x, by_threads.x);
  EXPECT_EQ(by_mpi.evaluations, 12u * 6u);
  for (const std::string file :
       {"pareto.csv", "generations/gen_0000.csv", "generations/gen_0005.csv", "checkpoint.bin"}) {
    EXPECT_FALSE(read(root / "threads" / file).empty()) << file;
    EXPECT_EQ(read(root / "mpi" / file), read(root / "threads" / file)) << file;
  }
  EXPECT_NE(read(root / "mpi" / "optimize.log").find("MPI: 2 worker ranks"), std::string::npos);
}

}  // namespace
}  // namespace felis::optimize

int main(int argc, char** argv) {
  using namespace felis::optimize;
  MpiWorld world;
  if (!world.is_coordinator()) {
    const MixedObjective objective;
    serve_evaluations(world, &objective, static_cast<unsigned>(world.rank()), "");
    return 0;
  }
  if (world.size() != 3) {
    std::cerr << "mpi_batch_evaluator_test: run me with mpirun -n 3 (got " << world.size()
              << " ranks)\n";
    return 1;
  }
  ::testing::InitGoogleTest(&argc, argv);
  MpiBatchEvaluator evaluator(world, 3);
  g_evaluator = &evaluator;
  return RUN_ALL_TESTS();
}
