#include "render/scene_maths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::render {
namespace {

Eigen::Vector3d apply(const Eigen::Matrix4d& m, const Eigen::Vector3d& p) {
  const Eigen::Vector4d h = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return h.head<3>() / h.w();
}

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << a.transpose() << " vs " << b.transpose();
}

TEST(LookAtMatrix, EyeToOriginTargetDownMinusZ) {
  // Eye 2 m along -y from the target, looking along +y with z up: world x is the camera's right.
  CameraPose pose;
  pose.eye = {1.0, -2.0, 0.5};
  pose.target = {1.0, 0.0, 0.5};
  pose.up = {0.0, 0.0, 1.0};
  const Eigen::Matrix4d view = look_at_matrix(pose);
  expect_near(apply(view, {1.0, -2.0, 0.5}), {0.0, 0.0, 0.0});
  expect_near(apply(view, {1.0, 0.0, 0.5}), {0.0, 0.0, -2.0});
  expect_near(apply(view, {2.0, -2.0, 0.5}), {1.0, 0.0, 0.0});  // right
  expect_near(apply(view, {1.0, -2.0, 1.5}), {0.0, 1.0, 0.0});  // up
}

TEST(PoseMatrix, QuarterTurnAboutZThenTranslation) {
  // (x, y, z, w) = (0, 0, sin 45°, cos 45°): 90° about z takes x to y.
  const double h = std::sqrt(0.5);
  const Eigen::Matrix4d m = pose_matrix({0.0, 0.0, h, h}, {1.0, 2.0, 3.0});
  expect_near(apply(m, {1.0, 0.0, 0.0}), {1.0, 3.0, 3.0});
  expect_near(apply(m, {0.0, 1.0, 0.0}), {0.0, 2.0, 3.0});
  expect_near(apply(m, {0.0, 0.0, 1.0}), {1.0, 2.0, 4.0});
}

TEST(PoseMatrix, NormalisesTheQuaternionAndTreatsZeroAsNoRotation) {
  const Eigen::Matrix4d scaled = pose_matrix({0.0, 0.0, 2.0, 2.0}, {0.0, 0.0, 0.0});
  expect_near(apply(scaled, {1.0, 0.0, 0.0}), {0.0, 1.0, 0.0});
  const Eigen::Matrix4d zero = pose_matrix({0.0, 0.0, 0.0, 0.0}, {0.5, 0.0, 0.0});
  expect_near(apply(zero, {1.0, 1.0, 1.0}), {1.5, 1.0, 1.0});
}

TEST(PlanarShadowMatrix, ProjectsAlongTheLightOntoThePlane) {
  // Flat ground z = 0, light from straight above: the shadow of (x, y, z) is (x, y, 0).
  const Eigen::Matrix4d down =
      planar_shadow_matrix(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ());
  expect_near(apply(down, {0.3, -0.2, 0.7}), {0.3, -0.2, 0.0});
  // Light at 45° towards +x (from the point, the light is up and along +x): a point at height h
  // casts its shadow h further along -x.
  const Eigen::Vector3d slant = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  const Eigen::Matrix4d oblique = planar_shadow_matrix(Eigen::Vector3d::UnitZ(), slant);
  expect_near(apply(oblique, {0.0, 0.0, 0.5}), {-0.5, 0.0, 0.0});
  // A tilted plane: the shadow lies on it, and moved along the light direction only.
  const Eigen::Vector3d n = Eigen::Vector3d(0.0, -std::sin(0.1), std::cos(0.1));
  const Eigen::Vector3d p(0.2, 0.4, 0.3);
  const Eigen::Vector3d s = apply(planar_shadow_matrix(n, slant), p);
  EXPECT_NEAR(n.dot(s), 0.0, 1e-12);
  EXPECT_NEAR((p - s).cross(slant).norm(), 0.0, 1e-12);
}

TEST(UnitOrUp, UnitLengthOrUp) {
  expect_near(unit_or_up({3.0, 0.0, 4.0}), {0.6, 0.0, 0.8});
  expect_near(unit_or_up({0.0, 0.0, 0.0}), {0.0, 0.0, 1.0});
}

}  // namespace
}  // namespace felis::render
