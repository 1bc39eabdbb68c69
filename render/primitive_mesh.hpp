// Indexed triangle meshes of the unit primitives the renderer scales into boxes, capsules and
// spheres (shared vertices: the software rasteriser transforms each vertex once).
#pragma once

#include <cstdint>
#include <vector>

namespace felis::render {

struct TriangleMesh {
  std::vector<float> positions;        // x y z per vertex
  std::vector<float> normals;          // unit outward normal per vertex
  std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise seen from outside

  int vertex_count() const { return static_cast<int>(positions.size() / 3); }
  int index_count() const { return static_cast<int>(indices.size()); }
};

// Cube of edge 1 centred at the origin, flat-shaded faces (4 vertices per face).
TriangleMesh unit_cube_mesh();

// Open cylinder of radius 1 along z from -0.5 to +0.5 (no end caps), smooth sides.
TriangleMesh unit_cylinder_mesh(int segments);

// Sphere of radius 1 at the origin, smooth, stacks x slices.
TriangleMesh unit_sphere_mesh(int stacks, int slices);

}  // namespace felis::render
