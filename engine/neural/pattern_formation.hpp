// Pattern formation (PF), paper eqs 1-7: per leg two spiking neurons PF_1, PF_2 (pf_neuron_pool
// .hpp, eqs 3-7) driven by the leg's rhythm-generator output, each spike advancing a counter pf
// (eq 2) whose bump (eq 1) is the output Y sent to the swing reflexes.
//
// Discrete time: the neurons run on a fixed neural cycle (params.update_period, default 5 ms);
// step(dt, ...) may be called with any dt, the cycles are accumulated internally and Y is held
// between cycles. Each cycle uses the latest rg_output given.
//
// Burst and normalisation (our reading of eq 2, see docs/model.md (Rhythm generator and pattern
// formation)): the leg is "in its flexor burst" while rg_output > burst_threshold. At each burst
// onset pf is reset to 0; every spike adds pf_full_scale / N_prev (N_prev = spikes of that neuron
// in the previous burst) or a fixed increment. With pf_full_scale = 2, pf crosses mu ~ 1 mid-burst
// and PF >= 0.5 for a fraction of about w of the burst (by spike count). Outside the burst Y = 0
// (gate_outside_burst).
#pragma once

#include <array>

#include "engine/neural/legs.hpp"
#include "engine/neural/pattern_formation_params.hpp"
#include "engine/neural/pf_neuron_pool.hpp"

namespace felis::neural {

class PatternFormation {
 public:
  explicit PatternFormation(const PatternFormationParams& params);

  // All neurons and counters back to their start (deterministic), neural time 0.
  void reset();

  // Advances by dt (s) with each leg's RG output (y_f - y_e, see rhythm_generator.hpp); runs as
  // many neural cycles as fall into dt (0, 1 or more).
  void step(double dt, const std::array<double, kNumLegs>& rg_output);

  double Y(int leg, int i) const { return legs_[leg].y[i]; }  // eq 1 output, [0, 1]
  double spike(int leg, int i) const {  // p_i of the latest cycle, eq 3 (0 or 1)
    return legs_[leg].pool.neuron(i).spike ? 1.0 : 0.0;
  }
  double pf(int leg, int i) const { return legs_[leg].pf[i]; }  // eq 2 counter (normalised)
  double h(int leg, int i) const { return legs_[leg].pool.neuron(i).h; }  // eq 4 inner state
  const PfNeuronState& neuron(int leg, int i) const { return legs_[leg].pool.neuron(i); }
  bool in_burst(int leg) const { return legs_[leg].in_burst; }
  // Spikes of neuron i in the leg's current (or latest) burst.
  int burst_spike_count(int leg, int i) const { return legs_[leg].burst_spikes[i]; }
  double mu(int leg, int i) const { return legs_[leg].mu[i]; }  // eq 1 centre
  double w(int leg, int i) const { return legs_[leg].w[i]; }    // eq 1 relative width
  long cycles() const { return cycles_; }                       // neural cycles run since reset
  double neural_time() const { return cycles_ * params_.update_period; }  // s
  const PatternFormationParams& params() const { return params_; }

 private:
  struct LegState {
    explicit LegState(const PatternFormationParams& p) : pool(p) {}
    PfNeuronPool pool;
    std::array<double, kPfNeuronsPerLeg> mu{};
    std::array<double, kPfNeuronsPerLeg> w{};
    std::array<double, kPfNeuronsPerLeg> pf{};
    std::array<double, kPfNeuronsPerLeg> y{};
    std::array<int, kPfNeuronsPerLeg> burst_spikes{};
    std::array<double, kPfNeuronsPerLeg> previous_burst_spikes{};
    bool in_burst = false;
  };
  void run_cycle(const std::array<double, kNumLegs>& rg_output);

  PatternFormationParams params_;
  std::array<LegState, kNumLegs> legs_;
  double accumulated_time_ = 0.0;
  long cycles_ = 0;
};

}  // namespace felis::neural
