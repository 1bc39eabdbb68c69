// Reports how long rendering, PNG writing and video encoding take (no thresholds).
// Usage: felis_render_speed [OUT_DIR]   (default: the system temp directory)
// Also leaves OUT_DIR/render_speed_frame.png, _strip.png and _video.mp4 for a visual check.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/snapshot_strip.hpp"
#include "render/video_writer.hpp"

namespace {

using felis::body::BodyState;
using felis::body::PartId;
using felis::body::ShapeKind;
using felis::body::ShapePose;

// A rough 4 kg cat mid-stride at time t, walking along +x at 0.5 m/s.
BodyState cat_at(double t) {
  const double pi = 3.14159265358979323846;
  BodyState state;
  state.time = t;
  const double x = 0.5 * t;
  state.torso_position = {x, 0.0, 0.24};
  ShapePose torso;
  torso.kind = ShapeKind::box;
  torso.size = {0.34, 0.11, 0.09};
  torso.position = state.torso_position;
  state.shapes.push_back(torso);
  const double hip_x[4] = {0.15, 0.15, -0.15, -0.15};
  const double side_y[4] = {0.05, -0.05, 0.05, -0.05};
  const double phase[4] = {0.0, 0.5, 0.75, 0.25};
  const double lengths[3] = {0.10, 0.10, 0.05};
  for (int leg = 0; leg < 4; ++leg) {
    double px = x + hip_x[leg], pz = 0.20;
    const double swing = 0.35 * std::sin(2 * pi * (1.5 * t + phase[leg]));
    const double angles[3] = {swing, -0.5 * swing + (leg < 2 ? -0.3 : 0.4), 0.2 * swing};
    double pitch = 0.0;
    for (int k = 0; k < 3; ++k) {
      pitch += angles[k];
      const double dx = std::sin(pitch) * lengths[k], dz = -std::cos(pitch) * lengths[k];
      ShapePose segment;
      segment.kind = ShapeKind::capsule;
      segment.size = {0.015 - 0.002 * k, lengths[k] - 0.02, 0.0};
      segment.position = {px + 0.5 * dx, side_y[leg], pz + 0.5 * dz};
      // Local z along the segment: rotate about y by (pi - pitch)... tilt = atan2(dx, dz).
      const double tilt = std::atan2(dx, dz);
      segment.orientation = {0.0, std::sin(0.5 * tilt), 0.0, std::cos(0.5 * tilt)};
      segment.part = PartId::segment(leg, k);
      state.shapes.push_back(segment);
      px += dx;
      pz += dz;
    }
    ShapePose foot;
    foot.kind = ShapeKind::sphere;
    foot.size = {0.008, 0, 0};
    foot.position = {px, side_y[leg], std::max(0.008, pz)};
    foot.part = PartId::foot(leg);
    state.shapes.push_back(foot);
  }
  return state;
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  namespace render = felis::render;
  const fs::path out = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path();
  fs::create_directories(out);
  const int frames = 100;

  for (int variant = 0; variant < 4; ++variant) {
    render::CameraSpec camera;
    render::SceneStyle style;
    camera.msaa = variant == 0 ? 1 : 4;
    style.shadows = variant < 2;
    style.draw_ground = variant < 3;
    render::SceneRenderer renderer(camera, style);
    renderer.render(cat_at(0.0));  // warm-up (shader compilation in llvmpipe)
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) renderer.render(cat_at(i / 30.0));
    std::printf("render 640x480 msaa %d, ground %s, shadows %s: %.2f ms/frame\n", camera.msaa,
                style.draw_ground ? "on" : "off", style.shadows ? "on" : "off",
                milliseconds_since(start) / frames);
  }

  render::SceneRenderer renderer(render::CameraSpec{});
  const render::Image frame = renderer.render(cat_at(0.4));
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 10; ++i) render::write_png(frame, (out / "render_speed_frame.png").string());
  std::printf("png write 640x480 (level 3): %.2f ms/frame\n", milliseconds_since(start) / 10);

  std::vector<render::Image> snapshots;
  std::vector<double> times;
  for (int i = 0; i < 6; ++i) {
    snapshots.push_back(renderer.render(cat_at(0.1 * i)));
    times.push_back(0.1 * i);
  }
  render::SnapshotStripSpec strip_spec;
  strip_spec.rows = 2;
  strip_spec.downsample = 2;
  render::write_png(render::compose_snapshot_strip(snapshots, times, strip_spec),
                    (out / "render_speed_strip.png").string());

  start = std::chrono::steady_clock::now();
  render::VideoWriter video((out / "render_speed_video.mp4").string(), 640, 480);
  for (int i = 0; i < frames; ++i) video.add_frame(renderer.render(cat_at(i / 30.0)));
  video.finish();
  std::printf("render + encode (libx264 veryfast, msaa 4): %.2f ms/frame\n",
              milliseconds_since(start) / frames);
  std::printf("outputs in %s\n", out.string().c_str());
  return 0;
}
