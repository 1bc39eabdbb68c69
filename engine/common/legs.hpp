// The one table of leg and joint names: legs are ordered LF, RF, LH, RH (index 0..3) in the body
// model, the muscles, the controller, the timeseries columns and the figures; joint k of a leg is
// shoulder/elbow/wrist (fore) or hip/knee/ankle (hind).
#pragma once

#include <array>

namespace felis {

constexpr int kLegCount = 4;
constexpr int kJointsPerLeg = 3;
constexpr std::array<const char*, kLegCount> kLegNames{"LF", "RF", "LH", "RH"};
constexpr std::array<const char*, kJointsPerLeg> kForelimbJointNames{"shoulder", "elbow", "wrist"};
constexpr std::array<const char*, kJointsPerLeg> kHindlimbJointNames{"hip", "knee", "ankle"};

constexpr bool is_forelimb(int leg) { return leg == 0 || leg == 1; }
constexpr const char* joint_name(int leg, int k) {
  return is_forelimb(leg) ? kForelimbJointNames[k] : kHindlimbJointNames[k];
}

}  // namespace felis
