// Curve values checked against hand evaluation of Geyer & Herr (2010), docs/model.md (Muscles).
#include "engine/muscle/curves.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::muscle {
namespace {

const CurveParams kGeyer{};

TEST(ForceLength, PeakIsOneAtOptimalLength) { EXPECT_DOUBLE_EQ(force_length(1.0, kGeyer), 1.0); }

TEST(ForceLength, FivePercentAtOnePlusMinusWidth) {
  // exp(ln(0.05) * 1^3) = 0.05 by construction of c.
  EXPECT_NEAR(force_length(1.0 + 0.56, kGeyer), 0.05, 1e-12);
  EXPECT_NEAR(force_length(1.0 - 0.56, kGeyer), 0.05, 1e-12);
}

TEST(ForceLength, SymmetricBellAtPointEightAndOnePointTwo) {
  // (0.2 / 0.56)^3 = 0.0455539; exp(-2.9957323 * 0.0455539) = exp(-0.1364682) = 0.8724348
  EXPECT_NEAR(force_length(0.8, kGeyer), 0.8724348, 1e-6);
  EXPECT_NEAR(force_length(1.2, kGeyer), 0.8724348, 1e-6);
}

TEST(ForceLength, SlopeMatchesFiniteDifference) {
  for (double l = 0.2; l < 2.0; l += 0.05) {
    const double h = 1e-6;
    const double fd = (force_length(l + h, kGeyer) - force_length(l - h, kGeyer)) / (2 * h);
    EXPECT_NEAR(force_length_slope(l, kGeyer), fd, 1e-6) << "l = " << l;
  }
}

TEST(ForceVelocity, ShorteningBranchByHand) {
  // (1 + v) / (1 - 5 v)
  EXPECT_NEAR(force_velocity(-0.5, kGeyer), 0.5 / 3.5, 1e-12);
  EXPECT_NEAR(force_velocity(-0.2, kGeyer), 0.8 / 2.0, 1e-12);
  EXPECT_NEAR(force_velocity(-0.1, kGeyer), 0.9 / 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(force_velocity(-1.0, kGeyer), 0.0);  // v = -v_max: no force
  EXPECT_DOUBLE_EQ(force_velocity(-3.0, kGeyer), 0.0);  // clamped below -1
  EXPECT_DOUBLE_EQ(force_velocity(0.0, kGeyer), 1.0);   // isometric
}

TEST(ForceVelocity, LengtheningBranchByHand) {
  // 1.5 + 0.5 (v - 1) / (1 + 37.8 v)
  EXPECT_NEAR(force_velocity(0.1, kGeyer), 1.5 - 0.45 / 4.78, 1e-12);
  EXPECT_NEAR(force_velocity(0.5, kGeyer), 1.5 - 0.25 / 19.9, 1e-12);
  EXPECT_NEAR(force_velocity(1.0, kGeyer), 1.5, 1e-12);  // N at v = +1
  EXPECT_NEAR(force_velocity_asymptote(kGeyer), 1.5 + 0.5 / 37.8, 1e-12);
}

TEST(ForceVelocity, ContinuousAtZero) {
  EXPECT_NEAR(force_velocity(-1e-9, kGeyer), 1.0, 1e-7);
  EXPECT_NEAR(force_velocity(1e-9, kGeyer), 1.0, 1e-7);
}

TEST(ForceVelocityInverse, ForwardOfInverseIsIdentityOverWholeRange) {
  const double f_cap = force_velocity_at_cap(kGeyer);
  for (double f = 0.0; f < f_cap; f += 1e-4) {
    const double v = force_velocity_inverse(f, kGeyer);
    EXPECT_NEAR(force_velocity(v, kGeyer), f, 1e-10) << "f = " << f;
  }
}

TEST(ForceVelocityInverse, InverseOfForwardIsIdentityOverWholeRange) {
  for (double v = -1.0; v <= kGeyer.lengthening_velocity_cap; v += 1e-3) {
    const double f = force_velocity(v, kGeyer);
    EXPECT_NEAR(force_velocity_inverse(f, kGeyer), v, 1e-8 * (1.0 + v * v * 100)) << "v = " << v;
  }
}

TEST(ForceVelocityInverse, HandValues) {
  // Shortening: v = (f - 1)/(1 + 5 f); f = 0.4 -> -0.6 / 3 = -0.2.
  EXPECT_NEAR(force_velocity_inverse(0.4, kGeyer), -0.2, 1e-12);
  // Lengthening: v = (f - 1)/(0.5 + 37.8 (1.5 - f)); f = 1.5 -> 0.5 / 0.5 = 1.
  EXPECT_NEAR(force_velocity_inverse(1.5, kGeyer), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(force_velocity_inverse(0.0, kGeyer), -1.0);
  EXPECT_DOUBLE_EQ(force_velocity_inverse(-5.0, kGeyer), -1.0);
}

TEST(ForceVelocityInverse, ClampedAboveTheAsymptote) {
  EXPECT_DOUBLE_EQ(force_velocity_inverse(1.52, kGeyer), kGeyer.lengthening_velocity_cap);
  EXPECT_DOUBLE_EQ(force_velocity_inverse(1e9, kGeyer), kGeyer.lengthening_velocity_cap);
  EXPECT_TRUE(std::isfinite(force_velocity_inverse(force_velocity_asymptote(kGeyer), kGeyer)));
}

TEST(ForceVelocityInverse, SlopeMatchesFiniteDifference) {
  for (double f = 0.05; f < 1.5; f += 0.05) {
    if (std::fabs(f - 1.0) < 1e-3) continue;  // kink at f = 1
    const double h = 1e-7;
    const double fd =
        (force_velocity_inverse(f + h, kGeyer) - force_velocity_inverse(f - h, kGeyer)) / (2 * h);
    EXPECT_NEAR(force_velocity_inverse_slope(f, kGeyer), fd, 1e-5 * (1 + std::fabs(fd)))
        << "f = " << f;
  }
}

TEST(Tendon, QuadraticInStrain) {
  EXPECT_DOUBLE_EQ(tendon_force(0.04, kGeyer), 1.0);  // eps_ref gives F_max
  EXPECT_NEAR(tendon_force(0.02, kGeyer), 0.25, 1e-12);
  EXPECT_NEAR(tendon_force(0.06, kGeyer), 2.25, 1e-12);
  EXPECT_DOUBLE_EQ(tendon_force(0.0, kGeyer), 0.0);
  EXPECT_DOUBLE_EQ(tendon_force(-0.01, kGeyer), 0.0);  // slack tendon
}

TEST(ParallelElastic, OneAtOnePlusWidthZeroBelowOptimum) {
  EXPECT_NEAR(parallel_force(1.56, kGeyer), 1.0, 1e-12);
  EXPECT_NEAR(parallel_force(1.28, kGeyer), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(parallel_force(0.9, kGeyer), 0.0);
  EXPECT_DOUBLE_EQ(parallel_force(1.0, kGeyer), 0.0);
}

TEST(Buffer, FiresBelowOneMinusWidthNotPointTwo) {
  EXPECT_DOUBLE_EQ(buffer_force(0.5, kGeyer), 0.0);
  EXPECT_DOUBLE_EQ(buffer_force(0.44, kGeyer), 0.0);
  EXPECT_GT(buffer_force(0.43, kGeyer), 0.0);            // already active well above 0.2
  EXPECT_NEAR(buffer_force(0.30, kGeyer), 0.25, 1e-12);  // ((0.30 - 0.44) / 0.28)^2
  EXPECT_NEAR(buffer_force(0.16, kGeyer), 1.0, 1e-12);   // ((0.16 - 0.44) / 0.28)^2
}

TEST(ElasticSlopes, MatchFiniteDifferences) {
  const double h = 1e-7;
  for (double x : {0.1, 0.3, 0.43, 1.1, 1.5, 2.0}) {
    EXPECT_NEAR(parallel_force_slope(x, kGeyer),
                (parallel_force(x + h, kGeyer) - parallel_force(x - h, kGeyer)) / (2 * h), 1e-5);
    EXPECT_NEAR(buffer_force_slope(x, kGeyer),
                (buffer_force(x + h, kGeyer) - buffer_force(x - h, kGeyer)) / (2 * h), 1e-5);
  }
  for (double e : {0.01, 0.04, 0.1}) {
    EXPECT_NEAR(tendon_force_slope(e, kGeyer),
                (tendon_force(e + h, kGeyer) - tendon_force(e - h, kGeyer)) / (2 * h), 1e-4);
  }
}

TEST(CurveParams, DefaultsAreValid) {
  EXPECT_TRUE(curve_params_valid(kGeyer));
  CurveParams bad;
  bad.eccentric_enhancement = 0.9;
  EXPECT_FALSE(curve_params_valid(bad));
}

}  // namespace
}  // namespace felis::muscle
