#include "engine/reflex/hindlimb_reflex.hpp"

#include <algorithm>

#include "engine/reflex/muscle_layout.hpp"
#include "engine/reflex/sensor_signals.hpp"

namespace felis::reflex {
namespace {

// (l_m - l_off) for hindlimb muscle m of a swing law, in the configured length unit and
// rectification.
double stretch(const HindlimbInputs& in, const ControllerParams& p, int muscle, double offset) {
  const double l =
      length_signal(in.fibre_length[muscle], in.optimal_length[muscle], p.options.length_measure);
  return stretch_term(l, offset, p.options.stretch_rectification);
}

// The same for a stance law: counted from l_opt or, with stretch_reference = standing, from the
// muscle's standing fibre length.
double stance_stretch(const HindlimbInputs& in, const ControllerParams& p, int muscle,
                      double offset) {
  const double l = stance_length_signal(in.fibre_length[muscle], in.optimal_length[muscle],
                                        in.standing_length[muscle], p.options);
  return stretch_term(l, offset, p.options.stretch_rectification);
}

// The factor on VA's swing postural reflex (options.va_swing_reflex). With ip_gated it fades with
// the hip-flexor burst: a stretched knee extensor otherwise brakes the knee flexion that lifts the
// foot (the shipped trot's hind feet slid for 0.13 s), while cats' vastii are silent through the
// flexion of swing. With silent it is off until the reach set points take over.
double va_swing_reflex_gate(VaSwingReflex mode, double Y_IP) {
  switch (mode) {
    case VaSwingReflex::ip_gated:
      return 1.0 - std::clamp(Y_IP, 0.0, 1.0);
    case VaSwingReflex::silent:
      return 0.0;
    case VaSwingReflex::full:
      break;
  }
  return 1.0;
}

}  // namespace

std::array<double, 4> hindlimb_stance_stimulation(const HindlimbInputs& in,
                                                  const ControllerParams& p) {
  std::array<double, 4> s{};
  // Eq 8: S_BFA = S_0,BFA + G_BFA^F F_leg . G_BFA^l (l_CE,BFA - l_off,BFA)
  s[hind::BFA] =
      p.S0_BFA + combine_stretch_force(p.G_BFA_F * in.F_leg,
                                       p.G_BFA_L * stance_stretch(in, p, hind::BFA, p.l_off_BFA),
                                       p.options.stretch_force_combination);
  // Eq 9: S_IP = S_0,IP + G_IP^f F_leg . G_IP^l (l_CE,IP - l_off,BFA)   [offset, sign: options]
  const double ip_offset =
      p.options.ip_stance_offset == IpStanceOffset::l_off_BFA ? p.l_off_BFA : p.l_off_IP;
  const double ip_sign = p.options.ip_stance_feedback_sign == FeedbackSign::positive ? 1.0 : -1.0;
  s[hind::IP] = p.S0_IP + ip_sign * combine_stretch_force(
                                        p.G_IP_F * in.F_leg,
                                        p.G_IP_L * stance_stretch(in, p, hind::IP, ip_offset),
                                        p.options.stretch_force_combination);
  // Eq 10: S_BFP = S_0,BFP + C_BFP^s - G_BFP^F F^A F^B
  const double interlimb =
      combine_interlimb_forces(in.F_A, in.F_B, p.options.interlimb_force_combination);
  s[hind::BFP] = p.S0_BFP + p.C_BFP_s - p.G_BFP_F * interlimb;
  // Eq 11: S_VA = S_0,VA + G_VA^F F^A F^B
  s[hind::VA] = p.S0_VA + p.G_VA_F * interlimb;
  // Support feedback (ours, 0 = printed): VA's own F+ (III-B-1 text), its own foot's load,
  // vestibular and postural reflexes.
  s[hind::VA] += p.G_VA_Fplus * in.own_force[hind::VA] + p.G_VA_Fleg * in.F_leg +
                 vestibular_feedback(in, p) + p.G_RG_VA * in.rg_extensor;
  // Stance sweep (ours, 0 = off): the hip's set point moves back through the extensor phase.
  const double sweep = p.stance_sweep_H * (in.stance_progress - 0.5);
  const std::array<double, 4> lambda{p.lambda_stance_IP + sweep, p.lambda_stance_BFA - sweep,
                                     p.lambda_stance_BFP, p.lambda_stance_VA};
  for (int m = 0; m < 4; ++m) {
    const bool proximal = m == hind::IP || m == hind::BFA;
    s[m] += stance_posture_feedback(in.fibre_length[m], in.optimal_length[m], in.fibre_velocity[m],
                                    proximal, lambda[m], p);
  }
  return clip_stimulations(s);
}

std::array<double, 4> hindlimb_swing_stimulation(const HindlimbInputs& in,
                                                 const ControllerParams& p) {
  const double Y_IP = pf_signal(in.Y, p.options.pf_IP);
  const double Y_BFP = pf_signal(in.Y, p.options.pf_BFP);
  std::array<double, 4> s{};
  // Eq 12: S_BFA = S_0,BFA - G_BFA^y Y_IP + G_BFA^{l,S} (l_CE,BFA - l_off,BFA)
  s[hind::BFA] = p.S0_BFA - p.G_BFA_Y * Y_IP + p.G_BFA_LS * stretch(in, p, hind::BFA, p.l_off_BFA);
  // Eq 13: S_IP = S_0,IP + G_IP^y Y_IP + G_IP^{l,S} (l_CE,IP - l_off,IP)
  s[hind::IP] = p.S0_IP + p.G_IP_Y * Y_IP + p.G_IP_LS * stretch(in, p, hind::IP, p.l_off_IP);
  // Eq 14: S_VA = S_0,VA - G_VA^y Y_IP + C_VA
  s[hind::VA] = p.S0_VA - p.G_VA_Y * Y_IP + p.C_VA;
  // Eq 15: S_BFP = S_0,BFP + G_BFP^y Y_BFP - C_BFP + G_BFP^F F_leg   (G_BFP^F here = G_BFP_FS)
  s[hind::BFP] = p.S0_BFP + p.G_BFP_Y * Y_BFP - p.C_BFP + p.G_BFP_FS * in.F_leg;
  // Postural reflex of the swing leg (ours, 0 = printed; options.swing_posture), or its reach set
  // points late in the flexor phase (swing_reach_onset) and while it lands (swing_landing).
  const std::array<double, 4> own_Y{Y_IP, Y_IP, Y_BFP, Y_IP};
  const std::array<double, 4> lambda{p.lambda_IP, p.lambda_BFA, p.lambda_BFP, p.lambda_VA};
  const std::array<double, 4> reach{p.lambda_reach_IP, p.lambda_reach_BFA, p.lambda_reach_BFP,
                                    p.lambda_reach_VA};
  const bool reaching = in.landing || in_swing_reach(in.swing_progress, p);
  // RG flexor drive of the knee flexor through the flexion (ours, G_RG_BFP = 0 as printed).
  if (!reaching) s[hind::BFP] += p.G_RG_BFP * in.rg_flexor;
  const double va_gate = va_swing_reflex_gate(p.options.va_swing_reflex, Y_IP);
  for (int m = 0; m < 4; ++m) {
    s[m] += reaching
                ? swing_set_point_feedback(in.fibre_length[m], in.optimal_length[m],
                                           in.fibre_velocity[m], reach[m], p)
                : (m == hind::VA ? va_gate : 1.0) *
                      swing_posture_feedback(in.fibre_length[m], in.optimal_length[m],
                                             in.fibre_velocity[m], in.Y, own_Y[m], lambda[m], p);
  }
  return clip_stimulations(s);
}

}  // namespace felis::reflex
