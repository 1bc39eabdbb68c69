// The support feedback added to the stance laws (G_VA_Fplus, G_VA_Fleg, G_EE_Fplus, G_stance_*,
// G_tilt_*, G_heave_rate): each term checked against a hand computation, and 0 gains leave the
// printed laws untouched.
#include <gtest/gtest.h>

#include "engine/reflex/forelimb_reflex.hpp"
#include "engine/reflex/hindlimb_reflex.hpp"
#include "engine/reflex/muscle_layout.hpp"
#include "engine/reflex/reflex_controller.hpp"

namespace felis::reflex {
namespace {

constexpr double kTol = 1e-12;

// All printed terms zero, so only the support feedback is left above S0 = 0.1.
ControllerParams quiet_params() {
  ControllerParams p;
  p.S0_IP = p.S0_BFA = p.S0_BFP = p.S0_VA = 0.1;
  p.S0_SF = p.S0_SE = p.S0_EF = p.S0_EE = p.S0_WF = p.S0_WE = 0.1;
  p.G_BFA_F = p.G_IP_F = p.G_BFP_F = p.G_VA_F = p.C_BFP_s = 0.0;
  p.G_SF_F = p.G_SF_FA = p.G_SE_F = p.G_EE_F = p.C_EE = p.G_WF_F = p.C_WF = 0.0;
  p.options.ee_symbols = EeSymbols::own;
  return p;
}

HindlimbInputs hind_inputs() {
  HindlimbInputs in;
  in.optimal_length = {0.04, 0.04, 0.05, 0.025};
  // l_CE / l_opt - 1: IP +0.05, BFA -0.05, BFP 0, VA +0.02
  in.fibre_length = {0.042, 0.038, 0.05, 0.0255};
  // v_CE / l_opt: IP 0, BFA 0, BFP 0, VA +0.1 /s
  in.fibre_velocity = {0.0, 0.0, 0.0, 0.0025};
  in.own_force = {0.0, 0.0, 0.0, 0.4};
  return in;
}

// All four legs in stance, every fibre at its optimal length (no stretch), F_max as given [N].
ReflexInputs standing_inputs(double max_force) {
  ReflexInputs in;
  in.stance = {true, true, true, true};
  in.fibre_length.fill(0.03);
  in.optimal_length.fill(0.03);
  in.max_force.fill(max_force);
  return in;
}

TEST(SupportFeedback, ZeroGainsKeepThePrintedLaws) {
  const ControllerParams p = quiet_params();
  const auto s = hindlimb_stance_stimulation(hind_inputs(), p);
  for (double value : s) EXPECT_NEAR(value, 0.1, kTol);
}

TEST(SupportFeedback, VastiOwnForceAndPosturalReflex) {
  ControllerParams p = quiet_params();
  p.G_VA_Fplus = 0.5;
  p.G_stance_L = 10.0;  // distal: VA, BFP
  p.G_stance_V = 2.0;
  p.G_stance_Lp = 4.0;  // proximal: IP, BFA
  HindlimbInputs in = hind_inputs();
  in.side_drop = 0.1;
  in.girdle_drop = -0.05;
  p.G_tilt_roll = 1.0;
  p.G_tilt_pitch = 2.0;
  const auto s = hindlimb_stance_stimulation(in, p);
  // VA: 0.1 + 0.5 * 0.4 + 10 * 0.02 + 2 * 0.1 + 1 * 0.1 + 2 * (-0.05) = 0.1 + 0.2 + 0.2 + 0.2 + 0 =
  // 0.7
  EXPECT_NEAR(s[hind::VA], 0.7, kTol);
  // IP: 0.1 + 4 * 0.05 = 0.3; BFA: 0.1 + 4 * (-0.05) = -0.1 -> clipped to 0.01
  EXPECT_NEAR(s[hind::IP], 0.3, kTol);
  EXPECT_NEAR(s[hind::BFA], kMinStimulation, kTol);
  EXPECT_NEAR(s[hind::BFP], 0.1, kTol);
  // The swing laws do not see the support feedback: eq 14 = S0 - G_VA^y Y + C_VA.
  const auto swing = hindlimb_swing_stimulation(in, p);
  EXPECT_NEAR(swing[hind::VA], 0.1 - p.G_VA_Y * 0.0 + p.C_VA, kTol);
}

TEST(SupportFeedback, VastiOwnFootLoad) {
  ControllerParams p = quiet_params();
  p.G_VA_F = 3.0;  // eq 11's interlimb term, zero here: the leg stands alone on its girdle
  p.G_VA_Fleg = 0.8;
  HindlimbInputs in;
  in.optimal_length = {0.04, 0.04, 0.05, 0.025};
  in.fibre_length = in.optimal_length;  // no stretch
  in.F_leg = 0.5;                       // the leg's own foot carries half the body weight
  in.F_A = 0.0;                         // the contralateral hind foot is in the air (trot)
  in.F_B = 0.0;                         // and so is the ipsilateral forefoot
  const auto s = hindlimb_stance_stimulation(in, p);
  // VA: 0.1 + 3 * 0 * 0 + 0.8 * 0.5 = 0.5; the other muscles keep S0 = 0.1.
  EXPECT_NEAR(s[hind::VA], 0.5, kTol);
  EXPECT_NEAR(s[hind::IP], 0.1, kTol);
  EXPECT_NEAR(s[hind::BFA], 0.1, kTol);
  EXPECT_NEAR(s[hind::BFP], 0.1, kTol);
  // Only the stance law reads it: eq 14 = S0 - G_VA^y Y + C_VA.
  const auto swing = hindlimb_swing_stimulation(in, p);
  EXPECT_NEAR(swing[hind::VA], 0.1 + p.C_VA, kTol);
}

TEST(SupportFeedback, StanceSetPointShiftMovesWhereTheReflexIsSilent) {
  ControllerParams p = quiet_params();
  p.G_stance_L = 10.0;         // distal: VA, BFP
  p.G_stance_Lp = 4.0;         // proximal: IP, BFA
  p.lambda_stance_IP = 0.05;   // IP silent at l_CE = 1.05 l_opt, which it has: 0.1 + 0
  p.lambda_stance_BFA = -0.1;  // BFA silent at 0.9 l_opt; it is at 0.95: 0.1 + 4 * 0.05 = 0.3
  p.lambda_stance_VA = -0.02;  // VA at 1.02: 0.1 + 10 * (0.02 + 0.02) = 0.5
  p.lambda_stance_BFP = 0.01;  // BFP at 1.0: 0.1 + 10 * (-0.01) = 0.0 -> clipped to 0.01
  const auto s = hindlimb_stance_stimulation(hind_inputs(), p);
  EXPECT_NEAR(s[hind::IP], 0.1, kTol);
  EXPECT_NEAR(s[hind::BFA], 0.3, kTol);
  EXPECT_NEAR(s[hind::VA], 0.5, kTol);
  EXPECT_NEAR(s[hind::BFP], kMinStimulation, kTol);
  // The shifts belong to the stance laws: the swing laws do not see them.
  ControllerParams unshifted = p;
  unshifted.lambda_stance_IP = unshifted.lambda_stance_BFA = 0.0;
  unshifted.lambda_stance_VA = unshifted.lambda_stance_BFP = 0.0;
  p.G_swing_L = unshifted.G_swing_L = 30.0;
  const auto swing = hindlimb_swing_stimulation(hind_inputs(), p);
  const auto swing_unshifted = hindlimb_swing_stimulation(hind_inputs(), unshifted);
  for (int m = 0; m < 4; ++m) EXPECT_EQ(swing[m], swing_unshifted[m]);
}

// Every forelimb fibre at its optimal length (0.03 m): the postural terms are G (0 - lambda).
ForelimbInputs fore_inputs_at_optimum() {
  ForelimbInputs in;
  in.fibre_length.fill(0.03);
  in.optimal_length.fill(0.03);
  return in;
}

TEST(SupportFeedback, StanceSweepMovesTheHipSetPointBackThroughTheExtensorPhase) {
  ControllerParams p = quiet_params();
  p.G_stance_Lp = 4.0;          // proximal: IP, BFA
  p.lambda_stance_IP = 0.05;    // IP at 1.05 l_opt: silent without the sweep
  p.lambda_stance_BFA = -0.05;  // BFA at 0.95 l_opt: silent without the sweep
  p.stance_sweep_H = 0.1;       // +-0.05 l_opt at the ends of the extensor phase
  HindlimbInputs in = hind_inputs();
  in.stance_progress = 0.5;  // the middle: the set points as written
  auto s = hindlimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], 0.1, kTol);
  EXPECT_NEAR(s[hind::BFA], 0.1, kTol);
  in.stance_progress = 0.0;  // touch-down: IP's set point 0.05 shorter, BFA's 0.05 longer
  s = hindlimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], 0.1 + 4 * 0.05, kTol);
  EXPECT_NEAR(s[hind::BFA], kMinStimulation, kTol);  // 0.1 - 4 * 0.05 < 0.01
  in.stance_progress = 1.0;  // lift-off: the retractor BFA pulls, IP lets go
  s = hindlimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], kMinStimulation, kTol);
  EXPECT_NEAR(s[hind::BFA], 0.1 + 4 * 0.05, kTol);
  // The knee muscles do not sweep.
  EXPECT_NEAR(s[hind::VA], 0.1, kTol);
  EXPECT_NEAR(s[hind::BFP], 0.1, kTol);
}

TEST(SupportFeedback, StanceSweepMovesTheShoulderSetPoint) {
  ControllerParams p = quiet_params();
  p.G_stance_Lp = 4.0;
  p.stance_sweep_F = 0.1;
  ForelimbInputs in = fore_inputs_at_optimum();
  in.stance_progress = 1.0;  // SF's set point 0.05 longer (silent), SE's 0.05 shorter
  const auto s = forelimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[fore::SF], kMinStimulation, kTol);
  EXPECT_NEAR(s[fore::SE], 0.1 + 4 * 0.05, kTol);
  EXPECT_NEAR(s[fore::EE], 0.1, kTol);
}

TEST(SupportFeedback, ForelimbStanceSetPointShiftPerMuscle) {
  ControllerParams p = quiet_params();
  p.G_stance_L = 10.0;
  p.G_stance_Lp = 4.0;
  p.lambda_stance_SE = -0.05;  // SE at l_opt, silent at 0.95: 0.1 + 4 * 0.05 = 0.3
  p.lambda_stance_EE = -0.02;  // EE at l_opt: 0.1 + 10 * 0.02 = 0.3
  p.lambda_stance_WF = 0.02;   // WF at l_opt: 0.1 - 10 * 0.02 < 0.01 -> clipped
  ForelimbInputs in = fore_inputs_at_optimum();
  const auto s = forelimb_stance_stimulation(in, p);
  EXPECT_NEAR(s[fore::SF], 0.1, kTol);
  EXPECT_NEAR(s[fore::SE], 0.3, kTol);
  EXPECT_NEAR(s[fore::EF], 0.1, kTol);
  EXPECT_NEAR(s[fore::EE], 0.3, kTol);
  EXPECT_NEAR(s[fore::WF], kMinStimulation, kTol);
  EXPECT_NEAR(s[fore::WE], 0.1, kTol);
}

TEST(SupportFeedback, TricepsOwnForceAndTilt) {
  ControllerParams p = quiet_params();
  p.G_EE_Fplus = 0.25;
  p.G_tilt_roll = 3.0;
  ForelimbInputs in;
  in.optimal_length.fill(0.025);
  in.fibre_length.fill(0.025);
  in.own_force[fore::EE] = 0.8;
  in.side_drop = 0.05;
  const auto s = forelimb_stance_stimulation(in, p);
  // EE: 0.1 + 0.25 * 0.8 + 3 * 0.05 = 0.45; every other muscle keeps S0.
  EXPECT_NEAR(s[fore::EE], 0.45, kTol);
  for (int m : {fore::SF, fore::SE, fore::EF, fore::WF, fore::WE}) EXPECT_NEAR(s[m], 0.1, kTol);
}

// The controller's stimulations with the torso rolled 0.1 rad (right side down) and pitched
// 0.05 rad (nose down), vestibular gains 2 (roll) and 1 (pitch), every other term quiet.
auto tilted_stimulations(VestibularSide side) {
  ControllerParams p = quiet_params();
  p.options.vestibular_side = side;
  p.G_tilt_roll = 2.0;
  p.G_tilt_pitch = 1.0;
  ReflexInputs in = standing_inputs(100.0);
  in.torso_roll = 0.1;    // + lowers the right side
  in.torso_pitch = 0.05;  // + lowers the nose
  ReflexController reflex(p, 40.0, 0.001);
  return reflex.step(in);
}

TEST(SupportFeedback, ControllerRoutesRollToTheLowSide) {
  const auto s = tilted_stimulations(VestibularSide::both);
  // Right legs: + 2 * 0.1; left legs: - 2 * 0.1. Forelimbs + 1 * 0.05, hindlimbs - 1 * 0.05.
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::EE)], 0.1 + 0.2 + 0.05, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::EE)], kMinStimulation, kTol);  // 0.1 - 0.2 + 0.05
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.1 + 0.2 - 0.05, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], kMinStimulation, kTol);  // 0.1 - 0.2 - 0.05
}

TEST(SupportFeedback, LowSideVestibularReflexLeavesTheHighSideAlone) {
  const auto s = tilted_stimulations(VestibularSide::low);
  // Each term rectified at 0: right legs + 2 * 0.1, left legs 0; forelimbs + 1 * 0.05, hind 0.
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::EE)], 0.1 + 0.2 + 0.05, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::EE)], 0.1 + 0.05, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.1 + 0.2, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], 0.1, kTol);
}

TEST(SupportFeedback, OwnForceIsNormalisedByMaxForceAndDelayed) {
  ControllerParams p = quiet_params();
  p.G_VA_Fplus = 1.0;
  p.force_delay = 0.002;  // two samples at 1 ms
  ReflexInputs in = standing_inputs(200.0);
  ReflexController reflex(p, 40.0, 0.001);
  const int va = flat_muscle_index(kLH, hind::VA);
  EXPECT_NEAR(reflex.step(in)[va], 0.1, kTol);  // no force yet
  in.muscle_force[va] = 60.0;                   // 0.3 F_max from now on
  EXPECT_NEAR(reflex.step(in)[va], 0.1, kTol);  // still the value of 2 samples ago
  EXPECT_NEAR(reflex.step(in)[va], 0.1, kTol);
  EXPECT_NEAR(reflex.step(in)[va], 0.1 + 0.3, kTol);
}

TEST(SupportFeedback, SwingPosturalReflexWaitsForThePfBurstToEnd) {
  ControllerParams p = quiet_params();
  p.G_BFA_Y = p.G_IP_Y = p.G_VA_Y = p.C_VA = p.G_BFP_Y = p.C_BFP = p.G_BFP_FS = 0.0;
  p.G_BFA_LS = p.G_IP_LS = 0.0;
  p.G_swing_L = 10.0;
  p.G_swing_V = 1.0;
  HindlimbInputs in = hind_inputs();  // VA: l/l_opt - 1 = 0.02, v/l_opt = 0.1
  in.Y = {0.0, 0.0};
  // Burst over: VA 0.1 + 10 * 0.02 + 1 * 0.1 = 0.4
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.4, kTol);
  in.Y = {0.25, 0.75};  // gate 1 - max(Y) = 0.25: 0.1 + 0.25 * 0.3 = 0.175
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.175, kTol);
  in.Y = {1.0, 0.0};  // inside the burst: no postural reflex
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.1, kTol);
}

// Quiet hindlimb swing laws (no PF or length terms of eqs 12-15) with the swing postural reflex
// G_swing_L = 10 and set-point shifts for IP and BFP, under the given swing_posture.
ControllerParams swing_posture_params(SwingPosture posture) {
  ControllerParams p = quiet_params();
  p.G_BFA_Y = p.G_IP_Y = p.G_VA_Y = p.C_VA = p.G_BFP_Y = p.C_BFP = p.G_BFP_FS = 0.0;
  p.G_BFA_LS = p.G_IP_LS = 0.0;
  p.options.swing_posture = posture;
  p.G_swing_L = 10.0;
  p.G_swing_V = 0.0;
  p.lambda_IP = -0.05;  // IP wants to be 5 % of l_opt shorter per unit Y_IP (hip flexion)
  p.lambda_BFP = 0.1;
  return p;
}

// va_swing_reflex: ip_gated scales VA's swing postural reflex by (1 - Y_IP) (held posture, so the
// reflex alone would run through the burst); the reach set points are not gated.
TEST(SupportFeedback, IpGatedVaSwingReflexFadesWithTheHipFlexorBurst) {
  ControllerParams p = swing_posture_params(SwingPosture::held);
  p.G_swing_V = 1.0;
  HindlimbInputs in = hind_inputs();  // VA: l/l_opt - 1 = 0.02, v/l_opt = 0.1; lambda_VA = 0
  in.Y = {0.75, 0.0};                 // Y_IP = PF_1 = 0.75
  // full: 0.1 + 10 * 0.02 + 1 * 0.1 = 0.4 whatever Y
  const auto full = hindlimb_swing_stimulation(in, p);
  EXPECT_NEAR(full[hind::VA], 0.4, kTol);
  p.options.va_swing_reflex = VaSwingReflex::ip_gated;
  // gated: 0.1 + (1 - 0.75) * 0.3 = 0.175; the other three muscles unchanged
  const auto s = hindlimb_swing_stimulation(in, p);
  EXPECT_NEAR(s[hind::VA], 0.175, kTol);
  for (int m : {hind::IP, hind::BFA, hind::BFP}) EXPECT_EQ(s[m], full[m]) << m;
  in.Y = {1.0, 0.0};
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.1, kTol);
  // Reaching (late in the flexor phase): VA's reach set point, not gated.
  p.swing_reach_onset = 0.5;
  in.swing_progress = 0.8;
  p.lambda_reach_VA = 0.0;
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.4, kTol);
}

// va_swing_reflex: silent leaves VA without its swing postural reflex until the reach phase,
// whatever Y does; the reach set point then drives it as under full.
TEST(SupportFeedback, SilentVaSwingReflexWaitsForTheReach) {
  ControllerParams p = swing_posture_params(SwingPosture::held);
  p.options.va_swing_reflex = VaSwingReflex::silent;
  p.G_swing_V = 1.0;
  p.swing_reach_onset = 0.5;
  p.lambda_reach_VA = 0.0;
  HindlimbInputs in = hind_inputs();  // VA: l/l_opt - 1 = 0.02, v/l_opt = 0.1; lambda_VA = 0
  for (double Y_IP : {0.0, 0.75}) {
    in.Y = {Y_IP, 0.0};
    in.swing_progress = 0.2;  // flexor phase: only S0_VA = 0.1
    EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.1, kTol) << Y_IP;
    in.swing_progress = 0.8;  // reaching: 0.1 + 10 * 0.02 + 1 * 0.1 = 0.4
    EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.4, kTol) << Y_IP;
  }
  // Landing (the RG burst over, the foot still up) counts as reaching too.
  in.swing_progress = 0.2;
  in.landing = true;
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::VA], 0.4, kTol);
}

TEST(SupportFeedback, ExcitatoryElbowFlexorDriveOfEq25) {
  ControllerParams p = quiet_params();
  p.S0_EF = 0.1;
  p.G_EF_Y = 0.5;
  p.G_EF_L = 0.0;
  ForelimbInputs in;
  in.optimal_length.fill(0.025);
  in.fibre_length.fill(0.025);
  in.Y = {0.0, 0.6};  // Y_EF = PF_2 by default
  // Printed: 0.1 - 0.5 * (1 - 0.6) = -0.1 -> clipped to 0.01; excitatory: 0.1 + 0.5 * 0.6 = 0.4
  EXPECT_NEAR(forelimb_swing_stimulation(in, p)[fore::EF], kMinStimulation, kTol);
  p.options.ef_swing_drive = EfSwingDrive::excitatory;
  EXPECT_NEAR(forelimb_swing_stimulation(in, p)[fore::EF], 0.4, kTol);
}

TEST(SupportFeedback, ShiftedSwingPostureMovesTheSetPointWithY) {
  const ControllerParams p = swing_posture_params(SwingPosture::shifted);
  HindlimbInputs in = hind_inputs();  // IP: l/l_opt - 1 = +0.05; BFP: 0
  in.Y = {0.6, 0.5};                  // Y_IP = PF_1 = 0.6, Y_BFP = PF_2 = 0.5
  const auto s = hindlimb_swing_stimulation(in, p);
  // IP: 0.1 + 10 (0.05 + 0.05 * 0.6) = 0.1 + 0.8 = 0.9 ; BFP: 0.1 + 10 (0 - 0.1 * 0.5) = -0.4 ->
  // 0.01
  EXPECT_NEAR(s[hind::IP], 0.9, kTol);
  EXPECT_NEAR(s[hind::BFP], kMinStimulation, kTol);
  // Not gated: at Y = 0 the plain postural reflex, also during the burst for lambda = 0 (VA).
  EXPECT_NEAR(s[hind::VA], 0.1 + 10 * 0.02, kTol);
}

// held: the set point is shifted by the whole lambda whatever Y is (here Y = 0, between PF bursts).
TEST(SupportFeedback, HeldSwingPostureKeepsTheWholeShift) {
  const ControllerParams p = swing_posture_params(SwingPosture::held);
  HindlimbInputs in = hind_inputs();  // IP: l/l_opt - 1 = +0.05; BFP: 0
  in.Y = {0.0, 0.0};
  const auto s = hindlimb_swing_stimulation(in, p);
  // IP: 0.1 + 10 (0.05 + 0.05) = 1.1 -> 1 ; BFP: 0.1 + 10 (0 - 0.1) = -0.9 -> 0.01
  EXPECT_NEAR(s[hind::IP], 1.0, kTol);
  EXPECT_NEAR(s[hind::BFP], kMinStimulation, kTol);
  EXPECT_NEAR(s[hind::VA], 0.1 + 10 * 0.02, kTol);  // lambda_VA = 0: the plain reflex
}

// The swing reach: past swing_reach_onset of the flexor phase the hip and knee muscles hold
// lambda_reach_m instead of their held set points (strictly past: at the onset itself, held).
TEST(SupportFeedback, SwingReachReplacesTheHeldSetPointsAfterItsOnset) {
  ControllerParams p = swing_posture_params(SwingPosture::held);
  p.swing_reach_onset = 0.6;
  p.lambda_reach_IP = 0.05;           // IP let out to its current length: the hip stops flexing
  p.lambda_reach_BFP = -0.02;         // BFP pulled 2 % shorter
  p.lambda_reach_VA = 0.02;           // VA let out to its current length
  HindlimbInputs in = hind_inputs();  // IP: l/l_opt - 1 = +0.05; BFP: 0; VA: +0.02
  in.Y = {0.0, 0.0};
  for (double progress : {0.0, 0.6}) {  // held, as in HeldSwingPostureKeepsTheWholeShift
    in.swing_progress = progress;
    const auto s = hindlimb_swing_stimulation(in, p);
    EXPECT_NEAR(s[hind::IP], 1.0, kTol);
    EXPECT_NEAR(s[hind::BFP], kMinStimulation, kTol);
    EXPECT_NEAR(s[hind::VA], 0.1 + 10 * 0.02, kTol);
  }
  in.swing_progress = 0.61;
  const auto s = hindlimb_swing_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], 0.1 + 10 * (0.05 - 0.05), kTol);
  EXPECT_NEAR(s[hind::BFP], 0.1 + 10 * (0.0 + 0.02), kTol);
  EXPECT_NEAR(s[hind::VA], 0.1 + 10 * (0.02 - 0.02), kTol);
  EXPECT_NEAR(s[hind::BFA], kMinStimulation, kTol);  // lambda_reach_BFA = 0: 0.1 - 0.5 -> floor
}

// A landing leg (swing_landing) holds the reach set points whatever its flexor-phase progress: the
// RG is in its extensor phase (progress 0) and the reach itself is off (onset 1).
TEST(SupportFeedback, ALandingLegHoldsTheReachSetPoints) {
  ControllerParams p = swing_posture_params(SwingPosture::held);
  p.lambda_reach_IP = 0.05;
  p.lambda_reach_BFP = -0.02;
  p.lambda_reach_VA = 0.02;
  HindlimbInputs in = hind_inputs();  // IP: l/l_opt - 1 = +0.05; BFP: 0; VA: +0.02
  in.Y = {0.0, 0.0};
  in.swing_progress = 0.0;
  in.landing = true;
  const auto s = hindlimb_swing_stimulation(in, p);
  EXPECT_NEAR(s[hind::IP], 0.1 + 10 * (0.05 - 0.05), kTol);
  EXPECT_NEAR(s[hind::BFP], 0.1 + 10 * (0.0 + 0.02), kTol);
  EXPECT_NEAR(s[hind::VA], 0.1 + 10 * (0.02 - 0.02), kTol);
  in.landing = false;  // the held set points again (HeldSwingPostureKeepsTheWholeShift)
  EXPECT_NEAR(hindlimb_swing_stimulation(in, p)[hind::IP], 1.0, kTol);
}

// In the forelimb the reach moves the shoulder and elbow muscles only; the wrists keep their
// held set points.
TEST(SupportFeedback, ForelimbSwingReachLeavesTheWrists) {
  ControllerParams p = quiet_params();
  p.G_SF_Y = p.G_SE_Y = p.G_EE_Y = p.G_EF_Y = p.G_WE_Y = p.G_WF_Y = 0.0;
  p.G_SF_L = p.G_SE_L = p.G_EE_L = p.G_EF_L = 0.0;
  p.options.swing_posture = SwingPosture::held;
  p.G_swing_L = 10.0;
  p.lambda_EE = 0.03;   // held: EE let out (elbow flexed)
  p.lambda_WE = -0.02;  // held: WE pulled shorter
  p.swing_reach_onset = 0.5;
  p.lambda_reach_EE = -0.03;  // reach: EE pulled shorter (elbow extends)
  p.lambda_reach_SF = -0.01;
  ForelimbInputs in = fore_inputs_at_optimum();  // every term G (0 - lambda)
  in.swing_progress = 0.2;
  auto s = forelimb_swing_stimulation(in, p);
  EXPECT_NEAR(s[fore::EE], kMinStimulation, kTol);  // 0.1 - 0.3 -> floor
  EXPECT_NEAR(s[fore::WE], 0.1 + 10 * 0.02, kTol);
  EXPECT_NEAR(s[fore::SF], 0.1, kTol);
  in.swing_progress = 0.9;
  s = forelimb_swing_stimulation(in, p);
  EXPECT_NEAR(s[fore::EE], 0.1 + 10 * 0.03, kTol);
  EXPECT_NEAR(s[fore::SF], 0.1 + 10 * 0.01, kTol);
  EXPECT_NEAR(s[fore::WE], 0.1 + 10 * 0.02, kTol);  // unchanged
}

TEST(SupportFeedback, ControllerRoutesAttitudeRatesLikeTheAngles) {
  ControllerParams p = quiet_params();
  p.G_tilt_roll_rate = 0.5;
  p.G_tilt_pitch_rate = 0.2;
  ReflexInputs in = standing_inputs(100.0);
  in.torso_roll_rate = 0.4;    // rad/s, right side going down
  in.torso_pitch_rate = -0.5;  // rad/s, nose going up
  ReflexController reflex(p, 40.0, 0.001);
  const auto s = reflex.step(in);
  // RF: 0.1 + 0.5 * 0.4 + 0.2 * (-0.5) = 0.2; LH: 0.1 - 0.2 + 0.1 = 0 -> 0.01; RH: 0.1 + 0.2 + 0.1
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::EE)], 0.2, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], kMinStimulation, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.4, kTol);
}

// The heave reflex: every stance leg's VA / EE gets + G x the torso's downward velocity, the same
// for all four (it is the whole body that sinks), both signs unless vestibular_side = low; the
// swing laws do not see it.
TEST(SupportFeedback, HeaveReflexDrivesEveryStanceExtensorWhileTheBodySinks) {
  ControllerParams p = quiet_params();
  p.G_heave_rate = 2.0;  // s/m
  ReflexInputs in = standing_inputs(100.0);
  in.torso_sink_rate = 0.1;  // m/s downward
  auto s = ReflexController(p, 40.0, 0.001).step(in);
  // 0.1 + 2 * 0.1 = 0.3 in EE (forelimbs) and VA (hindlimbs); the other muscles keep S0.
  for (int leg : {kLF, kRF}) EXPECT_NEAR(s[flat_muscle_index(leg, fore::EE)], 0.3, kTol);
  for (int leg : {kLH, kRH}) EXPECT_NEAR(s[flat_muscle_index(leg, hind::VA)], 0.3, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::BFA)], 0.1, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::SE)], 0.1, kTol);
  // Rising at 0.03 m/s: 0.1 - 2 * 0.03 = 0.04; with vestibular_side = low the rise adds nothing.
  in.torso_sink_rate = -0.03;
  s = ReflexController(p, 40.0, 0.001).step(in);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.04, kTol);
  p.options.vestibular_side = VestibularSide::low;
  s = ReflexController(p, 40.0, 0.001).step(in);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.1, kTol);
  // A leg in its swing law: eq 14 and the forelimb swing laws, no heave term.
  in.torso_sink_rate = 0.1;
  in.stance = {false, false, false, false};
  ControllerParams no_heave = p;
  no_heave.G_heave_rate = 0.0;
  const auto swing = ReflexController(p, 40.0, 0.001).step(in);
  const auto swing0 = ReflexController(no_heave, 40.0, 0.001).step(in);
  for (int m = 0; m < kNumMuscles; ++m) EXPECT_NEAR(swing[m], swing0[m], kTol);
}

// The heave reflex's gain follows the CPG's descending drive c: G_heave_rate x max(0, 1 +
// heave_drive_slope (c - 1)), so at c = 1, or with the slope 0, it is G_heave_rate itself.
TEST(SupportFeedback, HeaveGainGrowsWithTheDescendingDriveAndNeverTurnsNegative) {
  ControllerParams p = quiet_params();
  p.G_heave_rate = 2.0;  // s/m
  p.heave_drive_slope = 3.0;
  ReflexInputs in = standing_inputs(100.0);
  in.torso_sink_rate = 0.1;  // m/s downward
  const auto va_at_drive = [&](double drive) {
    in.descending_drive = drive;
    return ReflexController(p, 40.0, 0.001).step(in)[flat_muscle_index(kLH, hind::VA)];
  };
  // c = 1: 0.1 + 2 * 0.1 = 0.3, as without the slope.
  EXPECT_NEAR(va_at_drive(1.0), 0.3, kTol);
  // c = 1.2: the factor 1 + 3 * 0.2 = 1.6, so 0.1 + 2 * 1.6 * 0.1 = 0.42 (EE the same).
  EXPECT_NEAR(va_at_drive(1.2), 0.42, kTol);
  EXPECT_NEAR(ReflexController(p, 40.0, 0.001).step(in)[flat_muscle_index(kRF, fore::EE)], 0.42,
              kTol);
  // c = 0.8: 1 - 0.6 = 0.4, so 0.1 + 2 * 0.4 * 0.1 = 0.18; c = 0.6: 1 - 1.2 < 0, clamped to no
  // heave reflex at all (S0 = 0.1), not a reversed one.
  EXPECT_NEAR(va_at_drive(0.8), 0.18, kTol);
  EXPECT_NEAR(va_at_drive(0.6), 0.1, kTol);
  // Slope 0: the drive does not matter.
  p.heave_drive_slope = 0.0;
  EXPECT_NEAR(va_at_drive(0.6), 0.3, kTol);
}

// The RG extensor drive: only the extensor phase (rg_output < 0) adds, only to VA and EE, only in
// the stance law, through the controller's routing of each leg's RG output.
TEST(SupportFeedback, RgExtensorDriveAddsInTheExtensorPhaseOnly) {
  ControllerParams p = quiet_params();
  p.G_RG_VA = 0.5;
  p.G_RG_EE = 0.25;
  ReflexInputs in = standing_inputs(100.0);
  in.rg_output = {-0.4, 0.3, -0.6, 0.0};  // LF, RF extensor / flexor; LH extensor; RH at 0
  ReflexController reflex(p, 40.0, 0.001);
  const auto s = reflex.step(in);
  // LF EE: 0.1 + 0.25 * 0.4 = 0.2; RF EE: the flexor phase adds nothing: 0.1.
  EXPECT_NEAR(s[flat_muscle_index(kLF, fore::EE)], 0.2, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRF, fore::EE)], 0.1, kTol);
  // LH VA: 0.1 + 0.5 * 0.6 = 0.4; RH VA: 0.1.
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::VA)], 0.4, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::VA)], 0.1, kTol);
  // Other muscles of an extensor-phase leg are untouched (LH BFA stays at its quiet 0.1).
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::BFA)], 0.1, kTol);
  // In the swing law the drive is absent.
  in.stance = {false, false, false, false};
  const auto s_swing = ReflexController(p, 40.0, 0.001).step(in);
  ControllerParams no_drive = p;
  no_drive.G_RG_VA = no_drive.G_RG_EE = 0.0;
  const auto s_swing0 = ReflexController(no_drive, 40.0, 0.001).step(in);
  EXPECT_NEAR(s_swing[flat_muscle_index(kLH, hind::VA)], s_swing0[flat_muscle_index(kLH, hind::VA)],
              kTol);
}

// The RG flexor drive of BFP: in a hind leg's swing law only, the flexor phase (rg_output > 0)
// adds G_RG_BFP x rg_output to BFP until the reach (swing_reach_onset) or a landing.
TEST(SupportFeedback, RgFlexorDriveOfTheKneeFlexorUntilTheReach) {
  ControllerParams p = swing_posture_params(SwingPosture::held);
  p.G_swing_L = 0.0;  // no swing postural reflex: only S0 = 0.1 is left in the swing laws
  p.G_RG_BFP = 0.8;
  p.swing_reach_onset = 0.6;
  ReflexInputs in = standing_inputs(100.0);
  in.stance = {false, false, false, false};
  in.rg_output = {0.5, 0.5, 0.5, -0.2};  // LF, RF flexor; LH flexor; RH extensor
  in.swing_progress = {0.3, 0.3, 0.3, 0.3};
  const auto s = ReflexController(p, 40.0, 0.001).step(in);
  // LH BFP: 0.1 + 0.8 * 0.5 = 0.5; RH (extensor phase) 0.1; LH's other muscles and the forelimbs
  // (their printed swing laws) untouched.
  EXPECT_NEAR(s[flat_muscle_index(kLH, hind::BFP)], 0.5, kTol);
  EXPECT_NEAR(s[flat_muscle_index(kRH, hind::BFP)], 0.1, kTol);
  for (int m : {hind::IP, hind::BFA, hind::VA})
    EXPECT_NEAR(s[flat_muscle_index(kLH, m)], 0.1, kTol) << m;
  ControllerParams no_drive = p;
  no_drive.G_RG_BFP = 0.0;
  const auto s0 = ReflexController(no_drive, 40.0, 0.001).step(in);
  for (int m = 0; m < kForelimbMuscles; ++m)
    EXPECT_EQ(s[flat_muscle_index(kLF, m)], s0[flat_muscle_index(kLF, m)]) << m;
  // Past the reach onset, or landing, or in the stance law: no drive.
  in.swing_progress = {0.7, 0.7, 0.7, 0.7};
  EXPECT_NEAR(ReflexController(p, 40.0, 0.001).step(in)[flat_muscle_index(kLH, hind::BFP)], 0.1,
              kTol);
  in.swing_progress = {0.3, 0.3, 0.3, 0.3};
  in.landing = {false, false, true, false};
  EXPECT_NEAR(ReflexController(p, 40.0, 0.001).step(in)[flat_muscle_index(kLH, hind::BFP)], 0.1,
              kTol);
  in.landing = {};
  in.stance = {true, true, true, true};
  EXPECT_NEAR(ReflexController(p, 40.0, 0.001).step(in)[flat_muscle_index(kLH, hind::BFP)], 0.1,
              kTol);
}

}  // namespace
}  // namespace felis::reflex
