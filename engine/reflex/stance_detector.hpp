// Stance/swing detection per leg from its own foot's normal ground force, with hysteresis:
// a leg in swing enters stance when the force rises above F_on; a leg in stance returns to swing
// when the force falls below F_off < F_on. Forces between the two keep the current phase, so
// contact chatter at touch-down does not toggle the reflex laws. Deterministic, no timing.
#pragma once

#include <array>

#include "engine/reflex/controller_params.hpp"

namespace felis::reflex {

class StanceDetector {
 public:
  // Thresholds in N; requires 0 <= off_newton < on_newton (throws std::invalid_argument).
  StanceDetector(double on_newton, double off_newton, bool initially_in_stance = false);

  // Feeds one sample of the normal force [N]; returns whether the leg is now in stance.
  bool update(double normal_force_newton);
  bool in_stance() const { return in_stance_; }
  void reset(bool in_stance = false) { in_stance_ = in_stance; }

  double on_threshold() const { return on_newton_; }    // [N]
  double off_threshold() const { return off_newton_; }  // [N]

 private:
  double on_newton_;
  double off_newton_;
  bool in_stance_;
};

// A threshold from ControllerParams (stance_F_on / stance_F_off) converted to newtons.
double stance_threshold_newton(double value, ThresholdUnit unit, double body_weight_newton);

// One detector per leg (LF, RF, LH, RH), thresholds from params.stance_F_on / stance_F_off in
// params.options.stance_threshold_unit (default: fractions of body weight, 0.05 on, 0.02 off).
class LegStanceDetectors {
 public:
  LegStanceDetectors(const ControllerParams& params, double body_weight_newton);
  // Feeds one sample of the four normal forces [N]; returns the four stance flags.
  const std::array<bool, 4>& update(const std::array<double, 4>& normal_force_newton);
  const std::array<bool, 4>& stance() const { return stance_; }
  void reset(const std::array<bool, 4>& stance = {false, false, false, false});

 private:
  std::array<StanceDetector, 4> detectors_;
  std::array<bool, 4> stance_{};
};

}  // namespace felis::reflex
