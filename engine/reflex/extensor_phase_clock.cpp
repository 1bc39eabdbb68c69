#include "engine/reflex/extensor_phase_clock.hpp"

#include <algorithm>

namespace felis::reflex {

const std::array<double, kNumLegs>& ExtensorPhaseClock::update(
    double t, const std::array<double, kNumLegs>& rg) {
  for (int i = 0; i < kNumLegs; ++i) {
    Leg& leg = legs_[i];
    const bool extensor = rg[i] <= 0.0;
    if (leg.seen && extensor && !leg.extensor) {  // downward crossing: the extensor phase begins
      leg.started = t;
      leg.timing = true;
    } else if (leg.seen && !extensor && leg.extensor && leg.timing) {  // upward: it ends
      leg.last_length = t - leg.started;
      leg.timing = false;
    }
    leg.extensor = extensor;
    leg.seen = true;
    if (leg.last_length <= 0.0) {
      progress_[i] = 0.5;
    } else if (!extensor) {
      progress_[i] = 1.0;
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
