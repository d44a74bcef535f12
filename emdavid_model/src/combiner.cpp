// Texture environment: decoding, validation and the per-fragment function
// (rounding and the undefined-case choices are documented in combiner.h).
#include "combiner.h"

#include <cassert>

namespace emdavid {

namespace {

using hw::emdavid::CombineFunc;
using hw::emdavid::CombineOperand;
using hw::emdavid::CombineSource;
using hw::emdavid::ErrorCode;
using hw::emdavid::TexEnvMode;

// round(n / d) clamped to a byte; n <= 0 clamps to 0 anyway, so only
// non-negative values are rounded (half up).
uint8_t clamp_round(int64_t n, int64_t d) {
  if (n <= 0) return 0;
  const int64_t v = (2 * n + d) / (2 * d);
  return static_cast<uint8_t>(v > 255 ? 255 : v);
}

uint8_t mul(uint32_t x, uint32_t y) { return clamp_round(int64_t{x} * y, 255); }
// x * (1 - t) + y * t
uint8_t lerp(uint32_t x, uint32_t y, uint32_t t) { return clamp_round(int64_t{x} * (255 - t) + int64_t{y} * t, 255); }
uint8_t add(uint32_t x, uint32_t y) { return static_cast<uint8_t>(x + y > 255 ? 255 : x + y); }

CombineStage decode_stage(uint32_t word, uint32_t log2_scale) {
  namespace f = hw::emdavid::TEX_COMBINE_RGB;  // COMBINE_ALPHA has the same layout
  static_assert(f::SRC2.lsb == hw::emdavid::TEX_COMBINE_ALPHA::SRC2.lsb &&
                f::OP2.lsb == hw::emdavid::TEX_COMBINE_ALPHA::OP2.lsb);
  CombineStage st;
  st.func = f::FUNC.get(word);
  st.src = {f::SRC0.get(word), f::SRC1.get(word), f::SRC2.get(word)};
  st.op = {f::OP0.get(word), f::OP1.get(word), f::OP2.get(word)};
  st.log2_scale = log2_scale;
  return st;
}

uint32_t arity(CombineFunc f) {
  switch (f) {
    case CombineFunc::REPLACE: return 1;
    case CombineFunc::INTERPOLATE: return 3;
    default: return 2;
  }
}

Rgba8 source(const EnvState& env, CombineSource s, Rgba8 primary, Rgba8 previous, Rgba8 texel,
             const Rgba8* unit_texels) {
  switch (s) {
    case CombineSource::TEXTURE: return texel;
    case CombineSource::CONSTANT: return env.color;
    case CombineSource::PRIMARY_COLOR: return primary;
    case CombineSource::PREVIOUS: return previous;
    case CombineSource::TEXTURE0:
    case CombineSource::TEXTURE1:
      assert(unit_texels != nullptr && "COMBINE reads a crossbar texel the span routine did not provide");
      return unit_texels[s == CombineSource::TEXTURE0 ? 0 : 1];
  }
  return previous;
}

uint32_t operand(CombineOperand op, uint8_t colour, uint8_t alpha) {
  switch (op) {
    case CombineOperand::SRC_COLOR: return colour;
    case CombineOperand::ONE_MINUS_SRC_COLOR: return 255u - colour;
    case CombineOperand::SRC_ALPHA: return alpha;
    case CombineOperand::ONE_MINUS_SRC_ALPHA: return 255u - alpha;
  }
  return colour;
}

// One channel of a non-DOT3 function, scaled, rounded and clamped.
uint8_t combine_channel(CombineFunc f, const uint32_t x[3], uint32_t log2_scale) {
  const int64_t k = int64_t{1} << log2_scale;
  const int64_t x0 = x[0], x1 = x[1], x2 = x[2];
  switch (f) {
    case CombineFunc::REPLACE: return clamp_round(x0 * k, 1);
    case CombineFunc::MODULATE: return clamp_round(x0 * x1 * k, 255);
    case CombineFunc::ADD: return clamp_round((x0 + x1) * k, 1);
    case CombineFunc::ADD_SIGNED: return clamp_round((2 * (x0 + x1) - 255) * k, 2);
    case CombineFunc::INTERPOLATE: return clamp_round((x0 * x2 + x1 * (255 - x2)) * k, 255);
    case CombineFunc::SUBTRACT: return clamp_round((x0 - x1) * k, 1);
    case CombineFunc::DOT3_RGB:
    case CombineFunc::DOT3_RGBA: break;
  }
  assert(false && "DOT3 is not a per-channel function");
  return 0;
}

Rgba8 combine(const EnvState& env, Rgba8 primary, Rgba8 previous, Rgba8 texel, const Rgba8* unit_texels) {
  const CombineStage& cs = env.rgb;
  uint32_t rgb[3][3] = {};  // [argument][channel]; arguments past the arity stay 0
  for (uint32_t i = 0; i < arity(cs.func); ++i) {
    const Rgba8 c = source(env, cs.src[i], primary, previous, texel, unit_texels);
    rgb[i][0] = operand(cs.op[i], c.r, c.a);
    rgb[i][1] = operand(cs.op[i], c.g, c.a);
    rgb[i][2] = operand(cs.op[i], c.b, c.a);
  }
  Rgba8 out;
  if (cs.func == CombineFunc::DOT3_RGB || cs.func == CombineFunc::DOT3_RGBA) {
    // 4 * sum((a - 1/2)(b - 1/2)) with a = x / 255 is sum((2x0 - 255)(2x1 - 255)) / 255^2.
    int64_t dot = 0;
    for (int ch = 0; ch < 3; ++ch) dot += (2 * int64_t{rgb[0][ch]} - 255) * (2 * int64_t{rgb[1][ch]} - 255);
    const uint8_t v = clamp_round(dot << cs.log2_scale, 255);
    out = {v, v, v, v};
    if (cs.func == CombineFunc::DOT3_RGBA) return out;
  } else {
    const uint32_t r[3] = {rgb[0][0], rgb[1][0], rgb[2][0]}, g[3] = {rgb[0][1], rgb[1][1], rgb[2][1]},
                   b[3] = {rgb[0][2], rgb[1][2], rgb[2][2]};
    out.r = combine_channel(cs.func, r, cs.log2_scale);
    out.g = combine_channel(cs.func, g, cs.log2_scale);
    out.b = combine_channel(cs.func, b, cs.log2_scale);
  }
  const CombineStage& as = env.alpha;
  uint32_t a[3] = {0, 0, 0};
  for (uint32_t i = 0; i < arity(as.func); ++i) {
    const Rgba8 c = source(env, as.src[i], primary, previous, texel, unit_texels);
    a[i] = operand(as.op[i], c.a, c.a);
  }
  out.a = combine_channel(as.func, a, as.log2_scale);
  return out;
}

}  // namespace

EnvState EnvState::decode(uint32_t env, uint32_t env_color, uint32_t combine_rgb, uint32_t combine_alpha) {
  namespace f = hw::emdavid::TEX_ENV;
  EnvState st;
  st.mode = f::MODE.get(env);
  st.color = unpack_rgba8888(env_color);
  st.rgb = decode_stage(combine_rgb, f::RGB_SCALE.get(env));
  st.alpha = decode_stage(combine_alpha, f::ALPHA_SCALE.get(env));
  return st;
}

ErrorCode validate_env(const EnvState& env) {
  if (static_cast<uint32_t>(env.mode) >= hw::emdavid::kTexEnvModeCount) return ErrorCode::BAD_TEX_CONFIG;
  // The combiner words only matter in COMBINE mode; GL lets them hold
  // anything valid meanwhile, and the reset values are valid.
  if (env.mode != TexEnvMode::COMBINE) return ErrorCode::NONE;
  for (const CombineStage* st : {&env.rgb, &env.alpha}) {
    if (st->log2_scale > 2) return ErrorCode::BAD_TEX_CONFIG;
    for (const CombineSource s : st->src)
      if (static_cast<uint32_t>(s) >= hw::emdavid::kCombineSourceCount) return ErrorCode::BAD_TEX_CONFIG;
  }
  if (env.alpha.func == CombineFunc::DOT3_RGB || env.alpha.func == CombineFunc::DOT3_RGBA)
    return ErrorCode::BAD_TEX_CONFIG;
  for (const CombineOperand op : env.alpha.op)
    if (op == CombineOperand::SRC_COLOR || op == CombineOperand::ONE_MINUS_SRC_COLOR) return ErrorCode::BAD_TEX_CONFIG;
  return ErrorCode::NONE;
}

bool env_reads_unit(const EnvState& env, uint32_t unit) {
  if (env.mode != TexEnvMode::COMBINE) return false;
  const CombineSource wanted = unit == 0 ? CombineSource::TEXTURE0 : CombineSource::TEXTURE1;
  const bool alpha_used = env.rgb.func != CombineFunc::DOT3_RGBA;
  for (const CombineStage* st : {&env.rgb, &env.alpha}) {
    if (st == &env.alpha && !alpha_used) break;
    for (uint32_t i = 0; i < arity(st->func); ++i)
      if (st->src[i] == wanted) return true;
  }
  return false;
}

Rgba8 apply_env(const EnvState& env, hw::emdavid::TexFormat fmt, Rgba8 primary, Rgba8 previous, Rgba8 texel,
                const Rgba8* unit_texels) {
  if (env.mode == TexEnvMode::COMBINE) return combine(env, primary, previous, texel, unit_texels);
  // Tables 3.15/3.16 in terms of the expanded texel: for LUMINANCE(_ALPHA)
  // Ct = (Lt, Lt, Lt), so one colour formula serves every base format that
  // has colour; ALPHA textures leave the colour alone and formats without
  // alpha leave the alpha alone.
  const BaseFormat bf = base_format(fmt);
  const bool has_colour = bf != BaseFormat::ALPHA;
  const bool has_alpha = bf == BaseFormat::ALPHA || bf == BaseFormat::LUMINANCE_ALPHA || bf == BaseFormat::RGBA;
  const Rgba8 p = previous, t = texel, c = env.color;
  switch (env.mode) {
    case TexEnvMode::REPLACE:
      return {has_colour ? t.r : p.r, has_colour ? t.g : p.g, has_colour ? t.b : p.b, has_alpha ? t.a : p.a};
    case TexEnvMode::MODULATE:
      if (!has_colour) return {p.r, p.g, p.b, mul(p.a, t.a)};
      return {mul(p.r, t.r), mul(p.g, t.g), mul(p.b, t.b), has_alpha ? mul(p.a, t.a) : p.a};
    case TexEnvMode::DECAL:
      if (bf == BaseFormat::RGB) return {t.r, t.g, t.b, p.a};
      if (bf == BaseFormat::RGBA) return {lerp(p.r, t.r, t.a), lerp(p.g, t.g, t.a), lerp(p.b, t.b, t.a), p.a};
      return p;
    case TexEnvMode::BLEND:
      if (!has_colour) return {p.r, p.g, p.b, mul(p.a, t.a)};
      return {lerp(p.r, c.r, t.r), lerp(p.g, c.g, t.g), lerp(p.b, c.b, t.b), has_alpha ? mul(p.a, t.a) : p.a};
    case TexEnvMode::ADD:
      if (!has_colour) return {p.r, p.g, p.b, mul(p.a, t.a)};
      return {add(p.r, t.r), add(p.g, t.g), add(p.b, t.b), has_alpha ? mul(p.a, t.a) : p.a};
    case TexEnvMode::COMBINE: break;
  }
  assert(false && "apply_env() called with a MODE validate_env() rejects");
  return previous;
}

}  // namespace emdavid
