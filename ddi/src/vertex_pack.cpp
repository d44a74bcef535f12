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
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    if (!s.tex[u].enable) continue;
    // Q only matters for perspective-correct texturing; colour and fog are
    // interpolated in screen space by the device.
    l.attrs |= vb::kAttrTex[u] | vb::kAttrQ;
    if (s.tex[u].cube) {
      l.attrs |= vb::kAttrR[u];  // a direction: no wrap reduction, no divide
      continue;
    }
    l.repeat[u][0] = s.tex[u].wrap_s == em::TexWrap::REPEAT;
    l.repeat[u][1] = s.tex[u].wrap_t == em::TexWrap::REPEAT;
  }
  return l;
}

namespace {

// The words of one unit for the three vertices: coord[i][k] is what gets
// multiplied by vertex i's Q and written as word k (S, T[, R][, Qn]).
struct UnitWords {
  uint32_t count = 2;
  double coord[3][4] = {};
};

// s15.16 of a coordinate times Q; saturates (counted) beyond the range.
inline uint32_t tex_word(double v, uint32_t* saturated) {
  return static_cast<uint32_t>(tex_fixed_saturated(v, saturated));
}

// False when a value the unit needs is not finite.
bool unit_words(const Vertex v[3], const double q[3], uint32_t u, const RecordLayout& layout, uint32_t* attrs,
                UnitWords* w) {
  const auto c = [&](int i, int k) { return static_cast<double>(v[i].tex[u][k]); };
  if (layout.attrs & vb::kAttrR[u]) {
    // Cube map: the device needs only the direction of (s, t, r) * Q, so the
    // triangle's words are scaled up until the largest is 2^14, keeping 30
    // significant bits whatever the length of the vectors.
    double m = 0;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        if (!finite(c(i, k))) return false;
        m = std::fmax(m, std::fabs(c(i, k) * q[i]));
      }
    const double scale = m > 0 ? 16384.0 / m : 1.0;
    w->count = 3;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) w->coord[i][k] = c(i, k) * q[i] * scale;
    return true;
  }
  for (int i = 0; i < 3; ++i)
    if (!finite(c(i, 0)) || !finite(c(i, 1)) || !finite(c(i, 3))) return false;
  const bool same_q = c(0, 3) == c(1, 3) && c(1, 3) == c(2, 3);
  // Coordinates after the division by q, at the vertices (for the REPEAT shift).
  double st[3][2];
  bool divisible = true;  // q has one sign: s/q is continuous over the triangle
  for (int i = 0; i < 3; ++i) {
    const double qi = same_q && c(0, 3) == 0.0 ? 1.0 : c(i, 3);
    divisible = divisible && qi * c(0, 3) > 0;
    for (int a = 0; a < 2; ++a) st[i][a] = qi != 0 ? c(i, a) / qi : 0.0;
  }
  double shift[2] = {0, 0};
  for (int a = 0; a < 2; ++a) {
    if (!layout.repeat[u][a] || !(divisible || same_q)) continue;
    double lo = st[0][a], hi = lo;
    for (int i = 1; i < 3; ++i) lo = std::fmin(lo, st[i][a]), hi = std::fmax(hi, st[i][a]);
    // Per-unit, per-axis integer period subtracted from every vertex of this
    // triangle; REPEAT makes the image invariant under it.
    if (finite(lo) && finite(hi)) shift[a] = std::floor(0.5 * (lo + hi));
  }
  if (same_q) {
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 2; ++a) w->coord[i][a] = (st[i][a] - shift[a]) * q[i];
    return true;
  }
  // q varies: the device divides per pixel by the unit's own Qn = q * Q,
  // scaled (with S, T) so that the largest |Qn| is 1.0. s - shift * q keeps
  // (s/q - shift) exact in the ratio.
  double m = 0;
  for (int i = 0; i < 3; ++i) m = std::fmax(m, std::fabs(c(i, 3) * q[i]));
  const double scale = 1.0 / m;  // m > 0: the q differ, so one is non-zero
  *attrs |= vb::kAttrUnitQ[u];
  w->count = 3;
  for (int i = 0; i < 3; ++i) {
    for (int a = 0; a < 2; ++a) w->coord[i][a] = (c(i, a) - shift[a] * c(i, 3)) * q[i] * scale;
    w->coord[i][2] = c(i, 3) * q[i] * scale;
  }
  return true;
}

}  // namespace

PackResult pack_triangle(const Vertex v[3], const RecordLayout& layout, uint32_t* out, uint32_t* attrs_out,
                         uint32_t* saturated) {
  uint32_t attrs = layout.attrs;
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

  UnitWords unit[kTexUnits];
  for (uint32_t u = 0; u < kTexUnits; ++u)
    if ((attrs & vb::kAttrTex[u]) && !unit_words(v, q, u, layout, &attrs, &unit[u])) return PackResult::dropped;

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
      if (!(attrs & vb::kAttrTex[u])) continue;
      for (uint32_t k = 0; k < unit[u].count; ++k) *w++ = tex_word(unit[u].coord[i][k], &sat);
    }
  }
  *saturated += sat;
  *attrs_out = attrs;
  return PackResult::ok;
}

}  // namespace ddi::detail
