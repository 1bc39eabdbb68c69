// Renders known scenes and checks pixels against a pinhole projection worked out independently.
#include "render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace felis::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Side camera from the left at (0, 1, 0.2) looking horizontally along -y at (0, 0, 0.2).
CameraSpec horizontal_side_camera() {
  CameraSpec camera;
  camera.view = CameraSpec::View::side;
  camera.side = CameraSpec::Side::left;
  camera.distance = 1.0;
  camera.eye_height = 0.2;
  camera.target_height = 0.2;
  camera.fov_deg = 40.0;
  camera.width = 640;
  camera.height = 480;
  camera.follow = false;
  camera.fixed_target = {0.0, 0.0};
  return camera;
}

SceneStyle shapes_only_style() {
  SceneStyle style;
  style.draw_ground = false;
  style.shadows = false;
  return style;
}

Rgba to_bytes(const Colour& c) {
  return {static_cast<std::uint8_t>(std::lround(c[0] * 255)),
          static_cast<std::uint8_t>(std::lround(c[1] * 255)),
          static_cast<std::uint8_t>(std::lround(c[2] * 255)), 255};
}

bool near_colour(const Rgba& a, const Rgba& b, int tolerance) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
  }
  return true;
}

body::ShapePose box_at(std::array<double, 3> position, std::array<double, 3> size,
                       body::PartId part = body::PartId::torso()) {
  body::ShapePose shape;
  shape.kind = body::ShapeKind::box;
  shape.position = position;
  shape.size = size;
  shape.part = part;
  return shape;
}

// Pinhole projection for the camera above: right = -x, up = +z, depth = 1 - y.
// Focal length in pixels f = (H/2) / tan(fov/2); image centre (W/2, H/2); rows grow downwards.
struct Pixel {
  double x, y;
};
Pixel project_for_side_camera(double x, double y, double z) {
  const double focal = 240.0 / std::tan(20.0 * kPi / 180.0);
  const double depth = 1.0 - y;
  return {320.0 + focal * (-x) / depth, 240.0 - focal * (z - 0.2) / depth};
}

TEST(SceneRenderer, BoxLandsWhereThePinholeProjectionSays) {
  SceneRenderer renderer(horizontal_side_camera(), shapes_only_style());
  body::BodyState state;
  const std::array<double, 3> centre{0.3, 0.0, 0.25}, size{0.2, 0.02, 0.1};
  state.shapes.push_back(box_at(centre, size));
  const Image& image = renderer.render(state);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);

  // The projection of a convex box is bounded by its projected corners.
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int corner = 0; corner < 8; ++corner) {
    const double x = centre[0] + ((corner & 1) ? 0.5 : -0.5) * size[0];
    const double y = centre[1] + ((corner & 2) ? 0.5 : -0.5) * size[1];
    const double z = centre[2] + ((corner & 4) ? 0.5 : -0.5) * size[2];
    const Pixel p = project_for_side_camera(x, y, z);
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  // +x (forward) is on the left of the picture when looking at the cat's left side.
  EXPECT_LT(max_x, 320.0);

  const Rgba sky = to_bytes(SceneStyle{}.sky);
  int found_min_x = 10000, found_max_x = -1, found_min_y = 10000, found_max_y = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (near_colour(image.pixel(x, y), sky, 3)) continue;
      found_min_x = std::min(found_min_x, x);
      found_max_x = std::max(found_max_x, x);
      found_min_y = std::min(found_min_y, y);
      found_max_y = std::max(found_max_y, y);
    }
  }
  // Pixel i covers [i, i+1): the first covered pixel is floor(min), the last ceil(max) - 1.
  EXPECT_NEAR(found_min_x, std::floor(min_x), 2.0);
  EXPECT_NEAR(found_max_x, std::ceil(max_x) - 1, 2.0);
  EXPECT_NEAR(found_min_y, std::floor(min_y), 2.0);
  EXPECT_NEAR(found_max_y, std::ceil(max_y) - 1, 2.0);

  // The box's middle is lit torso colour: reddish (tan), clearly not sky.
  const Pixel middle = project_for_side_camera(centre[0], centre[1] + 0.01, centre[2]);
  const Rgba inside = image.pixel(int(middle.x), int(middle.y));
  EXPECT_FALSE(near_colour(inside, sky, 20));
  EXPECT_GT(inside[0], inside[2]);
  // Corners of the frame are sky.
  EXPECT_TRUE(near_colour(image.pixel(0, 0), sky, 2));
  EXPECT_TRUE(near_colour(image.pixel(639, 479), sky, 2));
}

TEST(SceneRenderer, GroundHorizonAndGridLinesAreWhereExpected) {
  SceneStyle style;
  style.shadows = false;
  SceneRenderer renderer(horizontal_side_camera(), style);
  const Image& image = renderer.render(body::BodyState{});
  const double focal = 240.0 / std::tan(20.0 * kPi / 180.0);
  const Rgba sky = to_bytes(style.sky);
  const Rgba ground = to_bytes(style.ground);

  // Upper half: sky (eye looks horizontally, ground is below).
  for (int x = 0; x < 640; x += 40) EXPECT_TRUE(near_colour(image.pixel(x, 100), sky, 2));
  // The ground's far edge is ground_half_extent behind the look-at point: depth 1 + 6 m.
  int first_ground_row = -1;
  for (int y = 0; y < 480 && first_ground_row < 0; ++y) {
    if (!near_colour(image.pixel(333, y), sky, 3)) first_ground_row = y;
  }
  EXPECT_NEAR(first_ground_row, 240.0 + focal * 0.2 / 7.0, 2.0);

  // The major line y = 0 lies at depth 1: row 240 + f * 0.2; column 353 is between x lines.
  const int line_row = static_cast<int>(240.0 + focal * 0.2);
  int darkest = 255;
  for (int y = line_row - 1; y <= line_row + 1; ++y)
    darkest = std::min<int>(darkest, image.pixel(353, y)[0]);
  EXPECT_LT(darkest, ground[0] - 40);
  // Half-way to the next line (y = 0.1 at depth 0.9) it is plain ground.
  const int between_row = static_cast<int>(0.5 * (line_row + 240.0 + focal * 0.2 / 0.9));
  EXPECT_TRUE(near_colour(image.pixel(353, between_row), ground, 3));
}

TEST(SceneRenderer, FollowingCameraGivesTheSamePictureAfterAWholeMetre) {
  CameraSpec camera = horizontal_side_camera();
  camera.follow = true;
  camera.eye_height = 0.35;
  SceneRenderer renderer(camera);
  auto scene = [](double shift) {
    body::BodyState state;
    state.torso_position = {shift, 0.0, 0.24};
    state.shapes.push_back(box_at({shift, 0.0, 0.24}, {0.34, 0.11, 0.09}));
    body::ShapePose foot;
    foot.kind = body::ShapeKind::sphere;
    foot.size = {0.008, 0, 0};
    foot.position = {shift + 0.15, 0.05, 0.008};
    foot.part = body::PartId::foot(0);
    state.shapes.push_back(foot);
    return state;
  };
  const Image first = renderer.render(scene(0.0));
  const Image& second = renderer.render(scene(1.0));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < first.rgba.size(); ++i) {
    if (std::abs(int(first.rgba[i]) - int(second.rgba[i])) > 8) ++differing;
  }
  EXPECT_LT(differing, first.rgba.size() / 1000);  // only rounding at a few edges
}

TEST(SceneRenderer, CapsuleSpansItsLengthPlusBothCaps) {
  SceneRenderer renderer(horizontal_side_camera(), shapes_only_style());
  body::BodyState state;
  body::ShapePose capsule;
  capsule.kind = body::ShapeKind::capsule;
  capsule.size = {0.02, 0.10, 0.0};  // radius, distance between cap centres (local z)
  capsule.position = {0.0, 0.0, 0.2};
  // Rotate local z onto world x: 90 degrees about y, quaternion (0, sin 45, 0, cos 45).
  capsule.orientation = {0.0, std::sqrt(0.5), 0.0, std::sqrt(0.5)};
  capsule.part = body::PartId::segment(2, 0);  // a hindlimb segment (LH hip)
  state.shapes.push_back(capsule);
  const Image& image = renderer.render(state);
  const Rgba sky = to_bytes(SceneStyle{}.sky);
  int min_x = 10000, max_x = -1;
  for (int x = 0; x < 640; ++x) {
    if (!near_colour(image.pixel(x, 240), sky, 3)) {
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
    }
  }
  // Along the centre row the silhouette ends at the cap tips x = +-0.07 m; each tip sphere's
  // nearest point is at depth ~1 (its silhouette ends at f * 0.07 / sqrt(1 - 0.02^2) ~ f*0.07).
  const double focal = 240.0 / std::tan(20.0 * kPi / 180.0);
  EXPECT_NEAR(max_x - min_x + 1, 2.0 * focal * 0.07, 3.0);
  // Hindlimb colour is green-dominant.
  const Rgba middle = image.pixel(320, 240);
  EXPECT_GT(middle[1], middle[0]);
  EXPECT_GT(middle[1], middle[2]);
}

TEST(SceneRenderer, SeveralRenderersCanLiveAndRenderInterleaved) {
  CameraSpec small = horizontal_side_camera();
  small.width = 160;
  small.height = 120;
  small.msaa = 1;
  SceneRenderer a(horizontal_side_camera(), shapes_only_style());
  SceneRenderer b(small, shapes_only_style());
  body::BodyState state;
  state.shapes.push_back(box_at({0.0, 0.0, 0.2}, {0.2, 0.02, 0.1}));
  const Image first_a = a.render(state);
  const Image& image_b = b.render(state);
  EXPECT_EQ(image_b.width, 160);
  EXPECT_EQ(image_b.height, 120);
  // Box centred on the optical axis: centre pixel is the box in both.
  EXPECT_FALSE(near_colour(image_b.pixel(80, 60), to_bytes(SceneStyle{}.sky), 20));
  const Image& second_a = a.render(state);
  EXPECT_EQ(first_a.rgba, second_a.rgba);  // deterministic and unaffected by the other context
}

}  // namespace
}  // namespace felis::render
