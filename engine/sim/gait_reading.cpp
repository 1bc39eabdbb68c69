// gait_reading: what the gait terms read of an episode's summary (engine/sim/gait_terms.hpp).
#include "engine/sim/episode.hpp"
#include "engine/sim/gait_terms.hpp"

namespace felis::sim {

GaitReading gait_reading(const Summary& s) {
  GaitReading r;
  r.not_survived = 1.0 - s.survived_fraction;
  r.steady_speed = s.steady_speed;
  r.phase_error = s.phase_error_max;
  r.stride_length = s.stride_length;
  r.cycle = s.cycle;
  r.cost_of_transport = s.cost_of_transport;
  r.speed_fluctuation = s.speed_fluctuation;
  r.pitch_fluctuation = s.pitch_fluctuation;
  r.forward_fraction = s.forward_window_fraction;
  r.duty_factor = s.gait.duty_factor;
  r.foot_clearance = s.foot_clearance;
  r.swing_duration = s.swing_duration;
  for (std::size_t leg = 0; leg < 4; ++leg)
    r.short_liftoffs[leg] = static_cast<double>(s.short_liftoffs[leg]);
  return r;
}

}  // namespace felis::sim
