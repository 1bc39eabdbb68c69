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

// The toe is the distal end of the foot segment: in the reference posture, the chain of segment
// vectors (-sin a, -cos a) x length at absolute angles a (hind -40, 50, -20 deg; fore 35, -5,
// -20 deg) from the leg's attachment, the torso level at the standing height.
TEST(CatBody, FootPositionIsTheDistalEndOfTheFootSegment) {
  const ModelSpec model = test_cat();
  const double height = standing_torso_height(model);
  CatBody body(model, WorldSpec{});
  const Sensors& s = body.sensors();
  const double hind_x =
      -0.125 + 0.104 * std::sin(deg(40)) - 0.111 * std::sin(deg(50)) + 0.065 * std::sin(deg(20));
  const double hind_z =
      height - 0.02 -
      (0.104 * std::cos(deg(40)) + 0.111 * std::cos(deg(50)) + 0.065 * std::cos(deg(20)));
  const double fore_x =
      0.125 - 0.0957 * std::sin(deg(35)) + 0.0848 * std::sin(deg(5)) + 0.035 * std::sin(deg(20));
  const double fore_z =
      height - 0.036 -
      (0.0957 * std::cos(deg(35)) + 0.0848 * std::cos(deg(5)) + 0.035 * std::cos(deg(20)));
  const Vec3 expected[kNumLegs] = {{fore_x, 0.04, fore_z},
                                   {fore_x, -0.04, fore_z},
                                   {hind_x, 0.045, hind_z},
                                   {hind_x, -0.045, hind_z}};
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(s.foot_position[leg][i], expected[leg][i], 1e-9) << kLegNames[leg] << " " << i;
  // The hind paw sets the standing height: its toe sits one end-cap radius (0.009 m) above ground.
  EXPECT_NEAR(s.foot_position[LH][2], 0.009, 1e-9);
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
      auto shape = [&](PartId part) {
        for (const ShapePose& s : st.shapes)
          if (s.part == part) return s;
        return ShapePose{};
      };
      // The parent of a leg's first segment is the torso, of the others the segment above.
      const int leg = j / 3, k = j % 3;
      const PartId parent = k == 0 ? PartId::torso() : PartId::segment(leg, k - 1);
      return absolute_pitch(shape(PartId::segment(leg, k))) - absolute_pitch(shape(parent));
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

// A splayed leg: the foot pad lies outside the hip/shoulder by sin(splay) x the leg's drop, on the
// outer side of each leg, and the torso stands lower by the factor cos(splay) on that drop. The
// expected positions are computed here from the segment lengths, not by distal_offset.
TEST(CatBody, SplayTiltsEachLegOutward) {
  ModelSpec model = test_cat();
  const double splay = deg(12);
  for (LegSpec& leg : model.legs) leg.splay = splay;
  WorldSpec world;
  world.gravity = 0.0;
  CatBody body(model, world);
  const BodyState st = body.state();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegSpec& spec = model.legs[leg];
    // Drop of the planar chain in the leg's plane: sum of L cos(absolute angle).
    const double a0 = spec.joints[0].reference, a1 = a0 + spec.joints[1].reference,
                 a2 = a1 + spec.joints[2].reference;
    const double drop = spec.segments[0].length * std::cos(a0) +
                        spec.segments[1].length * std::cos(a1) +
                        spec.segments[2].length * std::cos(a2);
    const double forward =
        -(spec.segments[0].length * std::sin(a0) + spec.segments[1].length * std::sin(a1) +
          spec.segments[2].length * std::sin(a2));
    const double side = leg == LF || leg == LH ? 1.0 : -1.0;
    const ShapePose* pad = nullptr;
    for (const ShapePose& s : st.shapes)
      if (s.part == PartId::foot(leg)) pad = &s;
    ASSERT_NE(pad, nullptr);
    const Vec3& torso = body.sensors().torso_position;
    EXPECT_NEAR(pad->position[0] - torso[0], spec.attachment[0] + forward, 1e-9) << leg;
    EXPECT_NEAR(pad->position[1] - torso[1], spec.attachment[1] + side * std::sin(splay) * drop,
                1e-9)
        << leg;
    EXPECT_NEAR(pad->position[2] - torso[2], spec.attachment[2] - std::cos(splay) * drop, 1e-9)
        << leg;
  }
  // The foot capsule's end cap (0.009) touches the ground in the reference posture.
  double lowest = 1e9;
  for (const ShapePose& s : st.shapes)
    if (s.part.kind() == PartId::Kind::foot) lowest = std::min(lowest, s.position[2] - 0.009);
  EXPECT_NEAR(lowest, 0.0, 1e-9);
}

// A start velocity is the torso's at t = 0; without gravity or contact the body coasts (Newton's
// first law), its legs unmoved.
TEST(CatBody, StartVelocityCoasts) {
  WorldSpec world;
  world.gravity = 0.0;
  world.drop_height = 0.5;
  world.start_velocity = {0.1, -0.2, 0.05};
  CatBody body(test_cat(), world);
  const Vec3 p0 = body.sensors().torso_position;
  for (int i = 0; i < 100; ++i) body.step();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(body.sensors().torso_velocity[i], world.start_velocity[i], 1e-9);
    EXPECT_NEAR(body.sensors().torso_position[i] - p0[i], world.start_velocity[i] * 0.1, 1e-9);
  }
}

// A wide pad lies across the leg: a level capsule across the torso even on a splayed leg, centred
// where the sphere pad would be, and its underside touches the ground in the reference posture.
TEST(CatBody, WidePadLiesAcrossTheLeg) {
  ModelSpec model = test_cat();
  for (LegSpec& leg : model.legs) {
    leg.splay = deg(12);
    leg.foot_width = 0.03;
  }
  ModelSpec narrow = model;
  for (LegSpec& leg : narrow.legs) leg.foot_width = 0.0;
  WorldSpec world;
  world.gravity = 0.0;
  const BodyState wide_state = CatBody(model, world).state();
  const BodyState narrow_state = CatBody(narrow, world).state();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    auto part = [&](const BodyState& st) {
      for (const ShapePose& s : st.shapes)
        if (s.part == PartId::foot(leg)) return s;
      return ShapePose{};
    };
    const ShapePose pad = part(wide_state), sphere = part(narrow_state);
    ASSERT_EQ(pad.kind, ShapeKind::capsule);
    EXPECT_NEAR(pad.size[1], 0.03 - 2 * 0.008, 1e-12);  // between the cap centres
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(pad.position[i], sphere.position[i], 1e-9);
    // Image of the local z axis: (2(xz+wy), 2(yz-wx), 1-2(x^2+y^2)).
    const double x = pad.orientation[0], y = pad.orientation[1], z = pad.orientation[2],
                 w = pad.orientation[3];
    const double axis_y = 2 * (y * z - w * x), axis_z = 1 - 2 * (x * x + y * y);
    // Level to within a degree; across the leg to within 5 degrees (the splayed leg's foot pitch
    // turns the pad about the vertical by sin(splay) sin(pitch), 4 degrees here).
    EXPECT_LT(std::abs(axis_z), std::sin(deg(1))) << leg;
    EXPECT_GT(std::abs(axis_y), std::cos(deg(5))) << leg;
    // The pad's underside (centre - radius, the capsule being level) is not below the ground.
    EXPECT_GE(pad.position[2] - 0.008, -1e-9) << leg;
  }
}

}  // namespace
}  // namespace felis::body
