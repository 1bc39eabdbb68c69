// Reads a PNG (any bit depth / colour type libpng can expand) into an 8-bit RGBA Image.
#pragma once

#include <string>

#include "render/image.hpp"

namespace felis::render {

// Throws std::runtime_error naming the path if the file is missing or not a PNG.
Image read_png(const std::string& path);

}  // namespace felis::render
