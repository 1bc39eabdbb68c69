#include "engine/reflex/swing_gate.hpp"

#include <gtest/gtest.h>

namespace felis::reflex {
namespace {

ControllerParams cpg_params(double threshold) {
  ControllerParams p;
  p.options.swing_onset = SwingOnset::cpg;
  p.swing_onset_rg = threshold;
  return p;
}

TEST(SwingGate, LoadOnsetFollowsTheFootAsPrinted) {
  SwingGate gate{ControllerParams{}};
  EXPECT_TRUE(gate.update(true, 0.9));     // loaded: stance law whatever the RG says
  EXPECT_FALSE(gate.update(false, -0.5));  // unloaded: swing law
  EXPECT_TRUE(gate.update(true, -0.5));
}

TEST(SwingGate, CpgOnsetLiftsALoadedLegAndTouchDownEndsTheSwing) {
  SwingGate gate{cpg_params(0.3)};
  EXPECT_TRUE(gate.update(true, -0.2));   // RG extensor phase, loaded
  EXPECT_TRUE(gate.update(true, 0.2));    // rising, still below the threshold
  EXPECT_FALSE(gate.update(true, 0.4));   // crossed 0.3: swing although loaded
  EXPECT_FALSE(gate.update(false, 0.5));  // in the air
  EXPECT_FALSE(gate.update(true, 0.35));  // early touch-down, burst still on: swing law kept
  EXPECT_FALSE(gate.update(false, 0.1));  // burst over, still in the air
  EXPECT_TRUE(gate.update(true, 0.0));    // touch-down after the burst: stance
  EXPECT_TRUE(gate.update(false, -0.3));  // bounce during the RG stance phase: stance law kept
  EXPECT_TRUE(gate.update(true, 0.25));
  EXPECT_FALSE(gate.update(true, 0.31));  // next burst
}

TEST(SwingGate, NoOnsetAtTheFirstSampleOrWhileStayingAbove) {
  SwingGate gate{cpg_params(0.3)};
  EXPECT_TRUE(gate.update(true, 0.6));  // starts inside a burst: no crossing seen
  EXPECT_TRUE(gate.update(true, 0.7));
  gate.reset();
  EXPECT_TRUE(gate.update(true, 0.0));
  EXPECT_FALSE(gate.update(true, 0.6));
}

TEST(LegSwingGates, OneGatePerLeg) {
  LegSwingGates gates{cpg_params(0.0)};
  gates.update({true, true, true, true}, {-0.1, -0.1, -0.1, -0.1});
  const auto& law = gates.update({true, true, true, true}, {0.1, -0.1, -0.1, 0.1});
  EXPECT_FALSE(law[0]);
  EXPECT_TRUE(law[1]);
  EXPECT_TRUE(law[2]);
  EXPECT_FALSE(law[3]);
  gates.reset();
  for (bool stance : gates.stance_law()) EXPECT_TRUE(stance);
}

}  // namespace
}  // namespace felis::reflex

namespace felis::reflex {
namespace {

TEST(SwingGate, NoCpgOnsetBeforeTheDelay) {
  ControllerParams p = cpg_params(0.3);
  p.swing_onset_delay = 0.5;
  SwingGate gate{p};
  EXPECT_TRUE(gate.update(true, 0.0, 0.0));
  EXPECT_TRUE(gate.update(true, 0.4, 0.1));  // a crossing before 0.5 s is ignored
  EXPECT_TRUE(gate.update(true, 0.0, 0.3));
  EXPECT_FALSE(gate.update(true, 0.4, 0.6));  // the next one after it starts a swing
}

// swing_end: burst ends the swing law with the RG flexor burst, even with the foot still in the
// air; touchdown (the default) keeps it until the foot is loaded.
TEST(SwingGate, BurstEndEndsTheSwingInTheAir) {
  ControllerParams p = cpg_params(0.3);
  p.options.swing_end = SwingEnd::burst;
  SwingGate burst{p};
  SwingGate touchdown{cpg_params(0.3)};
  for (SwingGate* gate : {&burst, &touchdown}) {
    EXPECT_TRUE(gate->update(true, 0.0));
    EXPECT_FALSE(gate->update(true, 0.4));   // burst begins: swing
    EXPECT_FALSE(gate->update(false, 0.5));  // lifted
    EXPECT_FALSE(gate->update(true, 0.35));  // early touch-down inside the burst: still swing
    EXPECT_FALSE(gate->update(false, 0.32));
  }
  EXPECT_TRUE(burst.update(false, 0.2));       // burst over, foot in the air: stance law
  EXPECT_FALSE(touchdown.update(false, 0.2));  // waits for the foot
  EXPECT_TRUE(touchdown.update(true, 0.1));
  EXPECT_TRUE(burst.update(true, 0.1));
  EXPECT_FALSE(burst.update(true, 0.31));  // next burst
}

TEST(SwingGate, MinimumAirborneTimeKeepsALateLiftOffInTheSwingLaw) {
  ControllerParams p = cpg_params(0.3);
  p.options.swing_end = SwingEnd::burst;
  p.swing_min_airborne = 0.06;
  SwingGate gate{p};
  EXPECT_TRUE(gate.update(true, 0.0, 1.00));
  EXPECT_FALSE(gate.update(true, 0.4, 1.01));    // burst begins on a loaded foot
  EXPECT_FALSE(gate.update(true, 0.5, 1.10));    // still loaded
  EXPECT_FALSE(gate.update(false, 0.35, 1.20));  // lifts off at 1.20 s
  EXPECT_FALSE(gate.update(false, 0.2, 1.22));   // burst over 20 ms after lift-off: swing kept
  EXPECT_FALSE(gate.update(false, 0.1, 1.25));   // 50 ms in the air
  EXPECT_TRUE(gate.update(false, 0.0, 1.27));    // 70 ms in the air: stance law, foot in the air
  // A foot that has been in the air for 70 ms when the burst ends: the burst's end ends it.
  EXPECT_FALSE(gate.update(true, 0.4, 2.00));
  EXPECT_FALSE(gate.update(false, 0.5, 2.01));
  EXPECT_TRUE(gate.update(false, 0.2, 2.08));
  // A late lift-off that lands within the minimum: touch-down ends the swing.
  EXPECT_FALSE(gate.update(true, 0.4, 3.00));
  EXPECT_FALSE(gate.update(false, 0.35, 3.20));
  EXPECT_FALSE(gate.update(false, 0.2, 3.21));
  EXPECT_TRUE(gate.update(true, 0.1, 3.23));
}

TEST(SwingGate, WithoutAMinimumAirborneTimeTheBurstEndEndsALateLiftOff) {
  ControllerParams p = cpg_params(0.3);
  p.options.swing_end = SwingEnd::burst;
  SwingGate gate{p};
  EXPECT_TRUE(gate.update(true, 0.0, 1.00));
  EXPECT_FALSE(gate.update(true, 0.4, 1.01));
  EXPECT_FALSE(gate.update(false, 0.35, 1.20));
  EXPECT_TRUE(gate.update(false, 0.2, 1.22));  // 20 ms in the air, burst over: stance law
}

// A gate (swing_end = burst) whose foot was loaded at 1.00 s, whose burst began at 1.01 s on the
// loaded foot and which lifted off at 1.05 s.
SwingGate lifted_at_1_05(const ControllerParams& p, bool forelimb) {
  SwingGate gate{p, false, false, forelimb};
  EXPECT_TRUE(gate.update(true, 0.0, 1.00));
  EXPECT_FALSE(gate.update(true, 0.4, 1.01));   // burst begins on a loaded foot
  EXPECT_FALSE(gate.update(false, 0.5, 1.05));  // lifts off at 1.05 s
  return gate;
}

ControllerParams touchdown_params(double hind, double fore) {
  ControllerParams p = cpg_params(0.3);
  p.options.swing_end = SwingEnd::burst;
  p.swing_touchdown_airborne_H = hind;
  p.swing_touchdown_airborne_F = fore;
  return p;
}

// swing_touchdown_airborne_H: a hind touch-down after at least that long in the air ends the swing
// law while the burst is still on (without it, the early touch-down above keeps the swing law).
TEST(SwingGate, ATouchDownAfterTheMinimumFlightEndsTheSwingDuringTheBurst) {
  SwingGate gate = lifted_at_1_05(touchdown_params(0.06, 0.0), false);  // a hind leg
  EXPECT_FALSE(gate.update(true, 0.45, 1.09));   // down after 40 ms: too short, swing kept
  EXPECT_FALSE(gate.update(false, 0.45, 1.10));  // off again at 1.10 s (the flight restarts)
  EXPECT_FALSE(gate.update(false, 0.4, 1.15));   // 50 ms in the air
  EXPECT_TRUE(gate.update(true, 0.4, 1.17));     // down after 70 ms, burst on: stance law
  EXPECT_TRUE(gate.update(false, 0.35, 1.18));   // a bounce in the burst keeps the stance law
  EXPECT_TRUE(gate.update(true, 0.1, 1.25));     // the burst ends: no new swing
  EXPECT_FALSE(gate.update(true, 0.4, 2.00));    // the next burst swings again
}

TEST(SwingGate, TheTouchDownRuleIsPerLegPair) {
  // _H only: a forelimb's burst still holds its swing on the ground.
  SwingGate forelimb = lifted_at_1_05(touchdown_params(0.06, 0.0), true);
  EXPECT_FALSE(forelimb.update(true, 0.4, 1.17));
  // _F 0.1: the forelimb's own minimum flight.
  SwingGate forelimb_f = lifted_at_1_05(touchdown_params(0.06, 0.1), true);
  EXPECT_FALSE(forelimb_f.update(true, 0.4, 1.12));  // 70 ms: under the forelimbs' 0.1 s
  EXPECT_FALSE(forelimb_f.update(false, 0.4, 1.13));
  EXPECT_TRUE(forelimb_f.update(true, 0.4, 1.25));  // 120 ms: stance law
}

TEST(SwingGate, WithoutTheTouchDownRuleAnEarlyTouchDownKeepsTheSwingUntilTheBurstEnds) {
  SwingGate gate = lifted_at_1_05(touchdown_params(0.0, 0.0), false);
  EXPECT_FALSE(gate.update(true, 0.4, 1.17));  // down after 120 ms, burst on: swing law kept
  EXPECT_TRUE(gate.update(true, 0.2, 1.20));   // the burst's end ends it
}

ControllerParams unload_params(double threshold, double unload) {
  ControllerParams p = cpg_params(threshold);
  p.options.swing_onset_gate = SwingOnsetGate::unload;
  p.swing_onset_unload = unload;
  return p;
}

TEST(SwingGate, UnloadGateWaitsForTheOtherLegsToTakeTheWeight) {
  SwingGate gate{unload_params(0.3, 0.1)};
  EXPECT_TRUE(gate.update(true, -0.2, kNoTime, 0.5));   // RG extensor phase, loaded
  EXPECT_TRUE(gate.update(true, 0.4, kNoTime, 0.54));   // crossed 0.3 with 0.54 body weight on
  EXPECT_TRUE(gate.update(true, 0.5, kNoTime, 0.2));    // unloading, still above 0.1: stance law
  EXPECT_FALSE(gate.update(true, 0.5, kNoTime, 0.09));  // below 0.1 body weight: swing law
  EXPECT_FALSE(gate.update(false, 0.4, kNoTime, 0.0));  // in the air
  EXPECT_TRUE(gate.update(true, 0.1, kNoTime, 0.3));    // touch-down after the burst: stance
}

// swing_onset_support: hind_pair: an unloaded hind leg's request waits until the other hind
// foot is loaded; the forelimbs do not wait.
TEST(LegSwingGates, HindPairWaitsForTheOtherHindFoot) {
  ControllerParams p = unload_params(0.3, 0.1);
  p.options.swing_onset_support = SwingOnsetSupport::hind_pair;
  LegSwingGates gates{p};
  const std::array<double, 4> unloaded{0.0, 0.0, 0.0, 0.0};
  gates.update({true, true, true, false}, {-0.2, -0.2, -0.2, -0.2}, kNoTime, unloaded);
  // LF and LH cross 0.3, both unloaded; RH is in the air: LF swings, LH waits.
  auto law = gates.update({true, true, true, false}, {0.4, -0.2, 0.4, -0.2}, kNoTime, unloaded);
  EXPECT_FALSE(law[0]);
  EXPECT_TRUE(law[2]);
  // RH touches down: LH's request goes through.
  law = gates.update({true, true, true, true}, {0.5, -0.2, 0.5, -0.2}, kNoTime, unloaded);
  EXPECT_FALSE(law[2]);
  // Without the option, LH would have swung at once.
  LegSwingGates plain{unload_params(0.3, 0.1)};
  plain.update({true, true, true, false}, {-0.2, -0.2, -0.2, -0.2}, kNoTime, unloaded);
  EXPECT_FALSE(
      plain.update({true, true, true, false}, {0.4, -0.2, 0.4, -0.2}, kNoTime, unloaded)[2]);
}

TEST(SwingGate, UnloadGateDropsABurstThatEndsOnALoadedFoot) {
  SwingGate gate{unload_params(0.3, 0.1)};
  EXPECT_TRUE(gate.update(true, 0.0, kNoTime, 0.5));
  EXPECT_TRUE(gate.update(true, 0.4, kNoTime, 0.5));    // swing requested
  EXPECT_TRUE(gate.update(true, 0.2, kNoTime, 0.5));    // burst over, foot never unloaded
  EXPECT_TRUE(gate.update(true, 0.2, kNoTime, 0.0));    // unloading now starts no swing
  EXPECT_FALSE(gate.update(true, 0.35, kNoTime, 0.0));  // the next burst, foot unloaded: at once
}

TEST(SwingGate, UnloadTimeoutStartsTheSwingOnALoadedFootAfterTheWait) {
  ControllerParams p = unload_params(0.3, 0.1);
  p.swing_onset_unload_timeout = 0.05;
  SwingGate gate{p};
  EXPECT_TRUE(gate.update(true, 0.0, 1.00, 0.5));
  EXPECT_TRUE(gate.update(true, 0.4, 1.01, 0.5));    // requested at 1.01 s, loaded
  EXPECT_TRUE(gate.update(true, 0.5, 1.05, 0.5));    // 40 ms: still waiting
  EXPECT_FALSE(gate.update(true, 0.5, 1.07, 0.5));   // 60 ms: swing law, load or not
  EXPECT_FALSE(gate.update(false, 0.4, 1.10, 0.0));  // in the air
  EXPECT_TRUE(gate.update(true, 0.1, 1.20, 0.3));    // touch-down after the burst
  // The next request waits from its own crossing, not from the first.
  EXPECT_TRUE(gate.update(true, 0.4, 2.00, 0.5));
  EXPECT_TRUE(gate.update(true, 0.5, 2.04, 0.5));
  EXPECT_FALSE(gate.update(true, 0.5, 2.06, 0.5));
}

TEST(SwingGate, WithoutTheGateTheLoadIsNotRead) {
  SwingGate gate{cpg_params(0.3)};
  EXPECT_TRUE(gate.update(true, 0.0, kNoTime, 0.9));
  EXPECT_FALSE(gate.update(true, 0.4, kNoTime, 0.9));  // loaded with 0.9 body weight, swing anyway
}

}  // namespace
}  // namespace felis::reflex

namespace felis::reflex {
namespace {

ControllerParams early_params(SwingOnsetEarly which) {
  ControllerParams p = unload_params(0.3, 0.1);
  p.options.swing_end = SwingEnd::burst;
  p.options.swing_onset_early = which;
  p.swing_onset_early_rg = -0.2;
  return p;
}

TEST(SwingGate, EarlyOnsetStartsAnUnloadedLegInLateStanceAndRunsThroughTheBurst) {
  SwingGate gate{early_params(SwingOnsetEarly::all), true};
  EXPECT_TRUE(gate.update(true, -0.5, kNoTime, 0.3));     // mid-stance, loaded
  EXPECT_TRUE(gate.update(true, -0.4, kNoTime, 0.05));    // unloaded, but the RG is below -0.2
  EXPECT_TRUE(gate.update(true, -0.15, kNoTime, 0.3));    // late stance, rising, but loaded
  EXPECT_FALSE(gate.update(false, -0.1, kNoTime, 0.05));  // rising above -0.2, unloaded: swing
  EXPECT_FALSE(gate.update(true, 0.1, kNoTime, 0.3));     // lands before the burst: swing law kept
  EXPECT_FALSE(gate.update(true, 0.5, kNoTime, 0.3));     // the burst
  EXPECT_TRUE(gate.update(true, 0.2, kNoTime, 0.3));      // burst over (swing_end: burst): stance
  // Falling back through -0.2 after the burst with the foot in the air starts nothing: the output
  // is not rising.
  EXPECT_TRUE(gate.update(false, -0.1, kNoTime, 0.0));
  EXPECT_TRUE(gate.update(false, -0.3, kNoTime, 0.0));
}

TEST(SwingGate, EarlyOnsetNeedsAFootThatHasBeenLoadedSinceItsLastSwing) {
  SwingGate gate{early_params(SwingOnsetEarly::all), true};
  // The drop at the start: the foot has never been loaded, so no early swing.
  EXPECT_TRUE(gate.update(false, -0.5, kNoTime, 0.0));
  EXPECT_TRUE(gate.update(false, -0.1, kNoTime, 0.0));
  EXPECT_TRUE(gate.update(true, -0.05, kNoTime, 0.3));  // lands
  EXPECT_FALSE(gate.update(false, 0.0, kNoTime, 0.0));  // unloads while rising: early swing
}

TEST(SwingGate, EarlyOnsetOnlyForTheLegsTheOptionNames) {
  ControllerParams p = early_params(SwingOnsetEarly::forelimbs);
  LegSwingGates gates(p);
  const std::array<bool, 4> loaded{true, true, true, true};
  const std::array<double, 4> load{0.0, 0.0, 0.0, 0.0};
  gates.update(loaded, {-0.5, -0.5, -0.5, -0.5}, kNoTime, load);
  const auto& law = gates.update(loaded, {-0.1, -0.1, -0.1, -0.1}, kNoTime, load);
  EXPECT_FALSE(law[0]);  // LF: early swing
  EXPECT_FALSE(law[1]);  // RF
  EXPECT_TRUE(law[2]);   // LH keeps its stance law
  EXPECT_TRUE(law[3]);
  // none: nobody starts early (the printed gate: the burst is needed).
  LegSwingGates off(early_params(SwingOnsetEarly::none));
  off.update(loaded, {-0.5, -0.5, -0.5, -0.5}, kNoTime, load);
  for (bool stance : off.update(loaded, {-0.1, -0.1, -0.1, -0.1}, kNoTime, load))
    EXPECT_TRUE(stance);
}

}  // namespace
}  // namespace felis::reflex

namespace felis::reflex {
namespace {

TEST(PatternFormationDrive, SwingLawOnsetSilencesTheLegsStillInTheirStanceLaw) {
  const std::array<double, 4> rg{0.4, 0.4, -0.3, 0.2};
  const std::array<bool, 4> stance{true, false, true, true};  // RF swings; LF waits to unload
  EXPECT_EQ(pattern_formation_drive(rg, stance, PfOnset::rg), rg);
  const auto gated = pattern_formation_drive(rg, stance, PfOnset::swing_law);
  EXPECT_EQ(gated[0], 0.0);   // in its burst but still in the stance law: silent
  EXPECT_EQ(gated[1], 0.4);   // swing law: the RG output
  EXPECT_EQ(gated[2], -0.3);  // extensor phase: unchanged (already below 0)
  EXPECT_EQ(gated[3], 0.0);
}

TEST(PatternFormationDrive, StanceSharesScaleTheBurstOfALegStillInItsStanceLaw) {
  const std::array<double, 4> rg{0.4, 0.4, 0.5, 0.5};
  const std::array<bool, 4> stance{true, false, true, false};  // LF and LH wait; RF and RH swing
  // Shares of 1 are the printed drive; shares of 0 are swing_law's silence.
  EXPECT_EQ(pattern_formation_drive(rg, stance, PfOnset::rg, 1.0, 1.0), rg);
  EXPECT_EQ(pattern_formation_drive(rg, stance, PfOnset::rg, 0.0, 0.0),
            pattern_formation_drive(rg, stance, PfOnset::swing_law));
  const auto scaled = pattern_formation_drive(rg, stance, PfOnset::rg, 0.25, 0.5);
  EXPECT_DOUBLE_EQ(scaled[0], 0.1);   // forelimb in its stance law: 0.25 x 0.4
  EXPECT_DOUBLE_EQ(scaled[1], 0.4);   // swing law: the RG output whatever the share
  EXPECT_DOUBLE_EQ(scaled[2], 0.25);  // hind leg in its stance law: 0.5 x 0.5
  EXPECT_DOUBLE_EQ(scaled[3], 0.5);
  // The extensor phase (output below 0) is never scaled.
  const auto extensor =
      pattern_formation_drive({-0.3, -0.3, -0.3, -0.3}, stance, PfOnset::rg, 0, 0);
  for (double d : extensor) EXPECT_EQ(d, -0.3);
}

}  // namespace
}  // namespace felis::reflex

namespace felis::reflex {
namespace {

ControllerParams landing_params(SwingLanding landing, double timeout) {
  ControllerParams p = cpg_params(0.3);
  p.options.swing_end = SwingEnd::burst;
  p.options.swing_landing = landing;
  p.swing_landing_timeout_H = timeout;
  p.swing_landing_timeout_F = timeout;
  return p;
}

// swing_landing: a swing law whose burst ends with the foot in the air lands (goes on, flagged
// landing) until touch-down, although swing_end is burst.
TEST(SwingGate, ALandingLegKeepsItsSwingLawFromTheBurstsEndToTouchDown) {
  SwingGate gate{landing_params(SwingLanding::all, 1.0), false, true};
  EXPECT_TRUE(gate.update(true, 0.0, 1.00));
  EXPECT_FALSE(gate.update(true, 0.4, 1.01));  // burst begins
  EXPECT_FALSE(gate.landing());
  EXPECT_FALSE(gate.update(false, 0.5, 1.05));  // lifted, burst on: swing, not landing
  EXPECT_FALSE(gate.landing());
  EXPECT_FALSE(gate.update(false, 0.2, 1.10));  // burst over in the air: landing
  EXPECT_TRUE(gate.landing());
  EXPECT_FALSE(gate.update(false, -0.4, 1.60));  // 0.5 s, inside the 1 s timeout: still landing
  EXPECT_TRUE(gate.landing());
  EXPECT_TRUE(gate.update(true, -0.5, 1.61));  // touch-down: stance law
  EXPECT_FALSE(gate.landing());
  // A burst that ends on a loaded foot does not land: the stance law at once.
  EXPECT_FALSE(gate.update(true, 0.4, 2.00));
  EXPECT_TRUE(gate.update(true, 0.2, 2.10));
  EXPECT_FALSE(gate.landing());
}

// A landing gate (every leg lands, the given timeout) whose foot was loaded at 1.00 s and is in
// the air from its burst's start at 1.01 s.
SwingGate gate_lifted_in_burst(double timeout) {
  SwingGate gate{landing_params(SwingLanding::all, timeout), false, true};
  gate.update(true, 0.0, 1.00);
  gate.update(false, 0.4, 1.01);
  return gate;
}

TEST(SwingGate, ALandingEndsInTheStanceLawAfterItsTimeout) {
  SwingGate gate = gate_lifted_in_burst(0.08);
  EXPECT_FALSE(gate.update(false, 0.2, 1.20));  // burst over at 1.20 s: landing
  EXPECT_FALSE(gate.update(false, 0.0, 1.27));  // 70 ms
  EXPECT_TRUE(gate.landing());
  EXPECT_TRUE(gate.update(false, -0.1, 1.28));  // 80 ms: the stance law, foot in the air
  EXPECT_FALSE(gate.landing());
}

// A timeout of 0: no landing, the burst's end ends the swing in the air (swing_end: burst).
TEST(SwingGate, AZeroLandingTimeoutIsNoLanding) {
  SwingGate gate = gate_lifted_in_burst(0.0);
  EXPECT_TRUE(gate.update(false, 0.2, 1.20));
  EXPECT_FALSE(gate.landing());
}

TEST(SwingGate, ANextBurstWhileLandingIsASwingAgain) {
  SwingGate gate = gate_lifted_in_burst(1.0);
  EXPECT_FALSE(gate.update(false, 0.2, 1.20));
  EXPECT_TRUE(gate.landing());
  EXPECT_FALSE(gate.update(false, 0.4, 1.90));  // the RG's next burst, foot never down
  EXPECT_FALSE(gate.landing());
}

TEST(LegSwingGates, LandingOnlyForTheLegsTheOptionNames) {
  LegSwingGates gates(landing_params(SwingLanding::hindlimbs, 1.0));
  const std::array<bool, 4> air{false, false, false, false};
  gates.update({true, true, true, true}, {0.0, 0.0, 0.0, 0.0}, 1.00);
  gates.update(air, {0.4, 0.4, 0.4, 0.4}, 1.01);
  const auto& law = gates.update(air, {0.2, 0.2, 0.2, 0.2}, 1.10);  // every burst over, in the air
  EXPECT_TRUE(law[0]);   // LF: swing_end: burst, the stance law
  EXPECT_TRUE(law[1]);   // RF
  EXPECT_FALSE(law[2]);  // LH lands
  EXPECT_FALSE(law[3]);  // RH lands
  EXPECT_EQ(gates.landing(), (std::array<bool, 4>{false, false, true, true}));
  gates.reset();
  EXPECT_EQ(gates.landing(), (std::array<bool, 4>{}));
}

// Each pair of legs has its own landing timeout: here the forefeet land for at most 50 ms, the
// hind feet for 150 ms.
TEST(LegSwingGates, ForeAndHindLegsHaveTheirOwnLandingTimeout) {
  ControllerParams p = landing_params(SwingLanding::all, 0.15);
  p.swing_landing_timeout_F = 0.05;
  LegSwingGates gates(p);
  const std::array<bool, 4> air{false, false, false, false};
  gates.update({true, true, true, true}, {0.0, 0.0, 0.0, 0.0}, 1.00);
  gates.update(air, {0.4, 0.4, 0.4, 0.4}, 1.01);
  gates.update(air, {0.2, 0.2, 0.2, 0.2}, 1.10);  // every leg lands from 1.10 s
  EXPECT_EQ(gates.update(air, {0.0, 0.0, 0.0, 0.0}, 1.14), (std::array<bool, 4>{}));
  EXPECT_EQ(gates.update(air, {0.0, 0.0, 0.0, 0.0}, 1.16),
            (std::array<bool, 4>{true, true, false, false}));  // forefeet: the stance law
  EXPECT_EQ(gates.update(air, {0.0, 0.0, 0.0, 0.0}, 1.26),
            (std::array<bool, 4>{true, true, true, true}));
}

}  // namespace
}  // namespace felis::reflex
