// Parameters of the pattern-formation (PF) layer, paper eqs 1-7: two spiking PF neurons per leg
// (PF_1, PF_2), driven by the leg's rhythm-generator output. Where the paper is ambiguous the
// reading is a field here; docs/model.md (Rhythm generator and pattern formation) gives each
// reading and why.
#pragma once

#include <array>

namespace felis::neural {

constexpr int kPfNeuronsPerLeg = 2;

// phi and psi of PF_1 and PF_2 for one limb type (Table I).
struct PfLimbParams {
  std::array<double, kPfNeuronsPerLeg> phi{};  // -, activation time; eq 1 mu = (30 - phi) / 30
  std::array<double, kPfNeuronsPerLeg> psi{};  // -, duration; eq 1 w = psi / 50
};

// How pf_i (eq 2) is scaled so that it can be compared with mu ~ 1 (eq 1).
enum class PfNormalisation {
  // pf is reset to 0 at the onset of the leg's RG flexor burst and grows by
  // pf_full_scale / N_prev per spike, N_prev = the neuron's spike count in the previous burst,
  // so pf runs from 0 to about pf_full_scale over one burst whatever the firing rate.
  previous_burst_count,
  // pf is reset at burst onset and grows by pf_fixed_increment per spike (the firing rate then
  // sets where in the burst the bump falls).
  fixed_increment,
};

// What eq 5's first term "gamma_syn * h^PSP" discounts.
enum class PfSynapticSelfTerm {
  previous_state,  // gamma_syn * h_i(t-1): the neuron's own previous inner state (our reading)
  own_psp,         // gamma_syn * h_i^PSP(t): the neuron's own post-synaptic potential (literal)
};

struct PatternFormationParams {
  // Table I optimised values. Note psi_1^F = 1.32 lies outside Table I's own range [5, 45].
  PfLimbParams hindlimb{{0.034, 0.230}, {13.234, 29.756}};
  PfLimbParams forelimb{{3.934, 0.0143}, {1.320, 32.120}};

  double update_period = 0.005;  // s, one neural cycle (the paper's 5 ms cycle). Default: paper.

  // Eq 4 external input h_ext = ext_gain * rg_output + ext_bias, rg_output = y_f - y_e.
  double ext_gain = 1.0;  // -, default 1 (RG output used as is)
  double ext_bias = 0.0;  // -, default 0 (so the neuron is silent while rg_output < 0)

  double threshold = 0.2;  // -, Theta of eq 3, in (0, 1) because h = tanh(...). Tuned, see docs.
  double refractory_drop = 0.4;  // -, R of eq 7 (> 0). Tuned, see docs.
  double gamma_ref = 0.5;  // -, discount of h_ref per cycle, eq 7, in [0, 1]. Tuned, see docs.
  double gamma_syn = 0.3;  // -, discount of the self term of eq 5, in [0, 1). Tuned, see docs.
  double tau_psp = 0.02;   // s, tau_i of eq 6 (PSP decay). Default: 4 neural cycles.
  PfSynapticSelfTerm self_term = PfSynapticSelfTerm::previous_state;

  // -, eq 5 w_ij (fixed, not learned): weights[i][j] multiplies PF_j's PSP in PF_i's h_syn, the
  // same for every leg. Default 0: the paper gives no values, each neuron follows the RG alone.
  std::array<std::array<double, kPfNeuronsPerLeg>, kPfNeuronsPerLeg> weights{};

  PfNormalisation normalisation = PfNormalisation::previous_burst_count;
  double pf_full_scale = 2.0;  // -, pf at the end of a burst (previous_burst_count mode); 2 puts
                               // mu ~ 1 mid-burst and maps w to the active fraction of the burst
  double first_burst_spike_count = 30.0;   // -, N_prev assumed for the very first burst
  double pf_fixed_increment = 2.0 / 30.0;  // -, per spike, fixed_increment mode

  double burst_threshold = 0.0;    // -, the leg is in its flexor (swing) burst while rg_output > it
  bool gate_outside_burst = true;  // Y = 0 outside the burst (else Y = eq 1 of the held pf)
};

}  // namespace felis::neural
