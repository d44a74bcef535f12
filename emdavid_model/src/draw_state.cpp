#include "draw_state.h"

#include <algorithm>
#include <cmath>

namespace emdavid {

namespace {

namespace e = hw::emdavid;

// A buffer of `height` rows of `row_bytes` at `base`, `stride` apart, must lie
// inside graphics memory; 64-bit sums so no register value can wrap.
bool buffer_fits(uint32_t base, uint32_t stride, uint32_t row_bytes, uint32_t height, uint32_t gmem_bytes) {
  const uint64_t end = uint64_t{base} + uint64_t{stride} * (height - 1) + row_bytes;
  return end <= gmem_bytes;
}

}  // namespace

VbResult decode_draw_state(const RegFile& regs, uint8_t* gmem, uint32_t gmem_bytes, const FixedFormats& formats,
                           bool for_triangles, DrawState& out) {
  DrawState s;
  s.formats = formats;
  s.texcoord_scale = std::ldexp(1.0, static_cast<int>(formats.texcoord_frac_bits) - 16);
  s.gmem = gmem;
  s.gmem_bytes = gmem_bytes;

  const uint32_t size = regs.get(e::FB_SIZE::kOffset);
  s.width = e::FB_SIZE::WIDTH.get(size);
  s.height = e::FB_SIZE::HEIGHT.get(size);
  if (s.width == 0 || s.height == 0 || s.width > e::kMaxTargetSide || s.height > e::kMaxTargetSide) return {ErrorCode::BAD_FB_CONFIG, size};
  const uint32_t fbf = regs.get(e::FB_FORMAT::kOffset);
  s.key.format = e::FB_FORMAT::FORMAT.get(fbf);
  if (static_cast<uint32_t>(s.key.format) >= e::kColorFormatCount) return {ErrorCode::BAD_FB_CONFIG, fbf};
  s.color_attached = e::FB_FORMAT::ENABLE.get(fbf) != 0;
  if (s.color_attached) {
    const uint32_t bpp = pixel_bytes(s.key.format);
    s.fb_base = regs.get(e::FB_BASE::kOffset);
    s.fb_stride = regs.get(e::FB_STRIDE::kOffset);
    if (s.fb_base % bpp != 0) return {ErrorCode::BAD_FB_CONFIG, s.fb_base};
    if (s.fb_stride < s.width * bpp || s.fb_stride % bpp != 0) return {ErrorCode::BAD_FB_CONFIG, s.fb_stride};
    if (!buffer_fits(s.fb_base, s.fb_stride, s.width * bpp, s.height, gmem_bytes))
      return {ErrorCode::FB_ADDRESS_RANGE, s.fb_base};
  }

  const uint32_t zf = regs.get(e::ZB_FORMAT::kOffset);
  s.depth_attached = e::ZB_FORMAT::ENABLE.get(zf) != 0;
  s.key.z24 = e::ZB_FORMAT::FORMAT.get(zf) == e::DepthFormat::Z24S8;
  s.z_bits = s.key.z24 ? std::min(formats.z_bits, 24u) : formats.z_bits;
  if (s.depth_attached) {
    s.zb_base = regs.get(e::ZB_BASE::kOffset);
    s.zb_stride = regs.get(e::ZB_STRIDE::kOffset);
    if (s.zb_base % 4 != 0) return {ErrorCode::BAD_FB_CONFIG, s.zb_base};
    if (s.zb_stride < s.width * 4 || s.zb_stride % 4 != 0) return {ErrorCode::BAD_FB_CONFIG, s.zb_stride};
    if (!buffer_fits(s.zb_base, s.zb_stride, s.width * 4, s.height, gmem_bytes))
      return {ErrorCode::FB_ADDRESS_RANGE, s.zb_base};
  }

  s.clip_x1 = static_cast<int32_t>(s.width);
  s.clip_y1 = static_cast<int32_t>(s.height);
  if (e::SCISSOR_CTRL::ENABLE.get(regs.get(e::SCISSOR_CTRL::kOffset))) {
    const uint32_t mn = regs.get(e::SCISSOR_MIN::kOffset), mx = regs.get(e::SCISSOR_MAX::kOffset);
    s.clip_x0 = static_cast<int32_t>(e::SCISSOR_MIN::X.get(mn));
    s.clip_y0 = static_cast<int32_t>(e::SCISSOR_MIN::Y.get(mn));
    s.clip_x1 = std::min(s.clip_x1, static_cast<int32_t>(e::SCISSOR_MAX::X.get(mx)));
    s.clip_y1 = std::min(s.clip_y1, static_cast<int32_t>(e::SCISSOR_MAX::Y.get(mx)));
  }

  const uint32_t raster = regs.get(e::RASTER::kOffset);
  s.key.gouraud = e::RASTER::SHADE_GOURAUD.get(raster) != 0;
  s.cull = e::RASTER::CULL_ENABLE.get(raster) != 0;
  s.cull_face = e::RASTER::CULL_FACE.get(raster);
  s.front_cw = e::RASTER::FRONT_CW.get(raster) != 0;

  const uint32_t depth = regs.get(e::DEPTH::kOffset);
  s.key.depth = s.depth_attached && e::DEPTH::TEST_ENABLE.get(depth) != 0;
  s.key.depth_z = s.key.depth;
  s.depth_func = e::DEPTH::FUNC.get(depth);
  s.depth_write = e::DEPTH::WRITE.get(depth) != 0;

  // Without a stencil buffer the stencil test behaves as disabled (GL 4.1.5).
  const uint32_t st = regs.get(e::STENCIL::kOffset), sop = regs.get(e::STENCIL_OP::kOffset);
  s.key.stencil = s.depth_attached && s.key.z24 && e::STENCIL::TEST_ENABLE.get(st) != 0;
  s.stencil_func = e::STENCIL::FUNC.get(st);
  s.stencil_ref = e::STENCIL::REF.get(st);
  s.stencil_mask = e::STENCIL::MASK.get(st);
  s.stencil_writemask = e::STENCIL::WRITEMASK.get(st);
  s.sfail = e::STENCIL_OP::SFAIL.get(sop);
  s.zfail = e::STENCIL_OP::ZFAIL.get(sop);
  s.zpass = e::STENCIL_OP::ZPASS.get(sop);

  const uint32_t at = regs.get(e::ALPHA_TEST::kOffset);
  s.key.alpha = e::ALPHA_TEST::ENABLE.get(at) != 0;
  s.alpha_func = e::ALPHA_TEST::FUNC.get(at);
  s.alpha_ref = e::ALPHA_TEST::REF.get(at);

  const uint32_t bl = regs.get(e::BLEND::kOffset);
  s.blend = {e::BLEND::SRC_RGB.get(bl), e::BLEND::DST_RGB.get(bl),  e::BLEND::SRC_ALPHA.get(bl),
             e::BLEND::DST_ALPHA.get(bl), e::BLEND::EQ_RGB.get(bl), e::BLEND::EQ_ALPHA.get(bl)};
  const uint32_t lo = regs.get(e::LOGIC_OP::kOffset);
  s.logic = e::LOGIC_OP::OP.get(lo);
  if (e::LOGIC_OP::ENABLE.get(lo))
    s.key.color_op = SpanKey::kOpLogic;  // logic op replaces blending (GL 4.1.10)
  else if (e::BLEND::ENABLE.get(bl))
    s.key.color_op = SpanKey::kOpBlend;

  s.key.fog = e::FOG::ENABLE.get(regs.get(e::FOG::kOffset)) != 0;
  s.fog_color = unpack_rgba8888(regs.get(e::FOG_COLOR::kOffset));

  const uint32_t cm = regs.get(e::COLOR_MASK::kOffset);
  s.color_mask_bits = cm & 0xF;
  s.key.dither = s.key.format != e::ColorFormat::RGBA8888 && e::COLOR_MASK::DITHER.get(cm) != 0;
  s.write_mask = color_write_mask(s.key.format, s.color_mask_bits);
  s.key.masked = s.write_mask != full_pixel_mask(s.key.format);

  for (uint32_t u = 0; u < 2; ++u) {
    const uint32_t ctrl = regs.get(e::TEX_CTRL::offset(u));
    if (!e::TEX_CTRL::ENABLE.get(ctrl)) continue;
    (u == 0 ? s.key.tex0 : s.key.tex1) = true;
    TextureUnit& tu = s.unit[u];
    tu.tex = TextureState::decode(ctrl, regs.get(e::TEX_SIZE::offset(u)), regs.get(e::TEX_BASE::offset(u)));
    tu.env = EnvState::decode(regs.get(e::TEX_ENV::offset(u)), regs.get(e::TEX_ENV_COLOR::offset(u)),
                              regs.get(e::TEX_COMBINE_RGB::offset(u)), regs.get(e::TEX_COMBINE_ALPHA::offset(u)));
    if (for_triangles) {
      const ErrorCode te = validate_texture(tu.tex, gmem_bytes);
      if (te != ErrorCode::NONE) return {te, te == ErrorCode::TEX_ADDRESS_RANGE ? tu.tex.base : ctrl};
      const ErrorCode ee = validate_env(tu.env);
      if (ee != ErrorCode::NONE) return {ee, regs.get(e::TEX_ENV::offset(u))};
    }
    const bool min_linear = tu.tex.min_filter != e::TexMinFilter::NEAREST;
    const bool mag_linear = tu.tex.mag_filter == e::TexMagFilter::LINEAR;
    tu.needs_lod = tu.tex.min_filter > e::TexMinFilter::LINEAR || min_linear != mag_linear;
    tu.crossbar = env_reads_unit(tu.env, 0) || env_reads_unit(tu.env, 1);
    tu.cube = tu.tex.cube;
    s.any_cube = s.any_cube || tu.cube;
  }
  out = s;
  return {};
}

}  // namespace emdavid
