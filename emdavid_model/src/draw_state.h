// The state a draw runs with, derived from the registers once per state
// change (never per triangle or pixel), validated against graphics memory
// before anything touches it, and the small key that picks the span stages.
// Per-draw values (reference constants, compare functions, blend factors)
// live in DrawState; only which stages run goes into the SpanKey.
#pragma once

#include <array>
#include <cstdint>

#include "color.h"
#include "combiner.h"
#include "emdavid_model/model.h"
#include "emdavid_model/vb_decoder.h"
#include "fragment_ops.h"
#include "regfile.h"
#include "texture.h"

namespace emdavid {

// Which stages a draw needs. Three groups, one per span stage, so the number
// of instantiated routines is the sum of the group sizes, not their product.
struct SpanKey {
  // interpolation stage
  bool gouraud = false, depth_z = false, fog = false, tex0 = false, tex1 = false;
  // test stage
  bool alpha = false, stencil = false, depth = false, z24 = false;
  // colour stage
  hw::emdavid::ColorFormat format = hw::emdavid::ColorFormat::RGBA8888;
  bool masked = false, dither = false;
  uint8_t color_op = 0;  // kOpNone, kOpBlend, kOpLogic

  static constexpr uint8_t kOpNone = 0, kOpBlend = 1, kOpLogic = 2;

  uint32_t interp_index() const { return gouraud | depth_z << 1 | fog << 2 | tex0 << 3 | tex1 << 4; }
  uint32_t test_index() const { return alpha | stencil << 1 | depth << 2 | z24 << 3; }
  uint32_t color_index() const {
    return static_cast<uint32_t>(format) | masked << 2 | dither << 3 | color_op << 4;
  }
  static constexpr uint32_t kColorRoutines = 4 * 2 * 2 * 3;
};

struct TextureUnit {
  TextureState tex;
  EnvState env;
  bool needs_lod = false;  // false when min and mag filter agree, so LOD cannot change a texel
  bool crossbar = false;   // the environment reads TEXTURE0/TEXTURE1 texels
  bool cube = false;       // TEX_CTRL.CUBE: (s, t, r) picks a face per pixel
};

struct DrawState {
  FixedFormats formats;
  double texcoord_scale = 1;  // s15.16 record word -> texcoord_frac_bits fixed point
  uint8_t* gmem = nullptr;
  uint32_t gmem_bytes = 0;

  uint32_t width = 0, height = 0;
  bool color_attached = true;  // FB_FORMAT.ENABLE; without it fragments write no colour
  uint32_t fb_base = 0, fb_stride = 0;
  bool depth_attached = false;
  uint32_t zb_base = 0, zb_stride = 0;
  uint32_t z_bits = 32;  // formats.z_bits, capped at 24 for a Z24S8 buffer

  // Pixel rectangle every fragment must lie in: the frame buffer, cut by the
  // scissor when it is on. [x0, x1) x [y0, y1), GL window rows.
  int32_t clip_x0 = 0, clip_y0 = 0, clip_x1 = 0, clip_y1 = 0;

  bool cull = false;
  hw::emdavid::CullFace cull_face = hw::emdavid::CullFace::BACK;
  bool front_cw = false;

  CompareFunc depth_func = CompareFunc::LESS;
  bool depth_write = true;
  CompareFunc stencil_func = CompareFunc::ALWAYS;
  uint32_t stencil_ref = 0, stencil_mask = 0xFF, stencil_writemask = 0xFF;
  StencilOp sfail = StencilOp::KEEP, zfail = StencilOp::KEEP, zpass = StencilOp::KEEP;
  CompareFunc alpha_func = CompareFunc::ALWAYS;
  uint32_t alpha_ref = 0;
  BlendState blend{};
  LogicOp logic = LogicOp::COPY;
  Rgba8 fog_color{};
  uint32_t color_mask_bits = 0xF;  // COLOR_MASK.R/G/B/A
  uint32_t write_mask = 0;         // COLOR_MASK as a mask of the stored pixel word

  std::array<TextureUnit, 2> unit{};
  bool any_cube = false;  // a cube unit: spans take the generic routine
  SpanKey key;
};

// Decodes the registers into `out` and checks the colour/depth buffers (and,
// with `for_triangles`, the enabled texture units) against graphics memory:
// BAD_FB_CONFIG / FB_ADDRESS_RANGE / BAD_TEX_CONFIG / TEX_ADDRESS_RANGE with
// ERROR_INFO = the offending register value or base address.
VbResult decode_draw_state(const RegFile& regs, uint8_t* gmem, uint32_t gmem_bytes, const FixedFormats& formats,
                           bool for_triangles, DrawState& out);

}  // namespace emdavid
