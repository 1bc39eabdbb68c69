#include "engine/sim/gait_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::sim {
namespace {

constexpr int kLF = 0, kRF = 1, kLH = 2, kRH = 3;

// 80 samples, 10 ms apart (t = 0 ... 0.79 s), every leg in stance with its toe 0.01 m up unless a
// test sets otherwise.
struct Record {
  std::vector<double> time;
  std::array<std::vector<double>, 4> stance, toe;
  Record() {
    for (int i = 0; i < 80; ++i) time.push_back(i * 0.01);
    for (int leg = 0; leg < 4; ++leg) {
      stance[leg].assign(80, 1.0);
      toe[leg].assign(80, 0.01);
    }
  }
  void swing(int leg, int first, int last) {  // samples first..last (inclusive) in swing
    for (int i = first; i <= last; ++i) stance[leg][i] = 0.0;
  }
};

TEST(GaitMeasures, SwingsOfAtLeastMinSwingTheirClearanceAndShortLiftoffs) {
  Record r;
  // LF: swing at samples 10-29 (lift-off t = 0.10, touch-down at sample 30, t = 0.30: 0.20 s),
  // toe peak 0.05 at sample 20, touch-down toe 0.012 -> clearance 0.038.
  r.swing(kLF, 10, 29);
  r.toe[kLF][20] = 0.05;
  r.toe[kLF][30] = 0.012;
  // A hop at samples 40-42 (0.40 -> 0.43: 0.03 s < 0.06): a short lift-off, its high toe ignored.
  r.swing(kLF, 40, 42);
  r.toe[kLF][41] = 0.2;
  // Swing 50-59 (0.50 -> 0.60: 0.10 s), peak 0.03 at sample 55, touch-down toe 0.01 -> 0.02.
  r.swing(kLF, 50, 59);
  r.toe[kLF][55] = 0.03;
  // Swing from sample 70 to the end: never touches down, counts as nothing.
  r.swing(kLF, 70, 79);
  r.toe[kLF][75] = 0.5;
  // LH starts in swing (no lift-off seen) and touches down at sample 5: not a swing.
  r.swing(kLH, 0, 4);
  // RH: 0.05 s (samples 10-14, short) and 0.07 s (samples 30-36, touch-down 0.37), peak 0.04 at
  // sample 33 and touch-down toe 0.01 -> clearance 0.03.
  r.swing(kRH, 10, 14);
  r.swing(kRH, 30, 36);
  r.toe[kRH][33] = 0.04;
  // RF stands throughout.

  const SwingMeasures m = swing_measures(r.time, r.stance, r.toe, 0.06);
  EXPECT_NEAR(m.swing_duration[kLF], (0.20 + 0.10) / 2, 1e-12);
  EXPECT_NEAR(m.foot_clearance[kLF], (0.038 + 0.02) / 2, 1e-12);
  EXPECT_EQ(m.short_liftoffs[kLF], 1);
  EXPECT_EQ(m.swing_duration[kRF], 0.0);
  EXPECT_EQ(m.foot_clearance[kRF], 0.0);
  EXPECT_EQ(m.short_liftoffs[kRF], 0);
  EXPECT_EQ(m.swing_duration[kLH], 0.0);
  EXPECT_EQ(m.short_liftoffs[kLH], 0);
  EXPECT_NEAR(m.swing_duration[kRH], 0.07, 1e-12);
  EXPECT_NEAR(m.foot_clearance[kRH], 0.03, 1e-12);
  EXPECT_EQ(m.short_liftoffs[kRH], 1);

  // With no minimum the hop is a swing too: LF's mean of 0.20, 0.03, 0.10 s, and clearance
  // (0.038 + (0.2 - 0.01) + 0.02) / 3.
  const SwingMeasures all = swing_measures(r.time, r.stance, r.toe, 0.0);
  EXPECT_NEAR(all.swing_duration[kLF], 0.11, 1e-12);
  EXPECT_NEAR(all.foot_clearance[kLF], (0.038 + 0.19 + 0.02) / 3, 1e-12);
  EXPECT_EQ(all.short_liftoffs[kLF], 0);
}

TEST(GaitMeasures, PhaseErrorMaxIsTheWorstLegOnTheCircle) {
  GaitMetrics g;
  g.strides = 3;
  g.phase_offset = {0.30, 0.70, 0.0, 0.95};
  const std::array<double, 4> walk{0.25, 0.75, 0.0, 0.5};
  // LF 0.05, RF 0.05, RH 0.45 cycles off.
  EXPECT_NEAR(phase_error_max(g, walk), 0.45, 1e-12);
  // Across the wrap: LF at 0.98 vs 0.02 is 0.04 off; RF 0.1 vs 0; RH 0.52 vs 0.5 is 0.02.
  g.phase_offset = {0.98, 0.1, 0.0, 0.52};
  EXPECT_NEAR(phase_error_max(g, {0.02, 0.0, 0.0, 0.5}), 0.1, 1e-12);
  g.strides = 0;
  EXPECT_EQ(phase_error_max(g, walk), 0.5);
}

TEST(GaitMeasures, CostOfTransportIsEffortOverWeightTimesDistance) {
  // sum S^2 dt = (2 + 2 + 4 + 0) x 0.005 = 0.04; m g d = 4 x 10 x 0.5 = 20 -> 0.002.
  const std::vector<double> effort{2, 2, 4, 0};
  EXPECT_NEAR(cost_of_transport(effort, 0.005, {1.0, 1.2, 1.3, 1.5}, 4.0, 10.0), 0.002, 1e-15);
  // Backwards by 0.1 m: d is the 0.01 m floor -> 0.04 / (4 x 10 x 0.01) = 0.1.
  EXPECT_NEAR(cost_of_transport(effort, 0.005, {1.0, 0.95, 0.9, 0.9}, 4.0, 10.0), 0.1, 1e-15);
  EXPECT_EQ(cost_of_transport({}, 0.005, {}, 4.0, 10.0), 0.0);
}

TEST(GaitMeasures, SpeedFluctuationIsRmsAboutTheMean) {
  EXPECT_NEAR(speed_fluctuation({1, 3, 1, 3}, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(speed_fluctuation({1, 3, 1, 3}, 0.0), std::sqrt(5.0), 1e-15);  // (1+9+1+9)/4
  EXPECT_EQ(speed_fluctuation({}, 0.0), 0.0);
}

TEST(GaitMeasures, PitchFluctuationIsRmsAboutTheSeriesOwnMean) {
  // Mean -0.1: deviations -0.1, +0.1, -0.1, +0.1 -> rms 0.1, whatever the mean attitude.
  EXPECT_NEAR(pitch_fluctuation({-0.2, 0.0, -0.2, 0.0}), 0.1, 1e-15);
  // Mean 1: deviations -1, -1, 2 -> sqrt((1 + 1 + 4) / 3) = sqrt(2).
  EXPECT_NEAR(pitch_fluctuation({0.0, 0.0, 3.0}), std::sqrt(2.0), 1e-15);
  EXPECT_EQ(pitch_fluctuation({0.3, 0.3}), 0.0);  // a steady tilt does not rock
  EXPECT_EQ(pitch_fluctuation({}), 0.0);
}

TEST(GaitMeasures, ForwardWindowFractionCountsWholeWindowsWithPositiveMeanSpeed) {
  // 21 samples 10 ms apart from t = 2 s: four whole 50 ms windows of 5 samples; the last sample
  // (t = 2.2) starts a fifth window that the series does not fill and is left out.
  std::vector<double> t;
  for (int i = 0; i <= 20; ++i) t.push_back(2.0 + i * 0.01);
  const std::vector<double> v{1,   1,  1,  1,  1,   // mean 1: forward
                              1,   1,  -3, -3, -3,  // mean -1.4: back
                              -1,  -1, -1, -1, 5,   // mean 0.2: forward
                              0,   0,  0,  0,  0,   // mean 0: not forward
                              -100};                // the partial window: ignored
  EXPECT_NEAR(forward_window_fraction(t, v, 0.05), 0.5, 1e-15);
  // One 100 ms window: the mean of samples 0-9 is (5 + 2 - 9) / 10 < 0; the other: > 0.
  EXPECT_NEAR(forward_window_fraction(t, v, 0.1), 0.5, 1e-15);
  // Shorter than one window: nothing to count.
  EXPECT_EQ(forward_window_fraction({2.0, 2.01}, {1, 1}, 0.05), 0.0);
}

}  // namespace
}  // namespace felis::sim
