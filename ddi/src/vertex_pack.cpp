// Fixed-point packing of vertex records; see vertex_pack.h and
// docs/vertex_buffers.md for the encodings and why Q is normalised.
//
// Arithmetic is in double: a float product of a large coordinate and 2^16
// loses the bits the rounding is about.
#include "vertex_pack.h"

#include <cmath>

#include "hw_regs/vb_packet.h"

namespace ddi::detail {
namespace {

namespace vb = hw::emdavid::vb;

// How far outside [0, 1] a value may be and still count as float error of a
// clamped computation, rather than as bad input.
constexpr double kUnitSlack = 1e-5;

bool finite(double v) { return std::isfinite(v); }

// [0, 1] within float error -> clamped value; else false.
bool unit_interval(double v, double* out) {
  if (!finite(v) || v < -kUnitSlack || v > 1.0 + kUnitSlack) return false;
  *out = v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
  return true;
}

// Round to nearest, ties to even, for |v| < 2^51: adding 1.5 * 2^52 leaves
// no fraction bits, so the FPU's default rounding does the work. This is what
// std::nearbyint computes, without its libc call per vertex word (the
// profile of the lit mesh had packing at a third of the frame with it).
inline double round_even(double v) {
  constexpr double kShifter = 6755399441055744.0;
  return (v + kShifter) - kShifter;
}

// Signed 32-bit fixed point with frac_bits fraction bits (s15.16 for both
// window and texture coordinates); false when v does not fit.
bool fixed(double v, uint32_t frac_bits, int32_t* out) {
  const double scaled = v * static_cast<double>(1u << frac_bits);  // exact: a power of two
  if (!(std::fabs(scaled) < 4294967296.0)) return false;           // also false for NaN
  const double f = round_even(scaled);
  if (!(f >= -2147483648.0 && f <= 2147483647.0)) return false;
  *out = static_cast<int32_t>(f);
  return true;
}

int32_t tex_fixed_saturated(double v, uint32_t* saturated) {
  int32_t r;
  if (fixed(v, vb::kTexFracBits, &r)) return r;
  ++*saturated;
  return v < 0 ? INT32_MIN : INT32_MAX;
}

}  // namespace

uint32_t unorm32(double v) { return static_cast<uint32_t>(round_even(v * 4294967295.0)); }

RecordLayout choose_layout(const RasterState& s) {
  RecordLayout l;
  l.attrs = vb::kAttrColor;
  if (s.fog) l.attrs |= vb::kAttrFog;
  const uint32_t tex_bits[kTexUnits] = {vb::kAttrTex0, vb::kAttrTex1};
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    if (!s.tex[u].enable) continue;
    // Q only matters for perspective-correct texturing; colour and fog are
    // interpolated in screen space by the device.
    l.attrs |= tex_bits[u] | vb::kAttrQ;
    l.repeat[u][0] = s.tex[u].wrap_s == em::TexWrap::REPEAT;
    l.repeat[u][1] = s.tex[u].wrap_t == em::TexWrap::REPEAT;
  }
  l.words = vb::record_words(l.attrs);
  return l;
}

PackResult pack_triangle(const Vertex v[3], const RecordLayout& layout, uint32_t* out,
                         uint32_t* saturated) {
  const uint32_t attrs = layout.attrs;
  double q[3] = {1.0, 1.0, 1.0};
  if (attrs & vb::kAttrQ) {
    // Divide by the triangle's largest 1/w: the largest Q is exactly 1.0, so
    // u1.31 keeps 31 bits of relative precision whatever the scene's w range.
    double max_inv_w = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (!finite(v[i].inv_w) || v[i].inv_w <= 0.0f) return PackResult::dropped;
      max_inv_w = std::fmax(max_inv_w, v[i].inv_w);
    }
    for (int i = 0; i < 3; ++i) q[i] = v[i].inv_w / max_inv_w;
  }

  // Per-unit, per-axis integer period subtracted from every vertex of this
  // triangle; REPEAT makes the image invariant under it.
  double shift[kTexUnits][2] = {};
  const uint32_t tex_bits[kTexUnits] = {vb::kAttrTex0, vb::kAttrTex1};
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    if (!(attrs & tex_bits[u])) continue;
    for (int a = 0; a < 2; ++a) {
      double lo = v[0].tex[u][a], hi = lo;
      for (int i = 0; i < 3; ++i) {
        if (!finite(v[i].tex[u][a])) return PackResult::dropped;
        lo = std::fmin(lo, v[i].tex[u][a]);
        hi = std::fmax(hi, v[i].tex[u][a]);
      }
      if (layout.repeat[u][a]) shift[u][a] = std::floor(0.5 * (lo + hi));
    }
  }

  uint32_t* w = out;
  uint32_t sat = 0;  // added to *saturated only if the triangle is kept
  for (int i = 0; i < 3; ++i) {
    const Vertex& p = v[i];
    int32_t x, y;
    double z;
    if (!fixed(p.x, vb::kXYFracBits, &x) || !fixed(p.y, vb::kXYFracBits, &y) || !unit_interval(p.z, &z)) return PackResult::dropped;
    *w++ = static_cast<uint32_t>(x);
    *w++ = static_cast<uint32_t>(y);
    *w++ = unorm32(z);
    if (attrs & vb::kAttrQ) {
      // A Q that rounds to 0 would make the device divide by zero; one ulp
      // is the closest representable perspective weight.
      const double qf = round_even(q[i] * static_cast<double>(vb::kQOne));
      *w++ = qf < 1.0 ? 1u : static_cast<uint32_t>(qf);
    }
    if (attrs & vb::kAttrColor) {
      uint32_t rgba = 0;
      for (int c = 0; c < 4; ++c) {
        double cv;
        if (!unit_interval(p.color[c], &cv)) return PackResult::dropped;
        rgba |= static_cast<uint32_t>(round_even(cv * 255.0)) << (8 * c);
      }
      *w++ = rgba;
    }
    if (attrs & vb::kAttrFog) {
      double f;
      if (!unit_interval(p.fog, &f)) return PackResult::dropped;
      *w++ = static_cast<uint32_t>(round_even(f * vb::kFogOne));
    }
    for (uint32_t u = 0; u < kTexUnits; ++u) {
      if (!(attrs & tex_bits[u])) continue;
      for (int a = 0; a < 2; ++a)
        *w++ = static_cast<uint32_t>(
            tex_fixed_saturated((static_cast<double>(p.tex[u][a]) - shift[u][a]) * q[i], &sat));
    }
  }
  *saturated += sat;
  return PackResult::ok;
}

}  // namespace ddi::detail
