// Texture environment: every mode x base format and the COMBINE functions,
// sources, operands and scales against a float reference written from the
// GLES 1.1 tables (3.15, 3.16, 3.17/3.18) independently of the model's
// integer formulation; a few hand-computed cases pin the rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "color.h"
#include "combiner.h"
#include "hw_regs/emdavid_regs.h"

namespace emdavid {
namespace {

using hw::emdavid::CombineFunc;
using hw::emdavid::CombineOperand;
using hw::emdavid::CombineSource;
using hw::emdavid::ErrorCode;
using hw::emdavid::TexEnvMode;
using hw::emdavid::TexFormat;

struct F4 {
  double r, g, b, a;
};

F4 to_f(Rgba8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0}; }
double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// Tables 3.15 and 3.16 row by row; p = previous, t = texel, c = env colour.
F4 reference_env(TexEnvMode mode, BaseFormat bf, F4 p, F4 t, F4 c) {
  const double L = t.r, A = t.a;
  const auto blend = [](double cp, double cc, double ct) { return cp * (1 - ct) + cc * ct; };
  switch (bf) {
    case BaseFormat::ALPHA:
      switch (mode) {
        case TexEnvMode::REPLACE: return {p.r, p.g, p.b, A};
        case TexEnvMode::DECAL: return p;  // undefined in GL; the model passes previous through
        default: return {p.r, p.g, p.b, p.a * A};  // MODULATE, BLEND, ADD
      }
    case BaseFormat::LUMINANCE:
      switch (mode) {
        case TexEnvMode::REPLACE: return {L, L, L, p.a};
        case TexEnvMode::MODULATE: return {p.r * L, p.g * L, p.b * L, p.a};
        case TexEnvMode::DECAL: return p;
        case TexEnvMode::BLEND: return {blend(p.r, c.r, L), blend(p.g, c.g, L), blend(p.b, c.b, L), p.a};
        default: return {clamp01(p.r + L), clamp01(p.g + L), clamp01(p.b + L), p.a};
      }
    case BaseFormat::LUMINANCE_ALPHA:
      switch (mode) {
        case TexEnvMode::REPLACE: return {L, L, L, A};
        case TexEnvMode::MODULATE: return {p.r * L, p.g * L, p.b * L, p.a * A};
        case TexEnvMode::DECAL: return p;
        case TexEnvMode::BLEND: return {blend(p.r, c.r, L), blend(p.g, c.g, L), blend(p.b, c.b, L), p.a * A};
        default: return {clamp01(p.r + L), clamp01(p.g + L), clamp01(p.b + L), p.a * A};
      }
    case BaseFormat::RGB:
      switch (mode) {
        case TexEnvMode::REPLACE: return {t.r, t.g, t.b, p.a};
        case TexEnvMode::MODULATE: return {p.r * t.r, p.g * t.g, p.b * t.b, p.a};
        case TexEnvMode::DECAL: return {t.r, t.g, t.b, p.a};
        case TexEnvMode::BLEND: return {blend(p.r, c.r, t.r), blend(p.g, c.g, t.g), blend(p.b, c.b, t.b), p.a};
        default: return {clamp01(p.r + t.r), clamp01(p.g + t.g), clamp01(p.b + t.b), p.a};
      }
    case BaseFormat::RGBA:
      switch (mode) {
        case TexEnvMode::REPLACE: return t;
        case TexEnvMode::MODULATE: return {p.r * t.r, p.g * t.g, p.b * t.b, p.a * A};
        case TexEnvMode::DECAL: return {blend(p.r, t.r, A), blend(p.g, t.g, A), blend(p.b, t.b, A), p.a};
        case TexEnvMode::BLEND:
          return {blend(p.r, c.r, t.r), blend(p.g, c.g, t.g), blend(p.b, c.b, t.b), p.a * A};
        default: return {clamp01(p.r + t.r), clamp01(p.g + t.g), clamp01(p.b + t.b), p.a * A};
      }
  }
  return p;
}

// The texel the sampler would hand over for a format: GL expansion of
// random channel values.
Rgba8 expanded_texel(TexFormat f, std::mt19937& rng) {
  const auto r8 = [&] { return static_cast<uint8_t>(rng()); };
  const Rgba8 c{r8(), r8(), r8(), r8()};
  switch (base_format(f)) {
    case BaseFormat::ALPHA: return {0, 0, 0, c.a};
    case BaseFormat::LUMINANCE: return {c.r, c.r, c.r, 255};
    case BaseFormat::LUMINANCE_ALPHA: return {c.r, c.r, c.r, c.a};
    case BaseFormat::RGB: return {c.r, c.g, c.b, 255};
    case BaseFormat::RGBA: return c;
  }
  return c;
}

Rgba8 random_colour(std::mt19937& rng) {
  return {static_cast<uint8_t>(rng()), static_cast<uint8_t>(rng()), static_cast<uint8_t>(rng()),
          static_cast<uint8_t>(rng())};
}

::testing::AssertionResult within_one_lsb(Rgba8 got, F4 want) {
  const double w[4] = {want.r, want.g, want.b, want.a};
  const int g[4] = {got.r, got.g, got.b, got.a};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(g[i] - w[i] * 255.0) > 1.0)
      return ::testing::AssertionFailure() << "channel " << "rgba"[i] << ": got " << g[i] << ", reference "
                                           << w[i] * 255.0;
  }
  return ::testing::AssertionSuccess();
}

EnvState env_of(TexEnvMode mode, Rgba8 colour = {0, 0, 0, 0}) {
  EnvState e;
  e.mode = mode;
  e.color = colour;
  return e;
}

TEST(TexEnv, BaseFormatsFollowTheTexelFormat) {
  EXPECT_EQ(base_format(TexFormat::L8), BaseFormat::LUMINANCE);
  EXPECT_EQ(base_format(TexFormat::A8), BaseFormat::ALPHA);
  EXPECT_EQ(base_format(TexFormat::LA88), BaseFormat::LUMINANCE_ALPHA);
  EXPECT_EQ(base_format(TexFormat::RGB565), BaseFormat::RGB);
  EXPECT_EQ(base_format(TexFormat::RGB888), BaseFormat::RGB);
  EXPECT_EQ(base_format(TexFormat::RGBA8888), BaseFormat::RGBA);
  EXPECT_EQ(base_format(TexFormat::RGBA4444), BaseFormat::RGBA);
  EXPECT_EQ(base_format(TexFormat::RGBA5551), BaseFormat::RGBA);
}

TEST(TexEnv, EveryModeAndBaseFormatMatchesTheGlTablesWithinOneLsb) {
  std::mt19937 rng(42);
  for (TexEnvMode mode : {TexEnvMode::REPLACE, TexEnvMode::MODULATE, TexEnvMode::DECAL, TexEnvMode::BLEND,
                          TexEnvMode::ADD}) {
    for (uint32_t fi = 0; fi < hw::emdavid::kTexFormatCount; ++fi) {
      const auto fmt = static_cast<TexFormat>(fi);
      for (int i = 0; i < 500; ++i) {
        const Rgba8 primary = random_colour(rng), prev = random_colour(rng), cc = random_colour(rng);
        const Rgba8 texel = expanded_texel(fmt, rng);
        const EnvState env = env_of(mode, cc);
        ASSERT_EQ(validate_env(env), ErrorCode::NONE);
        const Rgba8 got = apply_env(env, fmt, primary, prev, texel, nullptr);
        ASSERT_TRUE(within_one_lsb(got, reference_env(mode, base_format(fmt), to_f(prev), to_f(texel), to_f(cc))))
            << to_string(mode) << " " << to_string(fmt);
      }
    }
  }
}

TEST(TexEnv, ModulateRoundsTheProductToNearest) {
  const EnvState env = env_of(TexEnvMode::MODULATE);
  // 255 * 128 / 255 = 128; 128 * 128 / 255 = 64.25 -> 64; 200 * 100 / 255 = 78.43 -> 78; 3 * 85 / 255 = 1.
  const Rgba8 got = apply_env(env, TexFormat::RGBA8888, {}, {255, 128, 200, 3}, {128, 128, 100, 85}, nullptr);
  EXPECT_EQ(got, (Rgba8{128, 64, 78, 1}));
}

TEST(TexEnv, AddSaturatesAndDecalBlendsByTexelAlpha) {
  const Rgba8 prev{200, 10, 0, 99}, texel{100, 20, 255, 51};
  EXPECT_EQ(apply_env(env_of(TexEnvMode::ADD), TexFormat::RGB888, {}, prev, {100, 20, 255, 255}, nullptr),
            (Rgba8{255, 30, 255, 99}));
  // DECAL RGBA: p (1 - 0.2) + t 0.2: 160 + 20 = 180, 8 + 4 = 12, 0 + 51 = 51; alpha stays 99.
  EXPECT_EQ(apply_env(env_of(TexEnvMode::DECAL), TexFormat::RGBA8888, {}, prev, texel, nullptr),
            (Rgba8{180, 12, 51, 99}));
}

// ---------------------------------------------------------------- COMBINE

struct CombineCase {
  CombineFunc func;
  CombineSource src[3];
  CombineOperand op[3];
  uint32_t log2_scale;
};

EnvState combine_env(const CombineCase& rgb, const CombineCase& alpha, Rgba8 constant = {0, 0, 0, 0}) {
  EnvState e = env_of(TexEnvMode::COMBINE, constant);
  for (int i = 0; i < 3; ++i) {
    e.rgb.src[i] = rgb.src[i];
    e.rgb.op[i] = rgb.op[i];
    e.alpha.src[i] = alpha.src[i];
    e.alpha.op[i] = alpha.op[i];
  }
  e.rgb.func = rgb.func;
  e.rgb.log2_scale = rgb.log2_scale;
  e.alpha.func = alpha.func;
  e.alpha.log2_scale = alpha.log2_scale;
  return e;
}

struct Inputs {
  Rgba8 primary, previous, texel, constant, units[2];
};

F4 source_f(CombineSource s, const Inputs& in) {
  switch (s) {
    case CombineSource::TEXTURE: return to_f(in.texel);
    case CombineSource::CONSTANT: return to_f(in.constant);
    case CombineSource::PRIMARY_COLOR: return to_f(in.primary);
    case CombineSource::PREVIOUS: return to_f(in.previous);
    case CombineSource::TEXTURE0: return to_f(in.units[0]);
    case CombineSource::TEXTURE1: return to_f(in.units[1]);
  }
  return {};
}

// Table 3.17 (functions), 3.18/3.19 (operands), then scale and clamp.
double function_f(CombineFunc f, const double a[3]) {
  switch (f) {
    case CombineFunc::REPLACE: return a[0];
    case CombineFunc::MODULATE: return a[0] * a[1];
    case CombineFunc::ADD: return a[0] + a[1];
    case CombineFunc::ADD_SIGNED: return a[0] + a[1] - 0.5;
    case CombineFunc::INTERPOLATE: return a[0] * a[2] + a[1] * (1 - a[2]);
    case CombineFunc::SUBTRACT: return a[0] - a[1];
    default: return 0;
  }
}

F4 reference_combine(const CombineCase& rgb, const CombineCase& alpha, const Inputs& in) {
  double c[3][3], al[3];  // [argument][channel]
  for (int i = 0; i < 3; ++i) {
    const F4 s = source_f(rgb.src[i], in);
    const double ch[3] = {s.r, s.g, s.b};
    for (int k = 0; k < 3; ++k) {
      switch (rgb.op[i]) {
        case CombineOperand::SRC_COLOR: c[i][k] = ch[k]; break;
        case CombineOperand::ONE_MINUS_SRC_COLOR: c[i][k] = 1 - ch[k]; break;
        case CombineOperand::SRC_ALPHA: c[i][k] = s.a; break;
        case CombineOperand::ONE_MINUS_SRC_ALPHA: c[i][k] = 1 - s.a; break;
      }
    }
    const double sa = source_f(alpha.src[i], in).a;
    al[i] = alpha.op[i] == CombineOperand::SRC_ALPHA ? sa : 1 - sa;
  }
  const double rs = double(1u << rgb.log2_scale), as = double(1u << alpha.log2_scale);
  F4 out;
  if (rgb.func == CombineFunc::DOT3_RGB || rgb.func == CombineFunc::DOT3_RGBA) {
    double dot = 0;
    for (int k = 0; k < 3; ++k) dot += (c[0][k] - 0.5) * (c[1][k] - 0.5);
    const double v = clamp01(4 * dot * rs);
    out = {v, v, v, v};
    if (rgb.func == CombineFunc::DOT3_RGBA) return out;
  } else {
    double ch[3];
    for (int k = 0; k < 3; ++k) {
      const double args[3] = {c[0][k], c[1][k], c[2][k]};
      ch[k] = clamp01(function_f(rgb.func, args) * rs);
    }
    out = {ch[0], ch[1], ch[2], 0};
  }
  out.a = clamp01(function_f(alpha.func, al) * as);
  return out;
}

TEST(TexEnvCombine, RandomFunctionsSourcesOperandsAndScalesMatchTheReference) {
  std::mt19937 rng(7);
  int dot3 = 0;
  for (int i = 0; i < 30000; ++i) {
    const auto pick = [&](uint32_t n) { return static_cast<uint32_t>(rng() % n); };
    CombineCase rgb{static_cast<CombineFunc>(pick(hw::emdavid::kCombineFuncCount)), {}, {}, pick(3)};
    CombineCase alpha{static_cast<CombineFunc>(pick(6)), {}, {}, pick(3)};  // no DOT3 for alpha
    for (int k = 0; k < 3; ++k) {
      rgb.src[k] = static_cast<CombineSource>(rng() % hw::emdavid::kCombineSourceCount);
      alpha.src[k] = static_cast<CombineSource>(rng() % hw::emdavid::kCombineSourceCount);
      rgb.op[k] = static_cast<CombineOperand>(rng() % 4);
      alpha.op[k] = static_cast<CombineOperand>(2 + rng() % 2);
    }
    dot3 += rgb.func == CombineFunc::DOT3_RGB || rgb.func == CombineFunc::DOT3_RGBA;
    const Inputs in{random_colour(rng), random_colour(rng), random_colour(rng), random_colour(rng),
                    {random_colour(rng), random_colour(rng)}};
    const EnvState env = combine_env(rgb, alpha, in.constant);
    ASSERT_EQ(validate_env(env), ErrorCode::NONE);
    const Rgba8 got = apply_env(env, TexFormat::RGBA8888, in.primary, in.previous, in.texel, in.units);
    ASSERT_TRUE(within_one_lsb(got, reference_combine(rgb, alpha, in)))
        << "rgb " << to_string(rgb.func) << " scale " << (1 << rgb.log2_scale) << ", alpha "
        << to_string(alpha.func) << " scale " << (1 << alpha.log2_scale) << ", case " << i;
  }
  EXPECT_GT(dot3, 1000);
}

constexpr CombineSource T = CombineSource::TEXTURE, K = CombineSource::CONSTANT, P = CombineSource::PREVIOUS,
                        PC = CombineSource::PRIMARY_COLOR;
constexpr CombineOperand C = CombineOperand::SRC_COLOR, A = CombineOperand::SRC_ALPHA,
                         NC = CombineOperand::ONE_MINUS_SRC_COLOR, NA = CombineOperand::ONE_MINUS_SRC_ALPHA;

TEST(TexEnvCombine, AddSignedUsesTheExactHalfAndScales) {
  const CombineCase rgb{CombineFunc::ADD_SIGNED, {P, T, K}, {C, C, C}, 0};
  const CombineCase alpha{CombineFunc::ADD_SIGNED, {P, T, K}, {A, A, A}, 2};
  // (100 + 100 - 127.5) = 72.5 -> 73 (half up); alpha (60 + 40 - 127.5) * 4 < 0 -> 0.
  EXPECT_EQ(apply_env(combine_env(rgb, alpha), TexFormat::RGBA8888, {}, {100, 0, 255, 60}, {100, 0, 255, 40},
                      nullptr),
            (Rgba8{73, 0, 255, 0}));
  // alpha (100 + 60 - 127.5) * 4 = 130
  EXPECT_EQ(apply_env(combine_env(rgb, alpha), TexFormat::RGBA8888, {}, {0, 0, 0, 100}, {0, 0, 0, 60}, nullptr).a,
            130);
}

TEST(TexEnvCombine, InterpolateSubtractAndOperands) {
  const Rgba8 prim{10, 20, 30, 40}, prev{200, 100, 50, 255}, tex{0, 255, 128, 64}, k{255, 255, 255, 128};
  // INTERPOLATE(prev, primary, constant alpha = 128): 200 * 128/255 + 10 * 127/255 = 105.37 -> 105,
  // 100 * 128/255 + 20 * 127/255 = 60.16 -> 60, 50 * 128/255 + 30 * 127/255 = 40.04 -> 40.
  const CombineCase interp{CombineFunc::INTERPOLATE, {P, PC, K}, {C, C, A}, 0};
  // SUBTRACT(1 - texture alpha, primary alpha): (191 - 40) * 2 = 302 -> 255.
  const CombineCase sub{CombineFunc::SUBTRACT, {T, PC, K}, {NA, A, A}, 1};
  EXPECT_EQ(apply_env(combine_env(interp, sub, k), TexFormat::RGBA8888, prim, prev, tex, nullptr),
            (Rgba8{105, 60, 40, 255}));
  // MODULATE(1 - texture colour, previous alpha): (255, 0, 127) * 255/255.
  const CombineCase mod{CombineFunc::MODULATE, {T, P, K}, {NC, A, A}, 0};
  const CombineCase rep{CombineFunc::REPLACE, {K, P, K}, {A, A, A}, 0};
  EXPECT_EQ(apply_env(combine_env(mod, rep, k), TexFormat::RGBA8888, prim, prev, tex, nullptr),
            (Rgba8{255, 0, 127, 128}));
}

TEST(TexEnvCombine, Dot3OfUnitVectorsInColourCoding) {
  const CombineCase alpha{CombineFunc::REPLACE, {P, P, P}, {A, A, A}, 0};
  const Rgba8 nx{255, 128, 128, 7}, ny{128, 255, 128, 9};
  CombineCase dot{CombineFunc::DOT3_RGB, {T, P, K}, {C, C, C}, 0};
  // 4 * sum((a - 1/2)(b - 1/2)) = sum((2a - 255)(2b - 255)) / 255^2:
  // x.x = (255 * 255 + 1 + 1) / 255 = 255.01 -> 255, x.y = (255 + 255 + 1) / 255 = 2.004 -> 2.
  EXPECT_EQ(apply_env(combine_env(dot, alpha), TexFormat::RGBA8888, {}, nx, nx, nullptr), (Rgba8{255, 255, 255, 7}));
  EXPECT_EQ(apply_env(combine_env(dot, alpha), TexFormat::RGBA8888, {}, ny, nx, nullptr), (Rgba8{2, 2, 2, 9}));
  dot.log2_scale = 2;  // 2.004 * 4 = 8.02 -> 8
  EXPECT_EQ(apply_env(combine_env(dot, alpha), TexFormat::RGBA8888, {}, ny, nx, nullptr), (Rgba8{8, 8, 8, 9}));
  // DOT3_RGBA: alpha takes the dot product too, whatever the alpha function says.
  dot.func = CombineFunc::DOT3_RGBA;
  dot.log2_scale = 0;
  EXPECT_EQ(apply_env(combine_env(dot, alpha), TexFormat::RGBA8888, {}, ny, nx, nullptr), (Rgba8{2, 2, 2, 2}));
  // Opposite vectors give a negative dot product: clamped to 0.
  const Rgba8 mx{0, 128, 128, 0};
  dot.func = CombineFunc::DOT3_RGB;
  EXPECT_EQ(apply_env(combine_env(dot, alpha), TexFormat::RGBA8888, {}, mx, nx, nullptr).r, 0);
}

TEST(TexEnvCombine, CrossbarSourcesReadTheOtherUnitsTexels) {
  const CombineCase rgb{CombineFunc::MODULATE, {CombineSource::TEXTURE0, CombineSource::TEXTURE1, K}, {C, C, C}, 0};
  const CombineCase alpha{CombineFunc::REPLACE, {CombineSource::TEXTURE1, K, K}, {A, A, A}, 0};
  const EnvState env = combine_env(rgb, alpha);
  const Rgba8 units[2] = {{255, 128, 0, 10}, {128, 255, 255, 20}};
  EXPECT_EQ(apply_env(env, TexFormat::RGBA8888, {}, {}, {}, units), (Rgba8{128, 128, 0, 20}));
  EXPECT_TRUE(env_reads_unit(env, 0));
  EXPECT_TRUE(env_reads_unit(env, 1));
  // REPLACE reads only argument 0, so a TEXTURE1 in argument 1 is not a use.
  const CombineCase one_arg{CombineFunc::REPLACE, {CombineSource::TEXTURE0, CombineSource::TEXTURE1, K}, {C, C, C}, 0};
  const CombineCase alpha0{CombineFunc::REPLACE, {K, K, K}, {A, A, A}, 0};
  EXPECT_TRUE(env_reads_unit(combine_env(one_arg, alpha0), 0));
  EXPECT_FALSE(env_reads_unit(combine_env(one_arg, alpha0), 1));
  EXPECT_FALSE(env_reads_unit(env_of(TexEnvMode::MODULATE), 0));
}

TEST(TexEnvState, DecodesTheRegisterResetValues) {
  const EnvState e = EnvState::decode(hw::emdavid::TEX_ENV::kReset, 0x04030201, hw::emdavid::TEX_COMBINE_RGB::kReset,
                                      hw::emdavid::TEX_COMBINE_ALPHA::kReset);
  EXPECT_EQ(e.mode, TexEnvMode::MODULATE);
  EXPECT_EQ(e.color, (Rgba8{1, 2, 3, 4}));
  EXPECT_EQ(e.rgb.func, CombineFunc::MODULATE);
  EXPECT_EQ(e.rgb.src[0], CombineSource::TEXTURE);
  EXPECT_EQ(e.rgb.src[1], CombineSource::PREVIOUS);
  EXPECT_EQ(e.rgb.src[2], CombineSource::CONSTANT);
  EXPECT_EQ(e.rgb.op[0], CombineOperand::SRC_COLOR);
  EXPECT_EQ(e.rgb.op[2], CombineOperand::SRC_ALPHA);
  EXPECT_EQ(e.alpha.op[0], CombineOperand::SRC_ALPHA);
  EXPECT_EQ(e.rgb.log2_scale, 0u);
  EXPECT_EQ(validate_env(e), ErrorCode::NONE);
  namespace f = hw::emdavid::TEX_ENV;
  const EnvState scaled = EnvState::decode(f::MODE.put(TexEnvMode::COMBINE) | f::RGB_SCALE.put(2) |
                                               f::ALPHA_SCALE.put(1), 0, hw::emdavid::TEX_COMBINE_RGB::kReset,
                                           hw::emdavid::TEX_COMBINE_ALPHA::kReset);
  EXPECT_EQ(scaled.rgb.log2_scale, 2u);
  EXPECT_EQ(scaled.alpha.log2_scale, 1u);
}

TEST(TexEnvState, ValidationRejectsCodesTheHardwareDoesNotHave) {
  EnvState e = env_of(static_cast<TexEnvMode>(6));
  EXPECT_EQ(validate_env(e), ErrorCode::BAD_TEX_CONFIG);
  const CombineCase rgb{CombineFunc::MODULATE, {T, P, K}, {C, C, A}, 0};
  const CombineCase alpha{CombineFunc::MODULATE, {T, P, K}, {A, A, A}, 0};
  e = combine_env(rgb, alpha);
  EXPECT_EQ(validate_env(e), ErrorCode::NONE);
  e.rgb.log2_scale = 3;
  EXPECT_EQ(validate_env(e), ErrorCode::BAD_TEX_CONFIG);
  e = combine_env(rgb, alpha);
  e.alpha.op[1] = CombineOperand::SRC_COLOR;
  EXPECT_EQ(validate_env(e), ErrorCode::BAD_TEX_CONFIG);
  e = combine_env(rgb, alpha);
  e.alpha.func = CombineFunc::DOT3_RGBA;
  EXPECT_EQ(validate_env(e), ErrorCode::BAD_TEX_CONFIG);
  e = combine_env(rgb, alpha);
  e.rgb.src[2] = static_cast<CombineSource>(7);
  EXPECT_EQ(validate_env(e), ErrorCode::BAD_TEX_CONFIG);
  // Outside COMBINE the combiner words are not used and may hold anything.
  e.mode = TexEnvMode::MODULATE;
  EXPECT_EQ(validate_env(e), ErrorCode::NONE);
}

}  // namespace
}  // namespace emdavid
