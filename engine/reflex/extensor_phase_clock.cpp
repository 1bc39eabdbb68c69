#include "engine/reflex/extensor_phase_clock.hpp"

#include <algorithm>

namespace felis::reflex {

const std::array<double, kNumLegs>& ExtensorPhaseClock::update(
    double t, const std::array<double, kNumLegs>& rg) {
  static const std::array<bool, kNumLegs> kAllStance{true, true, true, true};
  return update(t, rg, kAllStance);
}

const std::array<double, kNumLegs>& ExtensorPhaseClock::update(
    double t, const std::array<double, kNumLegs>& rg,
    const std::array<bool, kNumLegs>& stance_law) {
  for (int i = 0; i < kNumLegs; ++i) {
    Leg& leg = legs_[i];
    const bool extensor = rg[i] <= 0.0;
    if (leg.seen && extensor && !leg.extensor) {  // downward crossing: the extensor phase begins
      leg.started = t;
      leg.timing = true;
      leg.early_stance = false;
    } else if (leg.seen && !extensor && leg.extensor && leg.timing) {  // upward: it ends
      leg.last_length = t - leg.started;
      leg.timing = false;
    }
    // A stance law that begins in the flexor phase: the foot is down before its extensor phase.
    if (restart_early_stance_ && leg.seen && !extensor && stance_law[i] && !leg.stance_law)
      leg.early_stance = true;
    leg.extensor = extensor;
    leg.stance_law = stance_law[i];
    leg.seen = true;
    if (leg.last_length <= 0.0) {
      progress_[i] = 0.5;
    } else if (!extensor) {
      progress_[i] = leg.early_stance ? 0.0 : 1.0;
    } else {
      progress_[i] = leg.timing ? std::clamp((t - leg.started) / leg.last_length, 0.0, 1.0) : 0.5;
    }
  }
  return progress_;
}

void ExtensorPhaseClock::reset() {
  legs_ = {};
  progress_ = {0.5, 0.5, 0.5, 0.5};
}

}  // namespace felis::reflex
