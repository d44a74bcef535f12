// Each per-fragment operation against pixels computed by hand from the GL
// rules (and the documented 8-bit rounding: products rounded to nearest
// 1/255, then the equation, then the clamp).
#include <gtest/gtest.h>

#include <random>

#include "model_harness.h"

namespace emdavid::test {
namespace {

constexpr uint32_t kW = 4, kH = 4;

// Two triangles covering the whole kW x kH target with one colour and depth.
void fill(Harness& h, uint32_t color, double z = 0.5, double fog = 1.0) {
  V a{0, 0, z, color}, b{kW, 0, z, color}, c{0, kH, z, color}, d{kW, kH, z, color};
  a.fog = b.fog = c.fog = d.fog = fog;
  h.draw(e::vb::kAttrColor | e::vb::kAttrFog, {a, b, c, b, d, c});
  ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
}

uint32_t r255(uint32_t x) { return static_cast<uint32_t>(std::lround(x / 255.0)); }

TEST(FragmentOps, DepthTestEachFuncPassesAndWritesAsGlSays) {
  const uint32_t stored = 0x80000000u;  // 0.5
  for (uint32_t f = 0; f < e::kCompareFuncCount; ++f)
    for (const double z : {0.25, 0.5000000001, 0.75}) {
      for (const bool write : {true, false}) {
        Harness h;
        h.target(kW, kH, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z32);
        for (uint32_t y = 0; y < kH; ++y)
          for (uint32_t x = 0; x < kW; ++x) h.set_zword(x, y, stored);
        h.state({{e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(static_cast<e::CompareFunc>(f)) |
                                         e::DEPTH::WRITE.put(write)}});
        fill(h, rgba(1, 2, 3, 4), z);
        const uint32_t zf = static_cast<uint32_t>(std::llround(z * 4294967295.0));
        const bool pass = f == 0 ? false : f == 1 ? zf < stored : f == 2 ? zf == stored : f == 3 ? zf <= stored
                        : f == 4 ? zf > stored : f == 5 ? zf != stored : f == 6 ? zf >= stored : true;
        EXPECT_EQ(h.pixel(1, 1), pass ? rgba(1, 2, 3, 4) : 0u) << "func " << f << " z " << z;
        // Flat z: the interpolated value equals the vertex value within one LSB.
        const uint32_t zw = h.zword(1, 1);
        if (pass && write) {
          EXPECT_NEAR(double(zw), double(zf), 1.0) << "func " << f;
        } else {
          EXPECT_EQ(zw, stored) << "func " << f;
        }
      }
    }
}

TEST(FragmentOps, DepthTestOffNeitherReadsNorWritesZ) {
  Harness h;
  h.target(kW, kH, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z32);
  h.set_zword(1, 1, 0);  // would fail LESS
  h.state({{e::DEPTH::kOffset, e::DEPTH::FUNC.put(e::CompareFunc::LESS) | e::DEPTH::WRITE.put(1)}});
  fill(h, rgba(5, 5, 5, 5), 0.5);
  EXPECT_EQ(h.pixel(1, 1), rgba(5, 5, 5, 5));
  EXPECT_EQ(h.zword(1, 1), 0u);
  EXPECT_EQ(h.zword(2, 2), 0u);
  EXPECT_EQ(h.counter(e::Counter::ZCACHE_HITS) + h.counter(e::Counter::ZCACHE_MISSES), 0u);
}

// FB_FORMAT.ENABLE = 0 (a depth-only render target): the depth test and
// writes run, passed fragments are counted, the colour buffer's memory (and
// the colour cache) is never touched, by fragments or by a colour clear, in
// both span routines.
TEST(FragmentOps, WithoutAColourBufferOnlyDepthIsWritten) {
  for (const bool specialised : {true, false}) {
    Params params;
    params.specialised_spans = specialised;
    Harness h(2u << 20, params);
    h.target(kW, kH, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z32, false);
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) h.set_pixel(x, y, rgba(7, 7, 7, 7)), h.set_zword(x, y, 0xFFFFFFFFu);
    h.state({{e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(e::CompareFunc::LESS) |
                                     e::DEPTH::WRITE.put(1)}});
    h.w(e::CLEAR_COLOR::kOffset, rgba(1, 2, 3, 4));
    h.command(e::COMMAND::CLEAR_COLOR.put(1));
    fill(h, rgba(5, 5, 5, 5), 0.5);
    ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
    EXPECT_EQ(h.pixel(2, 2), rgba(7, 7, 7, 7)) << specialised;
    EXPECT_EQ(h.zword(2, 2), 0x80000000u) << specialised;  // 0.5 in u0.32
    EXPECT_EQ(h.counter(e::Counter::FRAGMENTS_PASSED), h.counter(e::Counter::FRAGMENTS));
    EXPECT_GT(h.counter(e::Counter::FRAGMENTS), 0u);
    EXPECT_EQ(h.counter(e::Counter::CCACHE_HITS) + h.counter(e::Counter::CCACHE_MISSES), 0u);
  }
}

TEST(FragmentOps, Z24S8StoresDepthInTheTop24BitsAndKeepsStencil) {
  Harness h;
  h.target(kW, kH, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z24S8);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) h.set_zword(x, y, 0xFFFFFF00u | 0x5A);
  h.state({{e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(e::CompareFunc::LESS) |
                                   e::DEPTH::WRITE.put(1)}});
  fill(h, rgba(7, 7, 7, 7), 0.25);
  EXPECT_EQ(h.pixel(2, 2), rgba(7, 7, 7, 7));
  EXPECT_EQ(h.zword(2, 2) & 0xFF, 0x5Au);
  EXPECT_NEAR(double(h.zword(2, 2) >> 8), 0.25 * 16777215.0, 1.0);
}

TEST(FragmentOps, ZBitsLimitTheComparedDepthPrecision) {
  Params p;
  p.formats.z_bits = 16;
  Harness h(2u << 20, p);
  h.target(kW, kH, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z32);
  // 0.5 + 2^-20 differs from 0.5 only below 16 bits: EQUAL passes.
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) h.set_zword(x, y, 0x80000000u);
  h.state({{e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(e::CompareFunc::EQUAL)}});
  fill(h, rgba(1, 1, 1, 1), 0.5 + std::ldexp(1.0, -20));
  EXPECT_EQ(h.pixel(0, 0), rgba(1, 1, 1, 1));
  EXPECT_EQ(h.zword(0, 0) & 0xFFFF, 0u);  // stored with 16 bits
}

uint32_t stencil_apply(uint32_t op, uint32_t s, uint32_t ref) {
  switch (op) {
    case 0: return s;
    case 1: return 0;
    case 2: return ref;
    case 3: return s == 255 ? 255 : s + 1;
    case 4: return s == 0 ? 0 : s - 1;
    case 5: return ~s & 0xFF;
    case 6: return (s + 1) & 0xFF;
    default: return (s + 255) & 0xFF;
  }
}

TEST(FragmentOps, StencilFuncsAndOpsFollowGlWithMasks) {
  std::mt19937 rng(3);
  for (int iter = 0; iter < 200; ++iter) {
    const uint32_t func = rng() % 8, ref = rng() % 256, mask = rng() % 2 ? 0xFF : rng() % 256;
    const uint32_t wmask = rng() % 2 ? 0xFF : rng() % 256, stored = iter < 8 ? (iter % 2 ? 0 : 255) : rng() % 256;
    const uint32_t sfail = rng() % 8, zfail = rng() % 8, zpass = rng() % 8;
    const bool depth_on = rng() % 2, zpass_depth = rng() % 2;
    Harness h;
    h.target(kW, kH, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z24S8);
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) h.set_zword(x, y, 0x80000000u | stored);
    h.state({{e::STENCIL::kOffset, e::STENCIL::TEST_ENABLE.put(1) | e::STENCIL::FUNC.put(static_cast<e::CompareFunc>(func)) |
                                       e::STENCIL::REF.put(ref) | e::STENCIL::MASK.put(mask) |
                                       e::STENCIL::WRITEMASK.put(wmask)},
             {e::STENCIL_OP::kOffset, sfail | zfail << 4 | zpass << 8},
             {e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(depth_on) | e::DEPTH::FUNC.put(e::CompareFunc::LESS) |
                                     e::DEPTH::WRITE.put(0)}});
    fill(h, rgba(9, 9, 9, 9), zpass_depth ? 0.25 : 0.75);
    const uint32_t a = ref & mask, b = stored & mask;
    const bool spass = func == 0 ? false : func == 1 ? a < b : func == 2 ? a == b : func == 3 ? a <= b
                     : func == 4 ? a > b : func == 5 ? a != b : func == 6 ? a >= b : true;
    const bool dpass = !depth_on || zpass_depth;
    const uint32_t op = !spass ? sfail : !dpass ? zfail : zpass;
    const uint32_t expect = (stored & ~wmask) | (stencil_apply(op, stored, ref) & wmask);
    EXPECT_EQ(h.zword(1, 2) & 0xFF, expect) << "iter " << iter;
    EXPECT_EQ(h.pixel(1, 2), spass && dpass ? rgba(9, 9, 9, 9) : 0u) << "iter " << iter;
    EXPECT_EQ(h.zword(1, 2) >> 8, 0x800000u);
  }
}

TEST(FragmentOps, AlphaTestEachFuncAgainstTheReference) {
  for (uint32_t f = 0; f < 8; ++f)
    for (const uint32_t a : {0u, 99u, 100u, 101u, 255u}) {
      Harness h;
      h.target(kW, kH);
      h.state({{e::ALPHA_TEST::kOffset, e::ALPHA_TEST::ENABLE.put(1) |
                                            e::ALPHA_TEST::FUNC.put(static_cast<e::CompareFunc>(f)) |
                                            e::ALPHA_TEST::REF.put(100)}});
      fill(h, rgba(1, 2, 3, a));
      const bool pass = f == 0 ? false : f == 1 ? a < 100 : f == 2 ? a == 100 : f == 3 ? a <= 100
                      : f == 4 ? a > 100 : f == 5 ? a != 100 : f == 6 ? a >= 100 : true;
      EXPECT_EQ(h.pixel(3, 3), pass ? rgba(1, 2, 3, a) : 0u) << "func " << f << " alpha " << a;
    }
}

uint32_t factor(uint32_t f, uint32_t s, uint32_t d, uint32_t sa, uint32_t da, bool alpha) {
  switch (f) {
    case 0: return 0;
    case 1: return 255;
    case 2: return s;
    case 3: return 255 - s;
    case 4: return d;
    case 5: return 255 - d;
    case 6: return sa;
    case 7: return 255 - sa;
    case 8: return da;
    case 9: return 255 - da;
    default: return alpha ? 255 : std::min(sa, 255 - da);
  }
}

TEST(FragmentOps, EveryBlendFactorAndEquationMatchesHandComputedPixels) {
  const uint32_t src[4] = {200, 100, 30, 160}, dst[4] = {50, 220, 128, 90};
  for (uint32_t eq = 0; eq < 3; ++eq)
    for (uint32_t sf = 0; sf < e::kBlendFactorCount; ++sf)
      for (uint32_t df = 0; df < e::kBlendFactorCount; ++df) {
        Harness h;
        h.target(kW, kH);
        for (uint32_t y = 0; y < kH; ++y)
          for (uint32_t x = 0; x < kW; ++x) h.set_pixel(x, y, rgba(dst[0], dst[1], dst[2], dst[3]));
        // The alpha channel uses the rotated factors so that both halves of the
        // register are exercised.
        const uint32_t sfa = (sf + 3) % e::kBlendFactorCount, dfa = (df + 5) % e::kBlendFactorCount;
        h.state({{e::BLEND::kOffset, e::BLEND::ENABLE.put(1) | e::BLEND::SRC_RGB.put(static_cast<e::BlendFactor>(sf)) |
                                         e::BLEND::DST_RGB.put(static_cast<e::BlendFactor>(df)) |
                                         e::BLEND::SRC_ALPHA.put(static_cast<e::BlendFactor>(sfa)) |
                                         e::BLEND::DST_ALPHA.put(static_cast<e::BlendFactor>(dfa)) |
                                         e::BLEND::EQ_RGB.put(static_cast<e::BlendEquation>(eq)) |
                                         e::BLEND::EQ_ALPHA.put(static_cast<e::BlendEquation>((eq + 1) % 3))}});
        fill(h, rgba(src[0], src[1], src[2], src[3]));
        uint32_t expect[4];
        for (int c = 0; c < 4; ++c) {
          const bool alpha = c == 3;
          const uint32_t e_ = alpha ? (eq + 1) % 3 : eq;
          const int a = static_cast<int>(r255(src[c] * factor(alpha ? sfa : sf, src[c], dst[c], src[3], dst[3], alpha)));
          const int b = static_cast<int>(r255(dst[c] * factor(alpha ? dfa : df, src[c], dst[c], src[3], dst[3], alpha)));
          const int v = e_ == 0 ? a + b : e_ == 1 ? a - b : b - a;
          expect[c] = static_cast<uint32_t>(std::clamp(v, 0, 255));
        }
        EXPECT_EQ(h.pixel(2, 1), rgba(expect[0], expect[1], expect[2], expect[3]))
            << "eq " << eq << " src " << sf << " dst " << df;
      }
}

TEST(FragmentOps, EveryLogicOpOnRgba8888AndRgb565) {
  const uint32_t s = rgba(0xF0, 0x3C, 0xAA, 0x81), d = rgba(0xCC, 0x0F, 0x55, 0x7E);
  for (uint32_t op = 0; op < 16; ++op) {
    const uint32_t expect_fn[16] = {0,      s & d,  s & ~d,    s,         ~s & d,    d,          s ^ d,      s | d,
                                    ~(s | d), ~(s ^ d), ~d, s | ~d, ~s, ~s | d, ~(s & d), 0xFFFFFFFFu};
    Harness h;
    h.target(kW, kH);
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) h.set_pixel(x, y, d);
    // Logic op replaces blending even when blending is on.
    h.state({{e::LOGIC_OP::kOffset, e::LOGIC_OP::ENABLE.put(1) | e::LOGIC_OP::OP.put(static_cast<e::LogicOp>(op))},
             {e::BLEND::kOffset, e::BLEND::ENABLE.put(1)}});
    fill(h, s);
    EXPECT_EQ(h.pixel(0, 3), expect_fn[op]) << "op " << op;
  }
  // RGB565: the op works on the stored 16-bit word.
  Harness h;
  h.target(kW, kH, e::ColorFormat::RGB565);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) h.set_pixel(x, y, 0x1234);
  h.state({{e::LOGIC_OP::kOffset, e::LOGIC_OP::ENABLE.put(1) | e::LOGIC_OP::OP.put(e::LogicOp::XOR)}});
  fill(h, rgba(255, 0, 255, 255));
  EXPECT_EQ(h.pixel(1, 1), 0x1234u ^ 0xF81Fu);
}

TEST(FragmentOps, ColorMaskKeepsMaskedChannels) {
  for (uint32_t m = 0; m < 16; ++m) {
    Harness h;
    h.target(kW, kH);
    const uint32_t d = rgba(11, 22, 33, 44), s = rgba(101, 102, 103, 104);
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) h.set_pixel(x, y, d);
    h.state({{e::COLOR_MASK::kOffset, m}});
    fill(h, s);
    uint32_t expect = 0;
    for (uint32_t c = 0; c < 4; ++c) expect |= ((m >> c & 1) ? s : d) & (0xFFu << (8 * c));
    EXPECT_EQ(h.pixel(2, 2), expect) << "mask " << m;
  }
}

TEST(FragmentOps, ScissorLimitsFragmentsToItsRectangle) {
  Harness h;
  h.target(16, 16);
  h.state({{e::SCISSOR_CTRL::kOffset, 1},
           {e::SCISSOR_MIN::kOffset, e::SCISSOR_MIN::X.put(3) | e::SCISSOR_MIN::Y.put(5)},
           {e::SCISSOR_MAX::kOffset, e::SCISSOR_MAX::X.put(9) | e::SCISSOR_MAX::Y.put(7)}});
  h.draw(e::vb::kAttrColor, {V{0, 0, 0, 0xFF}, V{16, 0, 0, 0xFF}, V{0, 16, 0, 0xFF}, V{16, 0, 0, 0xFF},
                             V{16, 16, 0, 0xFF}, V{0, 16, 0, 0xFF}});
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x)
      EXPECT_EQ(h.pixel(x, y), (x >= 3 && x < 9 && y >= 5 && y < 7) ? 0xFFu : 0u) << x << "," << y;
  EXPECT_EQ(h.counter(e::Counter::FRAGMENTS), 12u);
}

TEST(FragmentOps, FogBlendsRgbTowardFogColorByTheFactor) {
  for (const double f : {0.0, 0.25, 0.5, 1.0}) {
    Harness h;
    h.target(kW, kH);
    h.state({{e::FOG::kOffset, 1}, {e::FOG_COLOR::kOffset, rgba(0, 100, 255, 7)}});
    fill(h, rgba(200, 0, 100, 50), 0.5, f);
    const uint32_t c[3] = {200, 0, 100}, fc[3] = {0, 100, 255};
    const uint32_t p = h.pixel(1, 1);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR((p >> (8 * k)) & 0xFF, f * c[k] + (1 - f) * fc[k], 0.51) << f;
    EXPECT_EQ(p >> 24, 50u) << "alpha is not fogged";
  }
}

TEST(FragmentOps, Rgb565RoundsToNearestAndDitherFollowsTheBayerMatrix) {
  const uint32_t v = 130;  // 130 * 31 / 255 = 15.8: rounds to 16; dithered between 15 and 16
  {
    Harness h;
    h.target(kW, kH, e::ColorFormat::RGB565);
    h.state({{e::COLOR_MASK::kOffset, e::COLOR_MASK::kReset & ~e::COLOR_MASK::DITHER.mask()}});
    fill(h, rgba(v, v, v, 255));
    const uint32_t r5 = (v * 31 + 127) / 255, g6 = (v * 63 + 127) / 255;
    EXPECT_EQ(h.pixel(0, 0), (r5 << 11) | (g6 << 5) | r5);
  }
  Harness h;
  h.target(kW, kH, e::ColorFormat::RGB565);
  h.state({{e::COLOR_MASK::kOffset, e::COLOR_MASK::kReset | e::COLOR_MASK::DITHER.put(1)}});
  fill(h, rgba(v, v, v, 255));
  const uint32_t bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  uint32_t sum = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const uint32_t t = bayer[y][x] * 16 + 8;
      const uint32_t r5 = (v * 31 + t) / 255, g6 = (v * 63 + t) / 255;
      EXPECT_EQ(h.pixel(x, y), (r5 << 11) | (g6 << 5) | r5) << x << "," << y;
      sum += r5;
    }
  // The 4x4 average approximates the exact 15.8 better than plain rounding.
  EXPECT_NEAR(sum / 16.0, v * 31 / 255.0, 0.25);
}

TEST(FragmentOps, ClearsHonourScissorColorMaskAndStencilWriteMask) {
  for (const bool rgb565 : {false, true}) {
    Harness h;
    h.target(8, 8, rgb565 ? e::ColorFormat::RGB565 : e::ColorFormat::RGBA8888, true, e::DepthFormat::Z24S8);
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 8; ++x) h.set_pixel(x, y, rgb565 ? 0x0841 : rgba(1, 2, 3, 4)), h.set_zword(x, y, 0x123456F0);
    h.w(e::SCISSOR_CTRL::kOffset, 1);
    h.w(e::SCISSOR_MIN::kOffset, e::SCISSOR_MIN::X.put(2) | e::SCISSOR_MIN::Y.put(1));
    h.w(e::SCISSOR_MAX::kOffset, e::SCISSOR_MAX::X.put(5) | e::SCISSOR_MAX::Y.put(4));
    h.w(e::COLOR_MASK::kOffset, 0b0101);  // R and B
    h.w(e::STENCIL::kOffset, (e::STENCIL::kReset & ~e::STENCIL::WRITEMASK.mask()) | e::STENCIL::WRITEMASK.put(0x0F));
    h.w(e::CLEAR_COLOR::kOffset, rgba(255, 255, 255, 255));
    h.w(e::CLEAR_DEPTH::kOffset, 0xABCDEF99u);
    h.w(e::CLEAR_STENCIL::kOffset, 0x0A);
    h.command(e::COMMAND::CLEAR_COLOR.put(1) | e::COMMAND::CLEAR_DEPTH.put(1) | e::COMMAND::CLEAR_STENCIL.put(1));
    EXPECT_TRUE(h.r(e::INT_STATUS::kOffset) & e::INT_STATUS::CMD_DONE.mask());
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 8; ++x) {
        const bool in = x >= 2 && x < 5 && y >= 1 && y < 4;
        const uint32_t color = rgb565 ? (in ? 0xF800u | 0x001Fu | 0x0040u : 0x0841u)
                                      : (in ? rgba(255, 2, 255, 4) : rgba(1, 2, 3, 4));
        EXPECT_EQ(h.pixel(x, y), color) << x << "," << y << " rgb565 " << rgb565;
        EXPECT_EQ(h.zword(x, y), in ? 0xABCDEF00u | 0xFA : 0x123456F0u) << x << "," << y;
      }
  }
}

TEST(FragmentOps, DepthClearHonoursTheDepthWriteMaskButStencilStillClears) {
  Harness h;
  h.target(4, 4, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z24S8);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) h.set_zword(x, y, 0x12345601);
  h.w(e::DEPTH::kOffset, e::DEPTH::WRITE.put(0));  // glDepthMask(GL_FALSE)
  h.w(e::CLEAR_DEPTH::kOffset, 0xFFFFFFFFu);
  h.w(e::CLEAR_STENCIL::kOffset, 0x7E);
  h.command(e::COMMAND::CLEAR_DEPTH.put(1) | e::COMMAND::CLEAR_STENCIL.put(1));
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(h.zword(x, y), 0x1234567Eu) << x << "," << y;
}

TEST(FragmentOps, FrameEndCountsFramesAndSetsFrameDone) {
  Harness h;
  h.target(4, 4);
  h.command(e::COMMAND::FRAME_END.put(1));
  h.command(e::COMMAND::FRAME_END.put(1));
  EXPECT_EQ(h.r(e::FRAME_COUNT::kOffset), 2u);
  EXPECT_TRUE(e::STATUS::FRAME_DONE.get(h.r(e::STATUS::kOffset)));
  EXPECT_TRUE(h.r(e::INT_STATUS::kOffset) & e::INT_STATUS::FRAME_DONE.mask());
  EXPECT_FALSE(e::STATUS::BUSY.get(h.r(e::STATUS::kOffset)));
}

}  // namespace
}  // namespace emdavid::test
