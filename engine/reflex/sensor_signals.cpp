#include "engine/reflex/sensor_signals.hpp"

#include <algorithm>
#include <cmath>

namespace felis::reflex {

double force_signal(double normal_force_newton, double body_weight_newton, ForceMeasure measure) {
  switch (measure) {
    case ForceMeasure::newton:
      return normal_force_newton;
    case ForceMeasure::body_weight:
      return normal_force_newton / body_weight_newton;
    case ForceMeasure::leg_share:
      return normal_force_newton / (body_weight_newton / 4.0);
  }
  return normal_force_newton;
}

double length_signal(double fibre_length, double optimal_length, LengthMeasure measure) {
  switch (measure) {
    case LengthMeasure::absolute:
      return fibre_length;
    case LengthMeasure::deviation:
      return fibre_length - optimal_length;
    case LengthMeasure::normalised_deviation:
      return fibre_length / optimal_length - 1.0;
  }
  return fibre_length;
}

double stance_length_signal(double fibre_length, double optimal_length, double standing_length,
                            const InterpretationOptions& options) {
  if (options.stretch_reference == StretchReference::optimal)
    return length_signal(fibre_length, optimal_length, options.length_measure);
  switch (options.length_measure) {
    case LengthMeasure::deviation:
      return fibre_length - standing_length;
    case LengthMeasure::normalised_deviation:
      return (fibre_length - standing_length) / optimal_length;
    case LengthMeasure::absolute:
      break;
  }
  return fibre_length;
}

double stretch_term(double length, double offset, StretchRectification rectification) {
  const double stretch = length - offset;
  return rectification == StretchRectification::positive_part ? std::max(0.0, stretch) : stretch;
}

double clip_stimulation(double stimulation) {
  if (std::isnan(stimulation)) return kMinStimulation;
  return std::clamp(stimulation, kMinStimulation, kMaxStimulation);
}

double stance_posture_feedback(double fibre_length, double optimal_length, double fibre_velocity,
                               bool proximal, double lambda, const ControllerParams& p) {
  const double gain_length = proximal ? p.G_stance_Lp : p.G_stance_L;
  const double gain_velocity = proximal ? p.G_stance_Vp : p.G_stance_V;
  if (gain_length == 0.0 && gain_velocity == 0.0) return 0.0;
  return gain_length * (fibre_length / optimal_length - 1.0 - lambda) +
         gain_velocity * fibre_velocity / optimal_length;
}

double swing_set_point_feedback(double fibre_length, double optimal_length, double fibre_velocity,
                                double lambda, const ControllerParams& p) {
  return p.G_swing_L * (fibre_length / optimal_length - 1.0 - lambda) +
         p.G_swing_V * fibre_velocity / optimal_length;
}

double swing_posture_feedback(double fibre_length, double optimal_length, double fibre_velocity,
                              const std::array<double, 2>& Y, double Y_m, double lambda,
                              const ControllerParams& p) {
  if (p.G_swing_L == 0.0 && p.G_swing_V == 0.0) return 0.0;
  if (p.options.swing_posture == SwingPosture::gated) {
    const double gate = 1.0 - std::max(Y[0], Y[1]);
    return gate * swing_set_point_feedback(fibre_length, optimal_length, fibre_velocity, 0.0, p);
  }
  const double shift = p.options.swing_posture == SwingPosture::held ? lambda : lambda * Y_m;
  return swing_set_point_feedback(fibre_length, optimal_length, fibre_velocity, shift, p);
}

}  // namespace felis::reflex
