#include "engine/muscle/muscle_set.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace felis::muscle {

const char* muscle_short_name(int i) {
  const int leg = leg_of_muscle(i);
  const int k = i - first_muscle(leg);
  return leg_is_forelimb(leg) ? kForelimbMuscleNames[k] : kHindlimbMuscleNames[k];
}

std::string muscle_full_name(int i) {
  return std::string(kLegNames[leg_of_muscle(i)]) + "_" + muscle_short_name(i);
}

MuscleSet::MuscleSet(MuscleSetSpec spec) : spec_(std::move(spec)) {
  if (static_cast<int>(spec_.muscles.size()) != kNumMuscles) {
    throw std::invalid_argument("MuscleSet: expected 20 muscles, got " +
                                std::to_string(spec_.muscles.size()));
  }
  for (int i = 0; i < kNumMuscles; ++i) {
    const MuscleSpec& m = spec_.muscles[i];
    if (m.leg != leg_of_muscle(i)) {
      throw std::invalid_argument("MuscleSet: muscle " + std::to_string(i) + " (" + m.name +
                                  ") must belong to leg " + kLegNames[leg_of_muscle(i)]);
    }
    for (int j = 0; j < m.geometry.num_crossings; ++j) {
      const int joint = m.geometry.crossings[j].joint;
      if (joint < 0 || joint > 2 || m.geometry.num_crossings > 2) {
        throw std::invalid_argument("MuscleSet: bad crossing of muscle " + m.name);
      }
    }
    if (!(m.params.l_opt > 0.0 && m.params.l_slack > 0.0 && m.params.f_max > 0.0 &&
          m.params.v_max > 0.0)) {
      throw std::invalid_argument("MuscleSet: non-positive f_max/l_opt/l_slack/v_max for " +
                                  m.name);
    }
    l_ref_[i] = reference_length(m.geometry, m.params.l_slack, m.params.l_opt);
    constants_[i] = mtu_constants(m.params);
  }
}

void MuscleSet::update_lengths(const double joint_angles[kNumJoints]) {
  for (int i = 0; i < kNumMuscles; ++i) {
    const MuscleSpec& m = spec_.muscles[i];
    l_mtu_[i] = mtu_length(m.geometry, l_ref_[i], joint_angles + 3 * m.leg);
  }
}

void MuscleSet::init(const double joint_angles[kNumJoints],
                     const double initial_stim[kNumMuscles]) {
  update_lengths(joint_angles);
  for (int i = 0; i < kNumMuscles; ++i) {
    states_[i] = equilibrium_state(spec_.muscles[i].params, l_mtu_[i], initial_stim[i]);
  }
}

void MuscleSet::init(const double joint_angles[kNumJoints], double initial_stim) {
  double stim[kNumMuscles];
  for (double& s : stim) s = initial_stim;
  init(joint_angles, stim);
}

void MuscleSet::step(double dt, const double stim[kNumMuscles],
                     const double joint_angles[kNumJoints], double torques[kNumJoints]) {
  update_lengths(joint_angles);
  if (dt != cached_dt_) {
    for (int i = 0; i < kNumMuscles; ++i) {
      const MuscleParams& p = spec_.muscles[i].params;
      rise_decay_[i] = std::exp(-dt / p.tau_act);
      fall_decay_[i] = std::exp(-dt / p.tau_deact);
    }
    cached_dt_ = dt;
  }
  for (int i = 0; i < kNumMuscles; ++i) {
    const MuscleParams& p = spec_.muscles[i].params;
    const double decay =
        clip_stimulation(stim[i], p) > states_[i].act ? rise_decay_[i] : fall_decay_[i];
    step_mtu(p, constants_[i], dt, stim[i], l_mtu_[i], decay, states_[i]);
  }
  add_torques(joint_angles, torques);
}

void MuscleSet::add_torques(const double joint_angles[kNumJoints],
                            double torques[kNumJoints]) const {
  for (int i = 0; i < kNumMuscles; ++i) {
    const MuscleSpec& m = spec_.muscles[i];
    add_joint_torques(m.geometry, joint_angles + 3 * m.leg, states_[i].force, torques + 3 * m.leg);
  }
}

}  // namespace felis::muscle
