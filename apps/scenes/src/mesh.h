// Procedural meshes for the scenes: indexed triangle lists with positions,
// normals and texture coordinates, each small enough for 16-bit indices
// (GLES 1.1 has no 32-bit ones), and the one function that draws them.
#pragma once

#include <cstdint>
#include <vector>

namespace scenes {

struct Mesh {
  std::vector<float> position;  // xyz
  std::vector<float> normal;    // xyz, unit
  std::vector<float> texcoord;  // st
  std::vector<uint16_t> index;  // triangles
  uint32_t vertex_count() const { return static_cast<uint32_t>(position.size() / 3); }
};

Mesh make_sphere(float radius, uint32_t slices, uint32_t stacks);
Mesh make_torus(float major, float minor, uint32_t segments, uint32_t sides);
Mesh make_cube(float half);  // 24 vertices, face normals, one [0,1]^2 per face
// A (p, q) torus knot tube: `along` rings of `around` vertices, split into
// pieces of at most 65536 vertices (neighbouring pieces share a ring).
std::vector<Mesh> make_torus_knot(uint32_t p, uint32_t q, float radius, float tube, uint32_t along, uint32_t around);
// Every triangle gets its own three vertices with the face normal, so GL_FLAT
// and smooth shading both show facets.
Mesh facet(const Mesh& m);

// Sets the vertex/normal/texcoord pointers (texcoords when with_texcoords)
// and issues one glDrawElements.
void draw_mesh(const Mesh& m, bool with_texcoords);

}  // namespace scenes
