#include "render/snapshot_strip.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "render/bitmap_font.hpp"

namespace felis::render {

namespace {

// Box-filter reduction by an integer factor (edges that do not fill a block are dropped).
Image downsampled(const Image& frame, int factor) {
  if (factor <= 1) return frame;
  Image out(std::max(1, frame.width / factor), std::max(1, frame.height / factor));
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      int count = 0;
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) {
          const int sx = x * factor + dx, sy = y * factor + dy;
          if (sx >= frame.width || sy >= frame.height) continue;
          const Rgba p = frame.pixel(sx, sy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
          ++count;
        }
      }
      Rgba p{};
      for (int c = 0; c < 4; ++c) p[c] = static_cast<std::uint8_t>(sum[c] / std::max(1, count));
      out.set_pixel(x, y, p);
    }
  }
  return out;
}

}  // namespace

std::string time_label(double time, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "t=%.*fs", std::max(0, decimals), time);
  return buffer;
}

Image compose_snapshot_strip(const std::vector<Image>& frames, const std::vector<double>& times,
                             const SnapshotStripSpec& spec) {
  if (frames.empty()) throw std::invalid_argument("compose_snapshot_strip: no frames");
  if (!times.empty() && times.size() != frames.size()) {
    throw std::invalid_argument("compose_snapshot_strip: " + std::to_string(times.size()) +
                                " times for " + std::to_string(frames.size()) + " frames");
  }
  for (const Image& frame : frames) {
    if (frame.width != frames[0].width || frame.height != frames[0].height || frame.empty()) {
      throw std::invalid_argument("compose_snapshot_strip: frames differ in size or are empty");
    }
  }
  const int count = static_cast<int>(frames.size());
  const int rows = std::clamp(spec.rows, 1, count);
  const int columns = (count + rows - 1) / rows;
  const int factor = std::max(1, spec.downsample);
  const int cell_width = std::max(1, frames[0].width / factor);
  const int cell_height = std::max(1, frames[0].height / factor);
  const int gap = std::max(0, spec.gap);
  Image strip(columns * cell_width + (columns + 1) * gap, rows * cell_height + (rows + 1) * gap,
              spec.background);

  for (int i = 0; i < count; ++i) {
    const Image cell = downsampled(frames[i], factor);
    const int origin_x = gap + (i % columns) * (cell_width + gap);
    const int origin_y = gap + (i / columns) * (cell_height + gap);
    for (int y = 0; y < cell.height; ++y) {
      std::copy_n(cell.rgba.data() + cell.offset(0, y), static_cast<std::size_t>(cell.width) * 4,
                  strip.rgba.data() + strip.offset(origin_x, origin_y + y));
    }
    if (spec.time_labels && !times.empty()) {
      const int scale = std::max(1, spec.label_scale);
      draw_text(strip, time_label(times[i], spec.label_decimals), origin_x + 2 * scale,
                origin_y + 2 * scale, scale, spec.label_colour);
    }
  }
  return strip;
}

}  // namespace felis::render
