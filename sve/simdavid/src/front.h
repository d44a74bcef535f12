// The front pipeline's stages and the vertex they pass along: fetch
// (api_draw.cpp) -> T&L (tnl.cpp) -> primitive assembly, clipping, face
// determination, culling, window transform (assembly.cpp, clip.cpp) ->
// Rasterizer. Stages take the state once per draw (TnlSetup) and run a plain
// loop over vertices: no allocation and no virtual call per vertex.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "linalg.h"
#include "simdavid/raster.h"

namespace simdavid {

class Context;

// OES_matrix_palette: GL_MAX_PALETTE_MATRICES_OES and GL_MAX_VERTEX_UNITS_OES,
// the extension's minimums (gles_api offers the same).
inline constexpr int kMaxPaletteMatrices = 9;
inline constexpr int kMaxVertexUnits = 3;

// A vertex as the arrays (or the current values) give it, object space.
struct VertexInput {
  Vec4 position{0, 0, 0, 1};
  std::array<double, 3> normal{0, 0, 1};
  Vec4 color{1, 1, 1, 1};
  std::array<Vec4, kTexUnits> tex{Vec4{0, 0, 0, 1}, Vec4{0, 0, 0, 1}};
  double point_size = 1;
  // OES_matrix_palette: the vertex units (palette matrix index, weight), used while GL_MATRIX_PALETTE_OES is on.
  int units = 0;
  std::array<double, kMaxVertexUnits> matrix_index{}, weight{};
};

// A vertex after T&L, in clip coordinates with everything clipping must
// interpolate (all of it is linear in clip space, hence also eye). `window`
// is the vertex the rasteriser receives: T&L fills its front colour,
// texture coordinates, fog distance and point size, assembly its position
// (the window transform of clip); keeping it inside, instead of in a
// second per-vertex array with copies of those attributes, makes a draw's
// vertices 240 bytes each instead of 352 (a 65536-vertex draw: 15 MB
// instead of 23 MB to fault in and stream through the caches).
struct FrontVertex {
  Vec4 clip{0, 0, 0, 1};
  Vec4 eye{0, 0, 0, 1};
  Vec4 back_color{};  // two-sided lighting's back face colour (the front one otherwise), clamped to [0, 1]
  Vertex window;      // color: the front face colour; fog: eye distance |z_eye| (GL 3.8 allows it for the true distance)
};

// Derived T&L state of one draw (GL 2.10-2.12), computed by prepare_tnl.
struct TnlSetup {
  Mat4 modelview, mvp;
  std::array<double, 9> normal_matrix{};  // inverse transpose of the upper 3x3, row-major
  double rescale = 1;                     // GL_RESCALE_NORMAL factor
  bool normalize = false;
  bool lighting = false, two_side = false, color_material = false;
  int light_count = 0;
  std::array<int, 8> lights{};  // indices of the enabled lights
  // Per enabled light, what is the same for every vertex of the draw
  // (computed as light_face would per vertex, so nothing changes a bit).
  struct LightSetup {
    double direction_length = 0;  // |spot direction|
    double cos_cutoff = -1;       // cos(spot cutoff)
    // Positional light: its position / w. Directional light: the unit
    // direction VP, and the half vector VP + (0, 0, 1) with its length.
    std::array<double, 3> position{}, vp{}, half{};
    double half_length = 0;
  };
  std::array<LightSetup, 8> light_setup{};
  std::array<bool, kTexUnits> tex_identity{};
  std::array<GLenum, kTexUnits> texgen{};  // 0 or GL_NORMAL_MAP_OES / GL_REFLECTION_MAP_OES
  bool needs_normal = false;              // lighting or texgen
  std::array<Mat4, kTexUnits> tex_matrix;
  bool attenuate_points = false;
  // OES_matrix_palette: eye = sum of weight * palette[index] * vertex in
  // place of the modelview, normals by each matrix's inverse transpose.
  bool palette = false;
  Mat4 projection;
  std::array<Mat4, kMaxPaletteMatrices> palette_matrix;
  std::array<std::array<double, 9>, kMaxPaletteMatrices> palette_normal{};
};

TnlSetup prepare_tnl(const Context& c);
// T&L in two stages: the position (eye and clip coordinates, fog distance),
// which clipping and culling need for every vertex, then the rest (normal,
// texture coordinates, lighting, point size; reads out.eye), which a draw
// runs only for the vertices of primitives that are not culled or rejected
// (assembly.cpp): a pure function of the vertex and the draw's state, so
// when it runs does not change a bit.
void transform_position(const TnlSetup& s, const VertexInput& in, FrontVertex& out);
void shade_vertex(const Context& c, const TnlSetup& s, const VertexInput& in, FrontVertex& out);
inline void transform_vertex(const Context& c, const TnlSetup& s, const VertexInput& in, FrontVertex& out) {
  transform_position(s, in, out);
  shade_vertex(c, s, in, out);
}

// The clip volume of a draw: the six frustum planes of clip space and the
// enabled user planes in eye space.
struct ClipPlanes {
  std::array<Vec4, 6> user{};
  int user_count = 0;
};
ClipPlanes prepare_clip(const Context& c);

inline constexpr int kMaxClipVertices = 3 + 6 + 6;  // a triangle gains at most one vertex per plane

// Clips the convex polygon poly[0..n) against every plane; returns the new
// vertex count (0: rejected) in poly. `created` counts the vertices made.
int clip_polygon(const ClipPlanes& planes, FrontVertex* poly, int n, uint64_t* created);
// Clips a segment in place; false when nothing is left.
bool clip_line(const ClipPlanes& planes, FrontVertex& a, FrontVertex& b, uint64_t* created);
bool point_inside(const ClipPlanes& planes, const FrontVertex& v);
// Outcode of v: bit p set when v is outside plane p (frustum 0..5, user 6..).
uint32_t outcode(const ClipPlanes& planes, const FrontVertex& v);

struct Fetch;  // fetch.h

// The vertices of one draw: slot k holds array element first + k, or
// elements[k] when elements is set; every slot's position is transformed,
// shade_vertex runs on a slot's first use by a primitive that is drawn.
struct DrawVertices {
  FrontVertex* v = nullptr;
  const Fetch* fetch = nullptr;
  const TnlSetup* setup = nullptr;
  uint32_t first = 0;
  const uint32_t* elements = nullptr;
  uint32_t element(uint32_t slot) const { return elements ? elements[slot] : first + slot; }
};

// Assembles the primitives of `mode` from slots order[i], i < count, clips,
// culls and rasterises them with `rs` (assembly.cpp).
void draw_primitives(Context& c, const RasterState& rs, GLenum mode, const DrawVertices& vertices,
                     const uint32_t* order, size_t count);

}  // namespace simdavid
