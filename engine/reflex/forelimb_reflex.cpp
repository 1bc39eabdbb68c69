#include "engine/reflex/forelimb_reflex.hpp"

#include "engine/reflex/muscle_layout.hpp"
#include "engine/reflex/sensor_signals.hpp"

namespace felis::reflex {
namespace {

// (l_m - l_off) for forelimb muscle m of a swing law, in the configured length unit and
// rectification.
double stretch(const ForelimbInputs& in, const ControllerParams& p, int muscle, double offset) {
  const double l =
      length_signal(in.fibre_length[muscle], in.optimal_length[muscle], p.options.length_measure);
  return stretch_term(l, offset, p.options.stretch_rectification);
}

// The same for a stance law: counted from l_opt or, with stretch_reference = standing, from the
// muscle's standing fibre length.
double stance_stretch(const ForelimbInputs& in, const ControllerParams& p, int muscle,
                      double offset) {
  const double l = stance_length_signal(in.fibre_length[muscle], in.optimal_length[muscle],
                                        in.standing_length[muscle], p.options);
  return stretch_term(l, offset, p.options.stretch_rectification);
}

// The muscle whose length drives SE's stretch reflex (printed: SF's).
int se_length_muscle(const ControllerParams& p) {
  return p.options.se_length_source == SeLengthSource::SF ? fore::SF : fore::SE;
}

// EE's baseline: S_0,SE as printed in eqs 18 and 24, or S0_EE.
double ee_baseline(const ControllerParams& p) {
  return p.options.ee_symbols == EeSymbols::printed ? p.S0_SE : p.S0_EE;
}

}  // namespace

std::array<double, 6> forelimb_stance_stimulation(const ForelimbInputs& in,
                                                  const ControllerParams& p) {
  const auto rule = p.options.stretch_force_combination;
  std::array<double, 6> s{};
  // Eq 16: S_SF = S_0,SF + G_SF^F F_leg . G_SF^l (l_CE,SF - l_off,SF) + G_SF^{F,A} F^A
  s[fore::SF] =
      p.S0_SF +
      combine_stretch_force(p.G_SF_F * in.F_leg,
                            p.G_SF_L * stance_stretch(in, p, fore::SF, p.l_off_SF), rule) +
      p.G_SF_FA * in.F_A;
  // Eq 17: S_SE = S_0,SE - G_SE^F F^A . G_SE^l (l_CE,SF - l_off,SF)
  s[fore::SE] =
      p.S0_SE - combine_stretch_force(
                    p.G_SE_F * in.F_A,
                    p.G_SE_L * stance_stretch(in, p, se_length_muscle(p), p.l_off_SF), rule);
  // Eq 18: S_EE = S_0,SE + G_SF^F F^A + C_EE   (printed symbols; or S0_EE, G_EE_F)
  const double ee_force_gain = p.options.ee_symbols == EeSymbols::printed ? p.G_SF_F : p.G_EE_F;
  s[fore::EE] = ee_baseline(p) + ee_force_gain * in.F_A + p.C_EE;
  // Eq 19: S_EF = S_0,EF
  s[fore::EF] = p.S0_EF;
  // Eq 20: S_WE = S_0,WE + G_WF^F F^A
  s[fore::WE] = p.S0_WE + p.G_WF_F * in.F_A;
  // Eq 21: S_WF = S_0,WF + C_WF
  s[fore::WF] = p.S0_WF + p.C_WF;
  // Support feedback (ours, 0 = printed): EE's own F+, vestibular and postural reflexes.
  s[fore::EE] += p.G_EE_Fplus * in.own_force[fore::EE] + vestibular_feedback(in, p) +
                 p.G_RG_EE * in.rg_extensor;
  // Stance sweep (ours, 0 = off): the shoulder's set point moves back through the extensor phase.
  const double sweep = p.stance_sweep_F * (in.stance_progress - 0.5);
  const std::array<double, 6> lambda{p.lambda_stance_SF + sweep, p.lambda_stance_SE - sweep,
                                     p.lambda_stance_EF,         p.lambda_stance_EE,
                                     p.lambda_stance_WF,         p.lambda_stance_WE};
  for (int m = 0; m < 6; ++m) {
    const bool proximal = m == fore::SF || m == fore::SE;
    s[m] += stance_posture_feedback(in.fibre_length[m], in.optimal_length[m], in.fibre_velocity[m],
                                    proximal, lambda[m], p);
  }
  return clip_stimulations(s);
}

std::array<double, 6> forelimb_swing_stimulation(const ForelimbInputs& in,
                                                 const ControllerParams& p) {
  const double Y_shoulder = pf_signal(in.Y, p.options.pf_shoulder);  // Y_SF = Y_SE
  const double Y_elbow = pf_signal(in.Y, p.options.pf_elbow);        // Y_EF = Y_EE
  const double Y_wrist = pf_signal(in.Y, p.options.pf_wrist);        // Y_WF = Y_WE
  std::array<double, 6> s{};
  // Eq 22: S_SF = S_0,SF + G_SF^y Y_SF + G_SF^l (l_CE,SF - l_off,SF)
  s[fore::SF] = p.S0_SF + p.G_SF_Y * Y_shoulder + p.G_SF_L * stretch(in, p, fore::SF, p.l_off_SF);
  // Eq 23: S_SE = S_0,SE - G_SE^Y Y_SE + G_SE^L (l_CE,SF - l_off,SF)
  s[fore::SE] =
      p.S0_SE - p.G_SE_Y * Y_shoulder + p.G_SE_L * stretch(in, p, se_length_muscle(p), p.l_off_SF);
  // Eq 24: S_EE = S_0,SE - G_EE^Y Y_EE + G_EE^L Y_EE (l_EE - (-l_off,EF))
  const double ee_offset =
      p.options.ee_swing_offset == EeSwingOffset::printed ? -p.l_off_EF : p.l_off_EF;
  s[fore::EE] = ee_baseline(p) - p.G_EE_Y * Y_elbow +
                p.G_EE_L * Y_elbow * stretch(in, p, fore::EE, ee_offset);
  // Eq 25: S_EF = S_0,EF - G_EF^Y (1 - Y_EF) + G_EF^L Y_EF (l_EF - l_off,EF)
  //         (or + G_EF^Y Y_EF with ef_swing_drive: excitatory)
  const double ef_drive = p.options.ef_swing_drive == EfSwingDrive::printed
                              ? -p.G_EF_Y * (1.0 - Y_elbow)
                              : p.G_EF_Y * Y_elbow;
  s[fore::EF] = p.S0_EF + ef_drive + p.G_EF_L * Y_elbow * stretch(in, p, fore::EF, p.l_off_EF);
  // Eq 26: S_WE = S_0,WE + G_WE^Y Y_WE
  s[fore::WE] = p.S0_WE + p.G_WE_Y * Y_wrist;
  // Eq 27: S_WF = S_0,WF + G_WF^Y (1 - Y_WF)
  s[fore::WF] = p.S0_WF + p.G_WF_Y * (1.0 - Y_wrist);
  // Postural reflex of the swing leg (ours, 0 = printed; options.swing_posture), or, for the
  // shoulder and elbow, its reach set points late in the flexor phase (swing_reach_onset) and
  // while it lands (swing_landing).
  const std::array<double, 6> own_Y{Y_shoulder, Y_shoulder, Y_elbow, Y_elbow, Y_wrist, Y_wrist};
  const std::array<double, 6> lambda{p.lambda_SF, p.lambda_SE, p.lambda_EF,
                                     p.lambda_EE, p.lambda_WF, p.lambda_WE};
  const std::array<double, 4> reach{p.lambda_reach_SF, p.lambda_reach_SE, p.lambda_reach_EF,
                                    p.lambda_reach_EE};
  const bool reaching = in.landing || in_swing_reach(in.swing_progress, p);
  for (int m = 0; m < 6; ++m) {
    const bool reaches = reaching && m != fore::WF && m != fore::WE;
    s[m] += reaches ? swing_set_point_feedback(in.fibre_length[m], in.optimal_length[m],
                                               in.fibre_velocity[m], reach[m], p)
                    : swing_posture_feedback(in.fibre_length[m], in.optimal_length[m],
                                             in.fibre_velocity[m], in.Y, own_Y[m], lambda[m], p);
  }
  return clip_stimulations(s);
}

}  // namespace felis::reflex
