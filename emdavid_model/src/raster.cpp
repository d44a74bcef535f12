#include "raster.h"

#include <algorithm>
#include <cmath>

namespace emdavid {

namespace {

namespace e = hw::emdavid;


}  // namespace

int64_t plane_at(const Triangle& t, Attr a, int32_t i, int32_t j) {
  const Plane& p = t.plane[a];
  return saturate(p.v0 + p.dx * (i + t.ox) + p.dy * (j + t.oy));
}

uint32_t needed_attrs(const DrawState& st, uint32_t attrs) {
  uint32_t m = 0;
  if (st.key.gouraud) m |= 1u << kR | 1u << kG | 1u << kB | 1u << kA;
  if (st.key.depth_z) m |= 1u << kZ;
  if (st.key.fog) m |= 1u << kFog;
  const bool on[2] = {st.key.tex0, st.key.tex1};
  for (uint32_t u = 0; u < 2; ++u) {
    if (!on[u]) continue;
    m |= 1u << kAttrS[u] | 1u << kAttrT[u];
    if (st.unit[u].cube)
      m |= 1u << kAttrRn[u];  // a direction: no division at all
    else if (attrs & e::vb::kAttrUnitQ[u])
      m |= 1u << kAttrQn[u];
    else
      m |= 1u << kQ;
  }
  return m;
}

SetupVertex decode_vertex(const DrawState& st, uint32_t attrs, uint32_t needed, const uint32_t* rec) {
  const FixedFormats& f = st.formats;
  // Only the attributes in `needed` are written and read (setup_triangle
  // builds planes for exactly those): no zero fill of the other planes.
  SetupVertex v;
  // Round to the subpixel grid, then keep one more bit so that pixel centres
  // (at .5) are integers of the same grid.
  const uint32_t drop = 16 - f.subpixel_bits;
  const auto snap = [&](uint32_t w) {
    const int64_t x = static_cast<int32_t>(w);
    return ((x + (int64_t{1} << drop >> 1)) >> drop) * 2;
  };
  v.x = snap(rec[0]);
  v.y = snap(rec[1]);
  // Only the attributes the draw's stages read are converted; the record is
  // walked in full to find the words.
  const auto wants = [&](Attr a) { return (needed >> a & 1) != 0; };
  if (wants(kZ)) v.v[kZ] = static_cast<double>(rec[2]) * (1u << kZExtraBits);
  uint32_t k = 3;
  const uint32_t q = (attrs & e::vb::kAttrQ) ? rec[k++] : e::vb::kQOne;
  if (wants(kQ)) v.v[kQ] = static_cast<double>(q) * (1u << (kQFracBits - 31));
  v.color = (attrs & e::vb::kAttrColor) ? rec[k++] : 0xFFFFFFFFu;
  if (wants(kR)) {
    const Rgba8 c = unpack_rgba8888(v.color);
    const double cs = static_cast<double>(1u << f.color_frac_bits);
    v.v[kR] = c.r * cs;
    v.v[kG] = c.g * cs;
    v.v[kB] = c.b * cs;
    v.v[kA] = c.a * cs;
  }
  const uint32_t fog = (attrs & e::vb::kAttrFog) ? (rec[k++] & 0xFFFFu) : e::vb::kFogOne;
  if (wants(kFog)) v.v[kFog] = static_cast<double>(fog) * (1u << kFogExtraBits);
  // A unit the state enables but the record lacks reads coordinates (0, 0).
  const auto texc = [&](uint32_t w) { return static_cast<double>(static_cast<int32_t>(w)) * st.texcoord_scale; };
  for (uint32_t unit = 0; unit < 2; ++unit) {
    const bool present = attrs & e::vb::kAttrTex[unit];
    const Attr sa = kAttrS[unit], ta = kAttrT[unit];
    if (wants(sa)) {
      v.v[sa] = present ? texc(rec[k]) : 0.0;
      v.v[ta] = present ? texc(rec[k + 1]) : 0.0;
    }
    if (!present) continue;
    k += 2;
    // A cube unit whose record lacks R reads r = 0.
    if (wants(kAttrRn[unit])) v.v[kAttrRn[unit]] = (attrs & e::vb::kAttrR[unit]) ? texc(rec[k]) : 0.0;
    if (attrs & e::vb::kAttrR[unit]) ++k;
    if (wants(kAttrQn[unit])) v.v[kAttrQn[unit]] = texc(rec[k]);
    if (attrs & e::vb::kAttrUnitQ[unit]) ++k;
  }
  return v;
}

SetupResult setup_triangle(const DrawState& st, const SetupVertex vin[3], uint32_t needed, Triangle& t) {
  const int64_t area2 = (vin[1].x - vin[0].x) * (vin[2].y - vin[0].y) - (vin[2].x - vin[0].x) * (vin[1].y - vin[0].y);
  if (area2 == 0) return SetupResult::culled;
  const bool ccw = area2 > 0;  // GL window coordinates, y up
  if (st.cull) {
    const bool front = st.front_cw ? !ccw : ccw;
    const bool drop = st.cull_face == e::CullFace::FRONT_AND_BACK ||
                      (st.cull_face == e::CullFace::FRONT && front) || (st.cull_face == e::CullFace::BACK && !front);
    if (drop) return SetupResult::culled;
  }
  // Counter-clockwise order from here on, so "inside" is E >= 0 for every edge.
  const SetupVertex* p[3] = {&vin[0], ccw ? &vin[1] : &vin[2], ccw ? &vin[2] : &vin[1]};

  const uint32_t sp = st.formats.subpixel_bits;
  const int64_t unit = int64_t{2} << sp;  // one pixel in vertex units
  const int64_t half = int64_t{1} << sp;
  for (int k = 0; k < 3; ++k) {
    const SetupVertex& a = *p[k];
    const SetupVertex& b = *p[(k + 1) % 3];
    const int64_t dx = b.x - a.x, dy = b.y - a.y;
    // Bottom-left rule in GL window coordinates (y up), as llvmpipe (the
    // top-left rule of gallium's y-down frame): a pixel centre exactly on an
    // edge belongs to the triangle when the edge is a left edge (it runs
    // downwards in CCW order) or a bottom edge (horizontal, running rightwards).
    const bool bottom_left = dy < 0 || (dy == 0 && dx > 0);
    t.edge[k] = {-dy * unit, dx * unit, dx * (half - a.y) - dy * (half - a.x) - (bottom_left ? 0 : 1)};
  }

  const int64_t xmin = std::min({p[0]->x, p[1]->x, p[2]->x}), xmax = std::max({p[0]->x, p[1]->x, p[2]->x});
  const int64_t ymin = std::min({p[0]->y, p[1]->y, p[2]->y}), ymax = std::max({p[0]->y, p[1]->y, p[2]->y});
  // One pixel is 2^(sp+1) units, so floor division is an arithmetic shift
  // (defined for negative values since C++20). First/last pixel centre inside
  // [min, max]: ceil((min - half) / unit) and floor((max - half) / unit).
  const uint32_t shift = sp + 1;
  const int64_t bx0 = -((half - xmin) >> shift), bx1 = ((xmax - half) >> shift) + 1;
  const int64_t by0 = -((half - ymin) >> shift), by1 = ((ymax - half) >> shift) + 1;
  t.x0 = static_cast<int32_t>(std::max<int64_t>(bx0, st.clip_x0));
  t.x1 = static_cast<int32_t>(std::min<int64_t>(bx1, st.clip_x1));
  t.y0 = static_cast<int32_t>(std::max<int64_t>(by0, st.clip_y0));
  t.y1 = static_cast<int32_t>(std::min<int64_t>(by1, st.clip_y1));
  t.flat_color = vin[2].color;
  t.attrs_used = needed;
  if (t.x0 >= t.x1 || t.y0 >= t.y1) return SetupResult::clipped;

  const double u = static_cast<double>(unit);
  const double x0 = p[0]->x / u, y0 = p[0]->y / u;
  const double x10 = (p[1]->x - p[0]->x) / u, y10 = (p[1]->y - p[0]->y) / u;
  const double x20 = (p[2]->x - p[0]->x) / u, y20 = (p[2]->y - p[0]->y) / u;
  const double inv_det = u * u / static_cast<double>(area2 > 0 ? area2 : -area2);
  t.ox = 0.5 - x0;
  t.oy = 0.5 - y0;
  for (uint32_t a = 0; a < kAttrCount; ++a) {
    if (!(needed >> a & 1)) continue;
    const double v0 = p[0]->v[a], d1 = p[1]->v[a] - v0, d2 = p[2]->v[a] - v0;
    Plane& pl = t.plane[a];
    pl.v0 = v0;
    pl.dx = (d1 * y20 - d2 * y10) * inv_det;
    pl.dy = (d2 * x10 - d1 * x20) * inv_det;
    pl.step = saturate(pl.dx);
  }
  return SetupResult::drawn;
}

}  // namespace emdavid
