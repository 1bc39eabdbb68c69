#include "engine/reflex/reflex_controller.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/reflex/forelimb_reflex.hpp"
#include "engine/reflex/hindlimb_reflex.hpp"
#include "engine/reflex/sensor_signals.hpp"

namespace felis::reflex {
namespace {

template <std::size_t N>
std::array<DelayLine, N> make_delays(double delay_seconds, double dt) {
  std::array<DelayLine, N> lines;
  for (auto& line : lines) line = DelayLine(delay_in_samples(delay_seconds, dt));
  return lines;
}

// One leg's view of the (delayed) afferents: its own and the other legs' forces, its muscles'
// lengths, forces and velocities, its PF outputs and the torso attitude as it lowers this leg.
template <class LimbInputs>
void fill_limb_inputs(LimbInputs& in, int leg, const std::array<double, kNumLegs>& force,
                      const std::array<double, kNumMuscles>& length,
                      const std::array<double, kNumMuscles>& own_force,
                      const std::array<double, kNumMuscles>& velocity, const ReflexInputs& inputs,
                      double heave_scale, double own_share_A = 0.0) {
  const NeighbourLegs other = neighbour_legs(leg);
  in.F_leg = force[leg];
  // F^A: the A leg's load blended with the leg's own (own_share_A > 0: forelimbs only). A share of
  // 0 gives force[other.A] exactly.
  in.F_A = (1.0 - own_share_A) * force[other.A] + own_share_A * force[leg];
  in.F_B = force[other.B];
  in.F_C = force[other.C];
  const int first = first_muscle(leg);
  for (std::size_t m = 0; m < in.fibre_length.size(); ++m) {
    in.fibre_length[m] = length[first + m];
    in.optimal_length[m] = inputs.optimal_length[first + m];
    in.standing_length[m] = inputs.standing_length[first + m];
    in.own_force[m] = own_force[first + m];
    in.fibre_velocity[m] = velocity[first + m];
  }
  in.Y = inputs.Y[leg];
  in.rg_extensor = std::max(0.0, -inputs.rg_output[leg]);
  in.stance_progress = inputs.stance_progress[leg];
  in.swing_progress = inputs.swing_progress[leg];
  in.landing = inputs.landing[leg];
  // Left legs (LF, LH) drop with negative roll, right legs with positive roll; the forelimbs with
  // positive pitch (nose down), the hindlimbs with negative.
  const double side_sign = (leg == kLF || leg == kLH) ? -1.0 : 1.0;
  const double girdle_sign = is_forelimb(leg) ? 1.0 : -1.0;
  in.side_drop = side_sign * inputs.torso_roll;
  in.side_drop_rate = side_sign * inputs.torso_roll_rate;
  in.girdle_drop = girdle_sign * inputs.torso_pitch;
  in.girdle_drop_rate = girdle_sign * inputs.torso_pitch_rate;
  // The heave gain is G_heave_rate x heave_scale (heave_drive_scale); scaling the signal it
  // multiplies is the same product and keeps vestibular_feedback one sum of gain x signal.
  in.sink_rate = heave_scale * inputs.torso_sink_rate;
}

}  // namespace

ReflexController::ReflexController(const ControllerParams& params, double body_weight_newton,
                                   double control_dt)
    : params_(resolve_shared_rows(params)), body_weight_(body_weight_newton) {
  validate(params_);
  if (!(body_weight_newton > 0.0)) {
    throw std::invalid_argument("ReflexController: body weight must be > 0 N");
  }
  force_delays_ = make_delays<kNumLegs>(params_.force_delay, control_dt);
  length_delays_ = make_delays<kNumMuscles>(params_.length_delay, control_dt);
  muscle_force_delays_ = make_delays<kNumMuscles>(params_.force_delay, control_dt);
  velocity_delays_ = make_delays<kNumMuscles>(params_.length_delay, control_dt);
  force_filters_.fill(LowPass(params_.force_filter_tau, control_dt));
  velocity_filters_.fill(LowPass(params_.velocity_filter_tau, control_dt));
}

void ReflexController::reset() {
  for (auto& line : force_delays_) line.reset();
  for (auto& line : length_delays_) line.reset();
  for (auto& line : muscle_force_delays_) line.reset();
  for (auto& line : velocity_delays_) line.reset();
  for (auto& filter : force_filters_) filter.reset();
  for (auto& filter : velocity_filters_) filter.reset();
}

std::array<double, kNumMuscles> ReflexController::step(const ReflexInputs& inputs) {
  if (params_.options.stretch_reference == StretchReference::standing) {
    for (double l_stand : inputs.standing_length) {
      if (!(l_stand > 0.0))
        throw std::invalid_argument(
            "stretch_reference: standing needs every standing fibre length > 0");
    }
  }
  std::array<double, kNumLegs> force{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    force[leg] = force_delays_[leg].push(force_filters_[leg].step(
        force_signal(inputs.ground_force[leg], body_weight_, params_.options.force_measure)));
  }
  std::array<double, kNumMuscles> length{};
  for (int m = 0; m < kNumMuscles; ++m) length[m] = length_delays_[m].push(inputs.fibre_length[m]);
  // Own-muscle afferents (Ib force as F/F_max, II velocity), for the support feedback.
  std::array<double, kNumMuscles> own_force{};
  std::array<double, kNumMuscles> velocity{};
  for (int m = 0; m < kNumMuscles; ++m) {
    const double f_max = inputs.max_force[m];
    own_force[m] = muscle_force_delays_[m].push(f_max > 0.0 ? inputs.muscle_force[m] / f_max : 0.0);
    velocity[m] = velocity_delays_[m].push(velocity_filters_[m].step(inputs.fibre_velocity[m]));
  }

  const double heave_scale = heave_drive_scale(inputs.descending_drive, params_);
  std::array<double, kNumMuscles> stimulation{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int first = first_muscle(leg);
    if (is_forelimb(leg)) {
      ForelimbInputs in;
      // options.forelimb_force_A = own: the forelimb's F^A is its own load; otherwise the share
      // forelimb_own_load_A of it (0 = the other forelimb's load only).
      fill_limb_inputs(in, leg, force, length, own_force, velocity, inputs, heave_scale,
                       params_.options.forelimb_force_A == ForelimbForceA::own
                           ? 1.0
                           : params_.forelimb_own_load_A);
      const auto s = inputs.stance[leg] ? forelimb_stance_stimulation(in, params_)
                                        : forelimb_swing_stimulation(in, params_);
      for (int m = 0; m < kForelimbMuscles; ++m) stimulation[first + m] = s[m];
    } else {
      HindlimbInputs in;
      fill_limb_inputs(in, leg, force, length, own_force, velocity, inputs, heave_scale);
      in.rg_flexor = std::max(0.0, inputs.rg_output[leg]);
      const auto s = inputs.stance[leg] ? hindlimb_stance_stimulation(in, params_)
                                        : hindlimb_swing_stimulation(in, params_);
      for (int m = 0; m < kHindlimbMuscles; ++m) stimulation[first + m] = s[m];
    }
  }
  return stimulation;
}

}  // namespace felis::reflex
