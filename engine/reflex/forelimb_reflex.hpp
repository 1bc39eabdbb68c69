// Forelimb muscle-reflex laws, paper eqs 16-21 (stance) and 22-27 (swing).
// Output order: SF, SE, EF, EE, WF, WE (see muscle_layout.hpp), each clipped to [0.01, 1].
#pragma once

#include <array>

#include "engine/reflex/controller_params.hpp"

namespace felis::reflex {

// The forelimb analogue of the paper's hindlimb afferents (docs/model.md (Reflex laws)):
// A = contralateral forelimb, B = ipsilateral hindlimb, C = contralateral hindlimb.
struct ForelimbInputs {
  // Force signals, in the unit of params.options.force_measure (default: per body weight).
  double F_leg = 0.0;  // this leg's foot
  double F_A = 0.0;    // contralateral forelimb
  double F_B = 0.0;    // ipsilateral hindlimb (no forelimb law reads it; kept for completeness)
  double F_C = 0.0;    // contralateral hindlimb (likewise unused)
  std::array<double, 6> fibre_length{};     // [m] l_CE of SF, SE, EF, EE, WF, WE
  std::array<double, 6> optimal_length{};   // [m] l_opt of SF, SE, EF, EE, WF, WE
  std::array<double, 6> standing_length{};  // [m] l_CE in the standing posture (stretch_reference)
  std::array<double, 6> own_force{};        // [F_max] F_m / F_max,m (support feedback)
  std::array<double, 6> fibre_velocity{};   // [m/s] v_CE, + lengthening (support feedback)
  std::array<double, 2> Y{};                // [0, 1] this leg's PF_1, PF_2 outputs
  double rg_extensor = 0.0;      // [-] max(0, -rg_output): the RG in its extensor phase (G_RG_EE)
  double stance_progress = 0.5;  // [0, 1] through the RG extensor phase (stance sweep)
  double swing_progress = 0.0;   // [0, 1] through the RG flexor phase (swing reach)
  bool landing = false;          // the swing law outlasts its burst (swing_landing): reach
  double side_drop = 0.0;        // [rad] torso roll that lowers this leg's side (vestibular reflex)
  double girdle_drop = 0.0;      // [rad] torso pitch that lowers this leg's girdle
  double side_drop_rate = 0.0;   // [rad/s] d/dt side_drop
  double girdle_drop_rate = 0.0;  // [rad/s] d/dt girdle_drop
  double sink_rate = 0.0;         // [m/s] the torso's downward velocity (G_heave_rate)
};

// Eqs 16-21. Uses params as given (call resolve_shared_rows first for tied Table I rows).
std::array<double, 6> forelimb_stance_stimulation(const ForelimbInputs& in,
                                                  const ControllerParams& params);
// Eqs 22-27.
std::array<double, 6> forelimb_swing_stimulation(const ForelimbInputs& in,
                                                 const ControllerParams& params);

}  // namespace felis::reflex
