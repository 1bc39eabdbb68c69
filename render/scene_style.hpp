// What the scene looks like: colours, ground grid, light and shadows. Camera is in camera.hpp.
#pragma once

#include <array>

namespace felis::render {

using Colour = std::array<float, 3>;  // linear RGB, 0..1

struct SceneStyle {
  Colour sky{0.80f, 0.87f, 0.95f};         // background; default light blue
  Colour torso{0.82f, 0.56f, 0.30f};       // part 0; default tan
  Colour forelimb{0.28f, 0.52f, 0.86f};    // parts 1..6 (LF, RF segments); default blue
  Colour hindlimb{0.30f, 0.68f, 0.34f};    // parts 7..12 (LH, RH segments); default green
  Colour foot{0.22f, 0.22f, 0.24f};        // parts 13..16 (foot pads); default near-black
  float right_side_shade = 0.72f;          // colour factor for right legs (RF, RH); default 0.72
  bool draw_ground = true;                 // ground plane with grid; default on
  Colour ground{0.86f, 0.84f, 0.79f};      // default light sand
  Colour grid_minor{0.62f, 0.61f, 0.58f};  // lines every grid_spacing; default grey
  Colour grid_major{0.38f, 0.37f, 0.35f};  // lines every grid_major_every lines; default dark
  double grid_spacing = 0.1;               // m between grid lines; default 0.1
  int grid_major_every = 10;               // every n-th line is major (1 m); default 10
  double ground_half_extent = 6.0;         // m, ground drawn this far around the look-at point
  bool shadows = true;                     // planar shadows of the body on the ground; default on
  float shadow_darkness = 0.35f;           // fraction of ground light the shadow removes
  std::array<double, 3> light_direction{0.35, 0.45, 1.0};  // towards the light (normalised)
  float ambient = 0.38f;      // ambient light intensity, 0..1; default 0.38
  float diffuse = 0.70f;      // diffuse light intensity, 0..1; default 0.70
  float specular = 0.15f;     // specular intensity, 0..1; default 0.15
  int capsule_segments = 20;  // tessellation around a capsule/sphere; default 20
};

}  // namespace felis::render
