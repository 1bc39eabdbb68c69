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
  // Planar chain in the leg's plane: a segment at absolute angle a points along (-sin a, -cos a)
  // in (forward, down-the-plane); the plane is tilted outward by the splay about x.
  double forward = 0.0, drop = 0.0, absolute = 0.0;
  for (int k = 0; k < 3; ++k) {
    absolute += joint_angles[k];
    forward -= leg.segments[k].length * std::sin(absolute);
    drop += leg.segments[k].length * std::cos(absolute);
  }
  Vec3 p = leg.attachment;
  p[0] += forward;
  p[1] += leg_side(leg) * std::sin(leg.splay) * drop;
  p[2] -= std::cos(leg.splay) * drop;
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
