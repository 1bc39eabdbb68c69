// Several frames side by side in one image (like the paper's Fig. 6), each with its time label.
#pragma once

#include <string>
#include <vector>

#include "render/image.hpp"

namespace felis::render {

struct SnapshotStripSpec {
  int rows = 1;             // 1 or more rows; frames fill row by row; default 1
  int gap = 4;              // pixels between frames and around the border; default 4
  int downsample = 1;       // average each n x n block of a frame (1 = full size); default 1
  bool time_labels = true;  // draw "t=1.25s" in each frame's top-left corner; default on
  int label_scale = 3;      // pixel size of the built-in font; default 3 (15 px tall digits)
  int label_decimals = 2;   // digits after the decimal point in the label; default 2
  Rgba background{255, 255, 255, 255};  // gap colour; default white
  Rgba label_colour{20, 20, 20, 255};   // default near-black
};

// Composes the frames (all the same size) in a grid of `spec.rows` rows. `times` (s) labels each
// frame; it may be empty (no labels) or must have one entry per frame. Throws
// std::invalid_argument on no frames, mismatched sizes or a times vector of the wrong length.
Image compose_snapshot_strip(const std::vector<Image>& frames, const std::vector<double>& times,
                             const SnapshotStripSpec& spec = {});

// "t=<time>s" with `decimals` digits after the point, as drawn in the strip.
std::string time_label(double time, int decimals);

}  // namespace felis::render
