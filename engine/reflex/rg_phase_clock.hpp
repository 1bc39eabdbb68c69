// How far each leg's rhythm generator is through its extensor (stance) phase and through its
// flexor (swing) phase, each in [0, 1]: the clocks of the stance sweep (stance_sweep_H,
// stance_sweep_F; docs/model.md "Stance sweep") and of the swing reach (swing_reach_onset).
//
// The extensor phase runs from the RG output's downward zero crossing (y_f - y_e falls through 0)
// to its upward one. Progress is the time since the downward crossing divided by the length of the
// leg's previous complete extensor phase, clamped to [0, 1]; it stays at 1 through the flexor
// phase. Normalising by the previous phase (as the PF neurons normalise by the previous burst)
// makes the clock follow the CPG input: a longer period or stance fraction stretches it, with
// nothing else to configure. Until a leg has timed one whole extensor phase its progress is 0.5
// (the middle: no sweep).
// Swing progress is the same for the flexor phase, from the upward crossing, normalised by the
// previous complete flexor phase and clamped to [0, 1]. It is 0 through the extensor phase and
// until a leg has timed one whole flexor phase (no reach).
// With options.stance_sweep_early_stance = restart, a leg whose stance law begins in the flexor
// phase (its foot landed, or its swing law ended, before the extensor phase) reads 0 from that
// onset until the extensor phase begins, instead of 1.
// Deterministic, no timing of its own: one update per control sample.
#pragma once

#include <array>

#include "engine/reflex/controller_params.hpp"
#include "engine/reflex/muscle_layout.hpp"

namespace felis::reflex {

class RgPhaseClock {
 public:
  explicit RgPhaseClock(StanceSweepEarlyStance early = StanceSweepEarlyStance::hold_end)
      : restart_early_stance_(early == StanceSweepEarlyStance::restart) {}
  // One sample at time t [s] with each leg's RG output (y_f - y_e), every leg in its stance law.
  const std::array<double, kNumLegs>& update(double t, const std::array<double, kNumLegs>& rg);
  // The same, knowing which legs run their stance law now (read only with restart).
  const std::array<double, kNumLegs>& update(double t, const std::array<double, kNumLegs>& rg,
                                             const std::array<bool, kNumLegs>& stance_law);
  // Progress through the extensor phase (what update returns).
  const std::array<double, kNumLegs>& progress() const { return progress_; }
  // Progress through the flexor phase, as of the last update.
  const std::array<double, kNumLegs>& swing_progress() const { return swing_progress_; }
  void reset();

 private:
  struct Leg {
    bool seen = false;                // a first sample was seen
    bool extensor = false;            // the RG is in its extensor phase (output <= 0)
    double started = 0.0;             // s, the current extensor phase's downward crossing
    bool timing = false;              // the current extensor phase began at a crossing we saw
    double last_length = 0.0;         // s, the previous complete extensor phase (0 = none yet)
    double flexor_started = 0.0;      // s, the current flexor phase's upward crossing
    bool flexor_timing = false;       // the current flexor phase began at a crossing we saw
    double last_flexor_length = 0.0;  // s, the previous complete flexor phase (0 = none yet)
    bool stance_law = true;           // the leg ran its stance law at the last sample
    bool early_stance = false;        // its stance law began in the current flexor phase
  };
  bool restart_early_stance_;
  std::array<Leg, kNumLegs> legs_{};
  std::array<double, kNumLegs> progress_{0.5, 0.5, 0.5, 0.5};
  std::array<double, kNumLegs> swing_progress_{};
};

}  // namespace felis::reflex
