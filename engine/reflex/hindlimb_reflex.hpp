// Hindlimb muscle-reflex laws, paper eqs 8-11 (stance) and 12-15 (swing).
// Output order: IP, BFA, BFP, VA (see muscle_layout.hpp), each clipped to [0.01, 1].
#pragma once

#include <array>

#include "engine/reflex/controller_params.hpp"

namespace felis::reflex {

struct HindlimbInputs {
  // Force signals, in the unit of params.options.force_measure (default: per body weight).
  double F_leg = 0.0;  // this leg's foot
  double F_A = 0.0;    // contralateral hindlimb
  double F_B = 0.0;    // ipsilateral forelimb
  double F_C = 0.0;    // contralateral forelimb (no hindlimb law reads it; kept for completeness)
  std::array<double, 4> fibre_length{};     // [m] l_CE of IP, BFA, BFP, VA
  std::array<double, 4> optimal_length{};   // [m] l_opt of IP, BFA, BFP, VA
  std::array<double, 4> standing_length{};  // [m] l_CE in the standing posture (stretch_reference)
  std::array<double, 4> own_force{};        // [F_max] F_m / F_max,m (support feedback)
  std::array<double, 4> fibre_velocity{};   // [m/s] v_CE, + lengthening (support feedback)
  std::array<double, 2> Y{};                // [0, 1] this leg's PF_1, PF_2 outputs
  double rg_extensor = 0.0;      // [-] max(0, -rg_output): the RG in its extensor phase (G_RG_VA)
  double rg_flexor = 0.0;        // [-] max(0, rg_output): the RG in its flexor phase (G_RG_BFP)
  double stance_progress = 0.5;  // [0, 1] through the RG extensor phase (stance sweep)
  double swing_progress = 0.0;   // [0, 1] through the RG flexor phase (swing reach)
  bool landing = false;          // the swing law outlasts its burst (swing_landing): reach
  double side_drop = 0.0;        // [rad] torso roll that lowers this leg's side (vestibular reflex)
  double girdle_drop = 0.0;      // [rad] torso pitch that lowers this leg's girdle
  double side_drop_rate = 0.0;   // [rad/s] d/dt side_drop
  double girdle_drop_rate = 0.0;  // [rad/s] d/dt girdle_drop
  double sink_rate = 0.0;         // [m/s] the torso's downward velocity (G_heave_rate)
};

// Eqs 8-11. Uses params as given (call resolve_shared_rows first for tied Table I rows).
std::array<double, 4> hindlimb_stance_stimulation(const HindlimbInputs& in,
                                                  const ControllerParams& params);
// Eqs 12-15.
std::array<double, 4> hindlimb_swing_stimulation(const HindlimbInputs& in,
                                                 const ControllerParams& params);

}  // namespace felis::reflex
