// Inter-leg coupling presets for the rhythm generator: walk (lateral sequence), trot, pace, bound.
//
// Phase lags are in cycles behind the left hind leg LH, legs ordered LF, RF, LH, RH:
//   walk  LF 0.25, RF 0.75, LH 0, RH 0.5   (lateral sequence LH -> LF -> RH -> RF)
//   trot  LF 0.5,  RF 0,    LH 0, RH 0.5   (diagonal pairs together)
//   pace  LF 0,    RF 0.5,  LH 0, RH 0.5   (ipsilateral pairs together)
//   bound LF 0.5,  RF 0.5,  LH 0, RH 0     (fore pair and hind pair together)
//
// Coupling scheme (same-type y-coupling, see rhythm_network_spec.hpp), one gain g > 0:
//   trot/pace/bound: W_ij = +g between legs meant to move in phase, -g between legs meant to be in
//     anti-phase. Symmetric y-coupling can only hold lags of 0 or 0.5.
//   walk: every leg inhibits every other (W_ij = -g), except along the directed ring
//     LH -> LF -> RH -> RF -> LH, where the predecessor excites its successor (W = +g instead).
//     The directed ring selects the quarter-cycle travelling wave. A purely inhibitory ring (the
//     first reading of the reference) holds the walk only from a start near it: from random starts
//     it mostly falls into the bound-like half-cycle wave or the reversed (diagonal-sequence) wave.
// Coupling changes the network period (at g = 0.2, default neuron: walk ~0.75 s, trot ~1.5 s);
// use settled_network_period() and time_scale_for_period() to set a cadence.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "engine/neural/legs.hpp"
#include "engine/neural/rhythm_network_spec.hpp"

namespace felis::neural {

enum class GaitPattern { walk, trot, pace, bound };

constexpr double kDefaultGaitCouplingGain = 0.2;  // -, g of the presets (tuned, see docs)

const char* gait_name(GaitPattern gait);                             // "walk", "trot", ...
std::optional<GaitPattern> gait_from_name(const std::string& name);  // nullopt if unknown

// Target lag of each leg behind LH, in cycles [0, 1), legs ordered LF, RF, LH, RH.
std::array<double, kNumLegs> gait_phase_lags(GaitPattern gait);

// Same-type coupling matrix of the preset (row = receiving leg, column = sending leg).
LegCouplingMatrix gait_coupling(GaitPattern gait, double gain = kDefaultGaitCouplingGain);

// A network spec with `neuron` and `time_scale`, the preset's coupling, no cross-type coupling,
// the given feedback gain, and the deterministic start on the gait's own target lags.
RhythmNetworkSpec gait_network_spec(GaitPattern gait, const MatsuokaParams& neuron = {},
                                    double time_scale = 1.0, double gain = kDefaultGaitCouplingGain,
                                    double feedback_gain = 0.0);

// Period (s) of LH's output after the network has settled (simulated without foot contact for
// settle_time, then measured over measure_time at dt = 1 ms); 0 if it does not oscillate.
double settled_network_period(const RhythmNetworkSpec& spec, double settle_time = 20.0,
                              double measure_time = 10.0);

// The time_scale that gives the feedback-free network `spec` the settled period target_period
// (s). Exact because every time constant scales together: period(s * k) = period(s) / k.
double time_scale_for_period(const RhythmNetworkSpec& spec, double target_period);

}  // namespace felis::neural
