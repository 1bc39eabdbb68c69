#include "engine/neural/gait_presets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/neural/phase_analysis.hpp"
#include "engine/neural/rhythm_generator.hpp"

namespace felis::neural {
namespace {

constexpr std::array<GaitPattern, 4> kAllGaits{GaitPattern::walk, GaitPattern::trot,
                                               GaitPattern::pace, GaitPattern::bound};

// Lags behind LH measured from upward zero crossings of each leg's output after t_settle.
std::array<PhaseOffsetStatistics, kNumLegs> measured_lags(const RhythmNetworkSpec& spec, double dt,
                                                          double duration, double t_settle) {
  RhythmGenerator rg(spec);
  std::vector<double> t;
  std::array<std::vector<double>, kNumLegs> y;
  const auto steps = static_cast<long>(std::lround(duration / dt));
  for (long k = 0; k < steps; ++k) {
    rg.step(dt);
    t.push_back(rg.time());
    for (int leg = 0; leg < kNumLegs; ++leg) y[leg].push_back(rg.output(leg));
  }
  const std::vector<double> reference = upward_crossing_times(t, y[kLegLH]);
  std::array<PhaseOffsetStatistics, kNumLegs> lags;
  for (int leg = 0; leg < kNumLegs; ++leg)
    lags[leg] = phase_offset(reference, upward_crossing_times(t, y[leg]), t_settle);
  return lags;
}

void expect_gait(GaitPattern gait, const RhythmNetworkSpec& spec, double dt, const char* label) {
  const std::array<double, kNumLegs> target = gait_phase_lags(gait);
  const auto lags = measured_lags(spec, dt, 40.0, 20.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ASSERT_GE(lags[leg].count, 5) << gait_name(gait) << " " << label;
    EXPECT_LT(std::fabs(phase_difference(lags[leg].mean, target[leg])), 0.05)
        << gait_name(gait) << " " << label << " " << kLegNames[leg] << " measured "
        << lags[leg].mean << " target " << target[leg];
    // Every cycle after settling, not only on average.
    EXPECT_LT(std::fabs(phase_difference(lags[leg].mean, target[leg])) + lags[leg].max_deviation,
              0.05)
        << gait_name(gait) << " " << label << " " << kLegNames[leg];
  }
}

TEST(GaitPresets, TargetLagsMatchTheGaitDefinitions) {
  // Reference section 3, relative to LH; order LF, RF, LH, RH.
  EXPECT_EQ(gait_phase_lags(GaitPattern::walk), (std::array<double, 4>{0.25, 0.75, 0.0, 0.5}));
  EXPECT_EQ(gait_phase_lags(GaitPattern::trot), (std::array<double, 4>{0.5, 0.0, 0.0, 0.5}));
  EXPECT_EQ(gait_phase_lags(GaitPattern::pace), (std::array<double, 4>{0.0, 0.5, 0.0, 0.5}));
  EXPECT_EQ(gait_phase_lags(GaitPattern::bound), (std::array<double, 4>{0.5, 0.5, 0.0, 0.0}));
  for (const GaitPattern g : kAllGaits) EXPECT_EQ(gait_from_name(gait_name(g)), g);
  EXPECT_FALSE(gait_from_name("gallop").has_value());
}

TEST(GaitPresets, WalkCouplingIsInhibitionPlusDirectedExcitatoryRing) {
  const LegCouplingMatrix w = gait_coupling(GaitPattern::walk, 0.2);
  // Ring LH -> LF -> RH -> RF -> LH: the successor's row has +g in the predecessor's column.
  EXPECT_DOUBLE_EQ(w[kLegLF][kLegLH], 0.2);
  EXPECT_DOUBLE_EQ(w[kLegRH][kLegLF], 0.2);
  EXPECT_DOUBLE_EQ(w[kLegRF][kLegRH], 0.2);
  EXPECT_DOUBLE_EQ(w[kLegLH][kLegRF], 0.2);
  EXPECT_DOUBLE_EQ(w[kLegLH][kLegLF], -0.2);  // reverse direction inhibits
  EXPECT_DOUBLE_EQ(w[kLegLH][kLegRH], -0.2);
}

TEST(GaitPresets, EveryGaitHoldsItsLagsFromThePresetStartAtOneAndFiveMs) {
  for (const GaitPattern gait : kAllGaits) {
    const RhythmNetworkSpec spec = gait_network_spec(gait);
    expect_gait(gait, spec, 0.001, "dt 1 ms");
    expect_gait(gait, spec, 0.005, "dt 5 ms");
  }
}

TEST(GaitPresets, EveryGaitIsReachedFromDisplacedStarts) {
  // Fixed, deterministic starts far from every target (including the generic default start).
  const std::array<std::array<double, kNumLegs>, 4> starts{{{0.10, 0.60, 0.0, 0.35},
                                                            {0.45, 0.15, 0.0, 0.80},
                                                            {0.90, 0.30, 0.0, 0.55},
                                                            {0.05, 0.40, 0.0, 0.20}}};
  for (const GaitPattern gait : kAllGaits) {
    for (const auto& start : starts) {
      RhythmNetworkSpec spec = gait_network_spec(gait);
      spec.initial_phase_lag = start;
      expect_gait(gait, spec, 0.005, "displaced start");
    }
  }
}

TEST(GaitPresets, TimeScaleSetsTheNetworkPeriodExactly) {
  RhythmNetworkSpec spec = gait_network_spec(GaitPattern::walk);
  const double period = settled_network_period(spec);
  EXPECT_GT(period, 0.5);
  const double target = 0.9;
  spec.time_scale = time_scale_for_period(spec, target);
  EXPECT_NEAR(spec.time_scale, period / target, 1e-12);
  EXPECT_NEAR(settled_network_period(spec), target, 2e-3 * target);
}

}  // namespace
}  // namespace felis::neural
