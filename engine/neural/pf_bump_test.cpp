#include "engine/neural/pf_bump.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::neural {
namespace {

TEST(PfBump, CentreAndWidthFromPhiAndPsi) {
  EXPECT_DOUBLE_EQ(pf_bump_centre(0.0), 1.0);
  EXPECT_DOUBLE_EQ(pf_bump_centre(3.0), 0.9);  // (30 - 3) / 30
  EXPECT_DOUBLE_EQ(pf_bump_centre(-2.0), 32.0 / 30.0);
  EXPECT_DOUBLE_EQ(pf_bump_relative_width(25.0), 0.5);  // 25 / 50
  EXPECT_DOUBLE_EQ(pf_bump_relative_width(5.0), 0.1);
}

TEST(PfBump, PeakHalfHeightAndTails) {
  const double mu = 0.9;
  const double w = 0.4;
  EXPECT_DOUBLE_EQ(pf_bump(mu, mu, w), 1.0);
  // |pf - mu| = mu w gives exp(log 0.5 * 1) = 0.5 on both sides.
  EXPECT_NEAR(pf_bump(mu * (1.0 - w), mu, w), 0.5, 1e-12);
  EXPECT_NEAR(pf_bump(mu * (1.0 + w), mu, w), 0.5, 1e-12);
  // Twice the half-width away: 0.5^(2^3) = 1/256.
  EXPECT_NEAR(pf_bump(mu + 2.0 * mu * w, mu, w), 1.0 / 256.0, 1e-12);
  EXPECT_NEAR(pf_bump(mu - 0.5 * mu * w, mu, w), std::pow(0.5, 0.125), 1e-12);
  EXPECT_EQ(pf_bump(1.0, 0.0, 0.4), 0.0);  // mu w = 0: undefined, reported as 0
  EXPECT_EQ(pf_bump(1.0, 1.0, -0.1), 0.0);
}

TEST(PfBump, HalfHeightWindowOfThePaperHindlimbValues) {
  // Table I: phi_1^H = 0.034, psi_1^H = 13.234.
  const double mu = (30.0 - 0.034) / 30.0;
  const double w = 13.234 / 50.0;
  const PfHalfHeightWindow win =
      pf_half_height_window(pf_bump_centre(0.034), pf_bump_relative_width(13.234));
  EXPECT_NEAR(win.lower, mu - mu * w, 1e-12);
  EXPECT_NEAR(win.upper, mu + mu * w, 1e-12);
  EXPECT_NEAR(win.lower, 0.7345, 1e-4);
  EXPECT_NEAR(win.upper, 1.2632, 1e-4);
}

}  // namespace
}  // namespace felis::neural
