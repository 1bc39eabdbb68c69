#include "render/camera.hpp"

#include <cmath>

namespace felis::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CameraPose camera_pose(const CameraSpec& spec, const Vec3& torso_position) {
  CameraPose pose;
  const double target_x = spec.follow ? torso_position[0] : spec.fixed_target[0];
  const double target_y = spec.follow ? torso_position[1] : spec.fixed_target[1];
  pose.target = {target_x, target_y, spec.target_height};

  // Horizontal unit vector from the look-at point towards the eye.
  double dir_x = 0.0;
  double dir_y = 0.0;
  switch (spec.view) {
    case CameraSpec::View::side:
      dir_y = spec.side == CameraSpec::Side::left ? 1.0 : -1.0;
      break;
    case CameraSpec::View::front:
      dir_x = 1.0;
      break;
    case CameraSpec::View::oblique: {
      const double azimuth = spec.oblique_azimuth_deg * kPi / 180.0;
      dir_x = std::cos(azimuth);
      dir_y = std::sin(azimuth);
      break;
    }
  }
  pose.eye = {target_x + spec.distance * dir_x, target_y + spec.distance * dir_y, spec.eye_height};
  pose.up = {0.0, 0.0, 1.0};
  return pose;
}

}  // namespace felis::render
