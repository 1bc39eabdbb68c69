#include "engine/sim/fitness.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace felis::sim {
namespace {

constexpr double kTol = 1e-9;

TEST(Fitness, FallAtTwoOfFiveSecondsCostsSixty) {
  FitnessInputs in;
  in.t_max = 5.0;
  in.t_stop = 2.0;
  in.distance = 3.0;
  // Eq 31: 20 * (5 - 2) = 60.
  EXPECT_NEAR(compute_fitness(in).f_fall, 60.0, kTol);
  in.t_stop = 5.0;  // no fall
  EXPECT_NEAR(compute_fitness(in).f_fall, 0.0, kTol);
}

TEST(Fitness, DistanceErrorIsAbsoluteDifference) {
  FitnessInputs in;
  in.distance = 2.5;  // eq 32: sqrt((3 - 2.5)^2) = 0.5
  EXPECT_NEAR(compute_fitness(in).f_dis, 0.5, kTol);
  in.distance = 3.75;  // sqrt((3 - 3.75)^2) = 0.75
  EXPECT_NEAR(compute_fitness(in).f_dis, 0.75, kTol);
}

TEST(Fitness, DefaultRulePenalisesLargeDistanceError) {
  FitnessInputs in;
  in.t_max = 5.0;
  in.t_stop = 2.0;
  in.sum_stim = 1500.0;
  in.sum_torso_ax = 40.0;
  in.distance = 0.5;  // f_dis = 2.5 > 1.2
  const FitnessTerms t = compute_fitness(in);
  // F1 = 1500 + 60 + 2e4 * (2.5 - 1.2) = 1560 + 26000 = 27560
  EXPECT_NEAR(t.F1, 27560.0, 1e-6);
  // F2 = 40 * (1 + 2/5) + 10 = 56 + 10 = 66
  EXPECT_NEAR(t.F2, 66.0, kTol);

  in.distance = 2.5;  // f_dis = 0.5 <= 1.2: no penalty
  const FitnessTerms good = compute_fitness(in);
  EXPECT_NEAR(good.F1, 1560.0, kTol);
  EXPECT_NEAR(good.F2, 56.0, kTol);
}

TEST(Fitness, TravelledBelowThresholdRule) {
  FitnessOptions o;
  o.distance_rule = DistancePenaltyRule::travelled_below_threshold;
  FitnessInputs in;  // t_stop = t_max = 5: no fall
  in.sum_stim = 100.0;
  in.sum_torso_ax = 10.0;
  in.distance = 0.5;  // 0.5 m <= 1.2 m: F1 += 2e4 * 0.7 = 14000
  const FitnessTerms t = compute_fitness(in, o);
  EXPECT_NEAR(t.F1, 14100.0, 1e-6);
  EXPECT_NEAR(t.F2, 10.0 * 2.0 + 10.0, kTol);  // (1 + 5/5) = 2
  in.distance = 1.5;
  EXPECT_NEAR(compute_fitness(in, o).F1, 100.0, kTol);
}

TEST(Fitness, PrintedRuleAsWritten) {
  FitnessOptions o;
  o.distance_rule = DistancePenaltyRule::printed;
  FitnessInputs in;
  in.distance = 2.5;  // f_dis = 0.5 <= 1.2: F1 += 2e4 * (1.2 - 0.5) = 14000
  EXPECT_NEAR(compute_fitness(in, o).F1, 14000.0, 1e-6);
  EXPECT_NEAR(compute_fitness(in, o).F2, 10.0, kTol);
  in.distance = 0.5;  // f_dis = 2.5: no penalty
  EXPECT_NEAR(compute_fitness(in, o).F1, 0.0, kTol);
}

TEST(Fitness, TimeLostFallFactor) {
  FitnessOptions o;
  o.fall_factor = FallFactor::time_lost;
  FitnessInputs in;
  in.t_stop = 2.0;
  in.distance = 3.0;
  in.sum_torso_ax = 10.0;
  // (1 + (5 - 2)/5) = 1.6
  EXPECT_NEAR(compute_fitness(in, o).F2, 16.0, kTol);
}

TEST(Fitness, DesiredDistanceScalesWithEpisodeLength) {
  FitnessOptions o;
  o.scale_desired_distance = true;
  FitnessInputs in;
  in.t_max = 10.0;
  in.t_stop = 10.0;
  in.distance = 6.0;  // 3 m per 5 s -> 6 m in 10 s
  EXPECT_NEAR(desired_distance(in, o), 6.0, kTol);
  EXPECT_NEAR(compute_fitness(in, o).f_dis, 0.0, kTol);
  o.scale_desired_distance = false;
  EXPECT_NEAR(compute_fitness(in, o).f_dis, 3.0, kTol);
}

TEST(FitnessAccumulator, SumsStimulationOverMusclesAndSamples) {
  FitnessAccumulator acc;
  std::array<double, 20> stim;
  stim.fill(0.1);
  for (int i = 0; i < 1000; ++i) acc.add_sample(stim, 0.0, 0.005);
  // eq 30: 1000 samples * 20 muscles * 0.1 = 2000
  EXPECT_NEAR(acc.sum_stim(), 2000.0, 1e-9);
  EXPECT_EQ(acc.samples(), 1000u);

  FitnessOptions o;
  o.stimulation = StimulationMeasure::time_integral;
  FitnessAccumulator integral(o);
  for (int i = 0; i < 1000; ++i) integral.add_sample(stim, 0.0, 0.005);
  // 2 (sum of S) * 5 s = 10
  EXPECT_NEAR(integral.sum_stim(), 10.0, 1e-9);
}

TEST(FitnessAccumulator, OscillationMeasures) {
  const std::vector<double> ax{1.0, -2.0, 3.0, -4.0};
  FitnessOptions abs_o, sq_o, signed_o;
  sq_o.oscillation = OscillationMeasure::square_sum;
  signed_o.oscillation = OscillationMeasure::signed_sum;
  FitnessAccumulator a(abs_o), s(sq_o), g(signed_o);
  const std::array<double, 1> none{0.0};
  for (double x : ax) {
    a.add_sample(none, x, 0.005);
    s.add_sample(none, x, 0.005);
    g.add_sample(none, x, 0.005);
  }
  EXPECT_NEAR(a.sum_torso_ax(), 10.0, kTol);  // 1 + 2 + 3 + 4
  EXPECT_NEAR(s.sum_torso_ax(), 30.0, kTol);  // 1 + 4 + 9 + 16
  EXPECT_NEAR(g.sum_torso_ax(), -2.0, kTol);  // 1 - 2 + 3 - 4
}

TEST(FitnessAccumulator, SignedSumTelescopesToVelocityChange) {
  // x(t) = 0.2 t + 0.05 sin(2 pi t): accelerations from finite differences of the velocity.
  // The signed sum times dt equals v_end - v_start whatever the wobble (why eq 33 needs |.|).
  FitnessOptions o;
  o.oscillation = OscillationMeasure::signed_sum;
  FitnessAccumulator signed_acc(o);
  FitnessAccumulator abs_acc;
  const double dt = 0.005;
  const double pi = std::acos(-1.0);
  auto v = [pi](double t) { return 0.2 + 0.05 * 2.0 * pi * std::cos(2.0 * pi * t); };
  const std::array<double, 1> none{0.0};
  for (int i = 1; i <= 1000; ++i) {
    const double ax = (v(i * dt) - v((i - 1) * dt)) / dt;
    signed_acc.add_sample(none, ax, dt);
    abs_acc.add_sample(none, ax, dt);
  }
  EXPECT_NEAR(signed_acc.sum_torso_ax() * dt, v(5.0) - v(0.0), 1e-9);  // = 0: five full periods
  // |a| integrates to 4 * amplitude of v per period: 5 periods * 4 * 0.1 pi = 2 pi.
  EXPECT_NEAR(abs_acc.sum_torso_ax() * dt, 2.0 * pi, 1e-3);
}

TEST(FitnessAccumulator, TermsUseAccumulatedSums) {
  FitnessAccumulator acc;
  const std::array<double, 2> stim{0.5, 0.25};
  acc.add_sample(stim, -1.0, 0.005);
  acc.add_sample(stim, 2.0, 0.005);
  const FitnessTerms t = acc.terms(5.0, 5.0, 3.0);
  EXPECT_NEAR(t.f_stim, 1.5, kTol);  // 2 * 0.75
  EXPECT_NEAR(t.f_osc, 3.0, kTol);   // |-1| + |2|
  EXPECT_NEAR(t.F1, 1.5, kTol);      // no fall, on target
  EXPECT_NEAR(t.F2, 6.0, kTol);      // 3 * (1 + 1)
}

}  // namespace
}  // namespace felis::sim
