#include "engine/reflex/stance_detector.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace felis::reflex {
namespace {

TEST(StanceDetector, HysteresisBetweenOnAndOff) {
  StanceDetector d(2.0, 1.0);  // on above 2 N, off below 1 N
  EXPECT_FALSE(d.in_stance());
  // force:            0.5    1.5    2.0    2.5   1.5   1.0   0.99   1.5    2.01
  const std::vector<double> force{0.5, 1.5, 2.0, 2.5, 1.5, 1.0, 0.99, 1.5, 2.01};
  const std::vector<bool> expected{false, false, false, true, true, true, false, false, true};
  for (std::size_t i = 0; i < force.size(); ++i) {
    EXPECT_EQ(d.update(force[i]), expected[i]) << "sample " << i << ", force " << force[i];
  }
}

TEST(StanceDetector, ChatterInsideTheBandDoesNotToggle) {
  StanceDetector d(2.0, 1.0, /*initially_in_stance=*/true);
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(d.update(i % 2 ? 1.1 : 1.9));
  d.reset(false);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(d.update(i % 2 ? 1.1 : 1.9));
}

TEST(StanceDetector, RejectsThresholdsWithoutHysteresis) {
  EXPECT_THROW(StanceDetector(1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(StanceDetector(1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(StanceDetector(1.0, -0.1), std::invalid_argument);
}

TEST(LegStanceDetectors, ThresholdsAsBodyWeightFraction) {
  ControllerParams p;     // defaults: on 0.05, off 0.02 of body weight
  const double W = 40.0;  // on 2 N, off 0.8 N
  LegStanceDetectors d(p, W);
  EXPECT_EQ(d.update({0.0, 2.5, 1.0, 30.0}), (std::array<bool, 4>{false, true, false, true}));
  EXPECT_EQ(d.update({1.0, 0.9, 2.1, 0.5}), (std::array<bool, 4>{false, true, true, false}));
  EXPECT_EQ(d.update({1.0, 0.7, 0.81, 0.5}), (std::array<bool, 4>{false, false, true, false}));

  p.options.stance_threshold_unit = ThresholdUnit::newton;
  p.stance_F_on = 5.0;
  p.stance_F_off = 3.0;
  LegStanceDetectors n(p, W);
  EXPECT_EQ(n.update({4.0, 5.5, 2.5, 6.0}), (std::array<bool, 4>{false, true, false, true}));
  EXPECT_EQ(n.update({4.0, 3.5, 2.5, 2.9}), (std::array<bool, 4>{false, true, false, false}));
}

}  // namespace
}  // namespace felis::reflex
