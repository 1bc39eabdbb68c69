#include "engine/sim/gait_metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace felis::sim {
namespace {

// Synthetic square-wave stance: period 0.8 s, duty 0.6, legs lagging LH by the given cycles.
GaitMetrics synthetic(const std::array<double, 4>& lag, double period, double duty, double from) {
  std::vector<double> t;
  std::array<std::vector<double>, 4> stance;
  for (int i = 0; i <= 8000; ++i) {
    const double time = i * 0.001;
    t.push_back(time);
    for (int leg = 0; leg < 4; ++leg) {
      double phase = std::fmod(time / period - lag[leg] + 10.0, 1.0);
      stance[leg].push_back(phase < duty ? 1.0 : 0.0);
    }
  }
  return gait_metrics(t, stance, from);
}

TEST(GaitMetrics, LateralSequenceWalk) {
  // LF 0.25, RF 0.75, LH 0, RH 0.5 cycles after LH.
  const GaitMetrics m = synthetic({0.25, 0.75, 0.0, 0.5}, 0.8, 0.6, 0.8);  // 9 whole periods
  EXPECT_NEAR(m.stride_frequency, 1.25, 1e-3);
  EXPECT_NEAR(m.phase_offset[0], 0.25, 2e-3);
  EXPECT_NEAR(m.phase_offset[1], 0.75, 2e-3);
  EXPECT_NEAR(m.phase_offset[3], 0.5, 2e-3);
  for (double d : m.duty_factor) EXPECT_NEAR(d, 0.6, 2e-3);
}

TEST(GaitMetrics, TrotWrapsPhaseNearZero) {
  const GaitMetrics m = synthetic({0.5, 0.99, 0.0, 0.5}, 0.5, 0.5, 1.0);
  EXPECT_NEAR(m.stride_frequency, 2.0, 1e-2);
  // RF lags by 0.99 cycle: it touches down just before LH; reported near 1, never 1 itself.
  EXPECT_NEAR(m.phase_offset[1], 0.99, 3e-3);
  EXPECT_LT(m.phase_offset[1], 1.0);
  EXPECT_NEAR(m.phase_offset[0], 0.5, 3e-3);
}

TEST(GaitMetrics, StandingHasNoStrides) {
  std::vector<double> t{0, 1, 2, 3};
  std::array<std::vector<double>, 4> stance;
  for (auto& s : stance) s = {1, 1, 1, 1};
  const GaitMetrics m = gait_metrics(t, stance, 0.0);
  EXPECT_EQ(m.strides, 0);
  EXPECT_EQ(m.stride_frequency, 0.0);
  for (double d : m.duty_factor) EXPECT_EQ(d, 1.0);
}

// The synthetic walk with 5 ms dropouts in the middle of every stance (touch-down chatter).
TEST(GaitMetrics, ChatterIsNotAStrideWithMinSwing) {
  std::vector<double> t;
  std::array<std::vector<double>, 4> stance;
  const std::array<double, 4> lag{0.25, 0.75, 0.0, 0.5};
  for (int i = 0; i <= 8000; ++i) {
    const double time = i * 0.001;
    t.push_back(time);
    for (int leg = 0; leg < 4; ++leg) {
      const double phase = std::fmod(time / 0.8 - lag[leg] + 10.0, 1.0);
      const bool dropout = phase > 0.3 && phase < 0.3 + 0.005 / 0.8;
      stance[leg].push_back(phase < 0.6 && !dropout ? 1.0 : 0.0);
    }
  }
  const GaitMetrics with = gait_metrics(t, stance, 0.8, 0.04);
  EXPECT_NEAR(with.stride_frequency, 1.25, 1e-3);  // the 0.8 s period, as without chatter
  EXPECT_NEAR(with.phase_offset[0], 0.25, 2e-3);
  EXPECT_NEAR(with.phase_offset[1], 0.75, 2e-3);
  EXPECT_NEAR(with.phase_offset[3], 0.5, 2e-3);
  // LH touches down at 0.8 k s, k = 1..10: 9 strides.
  EXPECT_EQ(with.strides, 9);
  // Counting every 0 -> 1 transition adds the 9 dropouts ends at 0.8 k + 0.245 s (k = 1..9):
  // 19 touch-downs, 18 intervals.
  const GaitMetrics without = gait_metrics(t, stance, 0.8, 0.0);
  EXPECT_EQ(without.strides, 18);
}

// A swing of exactly min_swing counts, also when the sample times' round-off makes it a hair short
// (2.56 - 2.5 computed from sums of 1 ms steps); a swing one 5 ms sample shorter does not.
TEST(GaitMetrics, SwingOfExactlyMinSwingCounts) {
  std::vector<double> t;
  std::array<std::vector<double>, 4> stance;
  // LH: stance, swing from 0.5 s, touch-down a hair before 0.56 s; stance, swing from 1.5 s,
  // touch-down 55 ms later; stance, swing from 2.5 s, down a hair before 2.56 s. The other legs
  // stand.
  const double hair = 1e-12;
  const std::vector<std::pair<double, double>> swings{
      {0.5, 0.56 - hair}, {1.5, 1.555}, {2.5, 2.56 - hair}};
  for (double time = 0.0; time < 3.0; time += 0.0025) t.push_back(time);
  for (const auto& [up, down] : swings) {
    t.push_back(up);
    t.push_back(down);
  }
  std::sort(t.begin(), t.end());
  for (double time : t) {
    bool swing = false;
    for (const auto& [up, down] : swings) swing = swing || (time >= up && time < down);
    for (int leg = 0; leg < 4; ++leg) stance[leg].push_back(leg == 2 && swing ? 0.0 : 1.0);
  }
  ASSERT_LT((0.56 - hair) - 0.5, 0.06);
  const GaitMetrics m = gait_metrics(t, stance, 0.0, 0.06);
  // Touch-downs at 0.56 and 2.56 s (not 1.555): one stride of 2 s.
  EXPECT_EQ(m.strides, 1);
  EXPECT_NEAR(m.stride_frequency, 0.5, 1e-9);
}

// Phase error against a pattern: circular distances, each at most half a cycle, summed over LF, RF
// and RH (by hand: walk measured 0.30 / 0.95 / 0.40 against 0.25 / 0.75 / 0.5).
TEST(FootfallPhaseError, SumsCircularDistancesOfTheThreeLegs) {
  GaitMetrics m;
  m.strides = 5;
  m.phase_offset = {0.30, 0.95, 0.0, 0.40};
  EXPECT_NEAR(footfall_phase_error(m, {0.25, 0.75, 0.0, 0.5}), 0.05 + 0.20 + 0.10, 1e-12);
  // Across the wrap: RF at 0.97 against a trot's 0 is 0.03 off, not 0.97.
  m.phase_offset = {0.5, 0.97, 0.0, 0.52};
  EXPECT_NEAR(footfall_phase_error(m, {0.5, 0.0, 0.0, 0.5}), 0.03 + 0.02, 1e-12);
  // A pace measured against a trot: both forelimbs half a cycle off.
  m.phase_offset = {0.0, 0.5, 0.0, 0.5};
  EXPECT_NEAR(footfall_phase_error(m, {0.5, 0.0, 0.0, 0.5}), 1.0, 1e-12);
}

TEST(FootfallPhaseError, NoStrideIsTheWorstCase) {
  GaitMetrics m;  // standing: no stride, phases 0
  EXPECT_DOUBLE_EQ(footfall_phase_error(m, {0.0, 0.0, 0.0, 0.0}), 1.5);
}

TEST(FootfallPhaseError, SyntheticWalkMatchesItsPattern) {
  const GaitMetrics m = synthetic({0.25, 0.75, 0.0, 0.5}, 0.8, 0.6, 0.8);
  EXPECT_LT(footfall_phase_error(m, {0.25, 0.75, 0.0, 0.5}), 6e-3);
  // The same footfalls read as a trot: LF 0.25, RF 0.25 and RH 0 off.
  EXPECT_NEAR(footfall_phase_error(m, {0.5, 0.0, 0.0, 0.5}), 0.25 + 0.25, 6e-3);
}

}  // namespace
}  // namespace felis::sim
