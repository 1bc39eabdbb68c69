// Off-screen OpenGL (OSMesa, llvmpipe) renderer of a BodyState: lit shapes, ground grid, sky.
#pragma once

#include <memory>

#include "engine/body/body_state.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/scene_style.hpp"

namespace felis::render {

// One OSMesa context per renderer; render() may be called any number of times, from one thread
// at a time (it makes its context current on the calling thread). Throws std::runtime_error if
// the context or framebuffer cannot be created.
class SceneRenderer {
 public:
  explicit SceneRenderer(CameraSpec camera, SceneStyle style = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws the state; the returned image (top-down rows) is valid until the next render() call.
  const Image& render(const body::BodyState& state);

  const CameraSpec& camera() const { return camera_; }
  const SceneStyle& style() const { return style_; }

 private:
  // The steps of render(), in order. `ground_normal` and `light` are unit vectors.
  void begin_frame(const CameraPose& pose);  // context current, cleared, camera matrices set
  void draw_ground(const CameraPose& pose, const Vec3& ground_normal);
  void draw_shadows(const body::BodyState& state, const Vec3& ground_normal, const Vec3& light);
  void draw_body(const body::BodyState& state, const Vec3& light);
  const Image& read_back();

  struct GlState;
  CameraSpec camera_;
  SceneStyle style_;
  std::unique_ptr<GlState> gl_;
  Image image_;
};

}  // namespace felis::render
