#include "render/bitmap_font.hpp"

#include <array>
#include <cstdint>

namespace felis::render {

namespace {

// Each glyph: 5 rows top to bottom, 3 bits per row (bit 2 = left column).
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

bool glyph_for(char c, Glyph& glyph) {
  switch (c) {
    case '0':
      glyph = {7, 5, 5, 5, 7};
      return true;
    case '1':
      glyph = {2, 6, 2, 2, 7};
      return true;
    case '2':
      glyph = {7, 1, 7, 4, 7};
      return true;
    case '3':
      glyph = {7, 1, 7, 1, 7};
      return true;
    case '4':
      glyph = {5, 5, 7, 1, 1};
      return true;
    case '5':
      glyph = {7, 4, 7, 1, 7};
      return true;
    case '6':
      glyph = {7, 4, 7, 5, 7};
      return true;
    case '7':
      glyph = {7, 1, 1, 1, 1};
      return true;
    case '8':
      glyph = {7, 5, 7, 5, 7};
      return true;
    case '9':
      glyph = {7, 5, 7, 1, 7};
      return true;
    case '.':
      glyph = {0, 0, 0, 0, 2};
      return true;
    case '-':
      glyph = {0, 0, 7, 0, 0};
      return true;
    case '=':
      glyph = {0, 7, 0, 7, 0};
      return true;
    case ':':
      glyph = {0, 2, 0, 2, 0};
      return true;
    case 's':
      glyph = {0, 3, 6, 1, 6};
      return true;
    case 't':
      glyph = {2, 7, 2, 2, 1};
      return true;
    default:
      return false;
  }
}

}  // namespace

int text_width(const std::string& text, int scale) {
  if (text.empty()) return 0;
  return static_cast<int>(text.size()) * (kGlyphWidth + 1) * scale - scale;
}

void draw_text(Image& image, const std::string& text, int x, int y, int scale, Rgba colour) {
  int pen_x = x;
  for (char c : text) {
    Glyph glyph{};
    if (glyph_for(c, glyph)) {
      for (int row = 0; row < kGlyphHeight; ++row) {
        for (int col = 0; col < kGlyphWidth; ++col) {
          if (((glyph[row] >> (kGlyphWidth - 1 - col)) & 1) == 0) continue;
          for (int dy = 0; dy < scale; ++dy) {
            for (int dx = 0; dx < scale; ++dx) {
              const int px = pen_x + col * scale + dx;
              const int py = y + row * scale + dy;
              if (px >= 0 && py >= 0 && px < image.width && py < image.height) {
                image.set_pixel(px, py, colour);
              }
            }
          }
        }
      }
    }
    pen_x += (kGlyphWidth + 1) * scale;
  }
}

}  // namespace felis::render
