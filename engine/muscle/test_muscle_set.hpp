// A 20-muscle set built in code for engine/muscle's own tests and benchmark. Each muscle crosses
// the joints its name implies, with the torque sign of its action (IP flexes the hip, VA extends
// the knee, ...), but every number is round and made up: this is not the cat. The cat's muscles
// are written once, in configs/models/cat.yaml, and tested through the model loader
// (scenarios/muscle_loader_test.cpp).
#pragma once

#include <array>

#include "engine/muscle/muscle_set.hpp"

namespace felis::muscle::testing {

// Arms of the set [m]: every crossing 10 mm, except BFP's knee crossing at 20 mm (so a test can
// tell the two crossings of the biarticular muscle apart).
constexpr double kArm = 0.010;
constexpr double kBfpKneeArm = 0.020;

// The posture the set is referenced to [rad], joint index 3 * leg + k.
inline std::array<double, kNumJoints> test_reference_posture() {
  constexpr std::array<double, 3> fore{0.6, -0.7, -0.3};
  constexpr std::array<double, 3> hind{-0.7, 1.6, -1.2};
  std::array<double, kNumJoints> q{};
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int k = 0; k < 3; ++k) q[3 * leg + k] = leg_is_forelimb(leg) ? fore[k] : hind[k];
  return q;
}

inline MuscleSetSpec test_muscle_set() {
  struct Crossing {
    int joint, sign;
  };
  struct Row {
    int count;
    Crossing first, second;
  };
  // Joints 0 hip/shoulder, 1 knee/elbow, 2 ankle/wrist.
  constexpr std::array<Row, 6> fore{{{1, {0, -1}, {}},       // SF
                                     {1, {0, +1}, {}},       // SE
                                     {1, {1, -1}, {}},       // EF
                                     {1, {1, +1}, {}},       // EE
                                     {1, {2, +1}, {}},       // WF
                                     {1, {2, -1}, {}}}};     // WE
  constexpr std::array<Row, 4> hind{{{1, {0, -1}, {}},       // IP
                                     {1, {0, +1}, {}},       // BFA
                                     {2, {0, +1}, {1, +1}},  // BFP
                                     {1, {1, -1}, {}}}};     // VA
  const std::array<double, kNumJoints> q_ref = test_reference_posture();
  MuscleSetSpec spec;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < muscles_in_leg(leg); ++k) {
      const Row& row = leg_is_forelimb(leg) ? fore[k] : hind[k];
      MuscleSpec m;
      m.name = muscle_short_name(muscle_index(leg, k));
      m.leg = leg;
      m.params.f_max = 100.0;
      m.params.l_opt = 0.030;
      m.params.l_slack = 0.050;
      m.params.v_max = 10.0;
      m.geometry.num_crossings = row.count;
      for (int c = 0; c < row.count; ++c) {
        const Crossing& x = c == 0 ? row.first : row.second;
        JointCrossing& j = m.geometry.crossings[c];
        j.joint = x.joint;
        j.sign = x.sign;
        j.r = c == 1 ? kBfpKneeArm : kArm;
        j.phi_ref = q_ref[3 * leg + x.joint];
        j.phi_max = j.phi_ref;
      }
      spec.muscles.push_back(m);
    }
  }
  return spec;
}

}  // namespace felis::muscle::testing
