// A Bullet-free snapshot of where every body part is: what the renderer draws and the recorder
// logs.
#pragma once

#include <array>
#include <vector>

#include "engine/common/legs.hpp"

namespace felis::body {

enum class ShapeKind { box, capsule, sphere };

// Which part of the cat a shape belongs to: the torso, segment k (0 proximal .. 2 distal) of a
// leg, or a leg's foot pad. The body names its shapes with it, the renderer colours by it.
// value(): 0 torso, 1 + 3 * leg + k for a segment (Bullet link 3 * leg + k), 13 + leg for a pad.
class PartId {
 public:
  enum class Kind { torso, segment, foot };
  static constexpr int kCount = 1 + kLegCount * kJointsPerLeg + kLegCount;  // 17

  constexpr PartId() = default;  // the torso
  static constexpr PartId torso() { return PartId(0); }
  static constexpr PartId segment(int leg, int k) { return PartId(1 + kJointsPerLeg * leg + k); }
  static constexpr PartId foot(int leg) { return PartId(1 + kLegCount * kJointsPerLeg + leg); }

  constexpr Kind kind() const {
    return value_ == 0                           ? Kind::torso
           : value_ <= kLegCount * kJointsPerLeg ? Kind::segment
                                                 : Kind::foot;
  }
  /// The leg of a segment or a foot pad; -1 for the torso.
  constexpr int leg() const {
    switch (kind()) {
      case Kind::segment:
        return (value_ - 1) / kJointsPerLeg;
      case Kind::foot:
        return value_ - 1 - kLegCount * kJointsPerLeg;
      default:
        return -1;
    }
  }
  constexpr int value() const { return value_; }
  constexpr bool operator==(PartId other) const { return value_ == other.value_; }
  constexpr bool operator!=(PartId other) const { return value_ != other.value_; }

 private:
  constexpr explicit PartId(int value) : value_(value) {}
  int value_ = 0;
};

// One drawable/collidable primitive in world coordinates.
struct ShapePose {
  ShapeKind kind = ShapeKind::box;
  std::array<double, 3> size{0, 0,
                             0};  // box: edge lengths; capsule: {radius, length between cap
                                  // centres, 0} along the local z axis; sphere: {radius, 0, 0}
  std::array<double, 3> position{0, 0, 0};        // m, world
  std::array<double, 4> orientation{0, 0, 0, 1};  // quaternion x, y, z, w (local -> world)
  PartId part;
};

struct BodyState {
  double time = 0.0;
  std::vector<ShapePose> shapes;
  std::array<double, 3> torso_position{0, 0, 0};
  std::array<double, 3> ground_normal{0, 0, 1};
};

}  // namespace felis::body
