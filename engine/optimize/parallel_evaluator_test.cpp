#include "engine/optimize/parallel_evaluator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace felis::optimize {
namespace {

TEST(ParallelEvaluator, EveryJobRunsOnceAndStoresByIndex) {
  for (unsigned threads : {1u, 2u, 7u}) {
    const ParallelEvaluator evaluator(threads);
    std::vector<std::atomic<int>> calls(100);
    std::vector<long> square(100, -1);
    evaluator.run(100, [&](std::size_t i) {
      ++calls[i];
      square[i] = static_cast<long>(i * i);
    });
    for (std::size_t i = 0; i < 100; ++i) {
      EXPECT_EQ(calls[i].load(), 1) << "job " << i << ", " << threads << " threads";
      EXPECT_EQ(square[i], static_cast<long>(i * i));
    }
  }
}

TEST(ParallelEvaluator, ZeroJobsIsFine) {
  const ParallelEvaluator evaluator(3);
  evaluator.run(0, [](std::size_t) { FAIL() << "no job expected"; });
}

TEST(ParallelEvaluator, ZeroThreadsMeansAllHardwareThreads) {
  EXPECT_EQ(ParallelEvaluator(0).threads(), default_thread_count());
  EXPECT_GE(default_thread_count(), 1u);
}

TEST(ParallelEvaluator, RethrowsTheLowestFailingIndexWithOneThread) {
  const ParallelEvaluator evaluator(1);
  try {
    evaluator.run(10, [](std::size_t i) {
      if (i == 3 || i == 6) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 3");
  }
}

TEST(ParallelEvaluator, PropagatesAnExceptionFromAnyThread) {
  const ParallelEvaluator evaluator(2);
  EXPECT_THROW(evaluator.run(50,
                             [](std::size_t i) {
                               if (i == 0) throw std::logic_error("first");
                             }),
               std::logic_error);
}

}  // namespace
}  // namespace felis::optimize
