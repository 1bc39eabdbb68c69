#include "render/scene_maths.hpp"

namespace felis::render {

Eigen::Vector3d unit_or_up(const Vec3& v) {
  const Eigen::Vector3d e = to_eigen(v);
  const double length = e.norm();
  return length > 0.0 ? Eigen::Vector3d(e / length) : Eigen::Vector3d::UnitZ();
}

Eigen::Matrix4d look_at_matrix(const CameraPose& pose) {
  const Eigen::Vector3d eye = to_eigen(pose.eye);
  const Eigen::Vector3d forward = (to_eigen(pose.target) - eye).normalized();
  const Eigen::Vector3d right = forward.cross(to_eigen(pose.up)).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(eye);
  m(1, 3) = -up.dot(eye);
  m(2, 3) = forward.dot(eye);
  return m;
}

Eigen::Matrix4d pose_matrix(const std::array<double, 4>& q, const Vec3& position) {
  const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);  // Eigen takes w first
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (rotation.squaredNorm() > 0.0) m.block<3, 3>(0, 0) = rotation.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = to_eigen(position);
  return m;
}

Eigen::Matrix4d planar_shadow_matrix(const Eigen::Vector3d& plane_normal,
                                     const Eigen::Vector3d& towards_light) {
  const Eigen::Vector4d plane(plane_normal.x(), plane_normal.y(), plane_normal.z(), 0.0);
  const Eigen::Vector4d light(towards_light.x(), towards_light.y(), towards_light.z(), 0.0);
  return plane_normal.dot(towards_light) * Eigen::Matrix4d::Identity() - light * plane.transpose();
}

}  // namespace felis::render
