// Texture environments (texenv.h).
#include "texenv.h"

#include <algorithm>

namespace simdavid {

namespace {

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

bool has_color(BaseFormat f) { return f != BaseFormat::alpha; }
bool has_alpha(BaseFormat f) {
  return f == BaseFormat::alpha || f == BaseFormat::luminance_alpha || f == BaseFormat::rgba;
}

Rgba combine_source(CombineSource src, const TexEnv& env, const Rgba& primary, const Rgba& previous,
                    const Rgba& texel, const std::array<Rgba, kTexUnits>& unit_texels) {
  switch (src) {
    case CombineSource::texture: return texel;
    case CombineSource::texture0: return unit_texels[0];
    case CombineSource::texture1: return unit_texels[1];
    case CombineSource::constant: return env.color;
    case CombineSource::primary_color: return primary;
    case CombineSource::previous: return previous;
  }
  return previous;
}

double operand(CombineOperand op, const Rgba& v, int c) {
  switch (op) {
    case CombineOperand::src_color: return v[c];
    case CombineOperand::one_minus_src_color: return 1 - v[c];
    case CombineOperand::src_alpha: return v[3];
    case CombineOperand::one_minus_src_alpha: return 1 - v[3];
  }
  return v[c];
}

double combine(CombineFunc f, double a0, double a1, double a2) {
  switch (f) {
    case CombineFunc::replace: return a0;
    case CombineFunc::modulate: return a0 * a1;
    case CombineFunc::add: return a0 + a1;
    case CombineFunc::add_signed: return a0 + a1 - 0.5;
    case CombineFunc::interpolate: return a0 * a2 + a1 * (1 - a2);
    case CombineFunc::subtract: return a0 - a1;
    case CombineFunc::dot3_rgb:
    case CombineFunc::dot3_rgba: return a0;  // handled by the caller (a sum over channels)
  }
  return a0;
}

Rgba apply_combine(const TexEnv& env, const Rgba& primary, const Rgba& previous, const Rgba& texel,
                   const std::array<Rgba, kTexUnits>& unit_texels) {
  std::array<Rgba, 3> rgb_src, alpha_src;
  for (int i = 0; i < 3; ++i) {
    rgb_src[i] = combine_source(env.src_rgb[i], env, primary, previous, texel, unit_texels);
    alpha_src[i] = combine_source(env.src_alpha[i], env, primary, previous, texel, unit_texels);
  }
  Rgba out;
  const bool dot3 = env.combine_rgb == CombineFunc::dot3_rgb || env.combine_rgb == CombineFunc::dot3_rgba;
  if (dot3) {
    double dot = 0;
    for (int c = 0; c < 3; ++c)
      dot += (operand(env.operand_rgb[0], rgb_src[0], c) - 0.5) * (operand(env.operand_rgb[1], rgb_src[1], c) - 0.5);
    const double v = clamp01(4 * dot * env.rgb_scale);
    out = {v, v, v, 0};
  } else {
    for (int c = 0; c < 3; ++c)
      out[c] = clamp01(env.rgb_scale * combine(env.combine_rgb, operand(env.operand_rgb[0], rgb_src[0], c),
                                               operand(env.operand_rgb[1], rgb_src[1], c),
                                               operand(env.operand_rgb[2], rgb_src[2], c)));
  }
  if (env.combine_rgb == CombineFunc::dot3_rgba) {
    // DOT3_RGBA writes the dot product to alpha too; COMBINE_ALPHA is ignored.
    out[3] = out[0];
  } else {
    out[3] = clamp01(env.alpha_scale * combine(env.combine_alpha, operand(env.operand_alpha[0], alpha_src[0], 3),
                                               operand(env.operand_alpha[1], alpha_src[1], 3),
                                               operand(env.operand_alpha[2], alpha_src[2], 3)));
  }
  return out;
}

}  // namespace

Rgba apply_env(const TexEnv& env, BaseFormat format, const Rgba& primary, const Rgba& previous, const Rgba& texel,
               const std::array<Rgba, kTexUnits>& unit_texels) {
  if (env.mode == EnvMode::combine) return apply_combine(env, primary, previous, texel, unit_texels);
  const Rgba& cf = previous;
  const Rgba& cs = texel;
  const bool color = has_color(format), alpha = has_alpha(format);
  Rgba out = cf;
  switch (env.mode) {
    case EnvMode::replace:
      if (color)
        for (int c = 0; c < 3; ++c) out[c] = cs[c];
      if (alpha) out[3] = cs[3];
      break;
    case EnvMode::modulate:
      if (color)
        for (int c = 0; c < 3; ++c) out[c] = cf[c] * cs[c];
      if (alpha) out[3] = cf[3] * cs[3];
      break;
    case EnvMode::decal:
      // Defined for RGB and RGBA only; the other formats leave the fragment.
      if (format == BaseFormat::rgb)
        for (int c = 0; c < 3; ++c) out[c] = cs[c];
      else if (format == BaseFormat::rgba)
        for (int c = 0; c < 3; ++c) out[c] = cf[c] * (1 - cs[3]) + cs[c] * cs[3];
      break;
    case EnvMode::blend:
      if (color)
        for (int c = 0; c < 3; ++c) out[c] = cf[c] * (1 - cs[c]) + env.color[c] * cs[c];
      if (alpha) out[3] = cf[3] * cs[3];
      break;
    case EnvMode::add:
      if (color)
        for (int c = 0; c < 3; ++c) out[c] = clamp01(cf[c] + cs[c]);
      if (alpha) out[3] = cf[3] * cs[3];
      break;
    case EnvMode::combine: break;
  }
  return out;
}

}  // namespace simdavid
