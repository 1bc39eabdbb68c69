#include "engine/sim/posture_controller.hpp"

namespace felis::sim {

PostureController::PostureController(const body::ModelSpec& model, const PostureGains& gains)
    : gains_(gains) {
  for (int leg = 0; leg < body::kNumLegs; ++leg)
    for (int k = 0; k < body::kJointsPerLeg; ++k)
      reference_[body::kJointsPerLeg * leg + k] = model.legs[leg].joints[k].reference;
}

void PostureController::update(const body::Sensors& sensors, double, JointTorques& torques) {
  for (int j = 0; j < body::kNumJoints; ++j) {
    const int k = j % body::kJointsPerLeg;
    torques[j] = gains_.kp[k] * (reference_[j] - sensors.joint_angle[j]) -
                 gains_.kd[k] * sensors.joint_velocity[j];
  }
}

}  // namespace felis::sim
