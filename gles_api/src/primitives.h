// What draw.cpp, points.cpp and lines.cpp share: the output batch of
// window-space triangles the driver takes, and the construction of window
// vertices for the geometry that points and lines become. The device draws
// triangles only; every point and line is made of triangles here, so which
// pixels it covers is decided by where those triangles' edges lie.
#pragma once

#include <cmath>
#include <cstdint>

#include "context.h"
#include "tnl.h"

namespace gles {

// llvmpipe's subpixel grid, in which point and line coverage is decided
// (points.cpp, lines.cpp): 1/256 pixel, positions rounded as its
// util_iround does (halves away from zero).
inline constexpr int32_t kPeerSubpixel = 256;
inline int32_t peer_snap(float v) {
  return static_cast<int32_t>(std::lround(v * static_cast<float>(kPeerSubpixel)));
}
// Whole pixels of a grid position, rounded down or up (negative ones too).
inline int32_t peer_floor(int32_t v) { return v >> 8; }
inline int32_t peer_ceil(int32_t v) { return -((-v) >> 8); }
static_assert(kPeerSubpixel == 1 << 8);

// Points and lines are built from window positions that clipping keeps in
// the viewport; one beyond 2^22 pixels (or non-finite) can only come from
// float error on absurd matrices, lies off every target, and would overflow
// the 1/256 grid: such a primitive is dropped.
inline bool drawable_position(const ddi::Vertex& v) {
  constexpr float kLimit = 4194304.0f;
  return std::fabs(v.x) <= kLimit && std::fabs(v.y) <= kLimit;  // false for NaN too
}

// Something to draw into: a framebuffer object (complete or not: the caller
// checks framebuffer_ready) or a current surface with buffers. A surfaceless
// context with no framebuffer object draws nothing.
inline bool has_draw_target(const Context& ctx) { return ctx.framebuffer.bound != 0 || ctx.surface_bound; }

// Appends one vertex to the output batch (three make a triangle); the batch
// goes to the driver when full.
inline void emit_vertex(Context& ctx, const ddi::Vertex& v) {
  Pipeline& pl = *ctx.pipeline;
  pl.out[pl.out_count++] = v;
  if (pl.out_count == kOutVertices) flush_vertices(ctx);
}

inline void emit_triangle(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b, const ddi::Vertex& c) {
  emit_vertex(ctx, a);
  emit_vertex(ctx, b);
  emit_vertex(ctx, c);
}

// The quad a, b, c, d (in order around it) as two triangles.
inline void emit_quad(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b, const ddi::Vertex& c,
                      const ddi::Vertex& d) {
  emit_triangle(ctx, a, b, c);
  emit_triangle(ctx, a, c, d);
}

// The attributes at parameter t of the window-space segment a-b, as the
// device interpolates them across a triangle: depth, colour and fog linearly
// in window space, texture coordinates and 1/w perspective-correctly
// (tex * 1/w and 1/w linear). t outside [0, 1] extrapolates, for the
// corners of line geometry beyond the ends. Position is the caller's.
void lerp_attributes(const ddi::Vertex& a, const ddi::Vertex& b, float t, ddi::Vertex* out);

// Builds a point (points.cpp) or line (lines.cpp) from vertices already in
// window space; `size` is the derived point size.
void emit_point(Context& ctx, const ddi::Vertex& v, float size);
void emit_line(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b);

}  // namespace gles
