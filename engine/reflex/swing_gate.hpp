// Which law (stance or swing) a leg runs, from its foot load and, with swing_onset = cpg, its
// rhythm generator (options.swing_onset, docs/model.md "Swing onset").
//   load: swing while the foot is unloaded (the stance detector's flag), as the laws are printed.
//   cpg:  swing starts when the RG output rises through swing_onset_rg (the flexor burst begins)
//         and ends at the first sample with the foot loaded once the output is back below it.
//         A foot that bounces off the ground during the RG's stance phase keeps the stance law.
//         With swing_end = burst the swing also ends, loaded or not, once the output is back below
//         swing_onset_rg: the swing law runs for the flexor burst only. With swing_min_airborne
//         > 0 a foot that has been off the ground for less than that when the burst ends keeps
//         its swing law until it lands or has been that long in the air.
//         With swing_touchdown_airborne_H (hind leg) or _F (forelimb) > 0 a touch-down after at
//         least that long in the air ends the swing law at once, burst over or not.
//         With swing_onset_gate = unload the crossing only requests the swing: the leg keeps its
//         stance law until its foot load falls below swing_onset_unload (body weight), and a burst
//         that ends first (output back below swing_onset_rg) drops the request. With
//         swing_onset_unload_timeout > 0 a request that has waited that long starts the swing on
//         the loaded foot.
//         With swing_onset_early (forelimbs | all, for the legs it names) the swing law also
//         starts when the output, rising (the late extensor phase), is above swing_onset_early_rg
//         and the foot load is below swing_onset_unload, provided the foot has been loaded since
//         its last swing (so not during the drop at the start); such a swing ends, as above, only
//         once the burst has come (output above swing_onset_rg) and gone.
//         With swing_landing naming the leg, a swing law whose burst is over while the foot is in
//         the air does not end with the burst (whatever swing_end): the leg lands. The landing
//         lasts until the foot is loaded, or until swing_landing_timeout_H (hind leg) or _F
//         (forelimb) after the burst's end; a timeout of 0 means the leg does not land, so a search
//         can take the landing away continuously (a caller without a clock gets no timeout).
//         landing() tells the reflex laws, which hold the reach set points while it lasts.
// Deterministic, no timing of its own: one update per control sample.
#pragma once

#include <array>
#include <limits>

#include "engine/reflex/controller_params.hpp"

namespace felis::reflex {

// The time a caller without a clock passes: later than any swing_onset_delay.
constexpr double kNoTime = std::numeric_limits<double>::infinity();

class SwingGate {
 public:
  // early: this leg may start an early swing (options.swing_onset_early names it); landing: it
  // lands (options.swing_landing names it); forelimb: its landing timeout is the forelimbs'.
  explicit SwingGate(const ControllerParams& params, bool early = false, bool landing = false,
                     bool forelimb = false);

  // One sample at time t [s]: the leg's foot load flag (stance detector), RG output (y_f - y_e)
  // and foot load [body weight] (read only with swing_onset_gate = unload). Returns true when the
  // leg runs its stance law. Before swing_onset_delay no crossing starts a swing.
  // partner_loaded: with swing_onset_support = hind_pair, whether the other hind foot is loaded
  // (a hind leg's swing request then also waits for it; true = no such wait).
  bool update(bool loaded, double rg_output, double t = kNoTime, double load = 0.0,
              bool partner_loaded = true);
  bool stance_law() const { return !in_swing_; }
  // In its swing law after the burst, the foot still in the air (as of the last update).
  bool landing() const { return landing_; }
  // Back to the start: stance law, no RG crossing seen yet.
  void reset();

 private:
  SwingOnset onset_;
  SwingEnd end_;
  SwingOnsetGate onset_gate_;
  double threshold_;
  double unload_;
  double delay_;
  double unload_timeout_;      // s, 0 = wait for the unload until the burst ends
  double min_airborne_;        // s, 0 = a burst's end always ends the swing (swing_end = burst)
  double touchdown_airborne_;  // s, 0 = off: a touch-down after this long in the air ends it
  bool early_;
  double early_rg_;
  double landing_timeout_;      // s, the longest landing
  bool lands_;                  // this leg lands (options.swing_landing, landing_timeout_ > 0)
  bool landing_ = false;        // the leg is landing (its swing law outlasts its burst)
  double landing_since_ = 0.0;  // s, the burst's end that began the landing
  bool in_swing_ = false;
  bool burst_seen_ = false;      // the current swing has seen the RG output above the threshold
  double last_rg_ = 0.0;         // RG output at the previous sample (rising or not)
  bool landed_ = false;          // the foot has been loaded since the last swing (early onset only)
  bool requested_ = false;       // the RG asked for a swing that waits for the foot to unload
  double requested_at_ = 0.0;    // s, when it asked
  bool above_ = false;           // RG output above the threshold at the previous sample
  bool started_ = false;         // a first sample was seen (no crossing is counted at the first)
  bool airborne_ = false;        // in the swing law, the foot unloaded since airborne_since_
  double airborne_since_ = 0.0;  // s, its lift-off within the current swing law
};

// What each leg's pattern-formation neurons see as their RG input (options.pf_onset): the RG
// output itself (rg), or, with swing_law, the output only while the leg runs its swing law and at
// most 0 otherwise (a silent PF layer: eq 4's input stays below threshold and no burst begins).
// With rg, fore_share and hind_share (pf_stance_drive_F, _H) scale a positive output that reaches
// a leg still in its stance law: 1 = all of it (eqs 1-7 as printed), 0 = none (as swing_law), so
// a search can move from the one onset to the other continuously.
std::array<double, 4> pattern_formation_drive(const std::array<double, 4>& rg_output,
                                              const std::array<bool, 4>& stance_law, PfOnset onset,
                                              double fore_share = 1.0, double hind_share = 1.0);

// One gate per leg (LF, RF, LH, RH).
class LegSwingGates {
 public:
  explicit LegSwingGates(const ControllerParams& params);
  // load: each foot's load [body weight] (read only with swing_onset_gate = unload).
  const std::array<bool, 4>& update(const std::array<bool, 4>& loaded,
                                    const std::array<double, 4>& rg_output, double t = kNoTime,
                                    const std::array<double, 4>& load = {});
  const std::array<bool, 4>& stance_law() const { return stance_law_; }
  // Which legs are landing (SwingGate::landing), as of the last update.
  std::array<bool, 4> landing() const;
  void reset();

 private:
  std::array<SwingGate, 4> gates_;
  std::array<bool, 4> stance_law_{true, true, true, true};
  bool hind_pair_ = false;  // options.swing_onset_support == hind_pair
};

}  // namespace felis::reflex
