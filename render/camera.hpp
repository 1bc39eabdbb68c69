// Where the camera stands and what it looks at: plain vector math, no GL.
#pragma once

#include <array>

namespace felis::render {

using Vec3 = std::array<double, 3>;

// How the scene is viewed. World axes: x forward (walking direction), y left, z up.
struct CameraSpec {
  enum class View {
    side,    // horizontal look along -y (from the cat's left) or +y (from its right), see side
    front,   // eye in front of the cat (+x), looking back along -x
    oblique  // eye at oblique_azimuth_deg from +x towards +y, i.e. in front and to the left
  };
  enum class Side { left, right };

  View view = View::side;
  Side side = Side::left;             // which flank the side view shows; default the left (+y)
  double distance = 1.0;              // m, horizontal distance eye -> look-at point; default 1.0
  double eye_height = 0.30;           // m, eye height above z = 0; default 0.30
  double target_height = 0.15;        // m, height of the look-at point; default 0.15 (mid-leg)
  double fov_deg = 40.0;              // degrees, vertical field of view; default 40
  double oblique_azimuth_deg = 45.0;  // degrees from +x towards +y for View::oblique; default 45
  int width = 640;                    // pixels; default 640
  int height = 480;                   // pixels; default 480
  bool follow = true;  // true: look-at point tracks the torso (x, y); false: fixed_target (x, y)
  std::array<double, 2> fixed_target{0.0, 0.0};  // m, look-at (x, y) when follow is false
  int msaa = 4;             // multisample count (1 = off, up to 4 on llvmpipe); default 4
  double near_clip = 0.01;  // m, near clipping plane; default 0.01
  double far_clip = 50.0;   // m, far clipping plane; default 50
};

// The resolved camera for one frame.
struct CameraPose {
  Vec3 eye{0, 0, 0};     // m, world
  Vec3 target{0, 0, 0};  // m, world
  Vec3 up{0, 0, 1};      // world up (always +z)
};

// Eye and look-at point for a torso at torso_position (only its x, y are used when following).
CameraPose camera_pose(const CameraSpec& spec, const Vec3& torso_position);

}  // namespace felis::render
