#include "span.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>

#include "combiner.h"
#include "fragment_ops.h"
#include "texture.h"

namespace emdavid {

namespace {

namespace e = hw::emdavid;

uint32_t load32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
void store32(uint8_t* p, uint32_t v) { std::memcpy(p, &v, 4); }
uint32_t load16(const uint8_t* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}
void store16(uint8_t* p, uint32_t v) {
  const uint16_t h = static_cast<uint16_t>(v);
  std::memcpy(p, &h, 2);
}

// ---------------------------------------------------------------- per-fragment pieces

// Rounded to the nearest 8-bit value, not truncated: truncation biases every
// interpolated channel down by up to one step, which a 16-bit target's
// rounding then turns into whole 6-bit steps (llvmpipe rounds).
uint8_t color_channel(int64_t v, uint32_t frac) {
  const int64_t half = frac ? int64_t{1} << (frac - 1) : 0;
  return static_cast<uint8_t>(std::clamp<int64_t>((v + half) >> frac, 0, 255));
}

uint32_t depth_value(int64_t v, uint32_t z_bits) {
  constexpr int64_t kMax = (int64_t{1} << (32 + kZExtraBits)) - 1;
  return static_cast<uint32_t>(std::clamp<int64_t>(v, 0, kMax) >> (32 + kZExtraBits - z_bits));
}

uint32_t fog_value(int64_t v) { return static_cast<uint32_t>(std::clamp<int64_t>(v >> kFogExtraBits, 0, 0xFFFF)); }

// Perspective-correct texture coordinate of one unit and its LOD: s = (s*q)/q
// per pixel, the derivatives analytically from the planes. The divisor is
// the shared Q plane (kQFracBits, always > 0) or the unit's own projective
// Qn plane (texcoord_frac_bits, any sign; 0 saturates the coordinate).
struct TexCoord {
  int64_t s, t;
  int32_t lod;
  uint32_t face = 0;
};

TexCoord tex_coord(const DrawState& st, const Triangle& tri, uint32_t unit, int64_t sq, int64_t tq, int64_t q,
                   Attr divisor = kQ) {
  const bool shared = divisor == kQ;
  const double one = shared ? 0x1p39 : std::ldexp(1.0, static_cast<int>(st.formats.texcoord_frac_bits));
  const double inv_q = one / static_cast<double>(shared ? (q > 0 ? q : 1) : (q != 0 ? q : 1));
  const double s = static_cast<double>(sq) * inv_q, t = static_cast<double>(tq) * inv_q;
  TexCoord c{saturate(s), saturate(t), 0};
  const TextureUnit& tu = st.unit[unit];
  if (tu.needs_lod) {
    const Plane& ps = tri.plane[kAttrS[unit]];
    const Plane& pt = tri.plane[kAttrT[unit]];
    const Plane& pq = tri.plane[divisor];
    const double qdx = pq.dx / one, qdy = pq.dy / one;
    c.lod = lod_from_derivatives(tu.tex.log2_w, tu.tex.log2_h, saturate((ps.dx - s * qdx) * inv_q),
                                 saturate((pt.dx - t * qdx) * inv_q), saturate((ps.dy - s * qdy) * inv_q),
                                 saturate((pt.dy - t * qdy) * inv_q), st.formats.texcoord_frac_bits);
  }
  return c;
}

// Cube-map coordinate of one unit from the interpolated direction (s, t, r)
// times Q: the face and its (s, t) need only ratios of the components, so Q
// cancels and there is no division by it. The LOD comes from the selected
// face's coordinates, d(sc / ma) = (dsc * ma - sc * dma) / ma^2, halved.
TexCoord cube_tex_coord(const DrawState& st, const Triangle& tri, uint32_t unit, const int64_t dir[3]) {
  const uint32_t f = st.formats.texcoord_frac_bits;
  const CubeCoord cc = cube_coord(dir[0], dir[1], dir[2], f);
  TexCoord c{cc.s, cc.t, 0, static_cast<uint32_t>(cc.face)};
  const TextureUnit& tu = st.unit[unit];
  if (tu.needs_lod && cc.ma != 0) {
    const Attr axis[3] = {kAttrS[unit], kAttrT[unit], kAttrRn[unit]};
    const double ma = static_cast<double>(cc.ma);
    const double k = std::ldexp(0.5, static_cast<int>(f)) / (ma * ma);
    const Plane& pm = tri.plane[axis[cc.ma_axis]];
    // The table's sign flips change no magnitude: the raw components serve.
    const auto d = [&](uint32_t a, bool dx) {
      const Plane& pc = tri.plane[axis[a]];
      return saturate(((dx ? pc.dx : pc.dy) * ma - static_cast<double>(dir[a]) * (dx ? pm.dx : pm.dy)) * k);
    };
    c.lod = lod_from_derivatives(tu.tex.log2_w, tu.tex.log2_h, d(cc.sc_axis, true), d(cc.tc_axis, true),
                                 d(cc.sc_axis, false), d(cc.tc_axis, false), f);
  }
  return c;
}

Rgba8 texture_fragment(const DrawState& st, const Frags& f, int32_t i, SpanSinks& sinks) {
  const Rgba8 primary = unpack_rgba8888(f.color[i]);
  Rgba8 texel[2] = {{0, 0, 0, 0}, {0, 0, 0, 0}};
  const bool on[2] = {st.key.tex0, st.key.tex1};
  TexelFetchSink sink{sinks.texture};
  for (uint32_t u = 0; u < 2; ++u)
    if (on[u])
      texel[u] = sample_face(st.unit[u].tex, st.gmem, f.face[u][i], f.s[u][i], f.t[u][i],
                             st.formats.texcoord_frac_bits, f.lod[u][i], sink);
  sinks.texels += sink.texels;
  Rgba8 prev = primary;
  for (uint32_t u = 0; u < 2; ++u)
    if (on[u])
      prev = apply_env(st.unit[u].env, st.unit[u].tex.format, primary, prev, texel[u],
                       st.unit[u].crossbar ? texel : nullptr);
  return prev;
}

uint8_t* depth_addr(const DrawState& st, int32_t x, int32_t y, uint32_t* addr) {
  *addr = st.zb_base + static_cast<uint32_t>(y) * st.zb_stride + static_cast<uint32_t>(x) * 4;
  return st.gmem + *addr;
}

// Alpha, stencil and depth test of one fragment (GL 4.1.4-4.1.6); updates the
// depth/stencil word. Returns whether the fragment survives.
template <bool kAlpha, bool kStencil, bool kDepth, bool kZ24>
bool test_fragment(const DrawState& st, uint32_t color, uint32_t z, int32_t x, int32_t y, SpanSinks& sinks) {
  if constexpr (kAlpha) {
    if (!compare(st.alpha_func, color >> 24, st.alpha_ref)) return false;
  }
  if constexpr (kStencil || kDepth) {
    uint32_t addr;
    uint8_t* p = depth_addr(st, x, y, &addr);
    const uint32_t word = load32(p);
    sinks.depth.access(addr, false, 4);
    uint32_t next = word;
    bool pass = true;
    StencilOp op = StencilOp::KEEP;
    if constexpr (kStencil) {
      const uint32_t s = word & 0xFF;
      if (!compare(st.stencil_func, st.stencil_ref & st.stencil_mask, s & st.stencil_mask)) {
        pass = false;
        op = st.sfail;
      }
    }
    if constexpr (kDepth) {
      if (pass) {
        const uint32_t stored = kZ24 ? (word >> 8) >> (24 - st.z_bits) : word >> (32 - st.z_bits);
        if (compare(st.depth_func, z, stored)) {
          if (st.depth_write)
            next = kZ24 ? ((z << (24 - st.z_bits)) << 8) | (next & 0xFF) : z << (32 - st.z_bits);
          op = st.zpass;
        } else {
          pass = false;
          op = st.zfail;
        }
      }
    } else if (pass) {
      op = st.zpass;
    }
    if constexpr (kStencil) {
      const uint32_t s = word & 0xFF;
      const uint32_t ns = stencil_op(op, s, st.stencil_ref);
      next = (next & ~0xFFu) | ((s & ~st.stencil_writemask) | (ns & st.stencil_writemask));
    }
    if (next != word) {
      store32(p, next);
      sinks.depth.access(addr, true, 4);
    }
    return pass;
  } else {
    (void)z, (void)x, (void)y, (void)sinks;
    return true;
  }
}

template <ColorFormat kFormat, bool kMasked, bool kDither, uint8_t kOp>
void write_fragment(const DrawState& st, uint32_t color, int32_t x, int32_t y, SpanSinks& sinks) {
  constexpr uint32_t kBpp = pixel_bytes(kFormat);
  const uint32_t addr = st.fb_base + static_cast<uint32_t>(y) * st.fb_stride + static_cast<uint32_t>(x) * kBpp;
  uint8_t* p = st.gmem + addr;
  constexpr bool kReadsDst = kMasked || kOp != SpanKey::kOpNone;
  uint32_t dst = 0;
  if constexpr (kReadsDst) {
    dst = kBpp == 2 ? load16(p) : load32(p);
    sinks.color.access(addr, false, kBpp);
  }
  Rgba8 c = unpack_rgba8888(color);
  if constexpr (kOp == SpanKey::kOpBlend) c = blend(st.blend, c, unpack_pixel<kFormat>(dst));
  uint32_t pixel =
      pack_pixel<kFormat>(c, dither_threshold(kDither, static_cast<uint32_t>(x), static_cast<uint32_t>(y)));
  if constexpr (kOp == SpanKey::kOpLogic) pixel = logic_op(st.logic, pixel, dst);
  if constexpr (kMasked) pixel = (pixel & st.write_mask) | (dst & ~st.write_mask);
  if constexpr (kBpp == 2)
    store16(p, pixel);
  else
    store32(p, pixel);
  sinks.color.access(addr, true, kBpp);
  ++sinks.passed;
}

// ---------------------------------------------------------------- specialised stages

template <bool kGouraud, bool kDepthZ, bool kFogged, bool kTex0, bool kTex1>
void interp_stage(const DrawState& st, const Triangle& tri, Frags& f) {
  const uint32_t cf = st.formats.color_frac_bits;
  int64_t v[kAttrCount];
  int64_t d[kAttrCount];
  const auto start = [&](Attr a) {
    v[a] = plane_at(tri, a, f.x, f.y);
    d[a] = tri.plane[a].step;
  };
  if constexpr (kGouraud) {
    start(kR), start(kG), start(kB), start(kA);
  }
  if constexpr (kDepthZ) start(kZ);
  if constexpr (kFogged) start(kFog);
  if constexpr (kTex0 || kTex1) start(kQ);
  if constexpr (kTex0) start(kS0), start(kT0);
  if constexpr (kTex1) start(kS1), start(kT1);
  for (int32_t i = 0; i < f.n; ++i) {
    if constexpr (kGouraud) {
      f.color[i] = pack_rgba8888({color_channel(v[kR], cf), color_channel(v[kG], cf), color_channel(v[kB], cf),
                                  color_channel(v[kA], cf)});
      v[kR] += d[kR], v[kG] += d[kG], v[kB] += d[kB], v[kA] += d[kA];
    } else {
      f.color[i] = tri.flat_color;
    }
    if constexpr (kDepthZ) {
      f.z[i] = depth_value(v[kZ], st.z_bits);
      v[kZ] += d[kZ];
    }
    if constexpr (kFogged) {
      f.fog[i] = fog_value(v[kFog]);
      v[kFog] += d[kFog];
    }
    if constexpr (kTex0) {
      const TexCoord c = tex_coord(st, tri, 0, v[kS0], v[kT0], v[kQ]);
      f.s[0][i] = c.s, f.t[0][i] = c.t, f.lod[0][i] = c.lod, f.face[0][i] = 0;
      v[kS0] += d[kS0], v[kT0] += d[kT0];
    }
    if constexpr (kTex1) {
      const TexCoord c = tex_coord(st, tri, 1, v[kS1], v[kT1], v[kQ]);
      f.s[1][i] = c.s, f.t[1][i] = c.t, f.lod[1][i] = c.lod, f.face[1][i] = 0;
      v[kS1] += d[kS1], v[kT1] += d[kT1];
    }
    if constexpr (kTex0 || kTex1) v[kQ] += d[kQ];
  }
}

template <bool kAlpha, bool kStencil, bool kDepth, bool kZ24>
void test_stage(const DrawState& st, Frags& f, SpanSinks& sinks) {
  for (int32_t i = 0; i < f.n; ++i)
    f.live[i] = test_fragment<kAlpha, kStencil, kDepth, kZ24>(st, f.color[i], f.z[i], f.x + i, f.y, sinks);
}

template <ColorFormat kFormat, bool kMasked, bool kDither, uint8_t kOp>
void color_stage(const DrawState& st, Frags& f, SpanSinks& sinks) {
  for (int32_t i = 0; i < f.n; ++i)
    if (f.live[i]) write_fragment<kFormat, kMasked, kDither, kOp>(st, f.color[i], f.x + i, f.y, sinks);
}

// No colour buffer attached (depth-only target): a fragment that passed the
// tests is counted and writes nothing.
void no_color_stage(const DrawState&, Frags& f, SpanSinks& sinks) {
  for (int32_t i = 0; i < f.n; ++i) sinks.passed += f.live[i];
}

template <uint32_t kIndex>
constexpr SpanRoutine::InterpFn interp_for() {
  return &interp_stage<(kIndex & 1) != 0, (kIndex & 2) != 0, (kIndex & 4) != 0, (kIndex & 8) != 0,
                       (kIndex & 16) != 0>;
}
template <uint32_t kIndex>
constexpr SpanRoutine::TestFn test_for() {
  return &test_stage<(kIndex & 1) != 0, (kIndex & 2) != 0, (kIndex & 4) != 0, (kIndex & 8) != 0>;
}
template <uint32_t kIndex>
constexpr SpanRoutine::ColorFn color_for() {
  return &color_stage<static_cast<ColorFormat>(kIndex & 3), (kIndex & 4) != 0, (kIndex & 8) != 0,
                      static_cast<uint8_t>(kIndex >> 4)>;
}

template <size_t... I>
constexpr std::array<SpanRoutine::InterpFn, sizeof...(I)> interp_table(std::index_sequence<I...>) {
  return {interp_for<I>()...};
}
template <size_t... I>
constexpr std::array<SpanRoutine::TestFn, sizeof...(I)> test_table(std::index_sequence<I...>) {
  return {test_for<I>()...};
}
template <size_t... I>
constexpr std::array<SpanRoutine::ColorFn, sizeof...(I)> color_table(std::index_sequence<I...>) {
  return {color_for<I>()...};
}

constexpr auto kInterp = interp_table(std::make_index_sequence<32>{});
constexpr auto kTests = test_table(std::make_index_sequence<16>{});
constexpr auto kColor = color_table(std::make_index_sequence<SpanKey::kColorRoutines>{});

template <bool kTex, bool kFogged>
void texture_fog_stage(const DrawState& st, Frags& f, SpanSinks& sinks) {
  for (int32_t i = 0; i < f.n; ++i) {
    Rgba8 c = kTex ? texture_fragment(st, f, i, sinks) : unpack_rgba8888(f.color[i]);
    if constexpr (kFogged) c = apply_fog(c, f.fog[i], st.fog_color);
    f.color[i] = pack_rgba8888(c);
  }
}

// ---------------------------------------------------------------- generic routine

using WriteFn = void (*)(const DrawState&, uint32_t, int32_t, int32_t, SpanSinks&);
template <uint32_t kIndex>
constexpr WriteFn write_for() {
  return &write_fragment<static_cast<ColorFormat>(kIndex & 3), (kIndex & 4) != 0, (kIndex & 8) != 0,
                         static_cast<uint8_t>(kIndex >> 4)>;
}
template <size_t... I>
constexpr std::array<WriteFn, sizeof...(I)> write_table(std::index_sequence<I...>) {
  return {write_for<I>()...};
}
// One instantiation per colour stage, picked per fragment by index.
constexpr auto kWrite = write_table(std::make_index_sequence<SpanKey::kColorRoutines>{});

// Every stage decided per fragment from the state: the reference the
// specialised stages are checked against, and the baseline they are timed
// against.
void generic_chunk(const DrawState& st, const Triangle& tri, Frags& f, SpanSinks& sinks) {
  const SpanKey& k = st.key;
  const uint32_t cf = st.formats.color_frac_bits;
  int64_t v[kAttrCount] = {};
  for (uint32_t a = 0; a < kAttrCount; ++a)
    if (tri.attrs_used >> a & 1) v[a] = plane_at(tri, static_cast<Attr>(a), f.x, f.y);
  for (int32_t i = 0; i < f.n; ++i) {
    const int32_t x = f.x + i;
    f.color[i] = k.gouraud ? pack_rgba8888({color_channel(v[kR], cf), color_channel(v[kG], cf),
                                            color_channel(v[kB], cf), color_channel(v[kA], cf)})
                           : tri.flat_color;
    f.z[i] = k.depth_z ? depth_value(v[kZ], st.z_bits) : 0;
    f.fog[i] = k.fog ? fog_value(v[kFog]) : 0xFFFF;
    for (uint32_t u = 0; u < 2; ++u) {
      if (!(u == 0 ? k.tex0 : k.tex1)) continue;
      TexCoord c;
      if (st.unit[u].cube) {
        const int64_t dir[3] = {v[kAttrS[u]], v[kAttrT[u]], v[kAttrRn[u]]};
        c = cube_tex_coord(st, tri, u, dir);
      } else {
        const Attr divisor = (tri.attrs_used >> kAttrQn[u] & 1) ? kAttrQn[u] : kQ;
        c = tex_coord(st, tri, u, v[kAttrS[u]], v[kAttrT[u]], v[divisor], divisor);
      }
      f.s[u][i] = c.s, f.t[u][i] = c.t, f.lod[u][i] = c.lod, f.face[u][i] = c.face;
    }
    for (uint32_t a = 0; a < kAttrCount; ++a)
      if (tri.attrs_used >> a & 1) v[a] += tri.plane[a].step;

    Rgba8 c = (k.tex0 || k.tex1) ? texture_fragment(st, f, i, sinks) : unpack_rgba8888(f.color[i]);
    if (k.fog) c = apply_fog(c, f.fog[i], st.fog_color);
    const uint32_t color = pack_rgba8888(c);

    bool live = true;
    if (k.alpha && !compare(st.alpha_func, color >> 24, st.alpha_ref)) live = false;
    if (live && (k.stencil || k.depth)) {
      // One instantiation per combination would be the specialised path; the
      // generic path dispatches at run time instead.
      using T = bool (*)(const DrawState&, uint32_t, uint32_t, int32_t, int32_t, SpanSinks&);
      static constexpr T kTest[8] = {
          &test_fragment<false, false, false, false>, &test_fragment<false, true, false, false>,
          &test_fragment<false, false, true, false>,  &test_fragment<false, true, true, false>,
          &test_fragment<false, false, false, true>,  &test_fragment<false, true, false, true>,
          &test_fragment<false, false, true, true>,   &test_fragment<false, true, true, true>};
      live = kTest[k.stencil | k.depth << 1 | k.z24 << 2](st, color, f.z[i], x, f.y, sinks);
    }
    if (!live) continue;
    if (!st.color_attached) {
      ++sinks.passed;
      continue;
    }
    kWrite[k.color_index()](st, color, x, f.y, sinks);
  }
}

}  // namespace

void SpanRoutine::select(const DrawState& st, bool specialised) {
  // Cube maps are rare enough to run only in the generic routine, which
  // keeps the number of specialised routines as it was (docs/rasterizer.md).
  specialised_ = specialised && !st.any_cube;
  const bool tex = st.key.tex0 || st.key.tex1;
  texture_fog_ = !tex && !st.key.fog ? nullptr
                 : !tex              ? &texture_fog_stage<false, true>
                 : st.key.fog        ? &texture_fog_stage<true, true>
                                     : &texture_fog_stage<true, false>;
  interp_ = kInterp[st.key.interp_index()];
  tests_ = kTests[st.key.test_index()];
  color_ = st.color_attached ? kColor[st.key.color_index()] : &no_color_stage;
}

void SpanRoutine::draw(const DrawState& st, const Triangle& tri, SpanSinks& sinks) const {
  Frags f;
  for (int32_t j = tri.y0; j < tri.y1; ++j) {
    // The covered run of row j: solve a*i + e0 >= 0 for each edge.
    int64_t lo = tri.x0, hi = tri.x1;
    for (const Edge& ed : tri.edge) {
      const int64_t e0 = ed.a * tri.x0 + ed.b * j + ed.c;
      if (ed.a > 0) {
        if (e0 < 0) lo = std::max(lo, tri.x0 + (-e0 + ed.a - 1) / ed.a);
      } else if (ed.a < 0) {
        if (e0 < 0) hi = lo;
        else hi = std::min(hi, tri.x0 + e0 / -ed.a + 1);
      } else if (e0 < 0) {
        hi = lo;
      }
    }
    for (int64_t x = lo; x < hi; x += kChunk) {
      f.x = static_cast<int32_t>(x);
      f.y = j;
      f.n = static_cast<int32_t>(std::min<int64_t>(kChunk, hi - x));
      sinks.fragments += static_cast<uint64_t>(f.n);
      if (sinks.cycles != nullptr) sinks.cycles->fragments(static_cast<uint64_t>(f.n));
      // Per-pixel projective division of a unit's own q is the generic routine's too.
      if (!specialised_ || (tri.attrs_used & kGenericOnlyAttrs)) {
        generic_chunk(st, tri, f, sinks);
        continue;
      }
      interp_(st, tri, f);
      if (texture_fog_ != nullptr) texture_fog_(st, f, sinks);
      tests_(st, f, sinks);
      color_(st, f, sinks);
    }
  }
}

}  // namespace emdavid
