#include "engine/reflex/rg_phase_clock.hpp"

#include <gtest/gtest.h>

namespace felis::reflex {
namespace {

std::array<double, kNumLegs> all(double rg) { return {rg, rg, rg, rg}; }

TEST(RgPhaseClock, MiddleUntilOneWholeExtensorPhaseIsTimed) {
  RgPhaseClock clock;
  EXPECT_DOUBLE_EQ(clock.update(0.0, all(-0.5))[0], 0.5);  // started inside a phase: not timed
  EXPECT_DOUBLE_EQ(clock.update(0.1, all(0.4))[0], 0.5);   // flexor phase
  EXPECT_DOUBLE_EQ(clock.update(0.2, all(-0.1))[0], 0.5);  // extensor phase begins at 0.2 s
  EXPECT_DOUBLE_EQ(clock.update(0.5, all(-0.6))[0], 0.5);  // still no length known
  EXPECT_DOUBLE_EQ(clock.update(0.6, all(0.2))[0], 1.0);   // ends at 0.6 s: 0.4 s long
}

TEST(RgPhaseClock, ProgressIsTimeOverThePreviousExtensorPhase) {
  RgPhaseClock clock;
  clock.update(0.0, all(0.3));
  clock.update(1.0, all(-0.2));  // extensor phase 1.0 - 1.6 s: 0.6 s
  clock.update(1.6, all(0.3));
  EXPECT_DOUBLE_EQ(clock.update(2.0, all(-0.2))[0], 0.0);  // the next one begins
  EXPECT_NEAR(clock.update(2.15, all(-0.5))[0], 0.25, 1e-12);
  EXPECT_NEAR(clock.update(2.3, all(-0.5))[0], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(clock.update(2.7, all(-0.1))[0], 1.0);  // longer than the last: held at 1
  EXPECT_DOUBLE_EQ(clock.update(2.8, all(0.1))[0], 1.0);   // flexor phase: 1
  // The 0.8 s phase just timed is the new reference.
  clock.update(3.0, all(-0.1));
  EXPECT_NEAR(clock.update(3.2, all(-0.4))[0], 0.25, 1e-12);
}

TEST(RgPhaseClock, LegsAreIndependent) {
  RgPhaseClock clock;
  clock.update(0.0, {0.1, -0.1, 0.1, 0.1});
  clock.update(0.5, {-0.1, 0.1, 0.1, 0.1});  // LF enters its extensor phase, RF leaves its own
  clock.update(1.0, {0.1, 0.1, 0.1, 0.1});   // LF's phase: 0.5 s
  const auto& p = clock.update(1.25, {-0.1, -0.1, 0.1, 0.1});
  EXPECT_NEAR(p[0], 0.0, 1e-12);  // LF just began again
  EXPECT_DOUBLE_EQ(p[1], 0.5);    // RF was never timed from its start
  clock.update(1.5, {-0.1, -0.1, 0.1, 0.1});
  EXPECT_NEAR(clock.progress()[0], 0.5, 1e-12);
}

// A stance law that begins in the flexor tail (the foot landed before the extensor phase): with
// restart the clock reads 0 from that onset and runs on from 0 at the downward crossing; held, it
// reads 1 (the set points fully retracted) until the crossing. Legs still in their stance law
// when the flexor phase begins (not yet swinging) keep 1 either way.
TEST(RgPhaseClock, EarlyStanceRestartsTheSweep) {
  const std::array<bool, kNumLegs> swing{false, false, false, false};
  const std::array<bool, kNumLegs> stance{true, true, true, true};
  for (bool restart : {false, true}) {
    RgPhaseClock clock{restart ? StanceSweepEarlyStance::restart
                               : StanceSweepEarlyStance::hold_end};
    clock.update(0.0, all(0.3), stance);
    clock.update(1.0, all(-0.2), stance);  // extensor phase 1.0 - 1.6 s: 0.6 s
    // The flexor phase begins with the leg still in its stance law: 1 either way.
    EXPECT_DOUBLE_EQ(clock.update(1.6, all(0.3), stance)[0], 1.0);
    clock.update(1.65, all(0.3), swing);  // it swings
    // It lands at 1.9 s, 0.1 s before its extensor phase.
    EXPECT_DOUBLE_EQ(clock.update(1.9, all(0.1), stance)[0], restart ? 0.0 : 1.0);
    EXPECT_DOUBLE_EQ(clock.update(1.95, all(0.05), stance)[0], restart ? 0.0 : 1.0);
    // The extensor phase begins at 2.0 s: 0 in both, then time over the 0.6 s reference.
    EXPECT_DOUBLE_EQ(clock.update(2.0, all(-0.1), stance)[0], 0.0);
    EXPECT_NEAR(clock.update(2.15, all(-0.4), stance)[0], 0.25, 1e-12);
    // The next flexor phase, again in the stance law from the extensor phase: 1.
    EXPECT_DOUBLE_EQ(clock.update(2.6, all(0.2), stance)[0], 1.0);
  }
}

// Swing progress: 0 until one whole flexor phase is timed and through every extensor phase; in a
// flexor phase, the time since its upward crossing over the previous flexor phase's length.
TEST(RgPhaseClock, SwingProgressIsTimeOverThePreviousFlexorPhase) {
  RgPhaseClock clock;
  clock.update(0.0, all(-0.3));
  clock.update(1.0, all(0.2));                            // flexor phase 1.0 - 1.4 s: 0.4 s
  EXPECT_DOUBLE_EQ(clock.update(1.2, all(0.5))[0], 0.5);  // (stance progress: untimed)
  EXPECT_DOUBLE_EQ(clock.swing_progress()[0], 0.0);       // no flexor length yet
  clock.update(1.4, all(-0.2));
  EXPECT_DOUBLE_EQ(clock.swing_progress()[0], 0.0);  // extensor phase
  clock.update(2.0, all(0.1));                       // the next flexor phase begins
  EXPECT_DOUBLE_EQ(clock.swing_progress()[0], 0.0);
  clock.update(2.1, all(0.6));
  EXPECT_NEAR(clock.swing_progress()[0], 0.25, 1e-12);
  clock.update(2.3, all(0.2));
  EXPECT_NEAR(clock.swing_progress()[0], 0.75, 1e-12);
  clock.update(2.5, all(0.1));
  EXPECT_DOUBLE_EQ(clock.swing_progress()[0], 1.0);  // longer than the last: held at 1
  clock.update(2.6, all(-0.1));                      // 0.6 s: the new reference
  EXPECT_DOUBLE_EQ(clock.swing_progress()[0], 0.0);
  clock.update(3.0, all(0.1));
  clock.update(3.3, all(0.1));
  EXPECT_NEAR(clock.swing_progress()[0], 0.5, 1e-12);
  clock.reset();
  EXPECT_DOUBLE_EQ(clock.swing_progress()[0], 0.0);
}

TEST(RgPhaseClock, ResetForgetsTheTimedLength) {
  RgPhaseClock clock;
  clock.update(0.0, all(0.1));
  clock.update(0.1, all(-0.1));
  clock.update(0.5, all(0.1));
  clock.reset();
  clock.update(1.0, all(0.1));
  EXPECT_DOUBLE_EQ(clock.update(1.1, all(-0.1))[0], 0.5);
}

}  // namespace
}  // namespace felis::reflex
