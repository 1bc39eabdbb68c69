// Plain description of the cat's body: what engine/body builds in Bullet.
// The engine never parses YAML: scenarios/model_loader fills these structs from
// configs/models/*.yaml.
//
// Frames and signs (see docs/model.md, "Body"):
//  - world: x forward, y left, z up; gravity along -z.
//  - every joint is a sagittal hinge about the +y axis of its parent segment. A positive joint
//  angle
//    rotates the child so that its distal end moves backward (-x) when the leg hangs down; joint
//    angles are zero when every segment of the leg hangs straight down (-z).
//  - a segment is a capsule from its proximal joint to its distal joint (the next joint, or the
//  foot).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/common/legs.hpp"

namespace felis::body {

using Vec3 = std::array<double, 3>;

// One rigid leg segment: a capsule hanging along -z from its proximal joint in the zero posture.
struct SegmentSpec {
  std::string name;     // e.g. "thigh"
  double length = 0.0;  // m, proximal joint to distal joint
  double radius = 0.0;  // m, capsule radius (collision and inertia shape)
  double mass = 0.0;    // kg
};

// The hinge at the proximal end of a segment.
struct JointSpec {
  std::string name;              // e.g. "hip"
  double lower = 0.0;            // rad, soft limit: a restoring torque acts below it
  double upper = 0.0;            // rad, soft limit: a restoring torque acts above it
  double reference = 0.0;        // rad, angle in the reference standing posture
  double limit_stiffness = 2.0;  // N m / rad beyond a limit
  double limit_damping = 0.02;   // N m s / rad beyond a limit (only while moving further out)
};

struct LegSpec {
  std::string name;                // LF, RF, LH, RH
  bool forelimb = false;           // shoulder/elbow/wrist (true) or hip/knee/ankle (false)
  Vec3 attachment{0.0, 0.0, 0.0};  // m, proximal joint position in the torso frame
  std::array<SegmentSpec, 3> segments;
  std::array<JointSpec, 3> joints;  // joints[k] is the proximal hinge of segments[k]
  double foot_radius = 0.01;        // m, sphere at the distal end of the last segment (contact pad)
  // m, side-to-side width of the pad: above 2 foot_radius the pad is a capsule of that overall
  // length lying across the leg (parallel to the torso's y axis); otherwise the sphere.
  double foot_width = 0.0;
  // rad, outward tilt of the leg's plane (and its hinge axes) about the torso's x axis: the foot
  // lies sin(splay) x (its drop) outside the proximal joint. The side is the sign of attachment y
  // (left legs y >= 0). 0 = the sagittal leg of the paper.
  double splay = 0.0;
};

// +1 for a left leg (attachment y >= 0), -1 for a right one: the outward direction of the splay.
inline double leg_side(const LegSpec& leg) { return leg.attachment[1] >= 0.0 ? 1.0 : -1.0; }

// Passive knee–ankle compliance of each hindlimb (paper III-A, "pantograph-like"): a torsional
// spring on q = knee + ankle, so the foot keeps its orientation relative to the thigh. Generalised
// torque -k (q - q_ref) - d dq/dt acts on both knee and ankle.
struct KneeAnkleCouplingSpec {
  bool enabled = true;
  double stiffness = 1.0;  // N m / rad
  double damping = 0.01;   // N m s / rad
  double q_ref = 0.0;      // rad; the loader sets it to knee_ref + ankle_ref when not given
};

struct TorsoSpec {
  Vec3 size{0.3, 0.1, 0.1};  // m, box edge lengths (x, y, z)
  double mass = 3.0;         // kg (trunk with head, neck and tail lumped)
};

struct ModelSpec {
  std::string name = "cat";
  TorsoSpec torso;
  std::array<LegSpec, 4> legs;  // order LF, RF, LH, RH
  KneeAnkleCouplingSpec knee_ankle;
  double total_mass() const;
};

// The physics world an episode runs in.
struct WorldSpec {
  double timestep = 0.001;     // s, physics step
  double gravity = 9.81;       // m/s^2, along -z
  double friction = 0.9;       // ground friction coefficient
  double slope = 0.0;          // rad, ground pitched about y; positive = uphill along +x
  int solver_iterations = 10;  // Bullet constraint solver iterations (at most, see below)
  // Bullet's m_leastSquaresResidualThreshold: the solver stops before solver_iterations once the
  // sum of squared impulse changes of an iteration falls to this (N^2 s^2); 0 = never early.
  double solver_residual_threshold = 0.0;
  double linear_damping = 0.0;  // Bullet multibody base damping (Bullet's default is 0.04)
  double angular_damping = 0.0;
  double drop_height = 0.0;            // m, start this far above the reference standing height
  Vec3 start_velocity{0.0, 0.0, 0.0};  // m/s, torso velocity at t = 0 (a push; world frame)
};

// Index helpers for the fixed layout: 4 legs x 3 joints, joint index = 3 * leg + k.
// The names: engine/common/legs.hpp.
constexpr int kNumLegs = kLegCount;
using felis::kJointsPerLeg;
constexpr int kNumJoints = kNumLegs * kJointsPerLeg;
enum Leg : int { LF = 0, RF = 1, LH = 2, RH = 3 };
using felis::joint_name;
using felis::kForelimbJointNames;
using felis::kHindlimbJointNames;
using felis::kLegNames;
// Position of the distal end (foot pad centre) of a leg in the torso frame, torso level, for the
// given three joint angles (forward kinematics of the planar chain).
Vec3 distal_offset(const LegSpec& leg, const std::array<double, 3>& joint_angles);

// Torso COM height above flat ground at which the lowest foot just touches it (pad sphere or the
// foot capsule's end cap, whichever is wider), in the reference posture with the torso level.
double standing_torso_height(const ModelSpec& model);

using felis::is_forelimb;

}  // namespace felis::body
