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

#include "engine/common/legs.hpp"
#include "render/primitive_mesh.hpp"
#include "render/scene_maths.hpp"

namespace felis::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

double dot(const Vec3& a, const Vec3& b) { return to_eigen(a).dot(to_eigen(b)); }
Vec3 unit_vector(const Vec3& v) {
  const Eigen::Vector3d unit = unit_or_up(v);
  return {unit.x(), unit.y(), unit.z()};
}

Colour part_colour(const SceneStyle& style, body::PartId part) {
  Colour colour = style.torso;
  switch (part.kind()) {
    case body::PartId::Kind::torso:
      break;
    case body::PartId::Kind::segment:
      colour = is_forelimb(part.leg()) ? style.forelimb : style.hindlimb;
      break;
    case body::PartId::Kind::foot:
      colour = style.foot;
      break;
  }
  const bool right_leg = part.leg() == 1 || part.leg() == 3;  // legs LF RF LH RH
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
  const Eigen::Matrix4d m = pose_matrix(shape.orientation, shape.position);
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
  const CameraPose pose = camera_pose(camera_, state.torso_position);
  const Vec3 light = unit_vector(style_.light_direction);
  const Vec3 ground_normal = unit_vector(state.ground_normal);
  begin_frame(pose);
  if (style_.draw_ground) {
    draw_ground(pose, ground_normal);
    if (style_.shadows && dot(ground_normal, light) > 1e-3)
      draw_shadows(state, ground_normal, light);
  }
  draw_body(state, light);
  return read_back();
}

void SceneRenderer::begin_frame(const CameraPose& pose) {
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

  // Camera: perspective (glFrustum) and view (gluLookAt).
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double top = camera_.near_clip * std::tan(0.5 * camera_.fov_deg * kPi / 180.0);
  const double right = top * camera_.width / camera_.height;
  glFrustum(-right, right, -top, top, camera_.near_clip, camera_.far_clip);
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d view = look_at_matrix(pose);
  glLoadMatrixd(view.data());

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
}

// The plane through the origin with normal `n`, as a quad around the camera target, and grid
// lines every grid_spacing (every grid_major_every-th darker). Marks its pixels 1 in the stencil
// buffer, where the shadows may then fall.
void SceneRenderer::draw_ground(const CameraPose& pose, const Vec3& ground_normal) {
  GlState& gl = *gl_;
  const Eigen::Vector3d n = to_eigen(ground_normal);
  // In-plane axes (u, v): x projected onto the plane (y if x is along the normal).
  Eigen::Vector3d u_axis = Eigen::Vector3d::UnitX() - n.x() * n;
  if (u_axis.squaredNorm() < 1e-6) u_axis = Eigen::Vector3d::UnitY();
  u_axis.normalize();
  const Eigen::Vector3d v_axis = n.cross(u_axis);
  const double spacing = style_.grid_spacing > 0.0 ? style_.grid_spacing : 0.1;
  const int half_lines = static_cast<int>(std::ceil(style_.ground_half_extent / spacing));
  const Eigen::Vector3d target = to_eigen(pose.target);
  const long centre_u = std::lround(target.dot(u_axis) / spacing);
  const long centre_v = std::lround(target.dot(v_axis) / spacing);
  const auto plane_point = [&](double u, double v) -> Eigen::Vector3d {
    return u * u_axis + v * v_axis;
  };
  const double u_min = (centre_u - half_lines) * spacing, u_max = (centre_u + half_lines) * spacing;
  const double v_min = (centre_v - half_lines) * spacing, v_max = (centre_v + half_lines) * spacing;

  glEnableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glColor3f(style_.ground[0], style_.ground[1], style_.ground[2]);
  glBegin(GL_QUADS);
  for (const Eigen::Vector3d& p : {plane_point(u_min, v_min), plane_point(u_max, v_min),
                                   plane_point(u_max, v_max), plane_point(u_min, v_max)}) {
    glVertex3d(p.x(), p.y(), p.z());
  }
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);

  gl.grid_minor_lines.clear();
  gl.grid_major_lines.clear();
  const int major_every = std::max(1, style_.grid_major_every);
  const auto add_line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool major) {
    auto& lines = major ? gl.grid_major_lines : gl.grid_minor_lines;
    for (const Eigen::Vector3d& p : {a, b}) {
      for (int i = 0; i < 3; ++i) lines.push_back(static_cast<float>(p[i]));
    }
  };
  for (long i = -half_lines; i <= half_lines; ++i) {
    const double u = (centre_u + i) * spacing;
    const double v = (centre_v + i) * spacing;
    add_line(plane_point(u, v_min), plane_point(u, v_max), (centre_u + i) % major_every == 0);
    add_line(plane_point(u_min, v), plane_point(u_max, v), (centre_v + i) % major_every == 0);
  }
  glStencilMask(0x00);  // the lines are ground too: they keep the stencil the quad wrote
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
  glDisable(GL_STENCIL_TEST);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Planar shadows of every shape on the ground, each ground pixel darkened at most once
// (stencil 1 -> 0 on the first hit).
void SceneRenderer::draw_shadows(const body::BodyState& state, const Vec3& ground_normal,
                                 const Vec3& light) {
  GlState& gl = *gl_;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.0f, 0.0f, 0.0f, style_.shadow_darkness);
  glPushMatrix();
  const Eigen::Matrix4d shadow = planar_shadow_matrix(to_eigen(ground_normal), to_eigen(light));
  glMultMatrixd(shadow.data());
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const body::ShapePose& shape : state.shapes) {
    draw_shape(shape, gl.cube, gl.shadow_cylinder, gl.shadow_sphere);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glPopMatrix();
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// The shapes, coloured by part: Lambert + a little Phong specular from one directional light
// fixed in the world.
void SceneRenderer::draw_body(const body::BodyState& state, const Vec3& light) {
  GlState& gl = *gl_;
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
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const body::ShapePose& shape : state.shapes) {
    const Colour colour = part_colour(style_, shape.part);
    glColor3f(colour[0], colour[1], colour[2]);
    draw_shape(shape, gl.cube, gl.cylinder, gl.sphere);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);
}

// Resolves the multisampled frame and copies it into image_ (top-down rows).
const Image& SceneRenderer::read_back() {
  GlState& gl = *gl_;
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
