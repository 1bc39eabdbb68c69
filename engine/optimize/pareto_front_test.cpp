#include "engine/optimize/pareto_front.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace felis::optimize {
namespace {

TEST(Dominates, NeedsNoWorseInBothAndBetterInOne) {
  EXPECT_TRUE(dominates({1, 1}, {2, 2}));
  EXPECT_TRUE(dominates({1, 2}, {1, 3}));
  EXPECT_FALSE(dominates({1, 1}, {1, 1}));
  EXPECT_FALSE(dominates({1, 3}, {2, 2}));
}

TEST(NondominatedRanks, PeelsFrontsByHand) {
  // (1,4) (2,2) (4,1) are mutually non-dominated: rank 0.
  // (3,3) is dominated by (2,2) only: rank 1.  (4,4) is dominated by (3,3): rank 2.
  // (2,2) twice: equal points share rank 0.
  const std::vector<ObjectiveVector> f{{4, 4}, {1, 4}, {3, 3}, {2, 2}, {4, 1}, {2, 2}};
  const std::vector<std::size_t> expected{2, 0, 1, 0, 0, 0};
  EXPECT_EQ(nondominated_ranks(f), expected);
}

TEST(ParetoIndices, OrderedByF1ThenF2ThenIndex) {
  const std::vector<ObjectiveVector> f{{4, 4}, {4, 1}, {2, 2}, {1, 4}, {2, 2}};
  const std::vector<std::size_t> expected{3, 2, 4, 1};
  EXPECT_EQ(pareto_indices(f), expected);
}

TEST(CompromiseIndex, ClosestToIdealInNormalisedSpace) {
  // Front (0,10) (1,2) (4,0): normalised by spans 4 and 10 -> (0,1) (0.25,0.2) (1,0);
  // distances^2 1, 0.1025, 1: the middle one.
  const std::vector<ObjectiveVector> f{{0, 10}, {1, 2}, {4, 0}};
  EXPECT_EQ(compromise_index(f, {0, 1, 2}), 1u);
}

TEST(CompromiseIndex, NormalisationMakesScalesIrrelevant) {
  // Raw Euclidean distance to (0,0) would pick (0, 1000) over (0.9, 400)... normalised:
  // (0, 1000) -> (0, 1); (0.9, 400) -> (0.9, 0.4) d^2 = 0.97; (1, 0) -> (1, 0) d^2 = 1.
  const std::vector<ObjectiveVector> f{{0, 1000}, {0.9, 400}, {1, 0}};
  EXPECT_EQ(compromise_index(f, {0, 1, 2}), 1u);
}

TEST(CompromiseIndex, SinglePointAndTies) {
  EXPECT_EQ(compromise_index({{5, 5}}, {0}), 0u);
  // Symmetric front: (0,1) and (1,0) tie; the earlier candidate wins.
  EXPECT_EQ(compromise_index({{0, 1}, {1, 0}}, {1, 0}), 1u);
  EXPECT_THROW(compromise_index({{0, 1}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace felis::optimize
