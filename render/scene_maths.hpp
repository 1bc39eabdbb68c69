// The renderer's 4x4 transforms (Eigen, column-major: .data() is what glLoadMatrixd takes).
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "render/camera.hpp"

namespace felis::render {

inline Eigen::Vector3d to_eigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

/// A direction of unit length ((0, 0, 1) for a zero vector).
Eigen::Vector3d unit_or_up(const Vec3& v);

/// The view matrix of gluLookAt: the eye goes to the origin, looking down -z, `up` in the y-z
/// plane.
Eigen::Matrix4d look_at_matrix(const CameraPose& pose);

/// Rigid transform of a shape: rotation by the quaternion (x, y, z, w), normalised, then
/// translation to `position`.
Eigen::Matrix4d pose_matrix(const std::array<double, 4>& quaternion_xyzw, const Vec3& position);

/// Projects every point along `towards_light` (a directional light) onto the plane
/// plane_normal . p = 0: the planar shadow matrix (plane . light) I - light plane^T in
/// homogeneous coordinates.
Eigen::Matrix4d planar_shadow_matrix(const Eigen::Vector3d& plane_normal,
                                     const Eigen::Vector3d& towards_light);

}  // namespace felis::render
