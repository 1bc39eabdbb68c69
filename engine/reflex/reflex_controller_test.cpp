#include "engine/reflex/reflex_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace felis::reflex {
namespace {

constexpr double kTol = 1e-12;
constexpr double kWeight = 40.0;  // N

// Every fibre at its optimal length, so all stretch terms are -l_off or 0.
ReflexInputs rest_inputs() {
  ReflexInputs in;
  in.fibre_length.fill(0.03);
  in.optimal_length.fill(0.03);
  // Foot forces 8, 4, 12, 16 N = 0.2, 0.1, 0.3, 0.4 body weights.
  in.ground_force = {8.0, 4.0, 12.0, 16.0};
  in.stance = {true, true, true, true};
  in.Y = {{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}}};
  return in;
}

ControllerParams simple_params() {
  ControllerParams p;  // paper values, then round numbers for the terms checked below
  p.G_BFP_F = 2.0;     // tied: G_VA_F becomes 2.0 as well
  p.G_VA_F = 99.0;     // ignored under shared_table_rows: tied
  p.C_BFP_s = 0.9;
  p.G_WF_F = 1.0;
  return p;
}

TEST(ReflexController, RoutesOtherLegsForcesIntoEachLaw) {
  ReflexController reflex(simple_params(), kWeight, 0.001);
  EXPECT_DOUBLE_EQ(reflex.params().G_VA_F, 2.0);
  const auto s = reflex.step(rest_inputs());
  // LH: F^A = RH = 0.4, F^B = LF = 0.2.  Eq 11: 0.05 + 2 * 0.08 = 0.21; eq 10: 0.95 - 0.16 = 0.79
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], 0.21, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::BFP)], 0.79, kTol);
  // RH: F^A = LH = 0.3, F^B = RF = 0.1.  Eq 11: 0.05 + 2 * 0.03 = 0.11
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.11, kTol);
  // LF: F^A = RF = 0.1.  Eq 20: 0.05 + 1 * 0.1 = 0.15;  RF: F^A = LF = 0.2 -> 0.25
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::WE)], 0.15, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::WE)], 0.25, kTol);
  // Eq 21: 0.05 + 0.2058 on both forelimbs
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::WF)], 0.2558, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::WF)], 0.2558, kTol);
}

TEST(ReflexController, OwnForceAMakesTheForelimbReadItsOwnLoad) {
  ControllerParams p = simple_params();
  p.options.forelimb_force_A = ForelimbForceA::own;
  ReflexController reflex(p, kWeight, 0.001);
  const auto s = reflex.step(rest_inputs());
  // Eq 20 with F^A = the leg's own load: LF 0.05 + 1 * 0.2 = 0.25, RF 0.05 + 1 * 0.1 = 0.15
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::WE)], 0.25, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::WE)], 0.15, kTol);
  // The hindlimbs keep the contralateral hind leg as A (eq 11 as in the test above).
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], 0.21, kTol);
}

TEST(ReflexController, OwnLoadShareBlendsTheForelimbsFA) {
  ControllerParams p = simple_params();
  p.forelimb_own_load_A = 0.25;
  ReflexController reflex(p, kWeight, 0.001);
  const auto s = reflex.step(rest_inputs());
  // Eq 20, F^A = 0.75 F_other + 0.25 F_own: LF 0.75 * 0.1 + 0.25 * 0.2 = 0.125 -> 0.175;
  // RF 0.75 * 0.2 + 0.25 * 0.1 = 0.175 -> 0.225.
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::WE)], 0.175, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::WE)], 0.225, kTol);
  p.forelimb_own_load_A = 1.5;
  EXPECT_THROW(ReflexController(p, kWeight, 0.001), std::invalid_argument);
}

TEST(ReflexController, StanceFlagSelectsTheLaw) {
  ReflexController reflex(simple_params(), kWeight, 0.001);
  ReflexInputs in = rest_inputs();
  in.stance[kRH] = false;
  in.Y[kRH] = {0.5, 0.0};
  in.stance[kRF] = false;
  in.Y[kRF] = {0.0, 1.0};
  const auto s = reflex.step(in);
  // RH swing, eq 14 with Y_IP = 0.5: 0.05 - 0.836 * 0.5 + 0.161 = -0.207 -> 0.01
  EXPECT_DOUBLE_EQ(s[flat_muscle_index(kRH, hind::VA)], kMinStimulation);
  // RH swing, eq 15 with Y_BFP = 0: 0.05 - 0.199 + 0.379 * 0.4 = 0.0026 -> 0.01
  EXPECT_DOUBLE_EQ(s[flat_muscle_index(kRH, hind::BFP)], kMinStimulation);
  // RF swing, eq 26 with Y_wrist = Y_2 = 1: 0.05 + 0.095 = 0.145; eq 27: 0.05 + 0 = 0.05
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::WE)], 0.145, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::WF)], 0.05, kTol);
  // LH stays in stance: unchanged from the all-stance case (0.21)
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], 0.21, kTol);
}

// A leg's landing flag (swing_landing) gives that leg's swing law its reach set points, and no
// other leg's.
TEST(ReflexController, LandingFlagGivesThatLegsSwingLawItsReachSetPoints) {
  ControllerParams p = simple_params();
  p.options.swing_posture = SwingPosture::held;
  p.G_swing_L = 10.0;
  p.lambda_VA = 0.0;
  p.lambda_reach_VA = -0.01;  // VA pulled 1 % shorter: + 10 * 0.01
  ReflexController reflex(p, kWeight, 0.001);
  ReflexInputs in = rest_inputs();  // every fibre at l_opt
  in.stance[kLH] = in.stance[kRH] = false;
  in.landing[kRH] = true;
  const auto s = reflex.step(in);
  // Eq 14 with Y = 0: 0.05 + 0.161 = 0.211, plus the set-point reflex 10 (0 - lambda).
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], 0.211, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.211 + 0.1, kTol);
}

TEST(ReflexController, ForceDelayInSamples) {
  ControllerParams p = simple_params();
  p.force_delay = 0.002;  // 2 samples at 1 ms
  ReflexController reflex(p, kWeight, 0.001);
  ReflexInputs in = rest_inputs();
  const int rf_we = flat_muscle_index(kRF, fore::WE);  // reads F^A = LF force
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.25, kTol);     // LF 0.2 BW
  in.ground_force[kLF] = 20.0;                         // LF 0.5 BW from now on
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.25, kTol);     // still the value of 2 samples ago
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.25, kTol);
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.55, kTol);  // 0.05 + 0.5
  reflex.reset();
  in.ground_force[kLF] = 8.0;
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.25, kTol);
}

TEST(ReflexController, ForceFilterLowPassesTheForceTheLawsRead) {
  // RF's WE reads F^A = LF's force (eq 20: 0.05 + 1.0 F^A). LF steps from 0.2 to 0.5 body weight;
  // with tau = 10 ms at 1 ms the law must see 0.2 + 0.3 (1 - e^{-k/10}) after k samples.
  ControllerParams p = simple_params();
  p.force_filter_tau = 0.01;
  ReflexController reflex(p, kWeight, 0.001);
  ReflexInputs in = rest_inputs();
  const int rf_we = flat_muscle_index(kRF, fore::WE);
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.25, kTol);  // primed at 0.2 BW: no start-up transient
  in.ground_force[kLF] = 20.0;
  for (int k = 1; k <= 5; ++k)
    EXPECT_NEAR(reflex.step(in)[rf_we], 0.05 + 0.2 + 0.3 * (1.0 - std::exp(-k / 10.0)), 1e-12);
  reflex.reset();
  EXPECT_NEAR(reflex.step(in)[rf_we], 0.55, kTol);  // primed again, at 0.5 BW
}

TEST(ReflexController, VelocityFilterLowPassesTheFibreVelocityOfThePosturalReflex) {
  // LF's EF in stance (eq 19 + the postural reflex, fibre at l_opt): 0.05 + G_stance_V v / l_opt.
  // v steps from 0 to 0.003 m/s = 0.1 l_opt/s; with G_stance_V = 2 and tau = 5 ms the law must
  // see 0.05 + 0.2 (1 - e^{-k/5}) after k samples of 1 ms.
  ControllerParams p = simple_params();
  p.G_stance_V = 2.0;
  p.velocity_filter_tau = 0.005;
  ReflexController reflex(p, kWeight, 0.001);
  ReflexInputs in = rest_inputs();
  in.max_force.fill(100.0);
  const int lf_ef = flat_muscle_index(kLF, fore::EF);
  EXPECT_NEAR(reflex.step(in)[lf_ef], 0.05, kTol);
  in.fibre_velocity[lf_ef] = 0.003;
  for (int k = 1; k <= 5; ++k)
    EXPECT_NEAR(reflex.step(in)[lf_ef], 0.05 + 0.2 * (1.0 - std::exp(-k / 5.0)), 1e-12);
  p.velocity_filter_tau = -0.001;
  EXPECT_THROW(ReflexController(p, kWeight, 0.001), std::invalid_argument);
}

TEST(ReflexController, AllOutputsInValidRangeAndDeterministic) {
  ReflexController a(ControllerParams{}, kWeight, 0.001);
  ReflexController b(ControllerParams{}, kWeight, 0.001);
  ReflexInputs in = rest_inputs();
  for (int k = 0; k < 200; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      in.stance[leg] = ((k / 10 + leg) % 2) == 0;
      in.ground_force[leg] = in.stance[leg] ? 10.0 + 0.1 * k : 0.0;
      in.Y[leg] = {(k % 7) / 6.0, (k % 5) / 4.0};
    }
    for (int m = 0; m < kNumMuscles; ++m) in.fibre_length[m] = 0.03 + 0.0001 * ((k + m) % 9 - 4);
    const auto sa = a.step(in);
    const auto sb = b.step(in);
    for (int m = 0; m < kNumMuscles; ++m) {
      EXPECT_GE(sa[m], kMinStimulation);
      EXPECT_LE(sa[m], kMaxStimulation);
      EXPECT_EQ(sa[m], sb[m]);
    }
  }
}

TEST(ReflexController, RejectsBadSetup) {
  EXPECT_THROW(ReflexController(ControllerParams{}, 0.0, 0.001), std::invalid_argument);
  ControllerParams p;
  p.stance_F_off = 1.0;
  EXPECT_THROW(ReflexController(p, kWeight, 0.001), std::invalid_argument);
}

}  // namespace
}  // namespace felis::reflex
