#include "render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::render {
namespace {

TEST(CameraPose, SideViewFromTheLeftStandsAtPlusYOfTheTorso) {
  CameraSpec spec;  // side, left, distance 1, eye 0.30, target 0.15, follow
  const CameraPose pose = camera_pose(spec, {2.0, -0.1, 0.24});
  EXPECT_DOUBLE_EQ(pose.target[0], 2.0);
  EXPECT_DOUBLE_EQ(pose.target[1], -0.1);
  EXPECT_DOUBLE_EQ(pose.target[2], 0.15);
  EXPECT_DOUBLE_EQ(pose.eye[0], 2.0);
  EXPECT_DOUBLE_EQ(pose.eye[1], 0.9);
  EXPECT_DOUBLE_EQ(pose.eye[2], 0.30);
}

TEST(CameraPose, RightSideFrontAndObliqueViews) {
  CameraSpec spec;
  spec.side = CameraSpec::Side::right;
  EXPECT_DOUBLE_EQ(camera_pose(spec, {0, 0, 0}).eye[1], -1.0);
  spec.view = CameraSpec::View::front;
  spec.distance = 2.0;
  const CameraPose front = camera_pose(spec, {1.0, 0.5, 0});
  EXPECT_DOUBLE_EQ(front.eye[0], 3.0);
  EXPECT_DOUBLE_EQ(front.eye[1], 0.5);
  spec.view = CameraSpec::View::oblique;
  spec.oblique_azimuth_deg = 60.0;
  const CameraPose oblique = camera_pose(spec, {0, 0, 0});
  EXPECT_NEAR(oblique.eye[0], 2.0 * 0.5, 1e-12);
  EXPECT_NEAR(oblique.eye[1], 2.0 * std::sqrt(3.0) / 2.0, 1e-12);
}

TEST(CameraPose, FixedCameraIgnoresTheTorso) {
  CameraSpec spec;
  spec.follow = false;
  spec.fixed_target = {0.5, 0.0};
  const CameraPose pose = camera_pose(spec, {10.0, 3.0, 0.2});
  EXPECT_DOUBLE_EQ(pose.target[0], 0.5);
  EXPECT_DOUBLE_EQ(pose.target[1], 0.0);
}

}  // namespace
}  // namespace felis::render
