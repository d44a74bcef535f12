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

// RGB565: the conversion from 8 bits adds a threshold before truncating;
// without dither it rounds to nearest, with dither the threshold follows a
// 4x4 ordered (Bayer) matrix indexed by the pixel position.
inline uint32_t dither_threshold(bool dither, uint32_t x, uint32_t y) {
  static constexpr uint8_t kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return dither ? kBayer[y & 3][x & 3] * 16u + 8u : 127u;
}

inline uint32_t pack_565(Rgba8 c, uint32_t threshold) {
  const uint32_t r = (c.r * 31 + threshold) / 255;
  const uint32_t g = (c.g * 63 + threshold) / 255;
  const uint32_t b = (c.b * 31 + threshold) / 255;
  return (r << 11) | (g << 5) | b;
}

inline Rgba8 unpack_565(uint32_t p) {
  const uint32_t r = (p >> 11) & 31, g = (p >> 5) & 63, b = p & 31;
  return {static_cast<uint8_t>((r << 3) | (r >> 2)), static_cast<uint8_t>((g << 2) | (g >> 4)),
          static_cast<uint8_t>((b << 3) | (b >> 2)), 255};
}

// Colour-mask bits (COLOR_MASK.R/G/B/A) as a mask of the stored pixel word.
inline uint32_t color_write_mask_8888(uint32_t rgba_bits) {
  return ((rgba_bits & 1) ? 0x000000FFu : 0) | ((rgba_bits & 2) ? 0x0000FF00u : 0) |
         ((rgba_bits & 4) ? 0x00FF0000u : 0) | ((rgba_bits & 8) ? 0xFF000000u : 0);
}
inline uint32_t color_write_mask_565(uint32_t rgba_bits) {
  return ((rgba_bits & 1) ? 0xF800u : 0) | ((rgba_bits & 2) ? 0x07E0u : 0) | ((rgba_bits & 4) ? 0x001Fu : 0);
}

}  // namespace emdavid
