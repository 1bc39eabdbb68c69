// A Bullet-free snapshot of where every body part is: what the renderer draws and the recorder
// logs.
#pragma once

#include <array>
#include <vector>

namespace felis::body {

enum class ShapeKind { box, capsule, sphere };

// One drawable/collidable primitive in world coordinates.
struct ShapePose {
  ShapeKind kind = ShapeKind::box;
  std::array<double, 3> size{0, 0,
                             0};  // box: edge lengths; capsule: {radius, length between cap
                                  // centres, 0} along the local z axis; sphere: {radius, 0, 0}
  std::array<double, 3> position{0, 0, 0};        // m, world
  std::array<double, 4> orientation{0, 0, 0, 1};  // quaternion x, y, z, w (local -> world)
  int part = 0;  // 0 torso, 1 + 3*leg + k for leg segment k, 13 + leg for a foot pad
};

struct BodyState {
  double time = 0.0;
  std::vector<ShapePose> shapes;
  std::array<double, 3> torso_position{0, 0, 0};
  std::array<double, 3> ground_normal{0, 0, 1};
};

}  // namespace felis::body
