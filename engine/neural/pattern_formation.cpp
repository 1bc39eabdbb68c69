#include "engine/neural/pattern_formation.hpp"

#include <stdexcept>

#include "engine/neural/pf_bump.hpp"

namespace felis::neural {

PatternFormation::PatternFormation(const PatternFormationParams& params)
    : params_(params),
      legs_{LegState(params), LegState(params), LegState(params), LegState(params)} {
  if (!(params_.update_period > 0.0))
    throw std::invalid_argument("PatternFormation: update_period must be > 0");
  if (!(params_.tau_psp > 0.0)) throw std::invalid_argument("PatternFormation: tau_psp <= 0");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const PfLimbParams& limb = is_hindlimb(leg) ? params_.hindlimb : params_.forelimb;
    for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
      legs_[leg].mu[i] = pf_bump_centre(limb.phi[i]);
      legs_[leg].w[i] = pf_bump_relative_width(limb.psi[i]);
    }
  }
  reset();
}

void PatternFormation::reset() {
  accumulated_time_ = 0.0;
  cycles_ = 0;
  for (LegState& leg : legs_) {
    leg.pool.reset();
    leg.pf.fill(0.0);
    leg.y.fill(0.0);
    leg.burst_spikes.fill(0);
    leg.previous_burst_spikes.fill(params_.first_burst_spike_count);
    leg.in_burst = false;
  }
}

void PatternFormation::step(double dt, const std::array<double, kNumLegs>& rg_output) {
  if (!(dt > 0.0)) return;
  accumulated_time_ += dt;
  // Tolerance so that e.g. five 1 ms steps make exactly one 5 ms cycle despite rounding.
  const double tolerance = 1e-9 * params_.update_period;
  while (accumulated_time_ >= params_.update_period - tolerance) {
    accumulated_time_ -= params_.update_period;
    run_cycle(rg_output);
  }
  if (accumulated_time_ < 0.0) accumulated_time_ = 0.0;
}

void PatternFormation::run_cycle(const std::array<double, kNumLegs>& rg_output) {
  ++cycles_;
  const double t = neural_time();
  for (int l = 0; l < kNumLegs; ++l) {
    LegState& leg = legs_[l];
    const bool burst = rg_output[l] > params_.burst_threshold;
    if (burst && !leg.in_burst) {
      // Burst onset: remember the finished burst's spike count (if it had any), restart pf.
      for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
        if (leg.burst_spikes[i] > 0) leg.previous_burst_spikes[i] = leg.burst_spikes[i];
        leg.burst_spikes[i] = 0;
        leg.pf[i] = 0.0;
      }
    }
    leg.in_burst = burst;

    const double h_ext = params_.ext_gain * rg_output[l] + params_.ext_bias;  // eq 4 input
    leg.pool.update(t, {h_ext, h_ext});

    for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
      if (leg.pool.neuron(i).spike) {
        // Eq 2, pf(t) = pf(t-1) + p_i, with p_i scaled by the normalisation.
        const double increment = params_.normalisation == PfNormalisation::previous_burst_count
                                     ? params_.pf_full_scale / leg.previous_burst_spikes[i]
                                     : params_.pf_fixed_increment;
        leg.pf[i] += increment;
        if (burst) ++leg.burst_spikes[i];
      }
      const bool gated = params_.gate_outside_burst && !burst;
      leg.y[i] = gated ? 0.0 : pf_bump(leg.pf[i], leg.mu[i], leg.w[i]);  // eq 1
    }
  }
}

}  // namespace felis::neural
