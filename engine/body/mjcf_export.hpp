// The cat as a MuJoCo MJCF document (`felis export --mjcf`, bench/mujoco): the same bodies,
// inertias, hinges, ranges, contact shapes and knee–ankle spring as CatBody builds in Bullet, on
// the same ground, with the same timestep and gravity. Bullet-free and MuJoCo-free: plain text.
//
// The mapping (docs/performance.md, "MuJoCo side by side"):
//  - torso: a body with a free joint, a box geom and the box's inertia; segment k of a leg: a body
//    whose frame sits at its proximal joint (a hinge about +y), a capsule geom from the joint to
//    the next one, and the solid-cylinder inertia CatBody uses at the capsule's midpoint; the
//    splay is the first segment's fixed roll about x.
//  - the foot pad: a sphere (or, for a wide pad, a capsule across the leg) at the distal end,
//    omitted when it lies inside the foot capsule's end cap (as CatBody does).
//  - knee–ankle spring: a fixed tendon knee + ankle (coefficients 1) with the spring's stiffness,
//    damping and springlength = q_ref: MuJoCo applies -k (L - q_ref) - d dL/dt to both joints,
//    exactly CatBody's coupling torque.
//  - soft joint limits: MuJoCo's joint limit constraint on the same range (limited="true"). It is
//    not felis's spring beyond the limit (MuJoCo cannot express that); bench/mujoco_cat turns the
//    constraint off and applies felis's own limit torques instead.
//  - one motor per joint (gear 1): ctrl[j] is the joint torque j (index 3 * leg + k).
//  - keyframe "start": the scenario's start (reference posture, torso level at the reference
//    standing height + drop_height, start_velocity).
#pragma once

#include <string>

#include "engine/body/model_spec.hpp"

namespace felis::body {

// Element and attribute names used by the document (and by its readers).
std::string mjcf_body_name(int leg, int k);   // e.g. "LH_thigh"
std::string mjcf_joint_name(int leg, int k);  // e.g. "LH_knee"
constexpr const char* kMjcfTorsoName = "torso";
constexpr const char* kMjcfStartKey = "start";

// The whole MJCF document. The world's friction is the ground's and every cat geom's (MuJoCo takes
// the larger of two geoms' frictions; CatBody multiplies by 1). Bullet's base damping
// (world.linear_damping, angular_damping) has no MuJoCo counterpart: a non-zero value is named in
// a comment of the document, not exported.
std::string mjcf_document(const ModelSpec& model, const WorldSpec& world);

}  // namespace felis::body
