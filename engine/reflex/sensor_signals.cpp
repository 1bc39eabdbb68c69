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

double stretch_term(double length, double offset, StretchRectification rectification) {
  const double stretch = length - offset;
  return rectification == StretchRectification::positive_part ? std::max(0.0, stretch) : stretch;
}

double clip_stimulation(double stimulation) {
  if (std::isnan(stimulation)) return kMinStimulation;
  return std::clamp(stimulation, kMinStimulation, kMaxStimulation);
}

}  // namespace felis::reflex
