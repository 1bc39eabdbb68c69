// Moment arms, torque signs and virtual-work consistency of the MTU geometry.
#include "engine/muscle/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::muscle {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

JointCrossing crossing(int joint, double r, int sign, MomentArmKind arm = MomentArmKind::constant,
                       double phi_ref = 0.0, double phi_max = 0.0, double rho = 1.0) {
  JointCrossing c;
  c.joint = joint;
  c.r = r;
  c.sign = sign;
  c.arm = arm;
  c.phi_ref = phi_ref;
  c.phi_max = phi_max;
  c.rho = rho;
  return c;
}

TEST(Geometry, ConstantArmTorqueIsSignTimesArmTimesForce) {
  MuscleGeometry g;
  g.crossings[0] = crossing(1, 0.01, -1);  // a knee extensor (VA)
  const double q[3] = {0.1, 1.2, -0.5};
  double tau[3] = {0.0, 0.0, 0.0};
  add_joint_torques(g, q, 50.0, tau);
  EXPECT_DOUBLE_EQ(tau[0], 0.0);
  EXPECT_NEAR(tau[1], -0.01 * 50.0, 1e-15);  // -0.5 N m: extends (decreases) the knee angle
  EXPECT_DOUBLE_EQ(tau[2], 0.0);
}

TEST(Geometry, CosineArmFollowsCosineOfOffset) {
  MuscleGeometry g;
  g.crossings[0] = crossing(2, 0.02, +1, MomentArmKind::cosine, 0.0, 30.0 * kDeg);
  const double q[3] = {0.0, 0.0, 90.0 * kDeg};
  EXPECT_NEAR(moment_arm(g.crossings[0], q[2]), 0.02 * std::cos(60.0 * kDeg), 1e-15);  // 0.01
  double tau[3] = {1.0, 2.0, 3.0};  // torques are added, not overwritten
  add_joint_torques(g, q, 10.0, tau);
  EXPECT_NEAR(tau[2], 3.0 + 0.01 * 10.0, 1e-14);
  EXPECT_DOUBLE_EQ(tau[0], 1.0);
  EXPECT_DOUBLE_EQ(tau[1], 2.0);
}

TEST(Geometry, BiarticularMuscleActsOnBothJoints) {
  // BFP: hip extensor (+hip) and knee flexor (+knee).
  MuscleGeometry g;
  g.num_crossings = 2;
  g.crossings[0] = crossing(0, 0.015, +1);
  g.crossings[1] = crossing(1, 0.010, +1);
  const double q[3] = {-0.7, 1.57, -1.2};
  double tau[3] = {0.0, 0.0, 0.0};
  add_joint_torques(g, q, 40.0, tau);
  EXPECT_NEAR(tau[0], 0.6, 1e-12);  // 0.015 m * 40 N
  EXPECT_NEAR(tau[1], 0.4, 1e-12);  // 0.010 m * 40 N
  EXPECT_DOUBLE_EQ(tau[2], 0.0);
  // Extending the hip or flexing the knee (both + angles) shortens it.
  const double q_hip[3] = {-0.6, 1.57, -1.2};
  const double q_knee[3] = {-0.7, 1.67, -1.2};
  EXPECT_NEAR(mtu_length(g, 0.2, q_hip) - mtu_length(g, 0.2, q), -0.015 * 0.1, 1e-12);
  EXPECT_NEAR(mtu_length(g, 0.2, q_knee) - mtu_length(g, 0.2, q), -0.010 * 0.1, 1e-12);
}

TEST(Geometry, ReferenceLengthAtReferencePosture) {
  MuscleGeometry g;
  g.crossings[0] = crossing(0, 0.012, -1, MomentArmKind::cosine, -40 * kDeg, -20 * kDeg);
  EXPECT_DOUBLE_EQ(reference_length(g, 0.045, 0.035), 0.08);  // l_slack + l_opt
  const double q[3] = {-40 * kDeg, 0.3, 0.2};
  EXPECT_NEAR(mtu_length(g, 0.08, q), 0.08, 1e-15);
  g.l_ref = 0.09;
  EXPECT_DOUBLE_EQ(reference_length(g, 0.045, 0.035), 0.09);
}

TEST(Geometry, VirtualWorkTorqueEqualsMinusForceTimesLengthGradient) {
  MuscleGeometry g;
  g.num_crossings = 2;
  g.crossings[0] = crossing(1, 0.011, -1, MomentArmKind::cosine, 90 * kDeg, 60 * kDeg, 0.7);
  g.crossings[1] = crossing(2, 0.008, +1, MomentArmKind::constant, -70 * kDeg, 0.0, 0.9);
  const double force = 37.0;
  for (double a = -1.5; a <= 1.5; a += 0.25) {
    for (double b = -1.5; b <= 1.5; b += 0.25) {
      const double q[3] = {0.3, 1.2 + a, -0.9 + b};
      double tau[3] = {0.0, 0.0, 0.0};
      add_joint_torques(g, q, force, tau);
      for (int j = 0; j < 3; ++j) {
        const double h = 1e-6;
        double qp[3] = {q[0], q[1], q[2]}, qm[3] = {q[0], q[1], q[2]};
        qp[j] += h;
        qm[j] -= h;
        const double dl = (mtu_length(g, 0.1, qp) - mtu_length(g, 0.1, qm)) / (2 * h);
        EXPECT_NEAR(tau[j], -force * dl, 1e-7) << "joint " << j;
      }
    }
  }
}

TEST(Geometry, GeyerModeAppliesRhoToLengthOnly) {
  MuscleGeometry g;
  g.crossings[0] = crossing(0, 0.02, +1, MomentArmKind::constant, 0.0, 0.0, 0.5);
  g.rho_scales_torque = false;
  const double q[3] = {0.2, 0.0, 0.0};
  double tau[3] = {0.0, 0.0, 0.0};
  add_joint_torques(g, q, 10.0, tau);
  EXPECT_NEAR(tau[0], 0.2, 1e-15);                                    // r F, no rho
  EXPECT_NEAR(mtu_length(g, 0.1, q), 0.1 - 0.5 * 0.02 * 0.2, 1e-15);  // rho r dphi
  g.rho_scales_torque = true;
  tau[0] = 0.0;
  add_joint_torques(g, q, 10.0, tau);
  EXPECT_NEAR(tau[0], 0.1, 1e-15);  // rho r F
}

}  // namespace
}  // namespace felis::muscle
