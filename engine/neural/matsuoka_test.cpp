#include "engine/neural/matsuoka.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::neural {
namespace {

TEST(MatsuokaCondition, InsideAndOutsideTheOscillationBand) {
  // Band 1 + tau/T < a < 1 + b = (1.0833, 3.5) for the defaults.
  MatsuokaParams p;
  EXPECT_TRUE(matsuoka_oscillates(p));  // a = 2
  p.a = 1.08;
  EXPECT_FALSE(matsuoka_oscillates(p));
  p.a = 1.09;
  EXPECT_TRUE(matsuoka_oscillates(p));
  p.a = 3.49;
  EXPECT_TRUE(matsuoka_oscillates(p));
  p.a = 3.51;
  EXPECT_FALSE(matsuoka_oscillates(p));
}

TEST(Matsuoka2011Formula, DefaultValueByHand) {
  // ((0.05 + 0.6) * 2.5 - 0.05 * 2) / (0.05 * 2) = 15.25; omega = sqrt(15.25) / 0.6.
  const MatsuokaParams p;
  const double omega = std::sqrt(15.25) / 0.6;
  EXPECT_NEAR(matsuoka2011_angular_frequency(p), omega, 1e-12);
  EXPECT_NEAR(matsuoka2011_period(p), 2.0 * 3.14159265358979323846 / omega, 1e-12);
  EXPECT_NEAR(matsuoka2011_period(p), 0.9654, 1e-4);
}

TEST(Matsuoka2011Formula, FrequencyScalesWithTauAndTTogetherNotWithC) {
  MatsuokaParams p;
  MatsuokaParams slow = p;
  slow.tau *= 2.0;
  slow.T *= 2.0;
  EXPECT_NEAR(matsuoka2011_period(slow), 2.0 * matsuoka2011_period(p), 1e-12);
  MatsuokaParams strong = p;
  strong.c = 3.0;
  EXPECT_DOUBLE_EQ(matsuoka2011_period(strong), matsuoka2011_period(p));
}

}  // namespace
}  // namespace felis::neural
