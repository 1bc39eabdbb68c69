#include "engine/body/passive_torques.hpp"

namespace felis::body {

double soft_limit_torque(const JointSpec& joint, double angle, double velocity) {
  if (angle > joint.upper) {
    const double damping = velocity > 0.0 ? joint.limit_damping * velocity : 0.0;
    return -joint.limit_stiffness * (angle - joint.upper) - damping;
  }
  if (angle < joint.lower) {
    const double damping = velocity < 0.0 ? joint.limit_damping * velocity : 0.0;
    return -joint.limit_stiffness * (angle - joint.lower) - damping;
  }
  return 0.0;
}

std::array<double, kNumJoints> passive_joint_torques(const ModelSpec& model,
                                                     const std::array<double, kNumJoints>& q,
                                                     const std::array<double, kNumJoints>& dq) {
  std::array<double, kNumJoints> torque{};
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const int j = kJointsPerLeg * leg + k;
      torque[j] = soft_limit_torque(model.legs[leg].joints[k], q[j], dq[j]);
    }
  const KneeAnkleCouplingSpec& c = model.knee_ankle;
  if (c.enabled) {
    for (int leg : {LH, RH}) {
      const int knee = kJointsPerLeg * leg + 1, ankle = knee + 1;
      const double coupling =
          -c.stiffness * (q[knee] + q[ankle] - c.q_ref) - c.damping * (dq[knee] + dq[ankle]);
      torque[knee] += coupling;
      torque[ankle] += coupling;
    }
  }
  return torque;
}

}  // namespace felis::body
