#include "engine/reflex/rg_phase_clock.hpp"

#include <algorithm>

namespace felis::reflex {

const std::array<double, kNumLegs>& RgPhaseClock::update(double t,
                                                         const std::array<double, kNumLegs>& rg) {
  static const std::array<bool, kNumLegs> kAllStance{true, true, true, true};
  return update(t, rg, kAllStance);
}

const std::array<double, kNumLegs>& RgPhaseClock::update(
    double t, const std::array<double, kNumLegs>& rg,
    const std::array<bool, kNumLegs>& stance_law) {
  for (int i = 0; i < kNumLegs; ++i) {
    Leg& leg = legs_[i];
    const bool extensor = rg[i] <= 0.0;
    if (leg.seen && extensor && !leg.extensor) {  // downward crossing: the extensor phase begins
      leg.started = t;
      leg.timing = true;
      leg.early_stance = false;
      if (leg.flexor_timing) leg.last_flexor_length = t - leg.flexor_started;
      leg.flexor_timing = false;
    } else if (leg.seen && !extensor && leg.extensor) {  // upward: the flexor phase begins
      if (leg.timing) leg.last_length = t - leg.started;
      leg.timing = false;
      leg.flexor_started = t;
      leg.flexor_timing = true;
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
    swing_progress_[i] =
        !extensor && leg.flexor_timing && leg.last_flexor_length > 0.0
            ? std::clamp((t - leg.flexor_started) / leg.last_flexor_length, 0.0, 1.0)
            : 0.0;
  }
  return progress_;
}

void RgPhaseClock::reset() {
  legs_ = {};
  progress_ = {0.5, 0.5, 0.5, 0.5};
  swing_progress_ = {};
}

}  // namespace felis::reflex
