// Conversions from physical sensor values to the signals the reflex laws read, per the options.
#pragma once

#include <algorithm>
#include <array>

#include "engine/reflex/controller_params.hpp"

namespace felis::reflex {

// Force signal F of eqs 8-20 from a foot's normal ground force [N] (see ForceMeasure).
// body_weight_newton = m g of the whole animal [N], > 0.
double force_signal(double normal_force_newton, double body_weight_newton, ForceMeasure measure);

// Length signal l of "(l - l_off)" from fibre length l_ce [m] and optimal fibre length l_opt [m]
// (see LengthMeasure). l_opt must be > 0 for normalised_deviation.
double length_signal(double fibre_length, double optimal_length, LengthMeasure measure);

// Length signal l of a stance law's "(l - l_off)" (eqs 8, 9, 16, 17): length_signal() with
// options.stretch_reference = optimal; with standing, counted from the standing fibre length
// l_stand [m] instead of l_opt: l_CE - l_stand (deviation), (l_CE - l_stand) / l_opt
// (normalised_deviation). (validate() refuses standing with an absolute length measure.)
double stance_length_signal(double fibre_length, double optimal_length, double standing_length,
                            const InterpretationOptions& options);

// The stretch term (l - l_off), or max(0, l - l_off) with positive_part rectification.
double stretch_term(double length, double offset, StretchRectification rectification);

// Selects Y_1 or Y_2 from a leg's two PF outputs.
inline double pf_signal(const std::array<double, 2>& Y, PfSource source) {
  return source == PfSource::Y1 ? Y[0] : Y[1];
}

// "G^F F . G^l (l - l_off)" of eqs 8, 9, 16, 17: the product (printed) or the sum of the parts.
inline double combine_stretch_force(double force_part, double stretch_part,
                                    StretchForceCombination rule) {
  return rule == StretchForceCombination::product ? force_part * stretch_part
                                                  : force_part + stretch_part;
}

// "F^A F^B" of eqs 10-11: the product (printed) or the sum.
inline double combine_interlimb_forces(double F_A, double F_B, InterlimbForceCombination rule) {
  return rule == InterlimbForceCombination::product ? F_A * F_B : F_A + F_B;
}

// Postural stretch and velocity reflex added to the stance laws (ours, docs/model.md
// "Support feedback"): G_L (l_CE / l_opt - 1 - lambda) + G_V v_CE / l_opt with the distal gains
// (G_stance_L, G_stance_V) or, for hip and shoulder muscles, the proximal ones (G_stance_Lp,
// G_stance_Vp); lambda = the muscle's lambda_stance_m. 0 when the gains are 0 (as printed).
double stance_posture_feedback(double fibre_length, double optimal_length, double fibre_velocity,
                               bool proximal, double lambda, const ControllerParams& params);
// The swing laws' postural reflex of one muscle: with swing_posture gated,
// (1 - max(Y_1, Y_2)) [G_swing_L (l_CE / l_opt - 1) + G_swing_V v_CE / l_opt]; with shifted,
// G_swing_L (l_CE / l_opt - 1 - lambda Y_m) + G_swing_V v_CE / l_opt; with held, the same with
// Y_m = 1 (the set point stays shifted for the whole swing law).
// Y = the leg's PF outputs, Y_m = the muscle's own PF signal, lambda its set-point shift.
double swing_posture_feedback(double fibre_length, double optimal_length, double fibre_velocity,
                              const std::array<double, 2>& Y, double Y_m, double lambda,
                              const ControllerParams& params);

// The swing laws' set-point reflex of one muscle: G_swing_L (l_CE / l_opt - 1 - lambda) +
// G_swing_V v_CE / l_opt. swing_posture_feedback uses it with its shifted or held set point, the
// swing reach (swing_reach_onset) with lambda_reach_m whatever options.swing_posture.
double swing_set_point_feedback(double fibre_length, double optimal_length, double fibre_velocity,
                                double lambda, const ControllerParams& params);
// True once a leg is further than swing_reach_onset through its RG flexor phase.
inline bool in_swing_reach(double swing_progress, const ControllerParams& params) {
  return swing_progress > params.swing_reach_onset;
}
// The factor on the heave reflex's gain at the CPG's descending drive c: max(0, 1 +
// heave_drive_slope (c - 1)); 1 at c = 1 and at every drive with heave_drive_slope = 0.
inline double heave_drive_scale(double drive, const ControllerParams& p) {
  return std::max(0.0, 1.0 + p.heave_drive_slope * (drive - 1.0));
}
// The vestibular support term of VA / EE in stance: G_tilt_roll side_drop + G_tilt_roll_rate
// side_drop_rate + G_tilt_pitch girdle_drop + G_tilt_pitch_rate girdle_drop_rate + G_heave_rate
// sink_rate, for any limb inputs with those five fields.
template <class LimbInputs>
double vestibular_feedback(const LimbInputs& in, const ControllerParams& p) {
  const bool low_only = p.options.vestibular_side == VestibularSide::low;
  const auto part = [low_only](double x) { return low_only ? std::max(0.0, x) : x; };
  return part(p.G_tilt_roll * in.side_drop) + part(p.G_tilt_roll_rate * in.side_drop_rate) +
         part(p.G_tilt_pitch * in.girdle_drop) + part(p.G_tilt_pitch_rate * in.girdle_drop_rate) +
         part(p.G_heave_rate * in.sink_rate);
}

// Clips a stimulation to the muscle's valid range [kMinStimulation, kMaxStimulation];
// NaN becomes kMinStimulation so a bad input can never drive a muscle.
double clip_stimulation(double stimulation);

}  // namespace felis::reflex

namespace felis::reflex {

// clip_stimulation applied to every element.
template <std::size_t N>
std::array<double, N> clip_stimulations(std::array<double, N> stimulations) {
  for (double& value : stimulations) value = clip_stimulation(value);
  return stimulations;
}

}  // namespace felis::reflex
