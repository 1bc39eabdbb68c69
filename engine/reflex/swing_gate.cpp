#include "engine/reflex/swing_gate.hpp"

namespace felis::reflex {

SwingGate::SwingGate(const ControllerParams& params)
    : onset_(params.options.swing_onset),
      end_(params.options.swing_end),
      onset_gate_(params.options.swing_onset_gate),
      threshold_(params.swing_onset_rg),
      unload_(params.swing_onset_unload),
      delay_(params.swing_onset_delay) {}

bool SwingGate::update(bool loaded, double rg_output, double t, double load) {
  if (onset_ == SwingOnset::load) {
    in_swing_ = !loaded;
    return !in_swing_;
  }
  const bool above = rg_output > threshold_;
  if (!in_swing_ && started_ && above && !above_ && t >= delay_) {  // burst begins
    if (onset_gate_ == SwingOnsetGate::none)
      in_swing_ = true;
    else
      requested_ = true;
  }
  if (requested_ && !above) requested_ = false;  // the burst ended with the foot still loaded
  if (requested_ && load < unload_) {            // the other legs took the weight
    in_swing_ = true;
    requested_ = false;
  }
  const bool burst_over = end_ == SwingEnd::burst || loaded;  // touch-down, or the burst's end
  if (in_swing_ && burst_over && !above) in_swing_ = false;
  above_ = above;
  started_ = true;
  return !in_swing_;
}

void SwingGate::reset() {
  in_swing_ = false;
  requested_ = false;
  above_ = false;
  started_ = false;
}

LegSwingGates::LegSwingGates(const ControllerParams& params)
    : gates_{SwingGate(params), SwingGate(params), SwingGate(params), SwingGate(params)} {}

const std::array<bool, 4>& LegSwingGates::update(const std::array<bool, 4>& loaded,
                                                 const std::array<double, 4>& rg_output, double t,
                                                 const std::array<double, 4>& load) {
  for (int leg = 0; leg < 4; ++leg)
    stance_law_[leg] = gates_[leg].update(loaded[leg], rg_output[leg], t, load[leg]);
  return stance_law_;
}

void LegSwingGates::reset() {
  for (auto& gate : gates_) gate.reset();
  stance_law_ = {true, true, true, true};
}

}  // namespace felis::reflex
