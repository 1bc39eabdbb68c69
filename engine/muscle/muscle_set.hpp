// The 20 muscles of the cat, stepped together: 6 per forelimb (SF SE EF EE WF WE), 4 per hindlimb
// (IP BFA BFP VA); legs ordered LF RF LH RH; muscle index = first_muscle(leg) + k.
// Joint index = 3 * leg + k (k = 0 hip/shoulder, 1 knee/elbow, 2 ankle/wrist).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/common/legs.hpp"
#include "engine/muscle/geometry.hpp"
#include "engine/muscle/mtu.hpp"

namespace felis::muscle {

constexpr int kNumLegs = kLegCount;
constexpr int kNumJoints = 12;
constexpr int kNumMuscles = 20;
constexpr int kMusclesPerForelimb = 6;
constexpr int kMusclesPerHindlimb = 4;
using felis::kLegNames;  // engine/common/legs.hpp
constexpr std::array<const char*, 6> kForelimbMuscleNames{"SF", "SE", "EF", "EE", "WF", "WE"};
constexpr std::array<const char*, 4> kHindlimbMuscleNames{"IP", "BFA", "BFP", "VA"};

constexpr bool leg_is_forelimb(int leg) { return is_forelimb(leg); }
constexpr int muscles_in_leg(int leg) {
  return leg_is_forelimb(leg) ? kMusclesPerForelimb : kMusclesPerHindlimb;
}
// Index of the first muscle of a leg: LF 0, RF 6, LH 12, RH 16.
constexpr int first_muscle(int leg) {
  return leg <= 2 ? leg * kMusclesPerForelimb
                  : 2 * kMusclesPerForelimb + (leg - 2) * kMusclesPerHindlimb;
}
constexpr int muscle_index(int leg, int k) { return first_muscle(leg) + k; }
// Leg of muscle i.
constexpr int leg_of_muscle(int i) {
  return i < 12 ? i / kMusclesPerForelimb : 2 + (i - 12) / kMusclesPerHindlimb;
}
// "SF", "VA", ...: the muscle's name within its leg.
const char* muscle_short_name(int i);
// "LF_SF", "RH_VA", ...: the column prefix used by the recorder.
std::string muscle_full_name(int i);

struct MuscleSpec {
  std::string name;         // short name within the leg, e.g. "SF"
  int leg = 0;              // 0 LF, 1 RF, 2 LH, 3 RH
  MuscleParams params;      // mechanics
  MuscleGeometry geometry;  // crossings within the leg
};

// Plain description of all 20 muscles, in the fixed order above.
struct MuscleSetSpec {
  std::vector<MuscleSpec> muscles;
};

class MuscleSet {
 public:
  // The spec must hold kNumMuscles muscles whose legs follow the fixed order (throws
  // std::invalid_argument otherwise).
  explicit MuscleSet(MuscleSetSpec spec);

  // Activation = clip(initial_stim[i]) and l_CE at static equilibrium for the MTU lengths of the
  // given posture, so that an episode starts without a force transient.
  void init(const double joint_angles[kNumJoints], const double initial_stim[kNumMuscles]);
  void init(const double joint_angles[kNumJoints], double initial_stim);

  // Advances every muscle by dt with the MTU lengths of joint_angles (held for the step) and adds
  // the resulting joint torques (forces at the end of the step) into torques[12].
  void step(double dt, const double stim[kNumMuscles], const double joint_angles[kNumJoints],
            double torques[kNumJoints]);

  // Adds the torques of the current forces at joint_angles (no state change).
  void add_torques(const double joint_angles[kNumJoints], double torques[kNumJoints]) const;

  int size() const { return kNumMuscles; }
  const MuscleSetSpec& spec() const { return spec_; }
  const MuscleState& state(int i) const { return states_[i]; }
  double act(int i) const { return states_[i].act; }      // [-]
  double stim(int i) const { return states_[i].stim; }    // [-], clipped
  double force(int i) const { return states_[i].force; }  // N
  double l_ce(int i) const { return states_[i].l_ce; }    // m
  double l_ce_norm(int i) const { return states_[i].l_ce / spec_.muscles[i].params.l_opt; }
  double v_ce(int i) const { return states_[i].v_ce; }  // m/s, + lengthening
  double v_ce_norm(int i) const {                       // [v_max l_opt]
    const MuscleParams& p = spec_.muscles[i].params;
    return states_[i].v_ce / (p.v_max * p.l_opt);
  }
  double l_mtu(int i) const { return l_mtu_[i]; }  // m, at the last init/step
  bool clamped(int i) const { return states_[i].clamped; }

 private:
  void update_lengths(const double joint_angles[kNumJoints]);

  MuscleSetSpec spec_;
  std::array<double, kNumMuscles> l_ref_{};
  std::array<double, kNumMuscles> l_mtu_{};
  std::array<MuscleState, kNumMuscles> states_{};
  std::array<MtuConstants, kNumMuscles> constants_{};  // fixed reciprocals of the params
  // exp(-dt / tau_act) and exp(-dt / tau_deact) per muscle for cached_dt_ (saves an exp a step).
  double cached_dt_ = -1.0;
  std::array<double, kNumMuscles> rise_decay_{};
  std::array<double, kNumMuscles> fall_decay_{};
};

}  // namespace felis::muscle
