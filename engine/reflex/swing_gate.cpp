#include "engine/reflex/swing_gate.hpp"

namespace felis::reflex {

SwingGate::SwingGate(const ControllerParams& params)
    : onset_(params.options.swing_onset),
      end_(params.options.swing_end),
      threshold_(params.swing_onset_rg),
      delay_(params.swing_onset_delay) {}

bool SwingGate::update(bool loaded, double rg_output, double t) {
  if (onset_ == SwingOnset::load) {
    in_swing_ = !loaded;
    return !in_swing_;
  }
  const bool above = rg_output > threshold_;
  if (!in_swing_ && started_ && above && !above_ && t >= delay_) in_swing_ = true;  // burst begins
  const bool burst_over = end_ == SwingEnd::burst || loaded;  // touch-down, or the burst's end
  if (in_swing_ && burst_over && !above) in_swing_ = false;
  above_ = above;
  started_ = true;
  return !in_swing_;
}

void SwingGate::reset() {
  in_swing_ = false;
  above_ = false;
  started_ = false;
}

LegSwingGates::LegSwingGates(const ControllerParams& params)
    : gates_{SwingGate(params), SwingGate(params), SwingGate(params), SwingGate(params)} {}

const std::array<bool, 4>& LegSwingGates::update(const std::array<bool, 4>& loaded,
                                                 const std::array<double, 4>& rg_output, double t) {
  for (int leg = 0; leg < 4; ++leg)
    stance_law_[leg] = gates_[leg].update(loaded[leg], rg_output[leg], t);
  return stance_law_;
}

void LegSwingGates::reset() {
  for (auto& gate : gates_) gate.reset();
  stance_law_ = {true, true, true, true};
}

}  // namespace felis::reflex
