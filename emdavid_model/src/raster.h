// Triangle setup and span generation: vertex records in, runs of covered
// pixels out to the span stages (span.h). See docs/rasterizer.md for the
// fixed-point formats, the fill rule and the interpolation scheme.
//
// Strategy: vertices are snapped to FixedFormats::subpixel_bits; coverage is
// decided by three int64 edge functions evaluated exactly at pixel centres
// (no overflow for any s15.16 input with up to 8 subpixel bits), so shared
// edges are watertight by construction. Each row's covered run is found by
// solving the three edge inequalities for x (one integer division per edge
// and row), not by testing every pixel of the bounding box. Attributes are
// planes over the pixel grid whose gradients the setup unit computes in
// double (modelling its floating-point reciprocal); the interpolators then
// step fixed-point values with the format's fraction bits.
#pragma once

#include <cstdint>

#include "draw_state.h"

namespace emdavid {

// kQ is the shared perspective weight (1/w); kQ0/kQ1 a unit's own
// projective divisor (q/w), kR0/kR1 the third coordinate of a cube-map unit.
enum Attr : uint32_t { kR, kG, kB, kA, kZ, kFog, kQ, kS0, kT0, kS1, kT1, kR0, kQ0, kR1, kQ1, kAttrCount };

inline constexpr Attr kAttrS[2] = {kS0, kS1}, kAttrT[2] = {kT0, kT1}, kAttrRn[2] = {kR0, kR1},
                      kAttrQn[2] = {kQ0, kQ1};
// Planes only the generic span routine interpolates (per-pixel projective
// division, cube-map directions).
inline constexpr uint32_t kGenericOnlyAttrs = 1u << kR0 | 1u << kQ0 | 1u << kR1 | 1u << kQ1;

// Fraction bits of the interpolators that are not FixedFormats parameters.
inline constexpr uint32_t kZExtraBits = 16;   // below the 32-bit depth
inline constexpr uint32_t kFogExtraBits = 8;  // below the u0.16 fog factor
inline constexpr uint32_t kQFracBits = 39;    // u1.31 Q plus 8 bits

// Attribute values of one vertex, in the interpolators' fixed-point units.
struct SetupVertex {
  int64_t x, y;  // snapped, in units of 2^-(subpixel_bits + 1) pixel
  double v[kAttrCount];
  uint32_t color;  // RGBA8888 as recorded (flat shading uses the last vertex's)
};

struct Edge {
  int64_t a, b, c;  // E(i, j) = a*i + b*j + c at the centre of pixel (i, j); covered when >= 0
};

// The value of one attribute at pixel (i, j) is
//   v0 + dx * (i + ox) + dy * (j + oy)
// with (ox, oy) the offset from pixel index to vertex 0; each run starts from
// that value and steps by `step` (dx in fixed point) per pixel.
struct Plane {
  double v0 = 0, dx = 0, dy = 0;
  int64_t step = 0;
};

struct Triangle {
  Edge edge[3];
  int32_t x0, y0, x1, y1;  // pixel bounding box, clipped; [x0, x1) x [y0, y1)
  double ox, oy;
  Plane plane[kAttrCount];
  uint32_t attrs_used;  // bit per Attr with a plane
  uint32_t flat_color;
};

// A double in fixed-point units as an int64, truncated toward zero and
// saturated to +-2^62 (NaN gives -2^62), so that no value the setup or the
// per-pixel divide produces can overflow the interpolators.
inline int64_t saturate(double v) {
  constexpr double kSat = 4611686018427387904.0;  // 2^62
  if (!(v > -kSat)) return -(int64_t{1} << 62);
  if (v >= kSat) return int64_t{1} << 62;
  return static_cast<int64_t>(v);
}

// The attribute's fixed-point value at pixel (i, j), saturated to +-2^62 so
// that an extrapolated value (a pixel centre just outside a sliver) stays a
// finite integer.
int64_t plane_at(const Triangle& t, Attr a, int32_t i, int32_t j);

// culled: facing or zero area (TRIANGLES_CULLED); clipped: no pixel centre of
// the bounding box is inside the frame buffer and scissor.
enum class SetupResult { drawn, culled, clipped };

// Builds the triangle from three decoded vertices. `needed` says which
// attribute planes the draw's stages read.
SetupResult setup_triangle(const DrawState& st, const SetupVertex v[3], uint32_t needed, Triangle& out);

// Decodes one vertex record (words of the layout `attrs` selects); only the
// attributes in `needed` (needed_attrs()) are filled in.
SetupVertex decode_vertex(const DrawState& st, uint32_t attrs, uint32_t needed, const uint32_t* rec);

// Attribute planes the state's stages read from records of layout `attrs`
// (a unit's own divisor Qn when the record carries it).
uint32_t needed_attrs(const DrawState& st, uint32_t attrs);

}  // namespace emdavid
