// Leg indexing shared by the neural layer: legs are ordered LF, RF, LH, RH (index 0..3), the same
// order as the body model and the timeseries columns (the names: engine/common/legs.hpp).
#pragma once

#include <array>

#include "engine/common/legs.hpp"

namespace felis::neural {

constexpr int kNumLegs = kLegCount;
constexpr int kLegLF = 0;  // left fore
constexpr int kLegRF = 1;  // right fore
constexpr int kLegLH = 2;  // left hind
constexpr int kLegRH = 3;  // right hind
using felis::kLegNames;

inline constexpr bool is_hindlimb(int leg) { return leg == kLegLH || leg == kLegRH; }

}  // namespace felis::neural
