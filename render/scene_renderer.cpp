#include "render/scene_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h brings in GL/gl.h; glext.h adds the framebuffer-object entry points OSMesa exports.
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/primitive_mesh.hpp"

namespace felis::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Matrix4 = std::array<GLdouble, 16>;  // column-major, as OpenGL expects

Vec3 subtract(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalised(const Vec3& a) {
  const double length = std::sqrt(dot(a, a));
  if (length <= 0.0) return {0.0, 0.0, 1.0};
  return {a[0] / length, a[1] / length, a[2] / length};
}

// The view matrix of gluLookAt: rows are the camera's right, up and backward axes.
Matrix4 look_at_matrix(const CameraPose& pose) {
  const Vec3 forward = normalised(subtract(pose.target, pose.eye));
  const Vec3 right = normalised(cross(forward, pose.up));
  const Vec3 up = cross(right, forward);
  Matrix4 m{};
  for (int i = 0; i < 3; ++i) {
    m[i * 4 + 0] = right[i];
    m[i * 4 + 1] = up[i];
    m[i * 4 + 2] = -forward[i];
  }
  m[12] = -dot(right, pose.eye);
  m[13] = -dot(up, pose.eye);
  m[14] = dot(forward, pose.eye);
  m[15] = 1.0;
  return m;
}

// Rigid transform of a shape: rotation from the unit quaternion (x, y, z, w), then translation.
Matrix4 pose_matrix(const std::array<double, 4>& q, const std::array<double, 3>& position) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  const double s = n > 0.0 ? 2.0 / (n * n) : 0.0;
  Matrix4 m{};
  m[0] = 1.0 - s * (y * y + z * z);
  m[1] = s * (x * y + w * z);
  m[2] = s * (x * z - w * y);
  m[4] = s * (x * y - w * z);
  m[5] = 1.0 - s * (x * x + z * z);
  m[6] = s * (y * z + w * x);
  m[8] = s * (x * z + w * y);
  m[9] = s * (y * z - w * x);
  m[10] = 1.0 - s * (x * x + y * y);
  m[12] = position[0];
  m[13] = position[1];
  m[14] = position[2];
  m[15] = 1.0;
  return m;
}

// Projects everything along the light direction onto the plane n . p = 0 (directional light).
Matrix4 planar_shadow_matrix(const Vec3& plane_normal, const Vec3& towards_light) {
  const std::array<double, 4> plane{plane_normal[0], plane_normal[1], plane_normal[2], 0.0};
  const std::array<double, 4> light{towards_light[0], towards_light[1], towards_light[2], 0.0};
  const double plane_dot_light = dot(plane_normal, towards_light);
  Matrix4 m{};
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      m[col * 4 + row] = (row == col ? plane_dot_light : 0.0) - light[row] * plane[col];
    }
  }
  return m;
}

Colour part_colour(const SceneStyle& style, int part) {
  Colour colour = style.other;
  int leg = -1;
  if (part == 0) {
    colour = style.torso;
  } else if (part >= 1 && part <= 12) {
    leg = (part - 1) / 3;
    colour = leg < 2 ? style.forelimb : style.hindlimb;
  } else if (part >= 13 && part <= 16) {
    leg = part - 13;
    colour = style.foot;
  }
  const bool right_leg = leg == 1 || leg == 3;  // legs LF RF LH RH
  if (right_leg) {
    for (float& c : colour) c *= style.right_side_shade;
  }
  return colour;
}

// A unit mesh uploaded once into buffer objects (client arrays are re-copied on every draw).
struct GpuMesh {
  GLuint positions = 0;
  GLuint normals = 0;
  GLuint indices = 0;
  GLsizei index_count = 0;
};

GpuMesh upload_mesh(const TriangleMesh& mesh) {
  GpuMesh gpu;
  gpu.index_count = mesh.index_count();
  glGenBuffers(1, &gpu.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glGenBuffers(1, &gpu.positions);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.positions);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.positions.size() * sizeof(float)),
               mesh.positions.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &gpu.normals);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.normals.size() * sizeof(float)),
               mesh.normals.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return gpu;
}

void delete_mesh(GpuMesh& mesh) {
  glDeleteBuffers(1, &mesh.positions);
  glDeleteBuffers(1, &mesh.normals);
  glDeleteBuffers(1, &mesh.indices);
  mesh = GpuMesh{};
}

void draw_mesh(const GpuMesh& mesh) {
  glBindBuffer(GL_ARRAY_BUFFER, mesh.positions);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.normals);
  glNormalPointer(GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

// Draws one primitive with the current colour; capsule = open cylinder + two end spheres.
void draw_shape(const body::ShapePose& shape, const GpuMesh& cube, const GpuMesh& cylinder,
                const GpuMesh& sphere) {
  glPushMatrix();
  const Matrix4 m = pose_matrix(shape.orientation, shape.position);
  glMultMatrixd(m.data());
  switch (shape.kind) {
    case body::ShapeKind::box:
      glScaled(shape.size[0], shape.size[1], shape.size[2]);
      draw_mesh(cube);
      break;
    case body::ShapeKind::capsule:
      glPushMatrix();
      glScaled(shape.size[0], shape.size[0], shape.size[1]);
      draw_mesh(cylinder);
      glPopMatrix();
      for (double end : {-0.5, 0.5}) {
        glPushMatrix();
        glTranslated(0.0, 0.0, end * shape.size[1]);
        glScaled(shape.size[0], shape.size[0], shape.size[0]);
        draw_mesh(sphere);
        glPopMatrix();
      }
      break;
    case body::ShapeKind::sphere:
      glScaled(shape.size[0], shape.size[0], shape.size[0]);
      draw_mesh(sphere);
      break;
  }
  glPopMatrix();
}

std::string gl_error_text(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default:
      return "GL error " + std::to_string(error);
  }
}

void throw_on_gl_error(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error(std::string("SceneRenderer: ") + where + ": " + gl_error_text(error));
  }
}

}  // namespace

struct SceneRenderer::GlState {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> colour_buffer;  // OSMesa's default framebuffer, bottom-up rows
  GLuint msaa_framebuffer = 0;
  GLuint msaa_colour = 0;
  GLuint msaa_depth_stencil = 0;
  int samples = 1;
  int width = 0;
  int height = 0;
  GpuMesh cube;
  GpuMesh cylinder;
  GpuMesh sphere;
  GpuMesh shadow_cylinder;  // coarser: shadows are flat and soft-edged anyway
  GpuMesh shadow_sphere;
  std::vector<float> grid_minor_lines;  // x y z pairs, rebuilt per frame
  std::vector<float> grid_major_lines;

  ~GlState() {
    if (context == nullptr) return;
    OSMesaMakeCurrent(context, colour_buffer.data(), GL_UNSIGNED_BYTE, width, height);
    for (GpuMesh* mesh : {&cube, &cylinder, &sphere, &shadow_cylinder, &shadow_sphere}) {
      if (mesh->positions != 0) delete_mesh(*mesh);
    }
    if (msaa_framebuffer != 0) {
      glDeleteFramebuffers(1, &msaa_framebuffer);
      glDeleteRenderbuffers(1, &msaa_colour);
      glDeleteRenderbuffers(1, &msaa_depth_stencil);
    }
    OSMesaDestroyContext(context);
  }
};

SceneRenderer::SceneRenderer(CameraSpec camera, SceneStyle style)
    : camera_(camera), style_(style), gl_(std::make_unique<GlState>()) {
  if (camera_.width <= 0 || camera_.height <= 0) {
    throw std::invalid_argument("SceneRenderer: image size must be positive, got " +
                                std::to_string(camera_.width) + "x" +
                                std::to_string(camera_.height));
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            0,
                            0};
  gl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (gl_->context == nullptr) {
    throw std::runtime_error("SceneRenderer: OSMesaCreateContextAttribs failed");
  }
  gl_->width = camera_.width;
  gl_->height = camera_.height;
  gl_->colour_buffer.resize(static_cast<std::size_t>(camera_.width) * camera_.height * 4);
  if (!OSMesaMakeCurrent(gl_->context, gl_->colour_buffer.data(), GL_UNSIGNED_BYTE, camera_.width,
                         camera_.height)) {
    throw std::runtime_error("SceneRenderer: OSMesaMakeCurrent failed");
  }

  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  gl_->samples = std::clamp(camera_.msaa, 1, std::max(1, static_cast<int>(max_samples)));
  if (gl_->samples > 1) {
    glGenFramebuffers(1, &gl_->msaa_framebuffer);
    glGenRenderbuffers(1, &gl_->msaa_colour);
    glGenRenderbuffers(1, &gl_->msaa_depth_stencil);
    glBindRenderbuffer(GL_RENDERBUFFER, gl_->msaa_colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, gl_->samples, GL_RGBA8, camera_.width,
                                     camera_.height);
    glBindRenderbuffer(GL_RENDERBUFFER, gl_->msaa_depth_stencil);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, gl_->samples, GL_DEPTH24_STENCIL8,
                                     camera_.width, camera_.height);
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              gl_->msaa_colour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              gl_->msaa_depth_stencil);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("SceneRenderer: multisample framebuffer incomplete (status " +
                               std::to_string(status) + ")");
    }
  }
  throw_on_gl_error("framebuffer setup");

  const int segments = std::max(6, style_.capsule_segments);
  gl_->cube = upload_mesh(unit_cube_mesh());
  gl_->cylinder = upload_mesh(unit_cylinder_mesh(segments));
  gl_->sphere = upload_mesh(unit_sphere_mesh(std::max(4, segments / 2), segments));
  gl_->shadow_cylinder = upload_mesh(unit_cylinder_mesh(8));
  gl_->shadow_sphere = upload_mesh(unit_sphere_mesh(4, 8));
  throw_on_gl_error("mesh upload");
  image_ = Image(camera_.width, camera_.height);
}

SceneRenderer::~SceneRenderer() = default;

const Image& SceneRenderer::render(const body::BodyState& state) {
  GlState& gl = *gl_;
  if (!OSMesaMakeCurrent(gl.context, gl.colour_buffer.data(), GL_UNSIGNED_BYTE, camera_.width,
                         camera_.height)) {
    throw std::runtime_error("SceneRenderer: OSMesaMakeCurrent failed");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, gl.samples > 1 ? gl.msaa_framebuffer : 0);
  glViewport(0, 0, camera_.width, camera_.height);
  glClearColor(style_.sky[0], style_.sky[1], style_.sky[2], 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // Camera: perspective (Eq. of glFrustum) and view (gluLookAt).
  const CameraPose pose = camera_pose(camera_, state.torso_position);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double top = camera_.near_clip * std::tan(0.5 * camera_.fov_deg * kPi / 180.0);
  const double right = top * camera_.width / camera_.height;
  glFrustum(-right, right, -top, top, camera_.near_clip, camera_.far_clip);
  glMatrixMode(GL_MODELVIEW);
  const Matrix4 view = look_at_matrix(pose);
  glLoadMatrixd(view.data());

  const Vec3 light = normalised(style_.light_direction);
  const Vec3 ground_normal = normalised(state.ground_normal);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glEnableClientState(GL_VERTEX_ARRAY);

  if (style_.draw_ground) {
    // Ground: the plane through the origin with the state's normal, in-plane axes (u, v).
    Vec3 u_axis = subtract(
        Vec3{1, 0, 0}, {ground_normal[0] * ground_normal[0], ground_normal[0] * ground_normal[1],
                        ground_normal[0] * ground_normal[2]});
    if (dot(u_axis, u_axis) < 1e-6) u_axis = {0, 1, 0};
    u_axis = normalised(u_axis);
    const Vec3 v_axis = cross(ground_normal, u_axis);
    const double spacing = style_.grid_spacing > 0.0 ? style_.grid_spacing : 0.1;
    const int half_lines = static_cast<int>(std::ceil(style_.ground_half_extent / spacing));
    const long centre_u = std::lround(dot(pose.target, u_axis) / spacing);
    const long centre_v = std::lround(dot(pose.target, v_axis) / spacing);
    auto plane_point = [&](double u, double v) {
      return Vec3{u * u_axis[0] + v * v_axis[0], u * u_axis[1] + v * v_axis[1],
                  u * u_axis[2] + v * v_axis[2]};
    };
    const double u_min = (centre_u - half_lines) * spacing,
                 u_max = (centre_u + half_lines) * spacing;
    const double v_min = (centre_v - half_lines) * spacing,
                 v_max = (centre_v + half_lines) * spacing;

    glDisable(GL_LIGHTING);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glColor3f(style_.ground[0], style_.ground[1], style_.ground[2]);
    glBegin(GL_QUADS);
    for (const Vec3& p : {plane_point(u_min, v_min), plane_point(u_max, v_min),
                          plane_point(u_max, v_max), plane_point(u_min, v_max)}) {
      glVertex3d(p[0], p[1], p[2]);
    }
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);

    // Grid lines every `spacing`, every grid_major_every-th one darker.
    gl.grid_minor_lines.clear();
    gl.grid_major_lines.clear();
    const int major_every = std::max(1, style_.grid_major_every);
    auto add_line = [&](const Vec3& a, const Vec3& b, bool major) {
      auto& lines = major ? gl.grid_major_lines : gl.grid_minor_lines;
      for (const Vec3& p : {a, b}) {
        for (double c : p) lines.push_back(static_cast<float>(c));
      }
    };
    for (long i = -half_lines; i <= half_lines; ++i) {
      const double u = (centre_u + i) * spacing;
      const double v = (centre_v + i) * spacing;
      add_line(plane_point(u, v_min), plane_point(u, v_max), (centre_u + i) % major_every == 0);
      add_line(plane_point(u_min, v), plane_point(u_max, v), (centre_v + i) % major_every == 0);
    }
    glStencilMask(0x00);
    glColor3f(style_.grid_minor[0], style_.grid_minor[1], style_.grid_minor[2]);
    glLineWidth(1.0f);
    glVertexPointer(3, GL_FLOAT, 0, gl.grid_minor_lines.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(gl.grid_minor_lines.size() / 3));
    glColor3f(style_.grid_major[0], style_.grid_major[1], style_.grid_major[2]);
    glLineWidth(2.0f);
    glVertexPointer(3, GL_FLOAT, 0, gl.grid_major_lines.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(gl.grid_major_lines.size() / 3));
    glLineWidth(1.0f);
    glStencilMask(0xFF);

    if (style_.shadows && dot(ground_normal, light) > 1e-3) {
      // Planar shadows, each ground pixel darkened at most once (stencil 1 -> 0 on first hit).
      glStencilFunc(GL_EQUAL, 1, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
      glDisable(GL_DEPTH_TEST);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glColor4f(0.0f, 0.0f, 0.0f, style_.shadow_darkness);
      glPushMatrix();
      const Matrix4 shadow = planar_shadow_matrix(ground_normal, light);
      glMultMatrixd(shadow.data());
      glEnableClientState(GL_NORMAL_ARRAY);
      for (const body::ShapePose& shape : state.shapes) {
        draw_shape(shape, gl.cube, gl.shadow_cylinder, gl.shadow_sphere);
      }
      glDisableClientState(GL_NORMAL_ARRAY);
      glPopMatrix();
      glDisable(GL_BLEND);
      glEnable(GL_DEPTH_TEST);
    }
    glDisable(GL_STENCIL_TEST);
  }

  // Body: Lambert + a little Phong specular from one directional light fixed in the world.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  const GLfloat no_global_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_global_ambient);
  const GLfloat light_position[] = {static_cast<GLfloat>(light[0]), static_cast<GLfloat>(light[1]),
                                    static_cast<GLfloat>(light[2]), 0.0f};
  const GLfloat ambient[] = {style_.ambient, style_.ambient, style_.ambient, 1.0f};
  const GLfloat diffuse[] = {style_.diffuse, style_.diffuse, style_.diffuse, 1.0f};
  const GLfloat specular[] = {style_.specular, style_.specular, style_.specular, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);  // transformed by the view matrix
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const body::ShapePose& shape : state.shapes) {
    const Colour colour = part_colour(style_, shape.part);
    glColor3f(colour[0], colour[1], colour[2]);
    draw_shape(shape, gl.cube, gl.cylinder, gl.sphere);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);

  if (gl.samples > 1) {
    // Resolve into OSMesa's buffer; FBO 0 must be bound again before glFinish (toolchain notes).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.msaa_framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, camera_.width, camera_.height, 0, 0, camera_.width, camera_.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  throw_on_gl_error("render");

  // OSMesa rows are bottom-up; Image rows are top-down.
  const std::size_t row_bytes = static_cast<std::size_t>(camera_.width) * 4;
  for (int row = 0; row < camera_.height; ++row) {
    std::memcpy(image_.rgba.data() + row_bytes * row,
                gl.colour_buffer.data() + row_bytes * (camera_.height - 1 - row), row_bytes);
  }
  return image_;
}

}  // namespace felis::render

// Mesa 22's OSMesa keeps ~250 bytes of framebuffer bookkeeping per context until exit, which
// LeakSanitizer reports although nothing of ours leaks. Suppress exactly those (stacks inside
// libOSMesa) for any sanitized binary that renders; no effect in normal builds.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
