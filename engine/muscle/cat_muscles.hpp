// The default cat muscle set (4 kg cat), the same numbers as configs/models/muscles.part.yaml.
// Derivations: docs/model.md (Muscles) "Cat parameters". The YAML is the source of truth once the
// model loader exists; this built-in copy lets tests and benches run without a config file.
#pragma once

#include <array>

#include "engine/muscle/muscle_set.hpp"

namespace felis::muscle {

// Reference standing posture [rad], joint index 3 * leg + k (LF, RF, LH, RH):
// forelimb shoulder 35, elbow -40, wrist -15 deg; hindlimb hip -40, knee 90, ankle -70 deg.
std::array<double, kNumJoints> cat_reference_posture();

// Hindlimb muscle k (0 IP, 1 BFA, 2 BFP, 3 VA) or forelimb muscle k (0 SF ... 5 WE) of a leg.
MuscleSpec cat_muscle(int leg, int k);

// All 20 muscles in the fixed order.
MuscleSetSpec default_cat_muscle_set();

}  // namespace felis::muscle
