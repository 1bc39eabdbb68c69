#include "engine/neural/phase_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace felis::neural {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(PhaseAnalysis, UpwardCrossingsOfASineAreInterpolated) {
  // sin(2 pi (t - t0) / P) crosses zero upward at t0 + k P.
  const double period = 0.8;
  const double t0 = 0.13;
  std::vector<double> t;
  std::vector<double> x;
  for (int k = 0; k <= 4000; ++k) {
    t.push_back(k * 0.001);
    x.push_back(std::sin(2.0 * kPi * (t.back() - t0) / period));
  }
  const std::vector<double> up = upward_crossing_times(t, x);
  ASSERT_EQ(up.size(), 5u);  // 0.13, 0.93, 1.73, 2.53, 3.33
  for (std::size_t k = 0; k < up.size(); ++k) EXPECT_NEAR(up[k], t0 + k * period, 1e-6);
  EXPECT_NEAR(mean_period(up), period, 1e-6);
  EXPECT_NEAR(mean_period(up, 1.0), period, 1e-6);  // from 1.73 on
  EXPECT_EQ(mean_period(up, 3.0), 0.0);             // a single event left
}

TEST(PhaseAnalysis, LevelCrossingAndLinearInterpolation) {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0};
  const std::vector<double> x{0.0, 2.0, 0.0, 4.0};
  const std::vector<double> up = upward_crossing_times(t, x, 1.0);
  ASSERT_EQ(up.size(), 2u);
  EXPECT_DOUBLE_EQ(up[0], 0.5);
  EXPECT_DOUBLE_EQ(up[1], 2.25);
}

TEST(PhaseAnalysis, WrapAndDifferenceOnTheCircle) {
  EXPECT_DOUBLE_EQ(wrap_phase(1.25), 0.25);
  EXPECT_DOUBLE_EQ(wrap_phase(-0.25), 0.75);
  EXPECT_NEAR(phase_difference(0.02, 0.98), 0.04, 1e-12);
  EXPECT_NEAR(phase_difference(0.98, 0.02), -0.04, 1e-12);
}

TEST(PhaseAnalysis, OffsetOfShiftedEvents) {
  std::vector<double> reference;
  std::vector<double> quarter;
  std::vector<double> near_zero;
  for (int k = 0; k <= 10; ++k) reference.push_back(1.0 * k);
  for (int k = 0; k < 10; ++k) {
    quarter.push_back(1.0 * k + 0.25);
    // Alternating just before / just after the reference: circular mean 0, not 0.5.
    near_zero.push_back(1.0 * k + ((k % 2) ? 0.98 : 0.02));
  }
  const PhaseOffsetStatistics q = phase_offset(reference, quarter);
  EXPECT_EQ(q.count, 10);
  EXPECT_NEAR(q.mean, 0.25, 1e-12);
  EXPECT_NEAR(q.max_deviation, 0.0, 1e-12);
  const PhaseOffsetStatistics z = phase_offset(reference, near_zero);
  EXPECT_NEAR(std::fabs(phase_difference(z.mean, 0.0)), 0.0, 1e-9);
  EXPECT_NEAR(z.max_deviation, 0.02, 1e-9);
  EXPECT_EQ(phase_offset(reference, quarter, 5.0).count, 5);  // events 5.25 .. 9.25
  // An event after the last reference event has no cycle to be measured in.
  reference.pop_back();
  EXPECT_EQ(phase_offset(reference, quarter).count, 9);
}

}  // namespace
}  // namespace felis::neural
