#include "render/snapshot_strip.hpp"

#include <gtest/gtest.h>

namespace felis::render {
namespace {

TEST(SnapshotStrip, FramesSitSideBySideWithGaps) {
  std::vector<Image> frames = {Image(10, 6, {255, 0, 0, 255}), Image(10, 6, {0, 255, 0, 255}),
                               Image(10, 6, {0, 0, 255, 255})};
  SnapshotStripSpec spec;
  spec.gap = 2;
  spec.time_labels = false;
  const Image strip = compose_snapshot_strip(frames, {}, spec);
  // 3 frames of 10 px plus 4 gaps of 2 px; one row: 6 + 2 gaps.
  EXPECT_EQ(strip.width, 3 * 10 + 4 * 2);
  EXPECT_EQ(strip.height, 6 + 2 * 2);
  EXPECT_EQ(strip.pixel(0, 0), (Rgba{255, 255, 255, 255}));   // gap
  EXPECT_EQ(strip.pixel(2, 2), (Rgba{255, 0, 0, 255}));       // first frame's corner
  EXPECT_EQ(strip.pixel(2 + 12, 2), (Rgba{0, 255, 0, 255}));  // second frame starts 12 px on
  EXPECT_EQ(strip.pixel(2 + 24 + 9, 2 + 5), (Rgba{0, 0, 255, 255}));
}

TEST(SnapshotStrip, TwoRowsAndDownsampling) {
  std::vector<Image> frames(4, Image(8, 8, {100, 100, 100, 255}));
  frames[3] = Image(8, 8, {200, 0, 0, 255});
  SnapshotStripSpec spec;
  spec.rows = 2;
  spec.gap = 1;
  spec.downsample = 2;
  spec.time_labels = false;
  const Image strip = compose_snapshot_strip(frames, {}, spec);
  EXPECT_EQ(strip.width, 2 * 4 + 3);
  EXPECT_EQ(strip.height, 2 * 4 + 3);
  EXPECT_EQ(strip.pixel(1 + 5, 1 + 5), (Rgba{200, 0, 0, 255}));  // 4th frame: second row, col 2
}

TEST(SnapshotStrip, TimeLabelIsDrawnInTheCorner) {
  std::vector<Image> frames(2, Image(60, 30, {255, 255, 255, 255}));
  SnapshotStripSpec spec;
  spec.gap = 0;
  spec.label_scale = 1;
  const Image strip = compose_snapshot_strip(frames, {0.0, 1.25}, spec);
  EXPECT_EQ(time_label(1.25, 2), "t=1.25s");
  // Label starts 2 px in; the 't' glyph's top row has its middle pixel set (x = 2 + 1, y = 2).
  EXPECT_EQ(strip.pixel(3, 2), spec.label_colour);
  // Far corner of each frame untouched.
  EXPECT_EQ(strip.pixel(59, 29), (Rgba{255, 255, 255, 255}));
  EXPECT_THROW(compose_snapshot_strip(frames, {0.0}, spec), std::invalid_argument);
  EXPECT_THROW(compose_snapshot_strip({}, {}, spec), std::invalid_argument);
}

}  // namespace
}  // namespace felis::render
