// The spiking part of pattern formation for one leg: kPfNeuronsPerLeg neurons updated once per
// neural cycle by paper eqs 3-7 (eq 1-2, the bump and the pf counter, are in pattern_formation).
//
// One cycle at time t (s), in this order:
//   eq 7  h_ref(t) = gamma_ref h_ref(t-1) - R p(t-1)
//   eq 6  h_PSP_j(t) = exp(-(t - t_j^f) / tau_psp) for a neuron that has fired, else 0
//   eq 5  h_syn_i(t) = gamma_syn * s_i + sum_{j != i} w_ij h_PSP_j(t),
//         s_i = h_i(t-1) (previous_state) or h_PSP_i(t) (own_psp)
//   eq 4  h_i(t) = tanh(h_syn_i + h_ext_i + h_ref_i)
//   eq 3  p_i(t) = 1 if h_i(t) >= Theta else 0;  a spike sets t_i^f = t.
#pragma once

#include <array>

#include "engine/neural/pattern_formation_params.hpp"

namespace felis::neural {

struct PfNeuronState {
  double h = 0.0;                // -, inner state, eq 4
  double h_ref = 0.0;            // -, refractory term, eq 7
  double h_syn = 0.0;            // -, synaptic term, eq 5
  double h_psp = 0.0;            // -, post-synaptic potential, eq 6
  bool spike = false;            // p_i of the latest cycle, eq 3
  bool has_fired = false;        // false until the first spike (then last_spike_time is valid)
  double last_spike_time = 0.0;  // s, t_i^(f)
};

class PfNeuronPool {
 public:
  explicit PfNeuronPool(const PatternFormationParams& params) : params_(params) {}
  void reset() { neurons_ = {}; }
  // One neural cycle at time t (s) with external inputs h_ext (eq 4).
  void update(double t, const std::array<double, kPfNeuronsPerLeg>& h_ext);
  const PfNeuronState& neuron(int i) const { return neurons_[i]; }

 private:
  PatternFormationParams params_;
  std::array<PfNeuronState, kPfNeuronsPerLeg> neurons_{};
};

}  // namespace felis::neural
