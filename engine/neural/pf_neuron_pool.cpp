#include "engine/neural/pf_neuron_pool.hpp"

#include <cmath>

namespace felis::neural {

void PfNeuronPool::update(double t, const std::array<double, kPfNeuronsPerLeg>& h_ext) {
  const PatternFormationParams& p = params_;
  // Eq 7 and eq 6 first: both use only the previous cycle's spikes.
  for (PfNeuronState& n : neurons_) {
    n.h_ref = p.gamma_ref * n.h_ref - (n.spike ? p.refractory_drop : 0.0);         // eq 7
    n.h_psp = n.has_fired ? std::exp(-(t - n.last_spike_time) / p.tau_psp) : 0.0;  // eq 6
  }
  std::array<double, kPfNeuronsPerLeg> h_syn{};
  for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
    const PfNeuronState& n = neurons_[i];
    const double self = p.self_term == PfSynapticSelfTerm::previous_state ? n.h : n.h_psp;
    double sum = p.gamma_syn * self;  // eq 5, first term
    for (int j = 0; j < kPfNeuronsPerLeg; ++j)
      if (j != i) sum += p.weights[i][j] * neurons_[j].h_psp;  // eq 5, sum over j != i
    h_syn[i] = sum;
  }
  for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
    PfNeuronState& n = neurons_[i];
    n.h_syn = h_syn[i];
    n.h = std::tanh(n.h_syn + h_ext[i] + n.h_ref);  // eq 4
    n.spike = n.h >= p.threshold;                   // eq 3
    if (n.spike) {
      n.has_fired = true;
      n.last_spike_time = t;
    }
  }
}

}  // namespace felis::neural
