// Test harness, not the paper's controller: a joint-space PD that holds the reference posture.
// It proves the body, contacts and sensors work before any muscle is involved.
#pragma once

#include <array>

#include "engine/sim/controller.hpp"

namespace felis::sim {

struct PostureGains {
  // Per joint position within a leg (proximal, middle, distal), applied to all four legs.
  // Explicit PD at 1 ms is stable while kd * dt / I and kp * dt^2 / I stay well below 2 for the
  // lightest distal segment (paw, I ~ 4e-6 kg m^2), hence the small distal gains.
  std::array<double, 3> kp{8.0, 8.0, 4.0};     // N m / rad
  std::array<double, 3> kd{0.3, 0.05, 0.002};  // N m s / rad
};

class PostureController final : public Controller {
 public:
  PostureController(const body::ModelSpec& model, const PostureGains& gains);
  void reset(const body::Sensors&) override {}
  void update(const body::Sensors& sensors, double dt, JointTorques& torques) override;

 private:
  std::array<double, body::kNumJoints> reference_{};
  PostureGains gains_;
};

}  // namespace felis::sim
