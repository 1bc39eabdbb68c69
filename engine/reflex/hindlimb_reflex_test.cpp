#include "engine/reflex/hindlimb_reflex.hpp"

#include <gtest/gtest.h>

#include "engine/reflex/muscle_layout.hpp"

namespace felis::reflex {
namespace {

constexpr double kTol = 1e-12;

// Round numbers so every expected value below can be checked by hand.
ControllerParams hand_params() {
  ControllerParams p;
  p.S0_IP = p.S0_BFA = p.S0_BFP = p.S0_VA = 0.05;
  p.G_BFA_F = 2.0;
  p.G_BFA_L = 100.0;
  p.l_off_BFA = 0.001;
  p.G_IP_F = 1.0;
  p.G_IP_L = 200.0;
  p.l_off_IP = 0.0005;
  p.G_BFP_F = 4.0;
  p.C_BFP_s = 0.9;
  p.G_VA_F = 3.0;
  p.G_BFA_Y = 0.1;
  p.G_BFA_LS = 50.0;
  p.G_IP_Y = 0.5;
  p.G_IP_LS = 100.0;
  p.G_VA_Y = 0.5;
  p.C_VA = 0.4;
  p.G_BFP_Y = 0.5;
  p.C_BFP = 0.1;
  p.G_BFP_FS = 0.2;
  return p;
}

HindlimbInputs hand_inputs() {
  HindlimbInputs in;
  in.F_leg = 0.5;
  in.F_A = 0.3;
  in.F_B = 0.4;
  in.F_C = 0.2;
  // l_CE - l_opt: IP 0.0015 m, BFA 0.003 m, BFP 0, VA 0.
  in.fibre_length = {0.0415, 0.033, 0.05, 0.06};
  in.optimal_length = {0.040, 0.030, 0.05, 0.06};
  in.Y = {0.6, 0.2};
  return in;
}

TEST(HindlimbStance, PrintedForm) {
  const auto s = hindlimb_stance_stimulation(hand_inputs(), hand_params());
  // Eq 8: 0.05 + (2 * 0.5) * (100 * (0.003 - 0.001)) = 0.05 + 1 * 0.2 = 0.25
  EXPECT_NEAR(s[hind::BFA], 0.25, kTol);
  // Eq 9: 0.05 + (1 * 0.5) * (200 * (0.0015 - 0.001)) = 0.05 + 0.5 * 0.1 = 0.10  (l_off,BFA)
  EXPECT_NEAR(s[hind::IP], 0.10, kTol);
  // Eq 10: 0.05 + 0.9 - 4 * 0.3 * 0.4 = 0.95 - 0.48 = 0.47
  EXPECT_NEAR(s[hind::BFP], 0.47, kTol);
  // Eq 11: 0.05 + 3 * 0.3 * 0.4 = 0.05 + 0.36 = 0.41
  EXPECT_NEAR(s[hind::VA], 0.41, kTol);
}

TEST(HindlimbStance, SumReadings) {
  ControllerParams p = hand_params();
  p.options.stretch_force_combination = StretchForceCombination::sum;
  p.options.interlimb_force_combination = InterlimbForceCombination::sum;
  p.G_BFA_F = 0.4;
  p.G_BFP_F = 0.5;
  p.G_VA_F = 0.5;
  const auto s = hindlimb_stance_stimulation(hand_inputs(), p);
  // Eq 8 as a sum: 0.05 + 0.4 * 0.5 + 100 * 0.002 = 0.05 + 0.2 + 0.2 = 0.45
  EXPECT_NEAR(s[hind::BFA], 0.45, kTol);
  // Eq 9 as a sum: 0.05 + 1 * 0.5 + 200 * 0.0005 = 0.65
  EXPECT_NEAR(s[hind::IP], 0.65, kTol);
  // Eq 10 with F^A + F^B: 0.95 - 0.5 * 0.7 = 0.60
  EXPECT_NEAR(s[hind::BFP], 0.60, kTol);
  // Eq 11 with F^A + F^B: 0.05 + 0.5 * 0.7 = 0.40
  EXPECT_NEAR(s[hind::VA], 0.40, kTol);
}

TEST(HindlimbStance, IpOffsetAndSignOptions) {
  ControllerParams p = hand_params();
  p.options.ip_stance_offset = IpStanceOffset::l_off_IP;
  // 0.05 + 0.5 * (200 * (0.0015 - 0.0005)) = 0.05 + 0.5 * 0.2 = 0.15
  EXPECT_NEAR(hindlimb_stance_stimulation(hand_inputs(), p)[hind::IP], 0.15, kTol);
  p.options.ip_stance_feedback_sign = FeedbackSign::negative;
  p.S0_IP = 0.3;
  // 0.3 - 0.1 = 0.2
  EXPECT_NEAR(hindlimb_stance_stimulation(hand_inputs(), p)[hind::IP], 0.2, kTol);
}

TEST(HindlimbStance, RectifiedStretch) {
  ControllerParams p = hand_params();
  p.S0_BFA = 0.5;
  HindlimbInputs in = hand_inputs();
  in.fibre_length[hind::BFA] = 0.0305;  // l - l_opt = 0.0005 < l_off = 0.001
  // Signed: 0.5 + 1 * 100 * (0.0005 - 0.001) = 0.5 - 0.05 = 0.45
  EXPECT_NEAR(hindlimb_stance_stimulation(in, p)[hind::BFA], 0.45, kTol);
  p.options.stretch_rectification = StretchRectification::positive_part;
  EXPECT_NEAR(hindlimb_stance_stimulation(in, p)[hind::BFA], 0.5, kTol);
}

TEST(HindlimbStance, PaperValuesAtRestLength) {
  // Table I values, every fibre at l_opt, each foot carrying a quarter of the body weight.
  const ControllerParams p;
  HindlimbInputs in;
  in.F_leg = in.F_A = in.F_B = in.F_C = 0.25;
  in.fibre_length = {0.03, 0.03, 0.03, 0.03};
  in.optimal_length = in.fibre_length;
  const auto s = hindlimb_stance_stimulation(in, p);
  // Eq 10: 0.05 + 0.9846 - 3.51 * 0.0625 = 1.0346 - 0.219375 = 0.815225
  EXPECT_NEAR(s[hind::BFP], 0.815225, 1e-12);
  // Eq 11: 0.05 + 3.51 * 0.0625 = 0.269375
  EXPECT_NEAR(s[hind::VA], 0.269375, 1e-12);
  // Eq 8: 0.05 + (3.455 * 0.25) * (1080 * -0.000247) = 0.05 - 0.86375 * 0.26676 = -0.1804 -> 0.01
  EXPECT_NEAR(s[hind::BFA], kMinStimulation, 1e-12);
}

TEST(HindlimbSwing, PrintedForm) {
  const auto s = hindlimb_swing_stimulation(hand_inputs(), hand_params());
  // Y_IP = Y_1 = 0.6, Y_BFP = Y_2 = 0.2.
  // Eq 12: 0.05 - 0.1 * 0.6 + 50 * (0.003 - 0.001) = 0.05 - 0.06 + 0.1 = 0.09
  EXPECT_NEAR(s[hind::BFA], 0.09, kTol);
  // Eq 13: 0.05 + 0.5 * 0.6 + 100 * (0.0015 - 0.0005) = 0.05 + 0.3 + 0.1 = 0.45
  EXPECT_NEAR(s[hind::IP], 0.45, kTol);
  // Eq 14: 0.05 - 0.5 * 0.6 + 0.4 = 0.15
  EXPECT_NEAR(s[hind::VA], 0.15, kTol);
  // Eq 15: 0.05 + 0.5 * 0.2 - 0.1 + 0.2 * 0.5 = 0.15
  EXPECT_NEAR(s[hind::BFP], 0.15, kTol);
}

TEST(HindlimbSwing, SwappedPfSources) {
  ControllerParams p = hand_params();
  p.options.pf_IP = PfSource::Y2;
  p.options.pf_BFP = PfSource::Y1;
  const auto s = hindlimb_swing_stimulation(hand_inputs(), p);
  // Y_IP = 0.2, Y_BFP = 0.6.
  EXPECT_NEAR(s[hind::BFA], 0.05 - 0.02 + 0.1, kTol);       // 0.13
  EXPECT_NEAR(s[hind::IP], 0.05 + 0.1 + 0.1, kTol);         // 0.25
  EXPECT_NEAR(s[hind::VA], 0.05 - 0.1 + 0.4, kTol);         // 0.35
  EXPECT_NEAR(s[hind::BFP], 0.05 + 0.3 - 0.1 + 0.1, kTol);  // 0.35
}

TEST(HindlimbReflex, OutputsClippedToValidRange) {
  ControllerParams p = hand_params();
  HindlimbInputs in = hand_inputs();
  in.F_A = in.F_B = 10.0;  // huge interlimb load: BFP far below 0, VA far above 1
  const auto stance = hindlimb_stance_stimulation(in, p);
  EXPECT_DOUBLE_EQ(stance[hind::BFP], kMinStimulation);
  EXPECT_DOUBLE_EQ(stance[hind::VA], kMaxStimulation);
  in.Y = {1.0, 1.0};
  p.G_VA_Y = 5.0;
  p.G_IP_Y = 5.0;
  const auto swing = hindlimb_swing_stimulation(in, p);
  EXPECT_DOUBLE_EQ(swing[hind::VA], kMinStimulation);
  EXPECT_DOUBLE_EQ(swing[hind::IP], kMaxStimulation);
  for (double value : swing) {
    EXPECT_GE(value, kMinStimulation);
    EXPECT_LE(value, kMaxStimulation);
  }
}

// options.stretch_reference = standing: eqs 8-9 count the stretch from the standing fibre length.
// Standing lengths: IP 0.0395 m (below its l_opt 0.040, as a loaded IP is), BFA 0.0315 m; the hand
// inputs then have the hip swept back: IP 2 mm longer than standing, BFA 1.5 mm longer.
TEST(HindlimbStance, StretchFromTheStandingLength) {
  ControllerParams p = hand_params();
  p.options.stretch_reference = StretchReference::standing;
  HindlimbInputs in = hand_inputs();
  in.standing_length = {0.0395, 0.0315, 0.05, 0.06};
  const auto s = hindlimb_stance_stimulation(in, p);
  // Eq 8: 0.05 + (2 * 0.5) * (100 * ((0.033 - 0.0315) - 0.001)) = 0.05 + 1 * 0.05 = 0.10
  EXPECT_NEAR(s[hind::BFA], 0.10, kTol);
  // Eq 9: 0.05 + (1 * 0.5) * (200 * ((0.0415 - 0.0395) - 0.001)) = 0.05 + 0.5 * 0.2 = 0.15
  EXPECT_NEAR(s[hind::IP], 0.15, kTol);
  // Eqs 10-11 read no length: as in PrintedForm.
  EXPECT_NEAR(s[hind::BFP], 0.47, kTol);
  EXPECT_NEAR(s[hind::VA], 0.41, kTol);
}

TEST(HindlimbStance, StandingStillGivesNoStretchDrive) {
  ControllerParams p = hand_params();
  p.l_off_BFA = 0.0;
  HindlimbInputs in = hand_inputs();
  in.fibre_length = {0.0395, 0.0315, 0.05, 0.06};  // IP 0.5 mm below l_opt, BFA 1.5 mm above
  in.standing_length = in.fibre_length;
  // Counted from l_opt, the loaded IP's short fibre inhibits it and BFA's long one excites it:
  // IP 0.05 + 0.5 * 200 * (-0.0005) = 0 -> 0.01 (clipped); BFA 0.05 + 1 * 100 * 0.0015 = 0.20.
  auto s = hindlimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], 0.01, kTol);
  EXPECT_NEAR(s[hind::BFA], 0.20, kTol);
  // Counted from the standing length, both are left at S0.
  p.options.stretch_reference = StretchReference::standing;
  s = hindlimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], 0.05, kTol);
  EXPECT_NEAR(s[hind::BFA], 0.05, kTol);
}

TEST(HindlimbSwing, StretchReferenceLeavesTheSwingLawsAlone) {
  ControllerParams p = hand_params();
  HindlimbInputs in = hand_inputs();
  in.standing_length = {0.0395, 0.0315, 0.05, 0.06};
  const auto optimal = hindlimb_swing_stimulation(in, p);
  p.options.stretch_reference = StretchReference::standing;
  const auto standing = hindlimb_swing_stimulation(in, p);
  for (int m = 0; m < 4; ++m) EXPECT_EQ(optimal[m], standing[m]) << m;
}

}  // namespace
}  // namespace felis::reflex
