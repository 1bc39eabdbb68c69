// Leg indexing shared by the neural layer: legs are ordered LF, RF, LH, RH (index 0..3), the same
// order as the body model and the timeseries columns.
#pragma once

#include <array>

namespace felis::neural {

constexpr int kNumLegs = 4;
constexpr int kLegLF = 0;  // left fore
constexpr int kLegRF = 1;  // right fore
constexpr int kLegLH = 2;  // left hind
constexpr int kLegRH = 3;  // right hind
constexpr std::array<const char*, kNumLegs> kNeuralLegNames{"LF", "RF", "LH", "RH"};

inline constexpr bool is_hindlimb(int leg) { return leg == kLegLH || leg == kLegRH; }

}  // namespace felis::neural
