// The cat's passive joint torques (soft joint limits, knee–ankle coupling) as plain functions of
// the joint angles and velocities. Bullet-free: CatBody applies them in Bullet, and the MuJoCo
// comparison (bench/mujoco_cat) applies exactly the same law in MuJoCo.
#pragma once

#include <array>

#include "engine/body/model_spec.hpp"

namespace felis::body {

// Restoring torque of a soft joint limit: a spring beyond the limit, damped only while the joint
// moves further out (so it does not stick to the limit on the way back). 0 inside the range.
double soft_limit_torque(const JointSpec& joint, double angle, double velocity);

// Passive torque on every joint (index 3 * leg + k): the soft limits plus, on each hindlimb's knee
// and ankle, the knee–ankle coupling -k (q_knee + q_ankle - q_ref) - d (dq_knee + dq_ankle).
std::array<double, kNumJoints> passive_joint_torques(
    const ModelSpec& model, const std::array<double, kNumJoints>& angle,
    const std::array<double, kNumJoints>& velocity);

}  // namespace felis::body
