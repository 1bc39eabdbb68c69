#include "engine/reflex/stance_detector.hpp"

#include <stdexcept>

namespace felis::reflex {

StanceDetector::StanceDetector(double on_newton, double off_newton, bool initially_in_stance)
    : on_newton_(on_newton), off_newton_(off_newton), in_stance_(initially_in_stance) {
  if (!(off_newton >= 0.0 && off_newton < on_newton)) {
    throw std::invalid_argument("StanceDetector: need 0 <= F_off < F_on");
  }
}

bool StanceDetector::update(double normal_force_newton) {
  if (in_stance_) {
    if (normal_force_newton < off_newton_) in_stance_ = false;
  } else if (normal_force_newton > on_newton_) {
    in_stance_ = true;
  }
  return in_stance_;
}

double stance_threshold_newton(double value, ThresholdUnit unit, double body_weight_newton) {
  return unit == ThresholdUnit::newton ? value : value * body_weight_newton;
}

namespace {
StanceDetector make_detector(const ControllerParams& p, double body_weight_newton) {
  const ThresholdUnit unit = p.options.stance_threshold_unit;
  return StanceDetector(stance_threshold_newton(p.stance_F_on, unit, body_weight_newton),
                        stance_threshold_newton(p.stance_F_off, unit, body_weight_newton));
}
}  // namespace

LegStanceDetectors::LegStanceDetectors(const ControllerParams& params, double body_weight_newton)
    : detectors_{
          make_detector(params, body_weight_newton), make_detector(params, body_weight_newton),
          make_detector(params, body_weight_newton), make_detector(params, body_weight_newton)} {}

const std::array<bool, 4>& LegStanceDetectors::update(
    const std::array<double, 4>& normal_force_newton) {
  for (int leg = 0; leg < 4; ++leg) stance_[leg] = detectors_[leg].update(normal_force_newton[leg]);
  return stance_;
}

void LegStanceDetectors::reset(const std::array<bool, 4>& stance) {
  for (int leg = 0; leg < 4; ++leg) detectors_[leg].reset(stance[leg]);
  stance_ = stance;
}

}  // namespace felis::reflex
