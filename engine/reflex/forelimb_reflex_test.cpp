#include "engine/reflex/forelimb_reflex.hpp"

#include <gtest/gtest.h>

#include "engine/reflex/muscle_layout.hpp"

namespace felis::reflex {
namespace {

constexpr double kTol = 1e-12;

ControllerParams hand_params() {
  ControllerParams p;
  p.S0_SF = p.S0_EF = p.S0_WF = p.S0_WE = 0.05;
  p.S0_SE = 0.1;  // distinct so the EE law shows which baseline it used
  p.S0_EE = 0.07;
  p.G_SF_F = 2.0;
  p.G_SF_L = 100.0;
  p.l_off_SF = 0.001;
  p.G_SF_FA = 0.5;
  p.G_SE_F = 3.0;
  p.G_SE_L = 50.0;
  p.G_EE_F = 1.0;
  p.C_EE = 0.3;
  p.G_WF_F = 0.6;
  p.C_WF = 0.25;
  p.G_SF_Y = 0.2;
  p.G_SE_Y = 0.1;
  p.G_EE_Y = 0.2;
  p.G_EE_L = 200.0;
  p.G_EF_Y = 0.04;
  p.G_EF_L = 300.0;
  p.l_off_EF = 0.0005;
  p.G_WE_Y = 0.5;
  p.G_WF_Y = 0.4;
  return p;
}

ForelimbInputs hand_inputs() {
  ForelimbInputs in;
  in.F_leg = 0.5;
  in.F_A = 0.2;
  in.F_B = 0.3;
  in.F_C = 0.1;
  // l_CE - l_opt: SF 0.003, SE 0.0005, EF 0.0015, EE 0.0012, WF 0, WE 0 (m).
  in.fibre_length = {0.033, 0.0305, 0.0215, 0.0412, 0.02, 0.02};
  in.optimal_length = {0.030, 0.030, 0.020, 0.040, 0.02, 0.02};
  in.Y = {0.8, 0.3};
  return in;
}

TEST(ForelimbStance, PrintedForm) {
  const auto s = forelimb_stance_stimulation(hand_inputs(), hand_params());
  // Eq 16: 0.05 + (2 * 0.5) * (100 * (0.003 - 0.001)) + 0.5 * 0.2 = 0.05 + 0.2 + 0.1 = 0.35
  EXPECT_NEAR(s[fore::SF], 0.35, kTol);
  // Eq 17 (SF's length): 0.1 - (3 * 0.2) * (50 * 0.002) = 0.1 - 0.06 = 0.04
  EXPECT_NEAR(s[fore::SE], 0.04, kTol);
  // Eq 18 (S_0,SE, G_SF^F): 0.1 + 2 * 0.2 + 0.3 = 0.8
  EXPECT_NEAR(s[fore::EE], 0.8, kTol);
  // Eq 19: S_0,EF
  EXPECT_NEAR(s[fore::EF], 0.05, kTol);
  // Eq 20: 0.05 + 0.6 * 0.2 = 0.17
  EXPECT_NEAR(s[fore::WE], 0.17, kTol);
  // Eq 21: 0.05 + 0.25 = 0.30
  EXPECT_NEAR(s[fore::WF], 0.30, kTol);
}

TEST(ForelimbStance, AlternativeReadings) {
  ControllerParams p = hand_params();
  p.options.se_length_source = SeLengthSource::SE;
  p.options.ee_symbols = EeSymbols::own;
  const auto s = forelimb_stance_stimulation(hand_inputs(), p);
  // Eq 17 with SE's own length: 0.1 - 0.6 * (50 * (0.0005 - 0.001)) = 0.1 + 0.015 = 0.115
  EXPECT_NEAR(s[fore::SE], 0.115, kTol);
  // Eq 18 with S0_EE, G_EE_F: 0.07 + 1 * 0.2 + 0.3 = 0.57
  EXPECT_NEAR(s[fore::EE], 0.57, kTol);

  p.options.stretch_force_combination = StretchForceCombination::sum;
  p.G_SF_F = 0.2;
  // Eq 16 as a sum: 0.05 + 0.2 * 0.5 + 100 * 0.002 + 0.5 * 0.2 = 0.05 + 0.1 + 0.2 + 0.1 = 0.45
  EXPECT_NEAR(forelimb_stance_stimulation(hand_inputs(), p)[fore::SF], 0.45, kTol);
}

TEST(ForelimbSwing, PrintedForm) {
  const auto s = forelimb_swing_stimulation(hand_inputs(), hand_params());
  // Shoulder Y = Y_1 = 0.8; elbow and wrist Y = Y_2 = 0.3.
  // Eq 22: 0.05 + 0.2 * 0.8 + 100 * 0.002 = 0.05 + 0.16 + 0.2 = 0.41
  EXPECT_NEAR(s[fore::SF], 0.41, kTol);
  // Eq 23: 0.1 - 0.1 * 0.8 + 50 * 0.002 = 0.1 - 0.08 + 0.1 = 0.12
  EXPECT_NEAR(s[fore::SE], 0.12, kTol);
  // Eq 24: 0.1 - 0.2 * 0.3 + 200 * 0.3 * (0.0012 + 0.0005) = 0.1 - 0.06 + 0.102 = 0.142
  EXPECT_NEAR(s[fore::EE], 0.142, kTol);
  // Eq 25: 0.05 - 0.04 * 0.7 + 300 * 0.3 * (0.0015 - 0.0005) = 0.05 - 0.028 + 0.09 = 0.112
  EXPECT_NEAR(s[fore::EF], 0.112, kTol);
  // Eq 26: 0.05 + 0.5 * 0.3 = 0.2
  EXPECT_NEAR(s[fore::WE], 0.2, kTol);
  // Eq 27: 0.05 + 0.4 * 0.7 = 0.33
  EXPECT_NEAR(s[fore::WF], 0.33, kTol);
}

TEST(ForelimbSwing, EeOffsetMinusAndPfSources) {
  ControllerParams p = hand_params();
  p.options.ee_swing_offset = EeSwingOffset::minus;
  // Eq 24 with (l_EE - l_off_EF): 0.1 - 0.06 + 200 * 0.3 * (0.0012 - 0.0005) = 0.04 + 0.042
  EXPECT_NEAR(forelimb_swing_stimulation(hand_inputs(), p)[fore::EE], 0.082, kTol);

  p = hand_params();
  p.options.pf_shoulder = PfSource::Y2;  // shoulder Y = 0.3
  p.options.pf_wrist = PfSource::Y1;     // wrist Y = 0.8
  const auto s = forelimb_swing_stimulation(hand_inputs(), p);
  EXPECT_NEAR(s[fore::SF], 0.05 + 0.2 * 0.3 + 0.2, kTol);  // 0.31
  EXPECT_NEAR(s[fore::WE], 0.05 + 0.5 * 0.8, kTol);        // 0.45
  EXPECT_NEAR(s[fore::WF], 0.05 + 0.4 * 0.2, kTol);        // 0.13
}

TEST(ForelimbReflex, OutputsClippedToValidRange) {
  ControllerParams p = hand_params();
  ForelimbInputs in = hand_inputs();
  in.F_A = 5.0;
  const auto stance = forelimb_stance_stimulation(in, p);
  EXPECT_DOUBLE_EQ(stance[fore::SF], kMaxStimulation);  // 0.05 + 0.2 + 2.5
  EXPECT_DOUBLE_EQ(stance[fore::SE], kMinStimulation);  // 0.1 - 15 * 0.1
  EXPECT_DOUBLE_EQ(stance[fore::EE], kMaxStimulation);
  p.S0_EF = 0.0;  // eq 19 alone would give 0: the floor still holds
  EXPECT_DOUBLE_EQ(forelimb_stance_stimulation(in, p)[fore::EF], kMinStimulation);
}

TEST(ForelimbStance, PaperValuesSaturateTricepsInStance) {
  // With Table I values, eq 18 alone is S_0,SE + C_EE = 0.05 + 0.73 = 0.78 with no load on the
  // contralateral forelimb, and 0.78 + 6.952 * 0.25 > 1 with a quarter of the body weight on it.
  const ControllerParams p;
  ForelimbInputs in;
  in.fibre_length = {0.03, 0.03, 0.03, 0.03, 0.03, 0.03};
  in.optimal_length = in.fibre_length;
  EXPECT_NEAR(forelimb_stance_stimulation(in, p)[fore::EE], 0.78, kTol);
  // Eq 21: 0.05 + 0.2058
  EXPECT_NEAR(forelimb_stance_stimulation(in, p)[fore::WF], 0.2558, kTol);
  in.F_A = 0.25;
  EXPECT_DOUBLE_EQ(forelimb_stance_stimulation(in, p)[fore::EE], kMaxStimulation);
}

// options.stretch_reference = standing: eqs 16-17 count SF's stretch from its standing length
// 0.0315 m (the hand input 0.033 m is then 1.5 mm longer than standing).
TEST(ForelimbStance, StretchFromTheStandingLength) {
  ControllerParams p = hand_params();
  p.options.stretch_reference = StretchReference::standing;
  ForelimbInputs in = hand_inputs();
  in.standing_length = {0.0315, 0.030, 0.020, 0.040, 0.02, 0.02};
  const auto s = forelimb_stance_stimulation(in, p);
  // Eq 16: 0.05 + (2 * 0.5) * (100 * (0.0015 - 0.001)) + 0.5 * 0.2 = 0.05 + 0.05 + 0.1 = 0.20
  EXPECT_NEAR(s[fore::SF], 0.20, kTol);
  // Eq 17 (SF's length): 0.1 - (3 * 0.2) * (50 * 0.0005) = 0.1 - 0.015 = 0.085
  EXPECT_NEAR(s[fore::SE], 0.085, kTol);
  EXPECT_NEAR(s[fore::EE], 0.8, kTol);  // eq 18 reads no length
}

}  // namespace
}  // namespace felis::reflex
