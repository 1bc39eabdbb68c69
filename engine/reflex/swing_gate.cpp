#include "engine/reflex/swing_gate.hpp"

#include <algorithm>

#include "engine/reflex/muscle_layout.hpp"

namespace felis::reflex {

SwingGate::SwingGate(const ControllerParams& params, bool early, bool landing, bool forelimb)
    : onset_(params.options.swing_onset),
      end_(params.options.swing_end),
      onset_gate_(params.options.swing_onset_gate),
      threshold_(params.swing_onset_rg),
      unload_(params.swing_onset_unload),
      delay_(params.swing_onset_delay),
      unload_timeout_(params.swing_onset_unload_timeout),
      min_airborne_(params.swing_min_airborne),
      touchdown_airborne_(forelimb ? params.swing_touchdown_airborne_F
                                   : params.swing_touchdown_airborne_H),
      early_(early),
      early_rg_(params.swing_onset_early_rg),
      landing_timeout_(forelimb ? params.swing_landing_timeout_F : params.swing_landing_timeout_H),
      lands_(landing && landing_timeout_ > 0.0) {}

bool SwingGate::update(bool loaded, double rg_output, double t, double load, bool partner_loaded) {
  if (onset_ == SwingOnset::load) {
    in_swing_ = !loaded;
    return !in_swing_;
  }
  const bool above = rg_output > threshold_;
  if (!in_swing_ && started_ && above && !above_ && t >= delay_) {  // burst begins
    if (onset_gate_ == SwingOnsetGate::none) {
      in_swing_ = true;
      burst_seen_ = true;
    } else {
      requested_ = true;
      requested_at_ = t;
    }
  }
  if (requested_ && !above) requested_ = false;  // the burst ended with the foot still loaded
  // The other legs took the weight, or (with a timeout) the leg has waited long enough: the swing
  // starts on a loaded foot rather than not at all, so a leg whose load never moves away (a fast
  // walk's forelimb) cannot stand through its burst.
  const bool waited_out = unload_timeout_ > 0.0 && t - requested_at_ >= unload_timeout_;
  if (requested_ && ((load < unload_ && partner_loaded) || waited_out)) {
    in_swing_ = true;
    requested_ = false;
  }
  // Early swing: the foot has unloaded in the late extensor phase (output rising, not yet at the
  // burst). The rising condition keeps a leg that is still in the air after its burst from
  // starting again as the output falls back through swing_onset_early_rg.
  // The foot must have been loaded since the last swing (not the drop at the start).
  if (loaded && !in_swing_) landed_ = true;
  if (early_ && landed_ && !in_swing_ && started_ && !above && rg_output > early_rg_ &&
      rg_output > last_rg_ && load < unload_ && t >= delay_) {
    in_swing_ = true;
    burst_seen_ = false;
  }
  if (in_swing_) landed_ = false;
  if (in_swing_ && above) burst_seen_ = true;
  // The foot's time in the air within this swing law (its lift-off, reset by a touch-down).
  if (in_swing_ && !loaded && !airborne_) {
    airborne_ = true;
    airborne_since_ = t;
  }
  // A touch-down after a flight of at least touchdown_airborne_ ends the swing law, burst or not:
  // the cat's stance begins at touch-down. Without it a hind foot of the trot that lands 60 ms
  // before its burst ends stays in the swing law, loaded to 37 N, and when the stance law takes
  // over at the burst's end the paw unloads and slides 6-7 cm forward (docs/results.md).
  if (touchdown_airborne_ > 0.0 && in_swing_ && loaded && airborne_ &&
      t - airborne_since_ >= touchdown_airborne_)
    in_swing_ = false;  // (landing_ is cleared below with every swing's end)
  if (loaded || !in_swing_) airborne_ = false;
  // With swing_end = burst the burst's end ends the swing, unless the foot lifted off less than
  // min_airborne_ ago: a foot that left the ground at the end of its burst is not put down at
  // once, so a late lift-off still makes a step (the trot's hind feet lifted 10 ms before it).
  const bool short_flight = airborne_ && t - airborne_since_ < min_airborne_;
  const bool burst_over = (end_ == SwingEnd::burst && !short_flight) || loaded;
  if (in_swing_ && burst_seen_ && !above) {
    if (lands_ && !loaded) {
      // The burst is over with the foot in the air: land rather than drop the swing law, so the
      // stance law's extensors do not push a leg that is still in the air (the trot's hind legs).
      if (!landing_) {
        landing_ = true;
        landing_since_ = t;
      }
      if (t - landing_since_ >= landing_timeout_) in_swing_ = false;
    } else if (burst_over) {
      in_swing_ = false;
    }
  }
  if (!in_swing_ || above) landing_ = false;  // (a next burst while still landing: a swing again)
  last_rg_ = rg_output;
  above_ = above;
  started_ = true;
  return !in_swing_;
}

void SwingGate::reset() {
  in_swing_ = false;
  burst_seen_ = false;
  landed_ = false;
  last_rg_ = 0.0;
  requested_ = false;
  requested_at_ = 0.0;
  above_ = false;
  started_ = false;
  airborne_ = false;
  airborne_since_ = 0.0;
  landing_ = false;
  landing_since_ = 0.0;
}

namespace {

// A forelimb's or a hind leg's gate, with the early onset and the landing the options name for it.
SwingGate leg_gate(const ControllerParams& params, bool forelimb) {
  const SwingOnsetEarly early = params.options.swing_onset_early;
  const SwingLanding landing = params.options.swing_landing;
  const bool starts_early =
      early == SwingOnsetEarly::all || (forelimb && early == SwingOnsetEarly::forelimbs);
  const bool lands = landing == SwingLanding::all ||
                     landing == (forelimb ? SwingLanding::forelimbs : SwingLanding::hindlimbs);
  return SwingGate(params, starts_early, lands, forelimb);
}

}  // namespace

LegSwingGates::LegSwingGates(const ControllerParams& params)
    : gates_{leg_gate(params, true), leg_gate(params, true), leg_gate(params, false),
             leg_gate(params, false)},
      hind_pair_(params.options.swing_onset_support == SwingOnsetSupport::hind_pair) {}

const std::array<bool, 4>& LegSwingGates::update(const std::array<bool, 4>& loaded,
                                                 const std::array<double, 4>& rg_output, double t,
                                                 const std::array<double, 4>& load) {
  // With swing_onset_support = hind_pair a hind leg lifts only onto the other hind foot: the
  // trot's pelvis fell 11-20 mm in the first 40-60 ms of each hind swing, both hind feet then
  // carrying 5.5-7 N (docs/model.md, "Hind support at the changeover").
  for (int leg = 0; leg < 4; ++leg) {
    const bool partner_loaded = !hind_pair_ || is_forelimb(leg) || loaded[neighbour_legs(leg).A];
    stance_law_[leg] =
        gates_[leg].update(loaded[leg], rg_output[leg], t, load[leg], partner_loaded);
  }
  return stance_law_;
}

std::array<bool, 4> LegSwingGates::landing() const {
  std::array<bool, 4> landing{};
  for (int leg = 0; leg < 4; ++leg) landing[leg] = gates_[leg].landing();
  return landing;
}

std::array<double, 4> pattern_formation_drive(const std::array<double, 4>& rg_output,
                                              const std::array<bool, 4>& stance_law, PfOnset onset,
                                              double fore_share, double hind_share) {
  std::array<double, 4> drive = rg_output;
  for (int leg = 0; leg < 4; ++leg) {
    if (!stance_law[leg] || drive[leg] <= 0.0) continue;
    if (onset == PfOnset::swing_law)
      drive[leg] = 0.0;
    else
      drive[leg] *= is_forelimb(leg) ? fore_share : hind_share;
  }
  return drive;
}

void LegSwingGates::reset() {
  for (auto& gate : gates_) gate.reset();
  stance_law_ = {true, true, true, true};
}

}  // namespace felis::reflex
