#include "engine/body/model_spec.hpp"

#include <cmath>

namespace felis::body {

double ModelSpec::total_mass() const {
  double mass = torso.mass;
  for (const LegSpec& leg : legs)
    for (const SegmentSpec& segment : leg.segments) mass += segment.mass;
  return mass;
}

Vec3 distal_offset(const LegSpec& leg, const std::array<double, 3>& joint_angles) {
  // Planar chain in the x-z plane: a segment at absolute angle a points along (-sin a, 0, -cos a).
  Vec3 p = leg.attachment;
  double absolute = 0.0;
  for (int k = 0; k < 3; ++k) {
    absolute += joint_angles[k];
    p[0] -= leg.segments[k].length * std::sin(absolute);
    p[2] -= leg.segments[k].length * std::cos(absolute);
  }
  return p;
}

double standing_torso_height(const ModelSpec& model) {
  double height = 0.0;
  for (const LegSpec& leg : model.legs) {
    const std::array<double, 3> ref{leg.joints[0].reference, leg.joints[1].reference,
                                    leg.joints[2].reference};
    const Vec3 foot = distal_offset(leg, ref);
    // The foot's lowest surface: its pad sphere, or the capsule's end cap if that is wider.
    const double pad = std::max(leg.foot_radius, leg.segments[2].radius);
    height = std::max(height, -foot[2] + pad);
  }
  return height;
}

}  // namespace felis::body
