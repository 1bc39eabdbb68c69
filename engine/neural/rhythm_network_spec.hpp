// Specification of the four-leg rhythm generator network: one Matsuoka half-centre per leg
// (flexor + extensor neuron), inter-leg coupling, time scale and foot-contact feedback.
//
// The "CPG input" of a gait scenario is three things together:
//   * the drive c (MatsuokaParams::c) sets the amplitude only,
//   * time_scale sets the frequency (tau and T are both divided by it, so the period is
//     period(time_scale = 1) / time_scale),
//   * the coupling matrices set the phase pattern (see gait_presets.hpp for walk/trot/pace/bound).
#pragma once

#include <array>

#include "engine/neural/legs.hpp"
#include "engine/neural/matsuoka.hpp"

namespace felis::neural {

// 4 x 4 weights, row i = receiving leg, column j = sending leg (legs ordered LF, RF, LH, RH).
using LegCouplingMatrix = std::array<std::array<double, kNumLegs>, kNumLegs>;

struct RhythmNetworkSpec {
  MatsuokaParams neuron;  // shared by all eight neurons (defaults: see matsuoka.hpp)

  // -, frequency factor: the oscillator runs with tau / time_scale and T / time_scale, so its
  // period is divided by time_scale; the amplitude is unchanged. Default 1 (period about 1.13 s
  // with the default neuron). Must be > 0.
  double time_scale = 1.0;

  // -, same-type coupling: leg j's flexor output y_f,j enters leg i's flexor equation and y_e,j
  // enters leg i's extensor equation, each multiplied by same_type_coupling[i][j]:
  //   tau dx_f,i/dt = ... + sum_j W_ij y_f,j,   tau dx_e,i/dt = ... + sum_j W_ij y_e,j.
  // Positive = excitatory (pulls leg i towards moving in phase with leg j), negative = inhibitory
  // (pulls towards anti-phase). Diagonal ignored. Default all 0 (four free oscillators).
  LegCouplingMatrix same_type_coupling{};

  // -, cross-type coupling: leg j's extensor output enters leg i's flexor equation and leg j's
  // flexor output enters leg i's extensor equation, multiplied by cross_type_coupling[i][j]:
  //   tau dx_f,i/dt = ... + sum_j C_ij y_e,j,   tau dx_e,i/dt = ... + sum_j C_ij y_f,j.
  // Positive pulls towards anti-phase, negative towards in-phase. Diagonal ignored. Default all 0.
  LegCouplingMatrix cross_type_coupling{};

  // -, foot-contact feedback gain k_fb. A contact signal g_i in [0, 1] (1 = loaded foot) adds
  // +k_fb * g_i to leg i's extensor equation and -k_fb * g_i to its flexor equation, so a loaded
  // foot prolongs the extensor (stance) burst and an unloaded foot releases the flexor (swing):
  // the oscillator entrains to the stepping. 0 switches feedback off. Default 0: the network is a
  // pure CPG unless a scenario asks for entrainment (then about 0.5 - 1 is a useful range).
  double feedback_gain = 0.0;

  // -, extensor bias beta: the extensor neurons get the tonic drive c (1 + beta) and the flexor
  // neurons c (1 - beta), so beta > 0 lengthens the extensor (stance) phase of every leg's cycle
  // and shortens its flexor (swing) phase. |beta| < 1. Default 0: the symmetric half-centre,
  // extensor and flexor phases of half a cycle each. extensor_bias_for_fraction()
  // (phase_shaping.hpp) finds the beta of a given extensor-phase fraction.
  double extensor_bias = 0.0;

  // cycles, the deterministic start: each leg starts on the free oscillator's limit cycle, lagging
  // the phase origin (upward zero crossing of y_f - y_e) by initial_phase_lag[i] cycles. The gait
  // presets set the gait's target lags here; the default is a fixed asymmetric set so that no two
  // legs start identical (identical legs under symmetric coupling would never separate).
  std::array<double, kNumLegs> initial_phase_lag{0.10, 0.60, 0.0, 0.35};
};

}  // namespace felis::neural
