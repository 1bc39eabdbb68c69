// The whole reflex layer for the four legs: picks stance or swing law per leg, feeds each law its
// own and the other legs' force afferents, and returns the 20 stimulations in the flat order
// LF[SF SE EF EE WF WE], RF[...], LH[IP BFA BFP VA], RH[...] (muscle_layout.hpp).
//
// Usage, once per control sample:
//   LegStanceDetectors detectors(params, body_weight);          // stance flags from foot forces
//   ReflexController reflex(params, body_weight, control_dt);
//   inputs.stance = detectors.update(inputs.ground_force);
//   std::array<double, 20> stimulation = reflex.step(inputs);
#pragma once

#include <array>

#include "engine/reflex/controller_params.hpp"
#include "engine/reflex/delay_line.hpp"
#include "engine/reflex/low_pass.hpp"
#include "engine/reflex/muscle_layout.hpp"

namespace felis::reflex {

struct ReflexInputs {
  std::array<bool, kNumLegs> stance{};               // true = stance law (eqs 8-11, 16-21)
  std::array<double, kNumLegs> ground_force{};       // [N] normal ground force on each foot
  std::array<double, kNumMuscles> fibre_length{};    // [m] l_CE, flat muscle order
  std::array<double, kNumMuscles> optimal_length{};  // [m] l_opt, flat muscle order
  // [m] l_CE of each muscle in the standing posture (the stance stretch reference with
  // options.stretch_reference = standing; unread with optimal). Must be > 0 when read.
  std::array<double, kNumMuscles> standing_length{};
  std::array<std::array<double, 2>, kNumLegs> Y{};  // [0, 1] PF_1, PF_2 output of each leg
  std::array<double, kNumLegs> rg_output{};         // [-] y_f - y_e of each leg's RG (G_RG_*)
  // [0, 1] each leg's progress through its RG extensor phase (RgPhaseClock; read only with
  // stance_sweep_H/F != 0).
  std::array<double, kNumLegs> stance_progress{0.5, 0.5, 0.5, 0.5};
  // [0, 1] each leg's progress through its RG flexor phase (RgPhaseClock; read only with
  // swing_reach_onset < 1).
  std::array<double, kNumLegs> swing_progress{};
  // Each leg is landing (SwingGate::landing; options.swing_landing): its swing law holds the reach
  // set points.
  std::array<bool, kNumLegs> landing{};
  // Support feedback (G_VA_Fplus, G_EE_Fplus, G_stance_L/V); unread while those gains are 0.
  std::array<double, kNumMuscles> muscle_force{};    // [N] MTU force, flat muscle order
  std::array<double, kNumMuscles> max_force{};       // [N] F_max, flat muscle order (> 0)
  std::array<double, kNumMuscles> fibre_velocity{};  // [m/s] v_CE, + lengthening
  double torso_roll = 0.0;        // [rad] about x (forward); + lowers the right side
  double torso_pitch = 0.0;       // [rad] about y (left); + lowers the nose
  double torso_roll_rate = 0.0;   // [rad/s]
  double torso_pitch_rate = 0.0;  // [rad/s]
  double torso_sink_rate = 0.0;   // [m/s] the torso's downward velocity, -v_z (G_heave_rate)
  double descending_drive = 1.0;  // [-] the RG's tonic drive c, the CPG input (heave_drive_slope)
};

class ReflexController {
 public:
  // params: validated and, with shared_table_rows = tied, resolved (resolve_shared_rows).
  // body_weight_newton: m g of the animal [N], > 0 (force and threshold normalisation).
  // control_dt: time between step() calls [s], > 0 (converts neural delays to samples).
  ReflexController(const ControllerParams& params, double body_weight_newton, double control_dt);

  // One control sample: the 20 stimulations, each in [0.01, 1].
  std::array<double, kNumMuscles> step(const ReflexInputs& inputs);

  // Forgets the delay-line and filter history.
  void reset();

  const ControllerParams& params() const { return params_; }  // as resolved
  double body_weight() const { return body_weight_; }

 private:
  ControllerParams params_;
  double body_weight_;
  std::array<DelayLine, kNumLegs> force_delays_;
  std::array<DelayLine, kNumMuscles> length_delays_;
  std::array<DelayLine, kNumMuscles> muscle_force_delays_;
  std::array<DelayLine, kNumMuscles> velocity_delays_;
  std::array<LowPass, kNumLegs> force_filters_;        // force_filter_tau
  std::array<LowPass, kNumMuscles> velocity_filters_;  // velocity_filter_tau
};

}  // namespace felis::reflex
