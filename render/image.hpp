// An 8-bit RGBA image with top-down rows: what the renderer produces and the writers consume.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace felis::render {

using Rgba = std::array<std::uint8_t, 4>;

struct Image {
  int width = 0;                   // pixels
  int height = 0;                  // pixels
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 = top row, R G B A order

  Image() = default;
  // A width x height image filled with one colour (default opaque black).
  Image(int image_width, int image_height, Rgba fill = {0, 0, 0, 255})
      : width(image_width), height(image_height) {
    rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
      for (int c = 0; c < 4; ++c) rgba[i + c] = fill[c];
    }
  }

  bool empty() const { return width <= 0 || height <= 0; }
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           4;
  }
  // Pixel at column x (0 = left), row y (0 = top). No bounds check.
  Rgba pixel(int x, int y) const {
    const std::size_t o = offset(x, y);
    return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
  }
  void set_pixel(int x, int y, Rgba colour) {
    const std::size_t o = offset(x, y);
    for (int c = 0; c < 4; ++c) rgba[o + c] = colour[c];
  }
};

}  // namespace felis::render
