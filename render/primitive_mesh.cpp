#include "render/primitive_mesh.hpp"

#include <array>
#include <cmath>

namespace felis::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint32_t add_vertex(TriangleMesh& mesh, const std::array<double, 3>& p,
                         const std::array<double, 3>& n) {
  const auto index = static_cast<std::uint32_t>(mesh.vertex_count());
  for (int i = 0; i < 3; ++i) mesh.positions.push_back(static_cast<float>(p[i]));
  for (int i = 0; i < 3; ++i) mesh.normals.push_back(static_cast<float>(n[i]));
  return index;
}

void add_triangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

}  // namespace

TriangleMesh unit_cube_mesh() {
  TriangleMesh mesh;
  // For each face: the outward axis and sign; the two in-plane axes follow cyclically so the
  // corners (u, v) = (-,-), (+,-), (+,+), (-,+) wind counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u_axis = (axis + 1) % 3;
      const int v_axis = (axis + 2) % 3;
      std::array<double, 3> normal{0, 0, 0};
      normal[axis] = sign;
      auto corner = [&](double u, double v) {
        std::array<double, 3> p{0, 0, 0};
        p[axis] = 0.5 * sign;
        p[u_axis] = 0.5 * u * sign;  // mirror u on the negative face to keep the winding outward
        p[v_axis] = 0.5 * v;
        return add_vertex(mesh, p, normal);
      };
      const auto a = corner(-1, -1);
      const auto b = corner(1, -1);
      const auto c = corner(1, 1);
      const auto d = corner(-1, 1);
      add_triangle(mesh, a, b, c);
      add_triangle(mesh, a, c, d);
    }
  }
  return mesh;
}

TriangleMesh unit_cylinder_mesh(int segments) {
  TriangleMesh mesh;
  for (int i = 0; i <= segments; ++i) {  // the seam vertex is repeated: simple indexing
    const double angle = 2.0 * kPi * i / segments;
    const std::array<double, 3> normal{std::cos(angle), std::sin(angle), 0.0};
    add_vertex(mesh, {normal[0], normal[1], -0.5}, normal);
    add_vertex(mesh, {normal[0], normal[1], 0.5}, normal);
  }
  for (int i = 0; i < segments; ++i) {
    const auto bottom0 = static_cast<std::uint32_t>(2 * i), top0 = bottom0 + 1;
    const auto bottom1 = bottom0 + 2, top1 = bottom0 + 3;
    add_triangle(mesh, bottom0, bottom1, top1);
    add_triangle(mesh, bottom0, top1, top0);
  }
  return mesh;
}

TriangleMesh unit_sphere_mesh(int stacks, int slices) {
  TriangleMesh mesh;
  for (int stack = 0; stack <= stacks; ++stack) {
    const double polar = kPi * stack / stacks;  // 0 at +z
    for (int slice = 0; slice <= slices; ++slice) {
      const double azimuth = 2.0 * kPi * slice / slices;
      const std::array<double, 3> p{std::sin(polar) * std::cos(azimuth),
                                    std::sin(polar) * std::sin(azimuth), std::cos(polar)};
      add_vertex(mesh, p, p);
    }
  }
  auto index = [&](int stack, int slice) {
    return static_cast<std::uint32_t>(stack * (slices + 1) + slice);
  };
  for (int stack = 0; stack < stacks; ++stack) {
    for (int slice = 0; slice < slices; ++slice) {
      const auto a = index(stack, slice), b = index(stack + 1, slice);
      const auto c = index(stack + 1, slice + 1), d = index(stack, slice + 1);
      if (stack != 0) add_triangle(mesh, a, b, d);           // top row: a == d, degenerate
      if (stack != stacks - 1) add_triangle(mesh, b, c, d);  // bottom row: b == c
    }
  }
  return mesh;
}

}  // namespace felis::render
