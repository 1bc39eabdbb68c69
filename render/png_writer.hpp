// PNG output of an Image (libpng). Written to a temporary name beside the target, then renamed.
#pragma once

#include <string>

#include "render/image.hpp"

namespace felis::render {

struct PngOptions {
  int compression_level = 3;  // zlib level 0..9; default 3 (~9 ms for 640x480)
  bool keep_alpha = false;    // false: write RGB (smaller; our frames are opaque); default false
};

// Writes `image` to `path` atomically (no half-written file ever has the final name).
// Throws std::runtime_error naming the path on any failure.
void write_png(const Image& image, const std::string& path, const PngOptions& options = {});

}  // namespace felis::render
