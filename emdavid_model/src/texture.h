// Texture sampling of one unit: the decoded TEXn_CTRL/SIZE/BASE state, its
// validation (once per state change, so the per-texel path needs no bounds
// checks) and the sampler the span routine calls per fragment.
//
// Strategy: the sampler is a header template over its memory-access sink
// (anything with texel(addr, bytes); TexelFetchSink for the model), so
// the per-texel path is inlined with no virtual call; it reads texels
// straight from graphics memory at the addresses texture_layout.h defines
// and reports each address to the sink (the texture cache). Arithmetic is
// exact integer:
//  - coordinates s, t are signed fixed point with F fraction bits
//    (8 <= F <= 32), 1.0 = the whole texture. REPEAT keeps only the fraction
//    of s and CLAMP_TO_EDGE limits s to [-1, 2] before scaling to texels:
//    both leave the texel choice unchanged and keep every int64 input free of
//    overflow;
//  - bilinear weights have kTexelWeightBits bits (the coordinate is
//    truncated below them); the four-texel sum is rounded to nearest once;
//  - LOD is log2(texels per pixel) in kLodFracBits fixed point. GL's rules:
//    LOD <= c magnifies, with c = 1/2 when the mag filter is LINEAR and the
//    min filter NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR (so that a
//    minified texture never looks sharper than a magnified one), else
//    c = 0; NEAREST_MIPMAP_* picks level
//    ceil(LOD + 1/2) - 1 (level 0 up to LOD 1/2); *_MIPMAP_LINEAR blends
//    floor(LOD) and the next level by frac(LOD). Levels past LEVELS-1 are
//    not stored, so LOD is limited to LEVELS-1 (GL's TEXTURE_MAX_LEVEL).
//
// Texel words are little-endian. 16-bit formats pack as GL's
// UNSIGNED_SHORT_5_6_5 / 4_4_4_4 / 5_5_5_1 (first component in the most
// significant bits); RGBA8888 and RGB888 are bytes R, G, B(, A) in address
// order; LA88 is L then A. Expansion follows GL: L -> (L, L, L, 1),
// A -> (0, 0, 0, A), LA -> (L, L, L, A), RGB -> (R, G, B, 1); 4/5/6-bit
// channels expand by bit replication.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>

#include "cache.h"
#include "color.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/texture_layout.h"
#include "timing.h"

namespace emdavid {

inline constexpr uint32_t kLodFracBits = 8;
inline constexpr uint32_t kTexelWeightBits = 8;
// lod_from_derivatives() for a texture that does not change across the pixel.
inline constexpr int32_t kLodMagnifyAll = -(64 << kLodFracBits);

struct TextureState {
  hw::emdavid::TexFormat format = hw::emdavid::TexFormat::RGBA8888;
  hw::emdavid::TexWrap wrap_s = hw::emdavid::TexWrap::REPEAT;
  hw::emdavid::TexWrap wrap_t = hw::emdavid::TexWrap::REPEAT;
  hw::emdavid::TexMinFilter min_filter = hw::emdavid::TexMinFilter::NEAREST_MIPMAP_NEAREST;
  hw::emdavid::TexMagFilter mag_filter = hw::emdavid::TexMagFilter::LINEAR;
  uint32_t base = 0;
  uint32_t log2_w = 0, log2_h = 0;
  uint32_t levels = 1;
  bool cube = false;  // TEX_CTRL.CUBE: wrap_s/wrap_t are then CLAMP_TO_EDGE whatever the register says
  // Derived by decode(): graphics-memory address of each stored level (of
  // face 0 for a cube map) and the distance between two faces.
  std::array<uint32_t, hw::emdavid::kMaxTexLevels> level_addr{};
  uint32_t face_bytes = 0;

  static TextureState decode(uint32_t ctrl, uint32_t size, uint32_t base);
};

// NONE, BAD_TEX_CONFIG (log2 size > 11, LEVELS 0 or more than
// max(log2_w, log2_h) + 1, a MIN_FILTER code past LINEAR_MIPMAP_LINEAR, BASE
// not 16-byte aligned, a cube map whose faces are not square) or
// TEX_ADDRESS_RANGE (for a cube map: all six faces) (the levels do not fit in
// gmem_bytes; ERROR_INFO should then carry state.base).
hw::emdavid::ErrorCode validate_texture(const TextureState& state, uint32_t gmem_bytes);

// LOD (kLodFracBits fixed point) from the screen-space derivatives of the
// normalised s, t (F = frac_bits fraction bits) for a level-0 size of
// 2^log2_w x 2^log2_h: log2 of GL's rho = max(|(du/dx, dv/dx)|, |(du/dy, dv/dy)|),
// rounded down. All-zero derivatives give kLodMagnifyAll.
int32_t lod_from_derivatives(uint32_t log2_w, uint32_t log2_h, int64_t dsdx, int64_t dtdx, int64_t dsdy,
                             int64_t dtdy, uint32_t frac_bits);

// A cube-map lookup: the face the direction (rx, ry, rz) points at and the
// coordinates in it, by the table of OES_texture_cube_map (GL 1.3 table 3.19):
//   major axis  face  sc   tc   ma
//   +rx         +X    -rz  -ry  rx
//   -rx         -X    +rz  -ry  rx
//   +ry         +Y    +rx  +rz  ry
//   -ry         -Y    +rx  -rz  ry
//   +rz         +Z    +rx  -ry  rz
//   -rz         -Z    -rx  -ry  rz
// s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2. Ties between axes of equal
// magnitude go to x, then y (as Mesa's swrast); a zero direction reads the
// centre of +X. s, t have frac_bits fraction bits, in [0, 1]; sc, tc, ma are
// the signed components picked (for the LOD).
struct CubeCoord {
  hw::emdavid::CubeFace face;
  int64_t s, t;
  int64_t sc, tc, ma;
  uint32_t sc_axis, tc_axis, ma_axis;  // 0 = x, 1 = y, 2 = z: where sc, tc, ma came from
};
CubeCoord cube_coord(int64_t rx, int64_t ry, int64_t rz, uint32_t frac_bits);

// The texel at p in GL's component expansion.
inline Rgba8 decode_texel(hw::emdavid::TexFormat format, const uint8_t* p) {
  using hw::emdavid::TexFormat;
  const uint32_t w16 = format == TexFormat::L8 || format == TexFormat::A8 ? p[0] : uint32_t{p[0]} | uint32_t{p[1]} << 8;
  switch (format) {
    case TexFormat::RGBA8888: return {p[0], p[1], p[2], p[3]};
    case TexFormat::RGB888: return {p[0], p[1], p[2], 255};
    case TexFormat::RGB565: return unpack_565(w16);
    case TexFormat::RGBA4444: return unpack_4444(w16);
    case TexFormat::RGBA5551: return unpack_5551(w16);
    case TexFormat::L8: return {p[0], p[0], p[0], 255};
    case TexFormat::A8: return {0, 0, 0, p[0]};
    case TexFormat::LA88: return {p[0], p[0], p[0], p[1]};
  }
  return {0, 0, 0, 0};
}

// The sampler's sink for the model: counts texels (a bilinear sample is 4,
// trilinear 8) and sends each fetch through the texture unit's memory port
// (TexelFetchSink{&tcache, &cycles} initialises the port; either may be null).
struct TexelFetchSink {
  MemoryPort port;
  uint64_t texels = 0;

  void texel(uint32_t addr, uint32_t bytes) {
    ++texels;
    port.access(addr, false, bytes);
  }
};

namespace texture_detail {

struct Level {
  uint32_t addr, log2_w, log2_h;
};

inline Level level(const TextureState& tex, uint32_t l, uint32_t face) {
  return {tex.level_addr[l] + face * tex.face_bytes, hw::emdavid::level_log2(tex.log2_w, l),
          hw::emdavid::level_log2(tex.log2_h, l)};
}

// The part of coordinate c (F fraction bits) that can still change the texel.
inline int64_t reduce_coord(int64_t c, hw::emdavid::TexWrap wrap, uint32_t frac_bits) {
  const int64_t one = int64_t{1} << frac_bits;
  if (wrap == hw::emdavid::TexWrap::REPEAT) return c & (one - 1);
  return c < -one ? -one : (c > 2 * one ? 2 * one : c);
}

inline uint32_t wrap_index(int64_t i, uint32_t log2_n, hw::emdavid::TexWrap wrap) {
  const int64_t n = int64_t{1} << log2_n;
  if (wrap == hw::emdavid::TexWrap::REPEAT) return static_cast<uint32_t>(i & (n - 1));
  return static_cast<uint32_t>(i < 0 ? 0 : (i >= n ? n - 1 : i));
}

template <class Sink>
Rgba8 fetch(const TextureState& tex, const uint8_t* gmem, const Level& lv, uint32_t x, uint32_t y, Sink& sink) {
  const uint32_t bytes = hw::emdavid::texel_bytes(tex.format);
  const uint32_t addr = lv.addr + ((y << lv.log2_w) + x) * bytes;
  sink.texel(addr, bytes);
  return decode_texel(tex.format, gmem + addr);
}

template <class Sink>
Rgba8 nearest(const TextureState& tex, const uint8_t* gmem, const Level& lv, int64_t s, int64_t t, uint32_t f,
              Sink& sink) {
  const int64_t u = reduce_coord(s, tex.wrap_s, f) << lv.log2_w;
  const int64_t v = reduce_coord(t, tex.wrap_t, f) << lv.log2_h;
  return fetch(tex, gmem, lv, wrap_index(u >> f, lv.log2_w, tex.wrap_s), wrap_index(v >> f, lv.log2_h, tex.wrap_t),
               sink);
}

template <class Sink>
Rgba8 bilinear(const TextureState& tex, const uint8_t* gmem, const Level& lv, int64_t s, int64_t t, uint32_t f,
               Sink& sink) {
  constexpr uint32_t kOne = 1u << kTexelWeightBits;
  const int64_t half = int64_t{1} << (f - 1);
  const int64_t u = (reduce_coord(s, tex.wrap_s, f) << lv.log2_w) - half;
  const int64_t v = (reduce_coord(t, tex.wrap_t, f) << lv.log2_h) - half;
  const uint32_t a = static_cast<uint32_t>(u >> (f - kTexelWeightBits)) & (kOne - 1);
  const uint32_t b = static_cast<uint32_t>(v >> (f - kTexelWeightBits)) & (kOne - 1);
  const int64_t i0 = u >> f, j0 = v >> f;
  const uint32_t x0 = wrap_index(i0, lv.log2_w, tex.wrap_s), x1 = wrap_index(i0 + 1, lv.log2_w, tex.wrap_s);
  const uint32_t y0 = wrap_index(j0, lv.log2_h, tex.wrap_t), y1 = wrap_index(j0 + 1, lv.log2_h, tex.wrap_t);
  const Rgba8 c00 = fetch(tex, gmem, lv, x0, y0, sink), c10 = fetch(tex, gmem, lv, x1, y0, sink);
  const Rgba8 c01 = fetch(tex, gmem, lv, x0, y1, sink), c11 = fetch(tex, gmem, lv, x1, y1, sink);
  const uint32_t w00 = (kOne - a) * (kOne - b), w10 = a * (kOne - b), w01 = (kOne - a) * b, w11 = a * b;
  const auto mix = [&](uint8_t p00, uint8_t p10, uint8_t p01, uint8_t p11) {
    return static_cast<uint8_t>((p00 * w00 + p10 * w10 + p01 * w01 + p11 * w11 + kOne * kOne / 2) >>
                                (2 * kTexelWeightBits));
  };
  return {mix(c00.r, c10.r, c01.r, c11.r), mix(c00.g, c10.g, c01.g, c11.g), mix(c00.b, c10.b, c01.b, c11.b),
          mix(c00.a, c10.a, c01.a, c11.a)};
}

template <class Sink>
Rgba8 filter_level(const TextureState& tex, const uint8_t* gmem, uint32_t face, uint32_t l, bool linear, int64_t s,
                   int64_t t, uint32_t f, Sink& sink) {
  const Level lv = level(tex, l, face);
  return linear ? bilinear(tex, gmem, lv, s, t, f, sink) : nearest(tex, gmem, lv, s, t, f, sink);
}

}  // namespace texture_detail

// The filtered texel at (s, t) of `face` (0 unless a cube map) for `lod`,
// from a texture validate_texture() accepted. frac_bits: fraction bits F of
// s and t, 8..32.
template <class Sink>
Rgba8 sample_face(const TextureState& tex, const uint8_t* gmem, uint32_t face, int64_t s, int64_t t,
                  uint32_t frac_bits, int32_t lod, Sink& sink) {
  using hw::emdavid::TexMinFilter;
  using texture_detail::filter_level;
  assert(frac_bits >= kTexelWeightBits && frac_bits <= 32);
  const int32_t one = 1 << kLodFracBits;
  const bool mag_linear = tex.mag_filter == hw::emdavid::TexMagFilter::LINEAR;
  const int32_t c = mag_linear && (tex.min_filter == TexMinFilter::NEAREST_MIPMAP_NEAREST ||
                                   tex.min_filter == TexMinFilter::NEAREST_MIPMAP_LINEAR)
                        ? one / 2
                        : 0;
  if (lod <= c) return filter_level(tex, gmem, face, 0, mag_linear, s, t, frac_bits, sink);
  const uint32_t top = tex.levels - 1;
  switch (tex.min_filter) {
    case TexMinFilter::NEAREST: return filter_level(tex, gmem, face, 0, false, s, t, frac_bits, sink);
    case TexMinFilter::LINEAR: return filter_level(tex, gmem, face, 0, true, s, t, frac_bits, sink);
    case TexMinFilter::NEAREST_MIPMAP_NEAREST:
    case TexMinFilter::LINEAR_MIPMAP_NEAREST: {
      const uint32_t d = static_cast<uint32_t>((lod + one / 2 + one - 1) >> kLodFracBits) - 1;
      return filter_level(tex, gmem, face, d < top ? d : top, tex.min_filter == TexMinFilter::LINEAR_MIPMAP_NEAREST, s,
                          t, frac_bits, sink);
    }
    case TexMinFilter::NEAREST_MIPMAP_LINEAR:
    case TexMinFilter::LINEAR_MIPMAP_LINEAR: {
      const bool linear = tex.min_filter == TexMinFilter::LINEAR_MIPMAP_LINEAR;
      const uint32_t d = static_cast<uint32_t>(lod >> kLodFracBits);
      if (d >= top) return filter_level(tex, gmem, face, top, linear, s, t, frac_bits, sink);
      const uint32_t w = static_cast<uint32_t>(lod) & (one - 1);
      const Rgba8 c1 = filter_level(tex, gmem, face, d, linear, s, t, frac_bits, sink);
      const Rgba8 c2 = filter_level(tex, gmem, face, d + 1, linear, s, t, frac_bits, sink);
      const auto mix = [&](uint8_t p1, uint8_t p2) {
        return static_cast<uint8_t>((p1 * (one - w) + p2 * w + one / 2) >> kLodFracBits);
      };
      return {mix(c1.r, c2.r), mix(c1.g, c2.g), mix(c1.b, c2.b), mix(c1.a, c2.a)};
    }
  }
  assert(false && "sample() called with a MIN_FILTER validate_texture() rejects");
  return {0, 0, 0, 0};
}

template <class Sink>
Rgba8 sample(const TextureState& tex, const uint8_t* gmem, int64_t s, int64_t t, uint32_t frac_bits, int32_t lod,
             Sink& sink) {
  return sample_face(tex, gmem, 0, s, t, frac_bits, lod, sink);
}

}  // namespace emdavid
