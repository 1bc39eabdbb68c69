#include "engine/reflex/sensor_signals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace felis::reflex {
namespace {

TEST(SensorSignals, ForceMeasures) {
  // A 4 kg cat: W = 4 * 9.81 = 39.24 N; a foot carrying 9.81 N.
  const double W = 39.24;
  EXPECT_DOUBLE_EQ(force_signal(9.81, W, ForceMeasure::newton), 9.81);
  EXPECT_NEAR(force_signal(9.81, W, ForceMeasure::body_weight), 0.25, 1e-12);
  EXPECT_NEAR(force_signal(9.81, W, ForceMeasure::leg_share), 1.0, 1e-12);
}

TEST(SensorSignals, LengthMeasures) {
  EXPECT_DOUBLE_EQ(length_signal(0.033, 0.030, LengthMeasure::absolute), 0.033);
  EXPECT_NEAR(length_signal(0.033, 0.030, LengthMeasure::deviation), 0.003, 1e-15);
  EXPECT_NEAR(length_signal(0.033, 0.030, LengthMeasure::normalised_deviation), 0.1, 1e-12);
}

TEST(SensorSignals, StretchRectification) {
  EXPECT_NEAR(stretch_term(0.001, 0.003, StretchRectification::none), -0.002, 1e-15);
  EXPECT_DOUBLE_EQ(stretch_term(0.001, 0.003, StretchRectification::positive_part), 0.0);
  EXPECT_NEAR(stretch_term(0.004, 0.003, StretchRectification::positive_part), 0.001, 1e-15);
}

TEST(SensorSignals, CombinationRules) {
  EXPECT_DOUBLE_EQ(combine_stretch_force(0.5, 0.4, StretchForceCombination::product), 0.2);
  EXPECT_DOUBLE_EQ(combine_stretch_force(0.5, 0.4, StretchForceCombination::sum), 0.9);
  EXPECT_DOUBLE_EQ(combine_interlimb_forces(0.5, 0.4, InterlimbForceCombination::product), 0.2);
  EXPECT_DOUBLE_EQ(combine_interlimb_forces(0.5, 0.4, InterlimbForceCombination::sum), 0.9);
}

TEST(SensorSignals, ClipStimulation) {
  EXPECT_DOUBLE_EQ(clip_stimulation(-3.0), 0.01);
  EXPECT_DOUBLE_EQ(clip_stimulation(0.005), 0.01);
  EXPECT_DOUBLE_EQ(clip_stimulation(0.5), 0.5);
  EXPECT_DOUBLE_EQ(clip_stimulation(7.0), 1.0);
  EXPECT_DOUBLE_EQ(clip_stimulation(std::nan("")), 0.01);
  EXPECT_DOUBLE_EQ(pf_signal({0.3, 0.7}, PfSource::Y1), 0.3);
  EXPECT_DOUBLE_EQ(pf_signal({0.3, 0.7}, PfSource::Y2), 0.7);
}

TEST(SensorSignals, StanceLengthFromTheStandingPosture) {
  InterpretationOptions o;
  // optimal: the plain length signal, l_CE - l_opt.
  EXPECT_DOUBLE_EQ(stance_length_signal(0.0415, 0.040, 0.0395, o), 0.0415 - 0.040);
  o.stretch_reference = StretchReference::standing;
  EXPECT_NEAR(stance_length_signal(0.0415, 0.040, 0.0395, o), 0.002, 1e-15);
  o.length_measure = LengthMeasure::normalised_deviation;  // (0.0415 - 0.0395) / 0.040
  EXPECT_NEAR(stance_length_signal(0.0415, 0.040, 0.0395, o), 0.05, 1e-13);
}

TEST(SensorSignals, StandingReferenceNeedsALengthDeviation) {
  ControllerParams p;
  p.options.stretch_reference = StretchReference::standing;
  EXPECT_NO_THROW(validate(p));
  p.options.length_measure = LengthMeasure::absolute;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace felis::reflex
