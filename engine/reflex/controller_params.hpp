// Every parameter of the paper's controller (Table I and eqs 1-27), by name, as plain numbers.
//
// Naming (ASCII, as the YAML files and the optimiser address them):
//   paper symbol        -> field          paper symbol          -> field
//   phi_i^(H), phi_i^(F)-> phi_i_H, phi_i_F  psi_i^(LEG)       -> psi_i_H, psi_i_F
//   G_m^F  (force gain) -> G_m_F          G_m^l / G_m^L (stretch gain, stance) -> G_m_L
//   G_m^{l,S} (stretch gain, swing) -> G_m_LS   G_m^y / G_m^Y (PF gain) -> G_m_Y
//   G_SF^{F,A}          -> G_SF_FA        G_BFP^F of eq 15 (swing) -> G_BFP_FS
//   l_off,m             -> l_off_m        C_BFP^s (eq 10) = C_BFP^SE (Table I) -> C_BFP_s
//   C_m                 -> C_m            S_0,m            -> S0_m
// Defaults are the paper's optimised values (Table I, "paper" column of configs/params/paper.yaml);
// fields the paper does not print carry our documented choice. Units of the gains follow the
// signal units chosen in InterpretationOptions: "per F" means per force-signal unit (default:
// per body weight), "per l" per length-signal unit (default: metre of l_CE - l_opt).
// How each ambiguity was read and why: docs/model.md (Reflex laws).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace felis::reflex {

// --- Interpretation options (one per ambiguity a reasonable reader could settle differently) ---

// How "G^F F . G^l (l - l_off)" combines (eqs 8, 9, 16, 17).
enum class StretchForceCombination {
  product,  // (G^F F) * (G^l (l - l_off)), as printed
  sum,      // (G^F F) + (G^l (l - l_off))
};
// How "F^A F^B" combines in eqs 10-11.
enum class InterlimbForceCombination {
  product,  // F^A * F^B, as printed
  sum,      // F^A + F^B
};
// Sign of the stance feedback term of eq 9 (printed +; the text says "negative force feedback").
enum class FeedbackSign { positive, negative };
// Which offset eq 9 subtracts from IP's fibre length.
enum class IpStanceOffset {
  l_off_BFA,  // as printed
  l_off_IP,   // IP's own offset, as in eq 13
};
// Whose fibre length drives SE's stretch term (eqs 17, 23).
enum class SeLengthSource {
  SF,  // as printed (l_CE,SF)
  SE,  // SE's own fibre length
};
// Symbols of the triceps (EE) laws, eqs 18 and 24.
enum class EeSymbols {
  printed,  // S_0,SE (eqs 18, 24) and G_SF^F (eq 18), as printed
  own,      // S0_EE and G_EE_F
};
// Offset term of eq 24, printed "(l_EE - (-l_off,EF))".
enum class EeSwingOffset {
  printed,  // l_EE + l_off_EF
  minus,    // l_EE - l_off_EF (the double minus read as a typo)
};
// How the swing legs' postural reflex (G_swing_L, G_swing_V) meets the PF signals.
enum class SwingPosture {
  gated,    // (1 - max(Y_1, Y_2)) x reflex: off during the PF burst, back for landing
  shifted,  // always on, its set point shifted by lambda_m Y_m (an equilibrium-point swing)
  held,     // always on, its set point shifted by lambda_m for the whole swing law (the RG burst
            // with swing_end: burst), whatever Y does
};
// Form of the PF term of eq 25 (S_EF).
enum class EfSwingDrive {
  printed,     // - G_EF^Y (1 - Y_EF): EF inhibited outside the PF burst, back to S_0,EF inside it
  excitatory,  // + G_EF^Y Y_EF: the PF burst excites the elbow flexor (lifts the paw)
};
// Unit of every force signal F_leg, F^A, F^B, F^C fed to the laws.
enum class ForceMeasure {
  newton,       // N
  body_weight,  // F / (m g)
  leg_share,    // F / (m g / 4): 1 when the weight is shared equally by four legs
};
// Unit of every length signal l in "(l - l_off)".
enum class LengthMeasure {
  absolute,              // l_CE [m]
  deviation,             // l_CE - l_opt [m]
  normalised_deviation,  // l_CE / l_opt - 1 [-]
};
// Whether stretch terms (l - l_off) may go negative (printed) or are half-wave rectified (Geyer).
enum class StretchRectification { none, positive_part };
// Which of the leg's two pattern-formation outputs drives a Y input.
enum class PfSource { Y1, Y2 };
// Table I lists several rows with two symbols and one value (e.g. "G_BFA^{L,S}, G_IP^{L,S}").
enum class SharedTableRows {
  tied,         // one parameter per row: the second symbol copies the first (resolve_shared_rows)
  independent,  // both symbols are separate parameters
};
// Unit of the stance detector thresholds stance_F_on / stance_F_off.
enum class ThresholdUnit { newton, body_weight };
// What ends a leg's stance (switches it to the swing laws).
enum class SwingOnset {
  load,  // only the foot unloading (force below stance_F_off), as the laws are printed
  cpg,   // also the leg's rhythm generator entering its flexor burst (rg output > swing_onset_rg),
         // the text of III-B: "the swing transition is initiated in the late stance phase ...
         // triggered by a signal from CPG"
};
// What ends a CPG-started swing (options.swing_onset = cpg only).
enum class SwingEnd {
  touchdown,  // the foot loaded again once the RG output is back below swing_onset_rg
  burst,      // also the RG flexor burst ending (output back below swing_onset_rg), loaded or not:
              // the stance law's extensors then bring the foot down (the RG extensor phase)
};

// Which stance legs the vestibular reflex (G_tilt_*) acts on (ours; docs/model.md).
enum class VestibularSide {
  both,  // every stance leg, signed: the low side's extensor gets more, the high side's less
  low,   // only the low side / girdle (the angle and rate terms each rectified at 0): the high
         // side's extensor keeps its drive, as in a trot its leg may be the only support there
};

// From which length the stretch terms (l - l_off) of the stance laws (eqs 8, 9, 16, 17) count.
enum class StretchReference {
  optimal,   // l_opt, as length_measure says (printed reading: l = l_CE - l_opt)
  standing,  // the muscle's fibre length in the standing posture (ReflexInputs::standing_length):
             // l = l_CE - l_stand (deviation) or (l_CE - l_stand) / l_opt (normalised_deviation)
};
// What else a CPG-started swing waits for (options.swing_onset = cpg only).
enum class SwingOnsetGate {
  none,    // the RG crossing alone starts the swing law
  unload,  // the swing law waits, after the crossing, until the foot's load has fallen below
           // swing_onset_unload (body weight); a burst that ends first starts no swing
};

struct InterpretationOptions {
  StretchForceCombination stretch_force_combination = StretchForceCombination::product;
  InterlimbForceCombination interlimb_force_combination = InterlimbForceCombination::product;
  FeedbackSign ip_stance_feedback_sign = FeedbackSign::positive;
  IpStanceOffset ip_stance_offset = IpStanceOffset::l_off_BFA;
  SeLengthSource se_length_source = SeLengthSource::SF;
  EeSymbols ee_symbols = EeSymbols::printed;
  EeSwingOffset ee_swing_offset = EeSwingOffset::printed;
  EfSwingDrive ef_swing_drive = EfSwingDrive::printed;
  SwingPosture swing_posture = SwingPosture::gated;
  ForceMeasure force_measure = ForceMeasure::body_weight;
  LengthMeasure length_measure = LengthMeasure::deviation;
  StretchRectification stretch_rectification = StretchRectification::none;
  PfSource pf_IP = PfSource::Y1;        // hindlimb Y_IP (eqs 12-14)
  PfSource pf_BFP = PfSource::Y2;       // hindlimb Y_BFP (eq 15)
  PfSource pf_shoulder = PfSource::Y1;  // forelimb Y_SF = Y_SE (eqs 22-23)
  PfSource pf_elbow = PfSource::Y2;     // forelimb Y_EF = Y_EE (eqs 24-25)
  PfSource pf_wrist = PfSource::Y2;     // forelimb Y_WF = Y_WE (eqs 26-27)
  SharedTableRows shared_table_rows = SharedTableRows::tied;
  ThresholdUnit stance_threshold_unit = ThresholdUnit::body_weight;
  SwingOnset swing_onset = SwingOnset::load;
  SwingEnd swing_end = SwingEnd::touchdown;
  VestibularSide vestibular_side = VestibularSide::both;
  StretchReference stretch_reference = StretchReference::optimal;
  SwingOnsetGate swing_onset_gate = SwingOnsetGate::none;
};

// All doubles come first and `options` last: the parameter-table test relies on that layout.
struct ControllerParams {
  // --- Pattern formation (eqs 1-2; used by engine/neural): mu = (30 - phi)/30, w = psi/50 ---
  double phi_1_H = 0.034;   // [-] activation time of PF_1, hindlimb (Table I: 0.034, -2..10)
  double phi_2_H = 0.230;   // [-] PF_2, hindlimb (Table I: 0.230)
  double phi_1_F = 3.934;   // [-] PF_1, forelimb (Table I: 3.934)
  double phi_2_F = 0.0143;  // [-] PF_2, forelimb (Table I: 0.0143)
  double psi_1_H = 13.234;  // [-] duration of PF_1 firing, hindlimb (Table I: 13.234, 5..45)
  double psi_2_H = 29.756;  // [-] PF_2, hindlimb (Table I: 29.756)
  double psi_1_F = 1.320;   // [-] PF_1, forelimb (Table I: 1.320, outside its own 5..45 range)
  double psi_2_F = 32.120;  // [-] PF_2, forelimb (Table I: 32.120)

  // --- Hindlimb, stance (eqs 8-11) ---
  double G_BFA_F = 3.455;   // [1/F] BFA force gain, eq 8 (Table I row "G_BFA^L, G_IP^L 0.5-3.5")
  double G_IP_F = 3.455;    // [1/F] IP force gain, eq 9 (same row; tied to G_BFA_F)
  double G_BFA_L = 1080.0;  // [1/l] BFA stretch gain, eq 8 (Table I: 1080, 300..1100)
  double G_IP_L = 1080.0;   // [1/l] IP stretch gain, eq 9 (tied to G_BFA_L)
  double l_off_BFA = 0.000247;  // [l] BFA length offset, eqs 8, 9, 12 (Table I: 0.000247)
  double l_off_IP = 0.000247;  // [l] IP length offset, eq 13 (not in Table I; = l_off_BFA, as eq 9)
  double G_BFP_F = 3.51;       // [1/F^2] BFP interlimb force gain, eq 10 (Table I: 3.51, 3.5..8.5)
  double G_VA_F = 3.51;        // [1/F^2] VA interlimb force gain, eq 11 (tied to G_BFP_F)
  double C_BFP_s = 0.9846;     // [-] BFP stance constant, eq 10 (Table I "C_BFP^SE": 0.9846)

  // --- Hindlimb, swing (eqs 12-15) ---
  double G_BFA_Y = 0.55;    // [-] BFA inhibition by Y_IP, eq 12 (not printed in Table I: mid-range)
  double G_IP_Y = 0.55;     // [-] IP drive by Y_IP, eq 13 (not printed in Table I: mid-range)
  double G_BFA_LS = 238.2;  // [1/l] BFA swing stretch gain, eq 12 (Table I: 238.2, 200..400)
  double G_IP_LS = 238.2;   // [1/l] IP swing stretch gain, eq 13 (tied to G_BFA_LS)
  double G_VA_Y = 0.836;    // [-] VA inhibition by Y_IP, eq 14 (Table I: 0.836)
  double C_VA = 0.161;      // [-] VA swing constant, eq 14 (Table I: 0.161)
  double G_BFP_Y = 0.242;   // [-] BFP drive by Y_BFP, eq 15 (Table I: 0.242)
  double C_BFP = 0.199;     // [-] BFP swing constant, eq 15 (Table I: 0.199)
  double G_BFP_FS = 0.379;  // [1/F] BFP swing force gain, eq 15 (Table I 2nd "G_BFP^F": 0.379)

  // --- Forelimb, stance (eqs 16-21) ---
  double G_SF_F = 6.952;       // [1/F] SF force gain, eq 16 (and EE in eq 18 as printed; 6.952)
  double G_SF_L = 50.2;        // [1/l] SF stretch gain, eqs 16, 22 (Table I: 50.2, 50..150)
  double G_SE_L = 50.2;        // [1/l] SE stretch gain, eqs 17, 23 (tied to G_SF_L)
  double l_off_SF = 0.000073;  // [l] SF length offset, eqs 16, 17, 22, 23 (Table I: 0.000073)
  double G_SF_FA = 2.02;       // [1/F] SF gain on F^A, eq 16 (Table I "G_SE^{F,A}": 2.02, 1..5)
  double G_SE_F = 255.199;     // [1/F] SE force gain on F^A, eq 17 (Table I: 255.199, 100..300)
  double G_EE_F = 6.952;       // [1/F] EE force gain, eq 18 with ee_symbols: own (not in Table I)
  double C_EE = 0.73;          // [-] EE stance constant, eq 18 (Table I: 0.73, 0.4..0.8)
  double G_WF_F = 1.0;         // [1/F] WE gain on F^A, eq 20 (printed G_WF^F; not in Table I)
  double C_WF = 0.2058;        // [-] WF stance constant, eq 21 (Table I: 0.2058)

  // --- Forelimb, swing (eqs 22-27) ---
  double G_SF_Y = 0.009;  // [-] SF drive by Y_SF, eq 22 (Table I "G_SF^Y, G_SE^Y": 0.009)
  double G_SE_Y = 0.009;  // [-] SE inhibition by Y_SE, eq 23 (tied to G_SF_Y)
  double G_EF_Y = 0.017;  // [-] EF gain, eq 25 (Table I 1st "G_EF^Y, G_EE^Y": 0.017)
  double G_EE_Y = 0.017;  // [-] EE inhibition by Y_EE, eq 24 (tied to G_EF_Y)
  double G_EF_L = 543.8;  // [1/l] EF stretch gain, eq 25 (Table I "G_EF^L, G_EE^L": 543.8)
  double G_EE_L = 543.8;  // [1/l] EE stretch gain, eq 24 (tied to G_EF_L)
  double l_off_EF = 0.0;  // [l] EF/EE length offset, eqs 24-25 (not in Table I: 0)
  double G_WF_Y = 0.095;  // [-] WF gain, eq 27 (Table I 2nd "G_EF^Y, G_EE^Y" read as wrist: 0.095)
  double G_WE_Y = 0.095;  // [-] WE drive by Y_WE, eq 26 (tied to G_WF_Y)

  // --- Baseline stimulations S_0 (not in Table I; our choice, docs/model.md (Reflex laws)) ---
  double S0_IP = 0.05;   // [-] tonic stimulation, iliopsoas
  double S0_BFA = 0.05;  // [-] biceps femoris anterior
  double S0_BFP = 0.05;  // [-] biceps femoris posterior
  double S0_VA = 0.05;   // [-] vastii
  double S0_SF = 0.05;   // [-] shoulder flexor
  double S0_SE = 0.05;   // [-] shoulder extensor (also EE's baseline as printed in eqs 18, 24)
  double S0_EF = 0.05;   // [-] elbow flexor (brachialis)
  double S0_EE = 0.05;   // [-] elbow extensor (triceps), used with ee_symbols: own
  double S0_WF = 0.05;   // [-] wrist flexor
  double S0_WE = 0.05;   // [-] wrist extensor

  // --- Support feedback added to the stance laws (ours, not printed; 0 = as printed) ---
  // The printed stance laws give the knee (VA, eq 11) and elbow (EE, eq 18) no feedback from their
  // own muscle, and no stance muscle any velocity feedback; without them no parameter set holds the
  // cat up (docs/walking-study.md). III-B-1 says VA "is stimulated with its own muscle activity
  // using F+" (Geyer's positive force feedback), which these gains make explicit.
  double G_VA_Fplus = 0.0;  // [1/F_max] VA own-force feedback in stance: + G F_VA / F_max,VA
  double G_EE_Fplus = 0.0;  // [1/F_max] EE own-force feedback in stance: + G F_EE / F_max,EE
  // Postural stretch reflex of a stance leg: + G_L (l_CE / l_opt - 1) + G_V v_CE / l_opt, with
  // one pair of gains for the knee, elbow and wrist muscles (VA, BFP; EF, EE, WF, WE) and one for
  // the hip and shoulder muscles (IP, BFA; SF, SE), which must let the leg sweep back.
  double G_stance_L = 0.0;   // [-] distal muscles, per unit of l_CE / l_opt - 1
  double G_stance_V = 0.0;   // [s] distal muscles, per l_opt/s (lengthening > 0)
  double G_stance_Lp = 0.0;  // [-] hip and shoulder muscles
  double G_stance_Vp = 0.0;  // [s] hip and shoulder muscles
  // Set-point shifts of that stance reflex, per muscle: + G_L (l_CE / l_opt - 1 - lambda_stance_m).
  // The reflex then holds the stance leg at the posture where l_CE = (1 + lambda) l_opt instead of
  // l_opt: a hip / shoulder extensor with lambda < 0 (and its flexor with lambda > 0) sweeps the
  // stance leg back past the swing's landing posture, which is the stride; a knee / elbow extensor
  // with lambda < 0 stays active at the short fibre lengths of a loaded stance leg.
  double lambda_stance_IP = 0.0, lambda_stance_BFA = 0.0;  // [l_opt]
  double lambda_stance_BFP = 0.0, lambda_stance_VA = 0.0;  // [l_opt]
  double lambda_stance_SF = 0.0, lambda_stance_SE = 0.0;   // [l_opt]
  double lambda_stance_EF = 0.0, lambda_stance_EE = 0.0;   // [l_opt]
  double lambda_stance_WF = 0.0, lambda_stance_WE = 0.0;   // [l_opt]
  // The same postural reflex in the swing laws (every muscle), gated by (1 - max(Y_1, Y_2)): off
  // while the PF burst drives the swing, back once it is over so the leg re-extends for landing.
  double G_swing_L = 0.0;  // [-] per unit of l_CE / l_opt - 1
  double G_swing_V = 0.0;  // [s] per l_opt/s
  // Set-point shifts of that reflex with swing_posture: shifted, per muscle, in units of l_opt per
  // unit of the muscle's PF signal (< 0: the muscle shortens the leg that way, e.g. IP flexes).
  double lambda_IP = 0.0, lambda_BFA = 0.0, lambda_BFP = 0.0, lambda_VA = 0.0;  // [l_opt]
  double lambda_SF = 0.0, lambda_SE = 0.0, lambda_EF = 0.0, lambda_EE = 0.0;    // [l_opt]
  double lambda_WF = 0.0, lambda_WE = 0.0;                                      // [l_opt]
  // Vestibular support reflex (ours): the knee and elbow extensors (VA, EE) of a stance leg get
  // + G_tilt_roll x (how far the torso's roll lowers this leg's side) + G_tilt_pitch x (how far the
  // pitch lowers this leg's girdle). Sagittal-hinge legs cannot step sideways, so roll can only be
  // corrected by leg length.
  double G_tilt_roll = 0.0;        // [1/rad]
  double G_tilt_pitch = 0.0;       // [1/rad]
  double G_tilt_roll_rate = 0.0;   // [s/rad] the same for the rate of that side drop
  double G_tilt_pitch_rate = 0.0;  // [s/rad] and of the girdle drop
  // RG extensor drive (ours): in the stance law VA (hindlimb) and EE (forelimb) get
  // + G x max(0, -rg_output), the leg's rhythm generator in its extensor phase, load or no load: a
  // leg that starts its stance in the air is driven to the ground by the CPG, not by F+ alone.
  double G_RG_VA = 0.0;  // [-] per unit of RG extensor output
  double G_RG_EE = 0.0;  // [-]
  // RG output above which a loaded leg starts its swing, with options.swing_onset = cpg [-].
  double swing_onset_rg = 0.0;
  // No CPG-started swing before this time [s] (the cat settles on four feet first).
  double swing_onset_delay = 0.0;
  // Foot load [body weight] below which a CPG-requested swing may begin, with
  // options.swing_onset_gate = unload (4 N for a 4 kg cat; a leg's share is 0.25).
  double swing_onset_unload = 0.1;

  // --- Sensing (ours) ---
  double stance_F_on = 0.05;   // stance starts when the foot force rises above this
                               // [body weight or N, see options.stance_threshold_unit]
  double stance_F_off = 0.02;  // stance ends when it falls below this (< stance_F_on)
  double force_delay = 0.0;    // [s] neural delay of the force afferents (Geyer: 0.005-0.02)
  double length_delay = 0.0;   // [s] neural delay of the fibre-length afferents

  InterpretationOptions options;
};

// Lowest and highest stimulation a muscle accepts (Geyer & Herr 2010).
constexpr double kMinStimulation = 0.01;
constexpr double kMaxStimulation = 1.0;

// A named numeric parameter bound to one field of a ControllerParams.
struct NamedParameter {
  std::string name;  // ASCII, e.g. "G_BFA_LS"
  double* value;     // the field
  std::string doc;   // paper symbol, equation, unit
};

// A named interpretation option bound to one enum field of a ControllerParams.
struct NamedOption {
  std::string name;                  // e.g. "stretch_force_combination"
  std::vector<std::string> choices;  // accepted spellings; choices[0] is the printed/default one
  std::string doc;
  std::function<std::string()> get;             // current choice
  std::function<bool(const std::string&)> set;  // false (and no change) for an unknown choice
};

// Every double field of `params`, by name (single source of truth for YAML and optimiser).
std::vector<NamedParameter> controller_parameter_table(ControllerParams& params);
// Every option of params.options, by name.
std::vector<NamedOption> controller_option_table(ControllerParams& params);

// Pairs (primary, secondary) of Table I rows that print two symbols with one value.
struct SharedRow {
  const char* primary;
  const char* secondary;
};
const std::vector<SharedRow>& shared_table_rows();

// With options.shared_table_rows == tied, returns a copy where every secondary symbol of a shared
// row equals its primary (e.g. G_IP_LS = G_BFA_LS); otherwise returns params unchanged.
// ReflexController applies this; the pure stimulation laws use the fields as given.
ControllerParams resolve_shared_rows(const ControllerParams& params);

// Throws std::invalid_argument when a value cannot work (stance_F_off >= stance_F_on, negative
// delays, a non-finite value).
void validate(const ControllerParams& params);

}  // namespace felis::reflex
