// Packs RasterState through the generated Fields. Validation comes first and
// names the offending member: Field::put only asserts in debug builds, and a
// value that does not fit would otherwise be truncated into a different
// setting than the caller asked for.
#include "state_words.h"

#include <cstdarg>
#include <cstdio>

#include "hw_regs/texture_layout.h"

namespace ddi::detail {
namespace {

using namespace hw::emdavid;

struct Offsets {
  uint32_t offset[kStateWords];
  uint32_t reset[kStateWords];
};

constexpr Offsets make_offsets() {
  Offsets o{};
  const uint32_t global[kGlobalStateWords][2] = {
      {RASTER::kOffset, RASTER::kReset},           {DEPTH::kOffset, DEPTH::kReset},
      {STENCIL::kOffset, STENCIL::kReset},         {STENCIL_OP::kOffset, STENCIL_OP::kReset},
      {ALPHA_TEST::kOffset, ALPHA_TEST::kReset},   {BLEND::kOffset, BLEND::kReset},
      {FOG::kOffset, FOG::kReset},                 {FOG_COLOR::kOffset, FOG_COLOR::kReset},
      {COLOR_MASK::kOffset, COLOR_MASK::kReset},   {SCISSOR_CTRL::kOffset, SCISSOR_CTRL::kReset},
      {SCISSOR_MIN::kOffset, SCISSOR_MIN::kReset}, {SCISSOR_MAX::kOffset, SCISSOR_MAX::kReset},
      {LOGIC_OP::kOffset, LOGIC_OP::kReset},
  };
  for (uint32_t i = 0; i < kGlobalStateWords; ++i) {
    o.offset[i] = global[i][0];
    o.reset[i] = global[i][1];
  }
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    const uint32_t unit[kUnitStateWords][2] = {
        {TEX_CTRL::offset(u), TEX_CTRL::kReset},
        {TEX_SIZE::offset(u), TEX_SIZE::kReset},
        {TEX_BASE::offset(u), TEX_BASE::kReset},
        {TEX_ENV::offset(u), TEX_ENV::kReset},
        {TEX_ENV_COLOR::offset(u), TEX_ENV_COLOR::kReset},
        {TEX_COMBINE_RGB::offset(u), TEX_COMBINE_RGB::kReset},
        {TEX_COMBINE_ALPHA::offset(u), TEX_COMBINE_ALPHA::kReset},
    };
    for (uint32_t i = 0; i < kUnitStateWords; ++i) {
      o.offset[kGlobalStateWords + u * kUnitStateWords + i] = unit[i][0];
      o.reset[kGlobalStateWords + u * kUnitStateWords + i] = unit[i][1];
    }
  }
  return o;
}

constexpr Offsets kOffsets = make_offsets();

// Collects the first validation failure with the member name and value.
class Checker {
 public:
  Checker(char* why, size_t bytes) : why_(why), bytes_(bytes) {}
  bool ok() const { return ok_; }

  void range(uint32_t v, uint32_t lo, uint32_t hi, const char* fmt, ...) __attribute__((format(printf, 5, 6))) {
    if (!ok_ || (v >= lo && v <= hi)) return;
    ok_ = false;
    char name[64];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(name, sizeof name, fmt, ap);
    va_end(ap);
    std::snprintf(why_, bytes_, "RasterState.%s = %u, outside %u..%u", name, v, lo, hi);
  }
  template <typename E>
  void enum_value(E v, uint32_t count, const char* name, uint32_t unit = ~0u) {
    const auto raw = static_cast<uint32_t>(v);
    if (unit == ~0u)
      range(raw, 0, count - 1, "%s", name);
    else
      range(raw, 0, count - 1, "tex[%u].%s", unit, name);
  }

 private:
  char* why_;
  size_t bytes_;
  bool ok_ = true;
};

void check_combiner(Checker& c, const CombinerState& cs, uint32_t unit, const char* which, bool alpha) {
  char name[48];
  std::snprintf(name, sizeof name, "%s.func", which);
  // DOT3 produces a colour; COMBINE_ALPHA cannot take it (emdavid.toml).
  c.enum_value(cs.func, alpha ? static_cast<uint32_t>(CombineFunc::DOT3_RGB) : kCombineFuncCount, name,
               unit);
  for (uint32_t k = 0; k < 3; ++k) {
    std::snprintf(name, sizeof name, "%s.src[%u]", which, k);
    c.enum_value(cs.src[k], kCombineSourceCount, name, unit);
    std::snprintf(name, sizeof name, "%s.op[%u]", which, k);
    // COMBINE_ALPHA takes only the alpha operands (SRC_ALPHA, ONE_MINUS_SRC_ALPHA).
    if (alpha) {
      c.range(static_cast<uint32_t>(cs.op[k]), static_cast<uint32_t>(CombineOperand::SRC_ALPHA),
              static_cast<uint32_t>(CombineOperand::ONE_MINUS_SRC_ALPHA), "tex[%u].%s", unit, name);
    } else {
      c.enum_value(cs.op[k], kCombineOperandCount, name, unit);
    }
  }
}

uint32_t u(bool v) { return v ? 1u : 0u; }

uint32_t combine_word(const CombinerState& cs) {
  // COMBINE_RGB and COMBINE_ALPHA share one layout.
  namespace C = TEX_COMBINE_RGB;
  return C::FUNC.put(cs.func) | C::SRC0.put(cs.src[0]) | C::SRC1.put(cs.src[1]) |
         C::SRC2.put(cs.src[2]) | C::OP0.put(cs.op[0]) | C::OP1.put(cs.op[1]) | C::OP2.put(cs.op[2]);
}
static_assert(TEX_COMBINE_RGB::OP2.lsb == TEX_COMBINE_ALPHA::OP2.lsb &&
              TEX_COMBINE_RGB::FUNC.width == TEX_COMBINE_ALPHA::FUNC.width);

}  // namespace

uint32_t state_offset(uint32_t i) { return kOffsets.offset[i]; }
uint32_t state_reset(uint32_t i) { return kOffsets.reset[i]; }

bool pack_state(const RasterState& s, uint32_t words[kStateWords], char* why, size_t why_bytes) {
  Checker c(why, why_bytes);
  c.enum_value(s.cull_face, kCullFaceCount, "cull_face");
  c.enum_value(s.depth_func, kCompareFuncCount, "depth_func");
  c.enum_value(s.stencil_func, kCompareFuncCount, "stencil_func");
  c.enum_value(s.stencil_sfail, kStencilOpCount, "stencil_sfail");
  c.enum_value(s.stencil_zfail, kStencilOpCount, "stencil_zfail");
  c.enum_value(s.stencil_zpass, kStencilOpCount, "stencil_zpass");
  c.enum_value(s.alpha_func, kCompareFuncCount, "alpha_func");
  c.enum_value(s.blend_src_rgb, kBlendFactorCount, "blend_src_rgb");
  c.enum_value(s.blend_dst_rgb, kBlendFactorCount, "blend_dst_rgb");
  c.enum_value(s.blend_src_alpha, kBlendFactorCount, "blend_src_alpha");
  c.enum_value(s.blend_dst_alpha, kBlendFactorCount, "blend_dst_alpha");
  c.enum_value(s.blend_eq_rgb, kBlendEquationCount, "blend_eq_rgb");
  c.enum_value(s.blend_eq_alpha, kBlendEquationCount, "blend_eq_alpha");
  c.enum_value(s.logic_op_mode, kLogicOpCount, "logic_op_mode");
  c.range(s.scissor_x0, 0, SCISSOR_MIN::X.low_mask(), "scissor_x0");
  c.range(s.scissor_y0, 0, SCISSOR_MIN::Y.low_mask(), "scissor_y0");
  c.range(s.scissor_x1, 0, kScissorOpen, "scissor_x1");
  c.range(s.scissor_y1, 0, kScissorOpen, "scissor_y1");
  for (uint32_t n = 0; n < kTexUnits; ++n) {
    const TextureUnitState& t = s.tex[n];
    c.enum_value(t.format, kTexFormatCount, "format", n);
    c.range(t.log2_w, 0, kMaxTexLog2, "tex[%u].log2_w", n);
    c.range(t.log2_h, 0, kMaxTexLog2, "tex[%u].log2_h", n);
    // A mip chain ends at 1x1: at most max(log2_w, log2_h) + 1 levels.
    c.range(t.levels, 1, (t.log2_w > t.log2_h ? t.log2_w : t.log2_h) + 1u, "tex[%u].levels", n);
    c.range(t.base % kTexLevelAlign, 0, 0, "tex[%u].base %% 16", n);
    // Cube faces are square (TEX_CTRL.CUBE): refused here rather than as
    // BAD_TEX_CONFIG at the next draw.
    if (t.cube) c.range(t.log2_h, t.log2_w, t.log2_w, "tex[%u].log2_h of a cube map (log2_w %u)", n, t.log2_w);
    c.enum_value(t.wrap_s, kTexWrapCount, "wrap_s", n);
    c.enum_value(t.wrap_t, kTexWrapCount, "wrap_t", n);
    c.enum_value(t.min_filter, kTexMinFilterCount, "min_filter", n);
    c.enum_value(t.mag_filter, kTexMagFilterCount, "mag_filter", n);
    c.enum_value(t.env_mode, kTexEnvModeCount, "env_mode", n);
    check_combiner(c, t.combine_rgb, n, "combine_rgb", false);
    check_combiner(c, t.combine_alpha, n, "combine_alpha", true);
    c.range(t.rgb_scale_log2, 0, 2, "tex[%u].rgb_scale_log2", n);
    c.range(t.alpha_scale_log2, 0, 2, "tex[%u].alpha_scale_log2", n);
  }
  if (!c.ok()) return false;

  uint32_t* w = words;
  *w++ = RASTER::SHADE_GOURAUD.put(u(s.gouraud)) | RASTER::CULL_ENABLE.put(u(s.cull_enable)) |
         RASTER::CULL_FACE.put(s.cull_face) | RASTER::FRONT_CW.put(u(s.front_cw));
  *w++ = DEPTH::TEST_ENABLE.put(u(s.depth_test)) | DEPTH::FUNC.put(s.depth_func) |
         DEPTH::WRITE.put(u(s.depth_write));
  *w++ = STENCIL::TEST_ENABLE.put(u(s.stencil_test)) | STENCIL::FUNC.put(s.stencil_func) |
         STENCIL::REF.put(s.stencil_ref) | STENCIL::MASK.put(s.stencil_mask) |
         STENCIL::WRITEMASK.put(s.stencil_writemask);
  *w++ = STENCIL_OP::SFAIL.put(s.stencil_sfail) | STENCIL_OP::ZFAIL.put(s.stencil_zfail) |
         STENCIL_OP::ZPASS.put(s.stencil_zpass);
  *w++ = ALPHA_TEST::ENABLE.put(u(s.alpha_test)) | ALPHA_TEST::FUNC.put(s.alpha_func) |
         ALPHA_TEST::REF.put(s.alpha_ref);
  *w++ = BLEND::ENABLE.put(u(s.blend)) | BLEND::SRC_RGB.put(s.blend_src_rgb) |
         BLEND::DST_RGB.put(s.blend_dst_rgb) | BLEND::SRC_ALPHA.put(s.blend_src_alpha) |
         BLEND::DST_ALPHA.put(s.blend_dst_alpha) | BLEND::EQ_RGB.put(s.blend_eq_rgb) |
         BLEND::EQ_ALPHA.put(s.blend_eq_alpha);
  *w++ = FOG::ENABLE.put(u(s.fog));
  *w++ = FOG_COLOR::RGBA.put(s.fog_color);
  *w++ = COLOR_MASK::R.put(u(s.mask_r)) | COLOR_MASK::G.put(u(s.mask_g)) |
         COLOR_MASK::B.put(u(s.mask_b)) | COLOR_MASK::A.put(u(s.mask_a)) |
         COLOR_MASK::DITHER.put(u(s.dither));
  *w++ = SCISSOR_CTRL::ENABLE.put(u(s.scissor));
  *w++ = SCISSOR_MIN::X.put(s.scissor_x0) | SCISSOR_MIN::Y.put(s.scissor_y0);
  *w++ = SCISSOR_MAX::X.put(s.scissor_x1) | SCISSOR_MAX::Y.put(s.scissor_y1);
  *w++ = LOGIC_OP::ENABLE.put(u(s.logic_op)) | LOGIC_OP::OP.put(s.logic_op_mode);
  for (uint32_t n = 0; n < kTexUnits; ++n) {
    const TextureUnitState& t = s.tex[n];
    *w++ = TEX_CTRL::ENABLE.put(u(t.enable)) | TEX_CTRL::FORMAT.put(t.format) |
           TEX_CTRL::WRAP_S.put(t.wrap_s) | TEX_CTRL::WRAP_T.put(t.wrap_t) | TEX_CTRL::CUBE.put(u(t.cube)) |
           TEX_CTRL::MIN_FILTER.put(t.min_filter) | TEX_CTRL::MAG_FILTER.put(t.mag_filter) |
           TEX_CTRL::LEVELS.put(t.levels);
    *w++ = TEX_SIZE::LOG2_W.put(t.log2_w) | TEX_SIZE::LOG2_H.put(t.log2_h);
    *w++ = TEX_BASE::ADDR.put(t.base);
    *w++ = TEX_ENV::MODE.put(t.env_mode) | TEX_ENV::RGB_SCALE.put(t.rgb_scale_log2) |
           TEX_ENV::ALPHA_SCALE.put(t.alpha_scale_log2);
    *w++ = TEX_ENV_COLOR::RGBA.put(t.env_color);
    *w++ = combine_word(t.combine_rgb);
    *w++ = combine_word(t.combine_alpha);
  }
  return w == words + kStateWords;
}

}  // namespace ddi::detail
