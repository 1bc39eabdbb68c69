// The cat in Bullet: a floating-base btMultiBody (torso + 4 legs x 3 hinged segments) on a ground
// plane. This header is Bullet-free (pimpl) so that only engine/body compiles against Bullet.
//
// Each step: the caller sets one actuator torque per joint; the body adds its passive torques
// (soft joint limits, knee–ankle coupling), steps Bullet once by WorldSpec::timestep and refreshes
// the sensors.
#pragma once

#include <array>
#include <memory>

#include "engine/body/body_state.hpp"
#include "engine/body/model_spec.hpp"
#include "engine/body/sensors.hpp"

namespace felis::body {

class CatBody {
 public:
  CatBody(const ModelSpec& model, const WorldSpec& world);
  ~CatBody();
  CatBody(const CatBody&) = delete;
  CatBody& operator=(const CatBody&) = delete;

  // Actuator torques (N m), index 3 * leg + k, held until changed. Positive increases the angle.
  void set_joint_torques(const std::array<double, kNumJoints>& torques);
  // An external force (N, world frame) on a body part's centre of mass during the next step()
  // only (forces added before one step sum). part: 0 torso, 1 + 3 * leg + k for segment k.
  void add_external_force(int part, const Vec3& force);
  // One physics step of WorldSpec::timestep.
  void step();

  const Sensors& sensors() const;
  // Passive torques applied in the last step (limits + coupling), for recording.
  const std::array<double, kNumJoints>& passive_torques() const;
  BodyState state() const;

  const ModelSpec& model() const;
  const WorldSpec& world() const;
  // Torso height of the reference standing posture on flat ground (feet just touching).
  double reference_torso_height() const;
  double total_mass() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace felis::body
