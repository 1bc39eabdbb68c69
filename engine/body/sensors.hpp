// What the body tells its controller each step (plain numbers, world frame unless noted).
#pragma once

#include <array>

#include "engine/body/model_spec.hpp"

namespace felis::body {

struct Sensors {
  double time = 0.0;                                // s since the episode started
  std::array<double, kNumJoints> joint_angle{};     // rad, index 3 * leg + k
  std::array<double, kNumJoints> joint_velocity{};  // rad/s
  std::array<double, kNumLegs> foot_force{};        // N, normal ground force on each foot segment
  bool non_foot_contact = false;  // any segment other than a foot (torso, thigh, ...) on the ground
  Vec3 torso_position{};          // m, torso centre of mass
  Vec3 torso_velocity{};          // m/s
  double torso_roll = 0.0;        // rad, about x
  double torso_pitch = 0.0;       // rad, about y (positive = nose down)
  double torso_yaw = 0.0;         // rad, about z
  // m, world: the toe of each leg, the distal end of its foot segment (the centre of the pad sphere
  // or pad capsule), legs LF RF LH RH.
  std::array<Vec3, kNumLegs> foot_position{};
};

}  // namespace felis::body
