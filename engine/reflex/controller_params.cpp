#include "engine/reflex/controller_params.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace felis::reflex {

// The name of each entry is the field's own spelling, so the two cannot drift apart.
#define FELIS_PARAM(field, doc) \
  NamedParameter { #field, &params.field, doc }

std::vector<NamedParameter> controller_parameter_table(ControllerParams& params) {
  return {
      FELIS_PARAM(phi_1_H, "phi_1^(H), eq 1: activation time of hindlimb PF_1 [-]"),
      FELIS_PARAM(phi_2_H, "phi_2^(H), eq 1: activation time of hindlimb PF_2 [-]"),
      FELIS_PARAM(phi_1_F, "phi_1^(F), eq 1: activation time of forelimb PF_1 [-]"),
      FELIS_PARAM(phi_2_F, "phi_2^(F), eq 1: activation time of forelimb PF_2 [-]"),
      FELIS_PARAM(psi_1_H, "psi_1^(H), eq 1: firing duration of hindlimb PF_1 [-]"),
      FELIS_PARAM(psi_2_H, "psi_2^(H), eq 1: firing duration of hindlimb PF_2 [-]"),
      FELIS_PARAM(psi_1_F, "psi_1^(F), eq 1: firing duration of forelimb PF_1 [-]"),
      FELIS_PARAM(psi_2_F, "psi_2^(F), eq 1: firing duration of forelimb PF_2 [-]"),
      FELIS_PARAM(G_BFA_F, "G_BFA^F, eq 8: BFA local force gain [1/F]"),
      FELIS_PARAM(G_IP_F, "G_IP^f, eq 9: IP local force gain [1/F]"),
      FELIS_PARAM(G_BFA_L, "G_BFA^l, eq 8: BFA stance stretch gain [1/l]"),
      FELIS_PARAM(G_IP_L, "G_IP^l, eq 9: IP stance stretch gain [1/l]"),
      FELIS_PARAM(l_off_BFA, "l_off,BFA, eqs 8, 9, 12: BFA length offset [l]"),
      FELIS_PARAM(l_off_IP, "l_off,IP, eq 13: IP length offset [l]"),
      FELIS_PARAM(G_BFP_F, "G_BFP^F, eq 10: BFP interlimb force gain [1/F^2]"),
      FELIS_PARAM(G_VA_F, "G_VA^F, eq 11: VA interlimb force gain [1/F^2]"),
      FELIS_PARAM(C_BFP_s, "C_BFP^s (Table I C_BFP^SE), eq 10: BFP stance constant [-]"),
      FELIS_PARAM(G_BFA_Y, "G_BFA^y, eq 12: BFA inhibition by Y_IP [-]"),
      FELIS_PARAM(G_IP_Y, "G_IP^y, eq 13: IP drive by Y_IP [-]"),
      FELIS_PARAM(G_BFA_LS, "G_BFA^{l,S}, eq 12: BFA swing stretch gain [1/l]"),
      FELIS_PARAM(G_IP_LS, "G_IP^{l,S}, eq 13: IP swing stretch gain [1/l]"),
      FELIS_PARAM(G_VA_Y, "G_VA^y, eq 14: VA inhibition by Y_IP [-]"),
      FELIS_PARAM(C_VA, "C_VA, eq 14: VA swing constant [-]"),
      FELIS_PARAM(G_BFP_Y, "G_BFP^y, eq 15: BFP drive by Y_BFP [-]"),
      FELIS_PARAM(C_BFP, "C_BFP, eq 15: BFP swing constant [-]"),
      FELIS_PARAM(G_BFP_FS, "G_BFP^F of eq 15: BFP swing local force gain [1/F]"),
      FELIS_PARAM(G_SF_F, "G_SF^F, eqs 16 (and 18 as printed): SF local force gain [1/F]"),
      FELIS_PARAM(G_SF_L, "G_SF^l, eqs 16, 22: SF stretch gain [1/l]"),
      FELIS_PARAM(G_SE_L, "G_SE^l, eqs 17, 23: SE stretch gain [1/l]"),
      FELIS_PARAM(l_off_SF, "l_off,SF, eqs 16, 17, 22, 23: SF length offset [l]"),
      FELIS_PARAM(G_SF_FA, "G_SF^{F,A} (Table I G_SE^{F,A}), eq 16: SF gain on F^A [1/F]"),
      FELIS_PARAM(G_SE_F, "G_SE^F, eq 17: SE gain on F^A [1/F]"),
      FELIS_PARAM(G_EE_F, "EE gain on F^A in eq 18 when ee_symbols = own [1/F]"),
      FELIS_PARAM(C_EE, "C_EE, eq 18: EE stance constant [-]"),
      FELIS_PARAM(G_WF_F, "G_WF^F, eq 20: WE gain on F^A (printed symbol) [1/F]"),
      FELIS_PARAM(C_WF, "C_WF, eq 21: WF stance constant [-]"),
      FELIS_PARAM(G_SF_Y, "G_SF^y, eq 22: SF drive by Y_SF [-]"),
      FELIS_PARAM(G_SE_Y, "G_SE^Y, eq 23: SE inhibition by Y_SE [-]"),
      FELIS_PARAM(G_EF_Y, "G_EF^Y, eq 25: EF gain on (1 - Y_EF) [-]"),
      FELIS_PARAM(G_EE_Y, "G_EE^Y, eq 24: EE inhibition by Y_EE [-]"),
      FELIS_PARAM(G_EF_L, "G_EF^L, eq 25: EF stretch gain [1/l]"),
      FELIS_PARAM(G_EE_L, "G_EE^L, eq 24: EE stretch gain [1/l]"),
      FELIS_PARAM(l_off_EF, "l_off,EF, eqs 24, 25: elbow length offset [l]"),
      FELIS_PARAM(G_WF_Y, "G_WF^Y, eq 27: WF gain on (1 - Y_WF) [-]"),
      FELIS_PARAM(G_WE_Y, "G_WE^Y, eq 26: WE drive by Y_WE [-]"),
      FELIS_PARAM(S0_IP, "S_0,IP: baseline stimulation [-]"),
      FELIS_PARAM(S0_BFA, "S_0,BFA: baseline stimulation [-]"),
      FELIS_PARAM(S0_BFP, "S_0,BFP: baseline stimulation [-]"),
      FELIS_PARAM(S0_VA, "S_0,VA: baseline stimulation [-]"),
      FELIS_PARAM(S0_SF, "S_0,SF: baseline stimulation [-]"),
      FELIS_PARAM(S0_SE, "S_0,SE: baseline stimulation (EE's too, as printed) [-]"),
      FELIS_PARAM(S0_EF, "S_0,EF: baseline stimulation [-]"),
      FELIS_PARAM(S0_EE, "S_0,EE: baseline stimulation (ee_symbols = own) [-]"),
      FELIS_PARAM(S0_WF, "S_0,WF: baseline stimulation [-]"),
      FELIS_PARAM(S0_WE, "S_0,WE: baseline stimulation [-]"),
      FELIS_PARAM(G_VA_Fplus, "VA own-force feedback in stance, + G F_VA/F_max (ours) [-]"),
      FELIS_PARAM(G_EE_Fplus, "EE own-force feedback in stance, + G F_EE/F_max (ours) [-]"),
      FELIS_PARAM(G_stance_L, "stance stretch reflex + G (l_CE/l_opt - 1), distal (ours) [-]"),
      FELIS_PARAM(G_stance_V, "stance velocity reflex + G v_CE/l_opt, distal (ours) [s]"),
      FELIS_PARAM(G_stance_Lp, "stance stretch reflex, hip and shoulder muscles (ours) [-]"),
      FELIS_PARAM(G_stance_Vp, "stance velocity reflex, hip and shoulder muscles (ours) [s]"),
      FELIS_PARAM(lambda_stance_IP, "IP stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_BFA, "BFA stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_BFP, "BFP stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_VA, "VA stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_SF, "SF stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_SE, "SE stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_EF, "EF stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_EE, "EE stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_WF, "WF stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(lambda_stance_WE, "WE stance set-point shift (ours) [l_opt]"),
      FELIS_PARAM(G_swing_L, "swing stretch reflex + G (l_CE/l_opt - 1), every muscle (ours) [-]"),
      FELIS_PARAM(G_swing_V, "swing velocity reflex + G v_CE/l_opt, every muscle (ours) [s]"),
      FELIS_PARAM(lambda_IP, "IP swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_BFA,
                  "BFA swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_BFP,
                  "BFP swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_VA, "VA swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_SF, "SF swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_SE, "SE swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_EF, "EF swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_EE, "EE swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_WF, "WF swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(lambda_WE, "WE swing set-point shift per unit Y, swing_posture: shifted [l_opt]"),
      FELIS_PARAM(G_tilt_roll, "vestibular reflex on VA/EE per rad of side drop (ours) [1/rad]"),
      FELIS_PARAM(G_tilt_pitch, "vestibular reflex on VA/EE per rad of girdle drop (ours) [1/rad]"),
      FELIS_PARAM(G_tilt_roll_rate, "vestibular reflex per rad/s of side drop (ours) [s/rad]"),
      FELIS_PARAM(G_tilt_pitch_rate, "vestibular reflex per rad/s of girdle drop (ours) [s/rad]"),
      FELIS_PARAM(G_RG_VA, "VA stance drive per unit RG extensor output (ours) [-]"),
      FELIS_PARAM(G_RG_EE, "EE stance drive per unit RG extensor output (ours) [-]"),
      FELIS_PARAM(swing_onset_rg, "RG output that starts swing, swing_onset = cpg (ours) [-]"),
      FELIS_PARAM(swing_onset_delay, "no CPG-started swing before this time (ours) [s]"),
      FELIS_PARAM(swing_onset_unload,
                  "foot load below which a CPG swing begins, swing_onset_gate = unload (ours) "
                  "[body weight]"),
      FELIS_PARAM(stance_F_on, "stance detector: on threshold [body weight or N]"),
      FELIS_PARAM(stance_F_off, "stance detector: off threshold (< on) [body weight or N]"),
      FELIS_PARAM(force_delay, "neural delay of force afferents [s]"),
      FELIS_PARAM(length_delay, "neural delay of fibre-length afferents [s]"),
  };
}

#undef FELIS_PARAM

namespace {

template <class Enum>
NamedOption make_option(const char* name, Enum* field,
                        std::vector<std::pair<std::string, Enum>> choices, const char* doc) {
  NamedOption option;
  option.name = name;
  option.doc = doc;
  for (const auto& choice : choices) option.choices.push_back(choice.first);
  option.get = [field, choices]() {
    for (const auto& choice : choices) {
      if (choice.second == *field) return choice.first;
    }
    return std::string("?");
  };
  option.set = [field, choices](const std::string& value) {
    for (const auto& choice : choices) {
      if (choice.first == value) {
        *field = choice.second;
        return true;
      }
    }
    return false;
  };
  return option;
}

}  // namespace

std::vector<NamedOption> controller_option_table(ControllerParams& params) {
  InterpretationOptions& o = params.options;
  using SFC = StretchForceCombination;
  using IFC = InterlimbForceCombination;
  const std::vector<std::pair<std::string, PfSource>> pf{{"Y1", PfSource::Y1},
                                                         {"Y2", PfSource::Y2}};
  return {
      make_option("stretch_force_combination", &o.stretch_force_combination,
                  {{"product", SFC::product}, {"sum", SFC::sum}},
                  "eqs 8, 9, 16, 17: G^F F . G^l (l - l_off) as a product or a sum"),
      make_option("interlimb_force_combination", &o.interlimb_force_combination,
                  {{"product", IFC::product}, {"sum", IFC::sum}},
                  "eqs 10-11: F^A F^B as a product or a sum"),
      make_option("ip_stance_feedback_sign", &o.ip_stance_feedback_sign,
                  {{"positive", FeedbackSign::positive}, {"negative", FeedbackSign::negative}},
                  "eq 9: sign of the IP stance feedback term (printed +)"),
      make_option(
          "ip_stance_offset", &o.ip_stance_offset,
          {{"l_off_BFA", IpStanceOffset::l_off_BFA}, {"l_off_IP", IpStanceOffset::l_off_IP}},
          "eq 9: offset subtracted from IP's length (printed l_off,BFA)"),
      make_option("se_length_source", &o.se_length_source,
                  {{"SF", SeLengthSource::SF}, {"SE", SeLengthSource::SE}},
                  "eqs 17, 23: whose fibre length drives SE's stretch term (printed SF)"),
      make_option("ee_symbols", &o.ee_symbols,
                  {{"printed", EeSymbols::printed}, {"own", EeSymbols::own}},
                  "eqs 18, 24: EE uses S0_SE and G_SF_F (printed) or S0_EE and G_EE_F (own)"),
      make_option("ee_swing_offset", &o.ee_swing_offset,
                  {{"printed", EeSwingOffset::printed}, {"minus", EeSwingOffset::minus}},
                  "eq 24: (l_EE - (-l_off_EF)) = l_EE + l_off_EF (printed) or l_EE - l_off_EF"),
      make_option("ef_swing_drive", &o.ef_swing_drive,
                  {{"printed", EfSwingDrive::printed}, {"excitatory", EfSwingDrive::excitatory}},
                  "eq 25: - G_EF^Y (1 - Y_EF) as printed, or + G_EF^Y Y_EF"),
      make_option("swing_posture", &o.swing_posture,
                  {{"gated", SwingPosture::gated},
                   {"shifted", SwingPosture::shifted},
                   {"held", SwingPosture::held}},
                  "swing postural reflex: off during the PF burst, set point shifted by Y, or "
                  "shifted for the whole swing"),
      make_option("force_measure", &o.force_measure,
                  {{"body_weight", ForceMeasure::body_weight},
                   {"newton", ForceMeasure::newton},
                   {"leg_share", ForceMeasure::leg_share}},
                  "unit of the force signals: F/(m g), N, or F/(m g/4)"),
      make_option("length_measure", &o.length_measure,
                  {{"deviation", LengthMeasure::deviation},
                   {"absolute", LengthMeasure::absolute},
                   {"normalised_deviation", LengthMeasure::normalised_deviation}},
                  "unit of l in (l - l_off): l_CE - l_opt [m], l_CE [m], or l_CE/l_opt - 1"),
      make_option("stretch_rectification", &o.stretch_rectification,
                  {{"none", StretchRectification::none},
                   {"positive_part", StretchRectification::positive_part}},
                  "(l - l_off) as printed, or max(0, l - l_off) as in Geyer & Herr 2010"),
      make_option("pf_IP", &o.pf_IP, pf, "hindlimb: PF output used as Y_IP (eqs 12-14)"),
      make_option("pf_BFP", &o.pf_BFP, {{"Y2", PfSource::Y2}, {"Y1", PfSource::Y1}},
                  "hindlimb: PF output used as Y_BFP (eq 15)"),
      make_option("pf_shoulder", &o.pf_shoulder, pf,
                  "forelimb: PF output used as Y_SF = Y_SE (eqs 22-23)"),
      make_option("pf_elbow", &o.pf_elbow, {{"Y2", PfSource::Y2}, {"Y1", PfSource::Y1}},
                  "forelimb: PF output used as Y_EF = Y_EE (eqs 24-25)"),
      make_option("pf_wrist", &o.pf_wrist, {{"Y2", PfSource::Y2}, {"Y1", PfSource::Y1}},
                  "forelimb: PF output used as Y_WF = Y_WE (eqs 26-27)"),
      make_option("shared_table_rows", &o.shared_table_rows,
                  {{"tied", SharedTableRows::tied}, {"independent", SharedTableRows::independent}},
                  "Table I rows with two symbols: one parameter (tied) or two (independent)"),
      make_option("stance_threshold_unit", &o.stance_threshold_unit,
                  {{"body_weight", ThresholdUnit::body_weight}, {"newton", ThresholdUnit::newton}},
                  "unit of stance_F_on / stance_F_off"),
      make_option("swing_onset", &o.swing_onset,
                  {{"load", SwingOnset::load}, {"cpg", SwingOnset::cpg}},
                  "what ends stance: the foot unloading (printed) or also the RG flexor burst"),
      make_option("swing_end", &o.swing_end,
                  {{"touchdown", SwingEnd::touchdown}, {"burst", SwingEnd::burst}},
                  "what ends a CPG-started swing: touch-down, or also the RG flexor burst ending"),
      make_option("vestibular_side", &o.vestibular_side,
                  {{"both", VestibularSide::both}, {"low", VestibularSide::low}},
                  "vestibular reflex on every stance leg (signed) or on the low side only"),
      make_option(
          "stretch_reference", &o.stretch_reference,
          {{"optimal", StretchReference::optimal}, {"standing", StretchReference::standing}},
          "eqs 8, 9, 16, 17: stance stretch measured from l_opt (printed) or from the "
          "standing fibre length"),
      make_option("swing_onset_gate", &o.swing_onset_gate,
                  {{"none", SwingOnsetGate::none}, {"unload", SwingOnsetGate::unload}},
                  "swing_onset = cpg: the RG crossing alone starts the swing, or it also waits for "
                  "the foot load to fall below swing_onset_unload"),
  };
}

const std::vector<SharedRow>& shared_table_rows() {
  static const std::vector<SharedRow> rows{
      {"G_BFA_LS", "G_IP_LS"}, {"G_BFA_L", "G_IP_L"}, {"G_SF_L", "G_SE_L"},
      {"G_EF_L", "G_EE_L"},    {"G_BFP_F", "G_VA_F"}, {"G_BFA_F", "G_IP_F"},
      {"G_SF_Y", "G_SE_Y"},    {"G_EF_Y", "G_EE_Y"},  {"G_WF_Y", "G_WE_Y"},
  };
  return rows;
}

ControllerParams resolve_shared_rows(const ControllerParams& params) {
  ControllerParams resolved = params;
  if (params.options.shared_table_rows != SharedTableRows::tied) return resolved;
  auto table = controller_parameter_table(resolved);
  auto field = [&table](const char* name) -> double* {
    for (auto& entry : table) {
      if (entry.name == name) return entry.value;
    }
    throw std::logic_error(std::string("shared_table_rows: unknown parameter ") + name);
  };
  for (const SharedRow& row : shared_table_rows()) *field(row.secondary) = *field(row.primary);
  return resolved;
}

void validate(const ControllerParams& params) {
  ControllerParams copy = params;
  for (const auto& entry : controller_parameter_table(copy)) {
    if (!std::isfinite(*entry.value)) {
      throw std::invalid_argument("controller parameter " + entry.name + " is not finite");
    }
  }
  if (!(params.stance_F_off < params.stance_F_on)) {
    throw std::invalid_argument("stance_F_off must be below stance_F_on (hysteresis)");
  }
  if (params.stance_F_off < 0.0) {
    throw std::invalid_argument("stance_F_off must not be negative");
  }
  if (params.force_delay < 0.0 || params.length_delay < 0.0) {
    throw std::invalid_argument("neural delays must not be negative");
  }
  if (params.swing_onset_unload < 0.0) {
    throw std::invalid_argument("swing_onset_unload must not be negative");
  }
  if (params.options.stretch_reference == StretchReference::standing &&
      params.options.length_measure == LengthMeasure::absolute) {
    throw std::invalid_argument(
        "stretch_reference: standing needs length_measure deviation or normalised_deviation "
        "(an absolute length has no reference)");
  }
  if (params.swing_onset_delay < 0.0) {
    throw std::invalid_argument("swing_onset_delay must not be negative");
  }
  // Negative stretch or velocity gains of the support reflexes would push a stretched muscle to
  // relax and an accelerating joint to speed up: refuse them rather than run a runaway.
  for (double gain : {params.G_stance_L, params.G_stance_V, params.G_stance_Lp, params.G_stance_Vp,
                      params.G_swing_L, params.G_swing_V}) {
    if (gain < 0.0) {
      throw std::invalid_argument(
          "the postural reflex gains G_stance_L/V, G_stance_Lp/Vp, G_swing_L/V must not be "
          "negative");
    }
  }
}

}  // namespace felis::reflex
