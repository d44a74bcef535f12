// The per-fragment arithmetic of the pixel pipeline: comparisons, stencil
// updates, blending, logic ops, fog, dither and pixel packing, on 8-bit
// channels. Both the specialised span stages and the generic routine call
// exactly these functions, which is what makes their pixels identical.
// Every function is a small inline so the stage loops compile without calls.
#pragma once

#include <algorithm>
#include <cstdint>

#include "color.h"
#include "hw_regs/emdavid_regs.h"

namespace emdavid {

using hw::emdavid::BlendEquation;
using hw::emdavid::BlendFactor;
using hw::emdavid::CompareFunc;
using hw::emdavid::LogicOp;
using hw::emdavid::StencilOp;

inline bool compare(CompareFunc f, uint32_t a, uint32_t b) {
  switch (f) {
    case CompareFunc::NEVER: return false;
    case CompareFunc::LESS: return a < b;
    case CompareFunc::EQUAL: return a == b;
    case CompareFunc::LEQUAL: return a <= b;
    case CompareFunc::GREATER: return a > b;
    case CompareFunc::NOTEQUAL: return a != b;
    case CompareFunc::GEQUAL: return a >= b;
    case CompareFunc::ALWAYS: return true;
  }
  return false;
}

// New stencil value before the write mask is applied.
inline uint32_t stencil_op(StencilOp op, uint32_t s, uint32_t ref) {
  switch (op) {
    case StencilOp::KEEP: return s;
    case StencilOp::ZERO: return 0;
    case StencilOp::REPLACE: return ref;
    case StencilOp::INCR: return s < 255 ? s + 1 : 255;
    case StencilOp::DECR: return s > 0 ? s - 1 : 0;
    case StencilOp::INVERT: return ~s & 0xFF;
    case StencilOp::INCR_WRAP: return (s + 1) & 0xFF;
    case StencilOp::DECR_WRAP: return (s - 1) & 0xFF;
  }
  return s;
}

// x / 255 rounded to nearest, exact for 0 <= x <= 255 * 255.
inline uint32_t div255(uint32_t x) { return (x + 128 + ((x + 128) >> 8)) >> 8; }

// Blend factor of one channel; `alpha` selects the alpha-channel meaning of
// SRC_ALPHA_SATURATE (which is 1 for alpha).
inline uint32_t blend_factor(BlendFactor f, uint32_t s, uint32_t d, uint32_t sa, uint32_t da, bool alpha) {
  switch (f) {
    case BlendFactor::ZERO: return 0;
    case BlendFactor::ONE: return 255;
    case BlendFactor::SRC_COLOR: return s;
    case BlendFactor::ONE_MINUS_SRC_COLOR: return 255 - s;
    case BlendFactor::DST_COLOR: return d;
    case BlendFactor::ONE_MINUS_DST_COLOR: return 255 - d;
    case BlendFactor::SRC_ALPHA: return sa;
    case BlendFactor::ONE_MINUS_SRC_ALPHA: return 255 - sa;
    case BlendFactor::DST_ALPHA: return da;
    case BlendFactor::ONE_MINUS_DST_ALPHA: return 255 - da;
    case BlendFactor::SRC_ALPHA_SATURATE: return alpha ? 255 : std::min(sa, 255 - da);
  }
  return 0;
}

// Each product is rounded to 8 bits, then the equation is applied and the
// result clamped to [0, 255].
inline uint32_t blend_channel(BlendEquation eq, uint32_t s, uint32_t sf, uint32_t d, uint32_t df) {
  const int32_t a = static_cast<int32_t>(div255(s * sf));
  const int32_t b = static_cast<int32_t>(div255(d * df));
  int32_t v = 0;
  switch (eq) {
    case BlendEquation::ADD: v = a + b; break;
    case BlendEquation::SUBTRACT: v = a - b; break;
    case BlendEquation::REVERSE_SUBTRACT: v = b - a; break;
  }
  return static_cast<uint32_t>(std::clamp(v, 0, 255));
}

struct BlendState {
  BlendFactor src_rgb, dst_rgb, src_a, dst_a;
  BlendEquation eq_rgb, eq_a;
};

inline Rgba8 blend(const BlendState& b, Rgba8 s, Rgba8 d) {
  auto ch = [&](uint32_t sc, uint32_t dc) {
    return static_cast<uint8_t>(blend_channel(b.eq_rgb, sc, blend_factor(b.src_rgb, sc, dc, s.a, d.a, false),
                                              dc, blend_factor(b.dst_rgb, sc, dc, s.a, d.a, false)));
  };
  return {ch(s.r, d.r), ch(s.g, d.g), ch(s.b, d.b),
          static_cast<uint8_t>(blend_channel(b.eq_a, s.a, blend_factor(b.src_a, s.a, d.a, s.a, d.a, true), d.a,
                                             blend_factor(b.dst_a, s.a, d.a, s.a, d.a, true)))};
}

inline uint32_t logic_op(LogicOp op, uint32_t s, uint32_t d) {
  switch (op) {
    case LogicOp::CLEAR: return 0;
    case LogicOp::AND: return s & d;
    case LogicOp::AND_REVERSE: return s & ~d;
    case LogicOp::COPY: return s;
    case LogicOp::AND_INVERTED: return ~s & d;
    case LogicOp::NOOP: return d;
    case LogicOp::XOR: return s ^ d;
    case LogicOp::OR: return s | d;
    case LogicOp::NOR: return ~(s | d);
    case LogicOp::EQUIV: return ~(s ^ d);
    case LogicOp::INVERT: return ~d;
    case LogicOp::OR_REVERSE: return s | ~d;
    case LogicOp::COPY_INVERTED: return ~s;
    case LogicOp::OR_INVERTED: return ~s | d;
    case LogicOp::NAND: return ~(s & d);
    case LogicOp::SET: return ~0u;
  }
  return d;
}

// Fog factor f is u0.16 (0xFFFF = 1.0 = the fragment's own colour); alpha is
// not fogged (GL 3.8).
inline Rgba8 apply_fog(Rgba8 c, uint32_t f, Rgba8 fog) {
  const uint32_t w = f + (f >> 15);  // 0xFFFF -> 0x10000, so f = 1.0 is exact
  auto ch = [&](uint32_t v, uint32_t fv) {
    return static_cast<uint8_t>((v * w + fv * (0x10000u - w) + 0x8000u) >> 16);
  };
  return {ch(c.r, fog.r), ch(c.g, fog.g), ch(c.b, fog.b), c.a};
}

// 16-bit formats: the conversion from 8 bits adds a threshold before
// truncating; without dither it rounds to nearest, with dither the threshold
// follows a 4x4 ordered (Bayer) matrix indexed by the pixel position.
inline uint32_t dither_threshold(bool dither, uint32_t x, uint32_t y) {
  static constexpr uint8_t kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return dither ? kBayer[y & 3][x & 3] * 16u + 8u : 127u;
}

// An 8-bit channel as 0..max.
inline uint32_t quantize(uint32_t c, uint32_t max, uint32_t threshold) { return (c * max + threshold) / 255; }

inline uint32_t pack_565(Rgba8 c, uint32_t threshold) {
  return quantize(c.r, 31, threshold) << 11 | quantize(c.g, 63, threshold) << 5 | quantize(c.b, 31, threshold);
}
inline uint32_t pack_4444(Rgba8 c, uint32_t threshold) {
  return quantize(c.r, 15, threshold) << 12 | quantize(c.g, 15, threshold) << 8 | quantize(c.b, 15, threshold) << 4 |
         quantize(c.a, 15, threshold);
}
// The 1-bit alpha is rounded, not dithered: a dithered coverage bit would be
// a screen-door pattern, not a smoother gradient.
inline uint32_t pack_5551(Rgba8 c, uint32_t threshold) {
  return quantize(c.r, 31, threshold) << 11 | quantize(c.g, 31, threshold) << 6 | quantize(c.b, 31, threshold) << 1 |
         quantize(c.a, 1, 127);
}

using hw::emdavid::ColorFormat;

constexpr uint32_t pixel_bytes(ColorFormat f) { return f == ColorFormat::RGBA8888 ? 4 : 2; }

// The stored pixel word of a colour and back; `threshold` only matters for
// the 16-bit formats.
template <ColorFormat F>
inline uint32_t pack_pixel(Rgba8 c, uint32_t threshold) {
  if constexpr (F == ColorFormat::RGBA8888) return pack_rgba8888(c);
  if constexpr (F == ColorFormat::RGB565) return pack_565(c, threshold);
  if constexpr (F == ColorFormat::RGBA4444) return pack_4444(c, threshold);
  if constexpr (F == ColorFormat::RGBA5551) return pack_5551(c, threshold);
}
template <ColorFormat F>
inline Rgba8 unpack_pixel(uint32_t p) {
  if constexpr (F == ColorFormat::RGBA8888) return unpack_rgba8888(p);
  if constexpr (F == ColorFormat::RGB565) return unpack_565(p);
  if constexpr (F == ColorFormat::RGBA4444) return unpack_4444(p);
  if constexpr (F == ColorFormat::RGBA5551) return unpack_5551(p);
}
inline uint32_t pack_pixel(ColorFormat f, Rgba8 c, uint32_t threshold) {
  switch (f) {
    case ColorFormat::RGBA8888: return pack_pixel<ColorFormat::RGBA8888>(c, threshold);
    case ColorFormat::RGB565: return pack_pixel<ColorFormat::RGB565>(c, threshold);
    case ColorFormat::RGBA4444: return pack_pixel<ColorFormat::RGBA4444>(c, threshold);
    case ColorFormat::RGBA5551: return pack_pixel<ColorFormat::RGBA5551>(c, threshold);
  }
  return 0;
}

// Colour-mask bits (COLOR_MASK.R/G/B/A) as a mask of the stored pixel word;
// the R, G, B, A fields of each format, from the top for the 16-bit ones.
inline uint32_t color_write_mask(ColorFormat f, uint32_t rgba_bits) {
  uint32_t field[4] = {0x000000FFu, 0x0000FF00u, 0x00FF0000u, 0xFF000000u};
  switch (f) {
    case ColorFormat::RGBA8888: break;
    case ColorFormat::RGB565: field[0] = 0xF800, field[1] = 0x07E0, field[2] = 0x001F, field[3] = 0; break;
    case ColorFormat::RGBA4444: field[0] = 0xF000, field[1] = 0x0F00, field[2] = 0x00F0, field[3] = 0x000F; break;
    case ColorFormat::RGBA5551: field[0] = 0xF800, field[1] = 0x07C0, field[2] = 0x003E, field[3] = 0x0001; break;
  }
  uint32_t m = 0;
  for (uint32_t i = 0; i < 4; ++i)
    if (rgba_bits >> i & 1) m |= field[i];
  return m;
}
inline uint32_t full_pixel_mask(ColorFormat f) { return color_write_mask(f, 0xF); }

}  // namespace emdavid
