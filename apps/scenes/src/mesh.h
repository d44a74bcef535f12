// The scenes' meshes as GLES 1.1 draws them: indexed triangle lists with
// positions, unit normals and (where the asset has them) texture
// coordinates, each small enough for 16-bit indices (GLES 1.1 has no 32-bit
// ones). They come from the Draco assets (assets.h); nothing is generated
// at run time.
#pragma once

#include <cstdint>
#include <vector>

namespace scenes {

struct Mesh {
  std::vector<float> position;  // xyz
  std::vector<float> normal;    // xyz, unit
  std::vector<float> texcoord;  // st; empty when the asset has none
  std::vector<uint16_t> index;  // triangles
  uint32_t vertex_count() const { return static_cast<uint32_t>(position.size() / 3); }
};

// Sets the vertex/normal/texcoord pointers (texcoords when with_texcoords;
// the mesh must then have them) and issues one glDrawElements.
void draw_mesh(const Mesh& m, bool with_texcoords);

}  // namespace scenes
