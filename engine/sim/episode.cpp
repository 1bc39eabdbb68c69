#include "engine/sim/episode.hpp"

#include <cmath>

#include "engine/sim/stepped_episode.hpp"

namespace felis::sim {

std::string fall_reason(const body::Sensors& s, double reference_height,
                        const std::array<double, 3>& n) {
  const auto& p = s.torso_position;
  const double height = p[0] * n[0] + p[1] * n[1] + p[2] * n[2];
  if (height < 0.5 * reference_height) return "torso low";
  const double limit = M_PI / 4;
  if (std::abs(s.torso_roll) > limit || std::abs(s.torso_pitch) > limit) return "tilt";
  if (s.non_foot_contact) return "body contact";
  return "";
}

EpisodeResult run_episode(const EpisodeSpec& spec, Controller& controller,
                          const StepObserver& observer) {
  SteppedEpisode episode(spec, controller, observer);
  while (!episode.done()) episode.step();
  return episode.result();
}

}  // namespace felis::sim
