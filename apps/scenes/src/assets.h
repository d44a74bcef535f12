// The Draco-compressed meshes of apps/assets/, compiled into the program
// (apps/assets/embed_asset.cmake: one object per asset, so a program links
// only the assets its scenes use and needs no files beside it on a board),
// and their one decoder (draco::Decoder), run when a scene starts.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesh.h"

namespace scenes {

struct Asset {
  std::string_view name;          // the file's stem in apps/assets/
  std::span<const uint8_t> drc;   // the file's bytes
};

// Decodes a Draco mesh into indexed triangle meshes of at most 65536
// vertices each (GLES 1.1's 16-bit indices): one for most assets, several
// for bigger ones (torus_knot), which share the vertices where they meet.
// Triangles keep Draco's order; each piece numbers its vertices in the order
// its triangles first use them. Positions and normals must be there
// (normals come back unit length), texcoords may be absent. Throws
// std::runtime_error naming the asset when the bytes do not decode or an
// attribute is missing.
std::vector<Mesh> decode_pieces(const Asset& asset);
// decode_pieces for an asset that fits one mesh; throws naming the asset
// when it does not.
Mesh decode_mesh(const Asset& asset);

}  // namespace scenes
