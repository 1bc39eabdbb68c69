// Fixed leg and muscle layout shared by the reflex laws, the controller and whoever logs
// stimulations.
//
// Legs: LF, RF, LH, RH (0..3). Muscles within a leg:
//   forelimb (LF, RF): SF SE EF EE WF WE  (shoulder flexor/extensor, elbow flexor = brachialis,
//                                           elbow extensor = triceps, wrist flexor/extensor)
//   hindlimb (LH, RH): IP BFA BFP VA      (iliopsoas, biceps femoris anterior/posterior, vastii)
// Flat order of the 20 stimulations (what ReflexController::step returns):
//   LF[0..5] = LF_SF..LF_WE, RF[6..11], LH[12..15] = LH_IP..LH_VA, RH[16..19].
#pragma once

#include <array>
#include <string>

#include "engine/common/legs.hpp"

namespace felis::reflex {

constexpr int kNumLegs = kLegCount;
enum LegIndex : int { kLF = 0, kRF = 1, kLH = 2, kRH = 3 };
using felis::kLegNames;  // engine/common/legs.hpp

constexpr int kForelimbMuscles = 6;
constexpr int kHindlimbMuscles = 4;
constexpr int kNumMuscles = 2 * kForelimbMuscles + 2 * kHindlimbMuscles;  // 20

// Muscle index within a forelimb.
namespace fore {
enum : int { SF = 0, SE = 1, EF = 2, EE = 3, WF = 4, WE = 5 };
}
// Muscle index within a hindlimb.
namespace hind {
enum : int { IP = 0, BFA = 1, BFP = 2, VA = 3 };
}

constexpr std::array<const char*, 6> kForelimbMuscleNames{"SF", "SE", "EF", "EE", "WF", "WE"};
constexpr std::array<const char*, 4> kHindlimbMuscleNames{"IP", "BFA", "BFP", "VA"};

using felis::is_forelimb;
constexpr int muscles_in_leg(int leg) {
  return is_forelimb(leg) ? kForelimbMuscles : kHindlimbMuscles;
}
// Flat index of the first muscle of `leg` (LF 0, RF 6, LH 12, RH 16).
constexpr int first_muscle(int leg) {
  return leg <= kRF ? leg * kForelimbMuscles
                    : 2 * kForelimbMuscles + (leg - kLH) * kHindlimbMuscles;
}
constexpr int flat_muscle_index(int leg, int muscle) { return first_muscle(leg) + muscle; }
inline const char* muscle_name(int leg, int muscle) {
  return is_forelimb(leg) ? kForelimbMuscleNames[muscle] : kHindlimbMuscleNames[muscle];
}
// "LF_SF", "RH_VA", ... for flat index 0..19.
std::string flat_muscle_label(int flat_index);

// The other three legs as the paper's force afferents see them (section III-A), for any leg:
//   A = contralateral leg of the same girdle, B = ipsilateral leg of the other girdle,
//   C = contralateral leg of the other girdle.
// For a hindlimb this is exactly the paper's A/B/C (contralateral hindlimb, ipsilateral forelimb,
// contralateral forelimb); for a forelimb it is our analogue (contralateral forelimb, ipsilateral
// hindlimb, contralateral hindlimb). With the index layout above: A = leg^1, B = leg^2, C = leg^3.
struct NeighbourLegs {
  int A;
  int B;
  int C;
};
constexpr NeighbourLegs neighbour_legs(int leg) { return {leg ^ 1, leg ^ 2, leg ^ 3}; }

}  // namespace felis::reflex
