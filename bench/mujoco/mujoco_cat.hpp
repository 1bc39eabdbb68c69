// The exported cat (engine/body/mjcf_export.hpp) stepped in MuJoCo, with the same passive torques
// as CatBody: MuJoCo's own joint-limit constraint is switched off and felis's soft limits
// (engine/body/passive_torques.hpp) are applied as generalised forces; the knee–ankle spring is
// the exported tendon. Built only where MuJoCo is installed (bench/mujoco/CMakeLists.txt).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "engine/body/model_spec.hpp"

struct mjModel_;
struct mjData_;

namespace felis::mujoco {

// The compiled MuJoCo model of one cat on one world (mj_loadXML of the exported document).
class MujocoModel {
 public:
  // Throws std::runtime_error with MuJoCo's message if the document does not load. pyramidal:
  // MuJoCo's default friction cone instead of the exported elliptic one (for timing).
  MujocoModel(const body::ModelSpec& model, const body::WorldSpec& world, bool pyramidal = false);
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const mjModel_* get() const { return model_; }
  const body::ModelSpec& spec() const { return spec_; }
  // The model without its knee–ankle coupling (MuJoCo's tendon is that): the passive torques
  // MujocoCat adds itself are this model's, i.e. the soft limits only.
  const body::ModelSpec& limits_only() const { return limits_only_; }
  const std::string& document() const { return document_; }

 private:
  body::ModelSpec spec_;
  body::ModelSpec limits_only_;
  std::string document_;
  mjModel_* model_ = nullptr;
};

// Bullet's btMultiBody clamps every velocity coordinate to +-100 (rad/s for the joints) each time
// it adds a velocity change (btMultiBody::applyDeltaVeeMultiDof, m_maxCoordinateVelocity), before
// it steps the positions. CatBody runs with that clamp, so MujocoCat applies it to the joints too.
constexpr double kBulletMaxJointVelocity = 100.0;

// One simulation of a MujocoModel, from its "start" keyframe (the scenario's start pose).
class MujocoCat {
 public:
  // max_joint_velocity: the clamp (rad/s) applied to the joint velocities before the positions are
  // stepped; 0 = none (MuJoCo as it is).
  explicit MujocoCat(const MujocoModel& model, double max_joint_velocity = kBulletMaxJointVelocity);
  ~MujocoCat();
  MujocoCat(const MujocoCat&) = delete;
  MujocoCat& operator=(const MujocoCat&) = delete;

  // Actuator torques (N m), index 3 * leg + k, held until changed (CatBody's convention).
  void set_joint_torques(const std::array<double, body::kNumJoints>& torques);
  // felis's passive torques from the current state, then one step of the model's timestep: as
  // mj_step (mj_forward, then the Euler integrator), with the joint-velocity clamp in between.
  void step();

  double time() const;
  body::Vec3 torso_position() const;
  // Same convention as CatBody (Bullet's getEulerYPR): asin(-R[2][0]), positive = nose down.
  double torso_pitch() const;
  double torso_roll() const;  // atan2(R[2][1], R[2][2]), as CatBody
  std::array<double, body::kNumJoints> joint_angles() const;
  std::array<double, body::kNumJoints> joint_velocities() const;
  int contacts() const;  // active contact points
  // m, the deepest penetration of any contact now (MuJoCo's contacts are soft: they sink), >= 0.
  double deepest_penetration() const;

 private:
  const MujocoModel& model_;
  double max_joint_velocity_ = 0.0;
  mjData_* data_ = nullptr;
};

}  // namespace felis::mujoco
