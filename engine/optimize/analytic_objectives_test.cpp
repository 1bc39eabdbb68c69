#include "engine/optimize/analytic_objectives.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace felis::optimize {
namespace {

TEST(Zdt1Objective, OnTheFrontF2IsOneMinusRootF1) {
  const Zdt1Objective zdt1(5);
  // x2..x5 = 0 -> g = 1, f2 = 1 - sqrt(0.25) = 0.5.
  const auto f = zdt1.evaluate({0.25, 0.0, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(f[0], 0.25);
  EXPECT_DOUBLE_EQ(f[1], 0.5);
}

TEST(Zdt1Objective, WorstCornerByHand) {
  const Zdt1Objective zdt1(3);
  // x = (1, 1, 1): g = 1 + 9 * 2 / 2 = 10, f2 = 10 (1 - sqrt(1 / 10)).
  const auto f = zdt1.evaluate({1.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_NEAR(f[1], 10.0 * (1.0 - std::sqrt(0.1)), 1e-12);
}

TEST(Zdt1Objective, ParametersAreUnitIntervals) {
  const auto parameters = Zdt1Objective(4).parameters();
  ASSERT_EQ(parameters.size(), 4u);
  EXPECT_EQ(parameters[0].name, "x1");
  EXPECT_EQ(parameters[3].name, "x4");
  EXPECT_EQ(parameters[2].lower, 0.0);
  EXPECT_EQ(parameters[2].upper, 1.0);
}

TEST(Zdt1Objective, NeedsTwoVariables) { EXPECT_THROW(Zdt1Objective(1), std::invalid_argument); }

TEST(SchafferObjective, SquaresDistanceToZeroAndTwo) {
  const auto f = SchafferObjective().evaluate({3.0});
  EXPECT_DOUBLE_EQ(f[0], 9.0);
  EXPECT_DOUBLE_EQ(f[1], 1.0);
}

}  // namespace
}  // namespace felis::optimize
