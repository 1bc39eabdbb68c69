#include "engine/neural/phase_shaping.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/neural/gait_presets.hpp"
#include "engine/neural/rhythm_generator.hpp"

namespace felis::neural {
namespace {

// Measured here by counting, independently of settled_extensor_fraction's crossing arithmetic:
// LH's samples with y_f - y_e <= 0 (extensor phase) over a whole number of cycles after 20 s.
struct CountedCycle {
  double period = 0.0;             // s, mean interval between upward zero crossings
  double extensor_fraction = 0.0;  // samples in the extensor phase / samples
};

CountedCycle count_cycle(const RhythmNetworkSpec& spec) {
  RhythmGenerator rg(spec);
  const double dt = 0.0005;
  for (int k = 0; k < 40000; ++k) rg.step(dt);  // 20 s
  // From one upward crossing of LH's output to the 12th after it.
  double previous = rg.output(kLegLH);
  int crossings = 0;
  long samples = 0, extensor = 0;
  double first = 0.0, last = 0.0;
  while (crossings < 13) {
    rg.step(dt);
    const double now = rg.output(kLegLH);
    if (previous <= 0.0 && now > 0.0) {
      ++crossings;
      (crossings == 1 ? first : last) = rg.time();
    }
    if (crossings >= 1 && crossings < 13) {
      ++samples;
      if (now <= 0.0) ++extensor;
    }
    previous = now;
  }
  return {(last - first) / 12.0, static_cast<double>(extensor) / static_cast<double>(samples)};
}

TEST(PhaseShaping, SymmetricHalfCentreSpendsHalfTheCycleInEachPhase) {
  // With beta = 0 the flexor and extensor equations are the same equation with the two neurons
  // swapped, so each phase is exactly half a cycle.
  const RhythmNetworkSpec spec = gait_network_spec(GaitPattern::walk);
  EXPECT_NEAR(count_cycle(spec).extensor_fraction, 0.5, 2e-3);
  EXPECT_NEAR(settled_extensor_fraction(spec), 0.5, 1e-3);
  EXPECT_EQ(extensor_bias_for_fraction(spec, 0.5), 0.0);
}

TEST(PhaseShaping, ExtensorBiasLengthensTheStancePhase) {
  RhythmNetworkSpec spec = gait_network_spec(GaitPattern::trot);
  spec.extensor_bias = 0.2;
  EXPECT_GT(count_cycle(spec).extensor_fraction, 0.55);
  spec.extensor_bias = -0.2;  // the mirror image: flexor and extensor swap roles
  EXPECT_LT(count_cycle(spec).extensor_fraction, 0.45);
}

// The asked fraction and period come back from the RG alone, whatever the gait.
void expect_shaped(GaitPattern gait, double fraction, double period) {
  RhythmNetworkSpec spec = gait_network_spec(gait);
  spec.extensor_bias = extensor_bias_for_fraction(spec, fraction);
  spec.time_scale = time_scale_for_period(spec, period);
  const CountedCycle cycle = count_cycle(spec);
  EXPECT_NEAR(cycle.period, period, 2e-3 * period) << gait_name(gait);
  EXPECT_NEAR(cycle.extensor_fraction, fraction, 4e-3) << gait_name(gait);
}

TEST(PhaseShaping, StanceFractionAndPeriodAsAsked) {
  expect_shaped(GaitPattern::walk, 0.65, 1.07);
  expect_shaped(GaitPattern::trot, 0.6, 0.66);
  expect_shaped(GaitPattern::walk, 0.4, 0.8);
}

TEST(PhaseShaping, RefusesFractionsOutOfReach) {
  const RhythmNetworkSpec spec = gait_network_spec(GaitPattern::walk);
  EXPECT_THROW(extensor_bias_for_fraction(spec, 1.0), std::invalid_argument);
  EXPECT_THROW(extensor_bias_for_fraction(spec, 0.0), std::invalid_argument);
  EXPECT_THROW(extensor_bias_for_fraction(spec, 0.995), std::runtime_error);
}

TEST(PhaseShaping, RejectsABiasOfOneOrMore) {
  RhythmNetworkSpec spec = gait_network_spec(GaitPattern::walk);
  spec.extensor_bias = 1.0;
  EXPECT_THROW(RhythmGenerator{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace felis::neural
