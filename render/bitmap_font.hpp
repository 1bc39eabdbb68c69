// A tiny built-in 3x5 pixel font (digits, '.', '-', '=', ':', 's', 't', space) for frame labels.
#pragma once

#include <string>

#include "render/image.hpp"

namespace felis::render {

constexpr int kGlyphWidth = 3;   // font pixels
constexpr int kGlyphHeight = 5;  // font pixels

// Width in image pixels of `text` drawn at `scale` (one font pixel = scale x scale image pixels,
// one font pixel of space between glyphs).
int text_width(const std::string& text, int scale);

// Draws `text` with its top-left corner at (x, y); characters without a glyph are skipped as
// spaces. Pixels outside the image are clipped.
void draw_text(Image& image, const std::string& text, int x, int y, int scale, Rgba colour);

}  // namespace felis::render
