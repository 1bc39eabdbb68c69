#include "engine/body/cat_body.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/body/test_model.hpp"

namespace felis::body {
namespace {

using testing::deg;
using testing::test_cat;

TEST(CatBody, TotalMassIsSumOfParts) {
  const ModelSpec model = test_cat();
  // 3.3 + 2 * (0.092 + 0.043 + 0.0094) + 2 * (0.125 + 0.062 + 0.0175), summed by hand.
  EXPECT_NEAR(model.total_mass(), 3.3 + 2 * 0.1444 + 2 * 0.2045, 1e-12);
  CatBody body(model, WorldSpec{});
  EXPECT_NEAR(body.total_mass(), 3.9978, 1e-12);
}

TEST(CatBody, StandingHeightFromForwardKinematics) {
  const ModelSpec model = test_cat();
  // Hindlimb: 0.104 cos40 + 0.111 cos50 + 0.065 cos20 + 0.009 (the foot capsule's end cap, wider
  // than the 0.008 pad) + hip 0.02 below torso centre.
  const double hind = 0.104 * std::cos(deg(40)) + 0.111 * std::cos(deg(50)) +
                      0.065 * std::cos(deg(20)) + 0.009 + 0.02;
  // Forelimb: 0.0957 cos35 + 0.0848 cos5 + 0.035 cos20 + 0.009 (paw cap) + 0.036.
  const double fore = 0.0957 * std::cos(deg(35)) + 0.0848 * std::cos(deg(5)) +
                      0.035 * std::cos(deg(20)) + 0.009 + 0.036;
  EXPECT_NEAR(standing_torso_height(model), std::max(hind, fore), 1e-12);
  CatBody body(model, WorldSpec{});
  EXPECT_NEAR(body.sensors().torso_position[2], std::max(hind, fore), 1e-9);
}

TEST(CatBody, FreeBodyFallsHalfGTSquared) {
  WorldSpec world;
  world.drop_height = 1.0;  // ground is reached after ~0.45 s
  CatBody body(test_cat(), world);
  const double z0 = body.sensors().torso_position[2];
  const int steps = 300;
  for (int i = 0; i < steps; ++i) body.step();
  const double t = steps * world.timestep;
  // Semi-implicit Euler: z_n = z0 - g dt^2 n(n+1)/2, which tends to g t^2 / 2.
  const double dt = world.timestep;
  EXPECT_NEAR(body.sensors().torso_position[2],
              z0 - world.gravity * dt * dt * steps * (steps + 1) / 2, 1e-9);
  EXPECT_NEAR(body.sensors().torso_position[2], z0 - 0.5 * world.gravity * t * t,
              world.gravity * t * dt);
  EXPECT_NEAR(body.sensors().torso_velocity[2], -world.gravity * t, 1e-9);
  EXPECT_NEAR(body.sensors().torso_acceleration[2], -world.gravity, 1e-6);
  // Uniform gravity does not move the joints.
  for (int j = 0; j < kNumJoints; ++j)
    EXPECT_NEAR(body.sensors().joint_angle[j], test_cat().legs[j / 3].joints[j % 3].reference,
                1e-9);
  for (double f : body.sensors().foot_force) EXPECT_EQ(f, 0.0);
}

// Absolute pitch (rotation about +y) of a shape: for a segment, of its downward axis; for the
// torso, of its forward axis. Rotation about +y by a takes (0,0,-1) to (-sin a, 0, -cos a).
double absolute_pitch(const ShapePose& s) {
  const double x = s.orientation[0], y = s.orientation[1], z = s.orientation[2],
               w = s.orientation[3];
  if (s.kind == ShapeKind::box) {  // image of (1,0,0): (1-2(y^2+z^2), ., 2(xz-wy))
    return std::atan2(-2 * (x * z - w * y), 1 - 2 * (y * y + z * z));
  }
  // image of (0,0,-1): -(2(xz+wy), 2(yz-wx), 1-2(x^2+y^2))
  return std::atan2(2 * (x * z + w * y), 1 - 2 * (x * x + y * y));
}

// The documented convention: joint angle = child pitch - parent pitch about +y, zero hanging down;
// a positive torque increases it.
TEST(CatBody, JointAngleIsRelativePitchAndPositiveTorqueIncreasesIt) {
  for (int joint = 0; joint < kNumJoints; ++joint) {
    WorldSpec world;
    world.gravity = 0.0;
    world.drop_height = 0.5;
    ModelSpec model = test_cat();
    model.knee_ankle.enabled = false;
    CatBody body(model, world);
    auto relative_pitch = [&](int j) {
      const BodyState st = body.state();
      auto shape = [&](int part) {
        for (const ShapePose& s : st.shapes)
          if (s.part == part) return s;
        return ShapePose{};
      };
      const int parent_part = j % 3 == 0 ? 0 : j;  // part of link j is 1 + j
      return absolute_pitch(shape(1 + j)) - absolute_pitch(shape(parent_part));
    };
    EXPECT_NEAR(relative_pitch(joint), body.sensors().joint_angle[joint], 1e-9);
    std::array<double, kNumJoints> torques{};
    torques[joint] = 0.01;
    body.set_joint_torques(torques);
    const double angle0 = body.sensors().joint_angle[joint];
    for (int i = 0; i < 20; ++i) body.step();
    EXPECT_GT(body.sensors().joint_angle[joint], angle0 + 1e-4) << "joint " << joint;
    // Collider poses are refreshed from the integrated state: equal up to round-off.
    EXPECT_NEAR(relative_pitch(joint), body.sensors().joint_angle[joint], 1e-6);
  }
}

TEST(CatBody, SoftLimitPushesBack) {
  WorldSpec world;
  world.gravity = 0.0;
  world.drop_height = 0.5;
  ModelSpec model = test_cat();
  model.legs[LH].joints[0].upper = model.legs[LH].joints[0].reference;  // at its upper limit
  CatBody body(model, world);
  std::array<double, kNumJoints> torques{};
  torques[3 * LH] = 0.05;
  body.set_joint_torques(torques);
  for (int i = 0; i < 2000; ++i) body.step();
  // Static balance beyond the limit: k * excess = torque (the free base makes it approximate).
  const double excess = body.sensors().joint_angle[3 * LH] - model.legs[LH].joints[0].upper;
  EXPECT_GT(excess, 0.0);
  // The torque was computed from the angle before the last step.
  EXPECT_NEAR(body.passive_torques()[3 * LH], -model.legs[LH].joints[0].limit_stiffness * excess,
              1e-4 * 0.05);
}

TEST(CatBody, KneeAnkleCouplingTorqueActsOnBoth) {
  WorldSpec world;
  world.gravity = 0.0;
  world.drop_height = 0.5;
  ModelSpec model = test_cat();
  model.knee_ankle.q_ref = deg(10);  // 10 degrees below the posture's knee + ankle = 20
  CatBody body(model, world);
  body.step();
  const double expected = -model.knee_ankle.stiffness * deg(10);
  EXPECT_NEAR(body.passive_torques()[3 * LH + 1], expected, 1e-6);
  EXPECT_NEAR(body.passive_torques()[3 * LH + 2], expected, 1e-6);
  EXPECT_NEAR(body.passive_torques()[3 * LF + 1], 0.0, 1e-12);
}

}  // namespace
}  // namespace felis::body
