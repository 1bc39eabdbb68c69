#include "engine/sim/gait_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace felis::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

GaitReading walking(double speed) {
  GaitReading r;
  r.steady_speed = speed;
  r.duty_factor = {0.6, 0.65, 0.7, 0.62};
  r.foot_clearance = {0.02, 0.018, 0.01, 0.025};
  r.swing_duration = {0.19, 0.18, 0.09, 0.0};  // RH made no swing of min_swing
  return r;
}

GaitTerm term(GaitMeasure measure, double lower, double upper, double weight = 1.0,
              double tolerance = 0.0) {
  GaitTerm t;
  t.measure = measure;
  t.lower = lower;
  t.upper = upper;
  t.weight = weight;
  t.tolerance = tolerance;
  return t;
}

TEST(BandDistance, ZeroInsideLinearOutside) {
  EXPECT_EQ(band_distance(0.5, 0.3, 0.8), 0.0);
  EXPECT_EQ(band_distance(0.3, 0.3, 0.8), 0.0);
  EXPECT_DOUBLE_EQ(band_distance(0.1, 0.3, 0.8), 0.2);
  EXPECT_DOUBLE_EQ(band_distance(1.0, 0.3, 0.8), 0.2);
  EXPECT_EQ(band_distance(5.0, 0.2, kInf), 0.0);
  EXPECT_EQ(band_distance(std::nan(""), 0.0, 1.0), kInf);
}

TEST(GaitTermCost, SpeedBandWeightedAndSummedOverItsScenarios) {
  // walk 0.1 m/s against [0.3, 0.8]: 0.2 short; trot 1.0: 0.2 over. Weight 200 each: 40 + 40.
  const std::vector<GaitReading> readings{walking(0.1), walking(1.0)};
  GaitTerm speed = term(GaitMeasure::steady_speed, 0.3, 0.8, 200.0);
  EXPECT_DOUBLE_EQ(gait_term_cost(speed, readings), 80.0);
  speed.scenarios = {1};  // trot only
  EXPECT_DOUBLE_EQ(gait_term_cost(speed, readings), 40.0);
  // A tolerance of 0.05 m/s forgives the first 0.05 of each shortfall: 200 x 0.15 = 30.
  speed.tolerance = 0.05;
  EXPECT_DOUBLE_EQ(gait_term_cost(speed, readings), 30.0);
}

TEST(GaitTermCost, PerLegMeasuresCostTheirWorstLeg) {
  // Clearances 2.0, 1.8, 1.0, 2.5 cm against >= 1.5 cm: LH is 0.5 cm short, the others pass.
  const std::vector<GaitReading> readings{walking(0.5)};
  const GaitTerm clearance = term(GaitMeasure::foot_clearance, 0.015, kInf, 100.0);
  EXPECT_DOUBLE_EQ(gait_term_value(clearance, readings, 0), 0.01);
  EXPECT_NEAR(gait_term_cost(clearance, readings), 0.5, 1e-12);  // 100 x 0.005
  // Duty factors 0.6-0.7 inside [0.55, 0.8]: nothing; against [0.3, 0.6]: RF 0.05, LH 0.1 and
  // RH 0.02 over; LH is the worst: 0.1.
  EXPECT_EQ(gait_term_cost(term(GaitMeasure::duty_factor, 0.55, 0.8), readings), 0.0);
  EXPECT_NEAR(gait_term_cost(term(GaitMeasure::duty_factor, 0.3, 0.6), readings), 0.1, 1e-12);
  // Swings 0.19, 0.18, 0.09 and 0 s (RH without a swing) against >= 0.15 s: RH is the worst,
  // 0.15 s short; at 100 per s that costs 15.
  const GaitTerm swing = term(GaitMeasure::swing_duration, 0.15, kInf, 100.0);
  EXPECT_EQ(gait_term_value(swing, readings, 0), 0.0);
  EXPECT_NEAR(gait_term_cost(swing, readings), 15.0, 1e-12);
}

TEST(GaitTermCost, SpeedOrderCostsTheShortfallOfTheFasterGait) {
  // trot must be >= 1.25 x walk: walk 0.4 -> trot needs 0.5; at 0.45 it is 0.05 short.
  std::vector<GaitReading> readings{walking(0.4), walking(0.45)};
  GaitTerm order = term(GaitMeasure::speed_order, -kInf, 0.0, 200.0);
  order.faster = 1;
  order.slower = 0;
  order.factor = 1.25;
  EXPECT_NEAR(gait_term_value(order, readings, 0), 0.05, 1e-12);
  EXPECT_NEAR(gait_term_cost(order, readings), 10.0, 1e-9);
  readings[1].steady_speed = 0.6;  // 1.5 x: satisfied
  EXPECT_EQ(gait_term_cost(order, readings), 0.0);
}

TEST(GaitTermCost, SurvivalAndMinimisedMeasures) {
  GaitReading fell = walking(0.2);
  fell.not_survived = 0.25;  // fell at 15 s of 20
  fell.cost_of_transport = 3.0;
  const std::vector<GaitReading> readings{fell};
  EXPECT_DOUBLE_EQ(gait_term_cost(term(GaitMeasure::survival, 0, 0, 100.0), readings), 25.0);
  EXPECT_DOUBLE_EQ(gait_term_cost(term(GaitMeasure::cost_of_transport, 0, 0, 0.5), readings), 1.5);
}

TEST(GaitMeasureNames, EveryMeasureHasAName) {
  for (GaitMeasure m : all_gait_measures()) EXPECT_STRNE(gait_measure_name(m), "?");
  EXPECT_STREQ(gait_measure_name(GaitMeasure::speed_order), "speed_order");
}

}  // namespace
}  // namespace felis::sim
