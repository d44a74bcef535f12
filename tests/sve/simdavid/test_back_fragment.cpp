// The per-fragment operations on single pixels: fog, alpha test, stencil,
// depth, blending, logic op, colour masks, 16-bit surfaces and clears.
#include <cmath>

#include "back_fixture.h"

namespace simdavid::testing {
namespace {

class Fragment : public Back {
 protected:
  Fragment() : Back(make_desc(4, 4)) {}
  void dot(const RasterState& s, std::array<double, 4> color, double z = 0.5) { rect(s, 0, 0, 1, 1, color, z); }
};

TEST_F(Fragment, FogModesBlendTowardsTheFogColourByTheSpecFactor) {
  struct Case {
    FogMode mode;
    double factor;
  };
  // Fog coordinate 2, density 0.5, start 1, end 5.
  for (const Case& c : {Case{FogMode::linear, 0.75}, Case{FogMode::exp, std::exp(-1.0)}, Case{FogMode::exp2, std::exp(-1.0)}}) {
    RasterState s;
    s.fog = FogState{true, c.mode, 0.5, 1, 5, {0, 1, 0, 1}};
    DrawTexRect r;
    r.width = r.height = 1;
    r.color = {1, 0, 0, 0.3};
    r.fog = 2;
    raster.draw_tex(s, r);
    const auto p = pixel_float(0, 0);
    EXPECT_NEAR(p[0], c.factor, 1e-6);
    EXPECT_NEAR(p[1], 1 - c.factor, 1e-6);
    EXPECT_NEAR(p[3], 0.3, 1e-6);  // fog leaves alpha
  }
}

TEST_F(Fragment, AlphaTestComparesWithTheReference) {
  RasterState s;
  s.alpha_test = true;
  s.alpha_ref = 0.5;
  const std::pair<Compare, std::array<bool, 3>> cases[] = {  // alpha 0.25, 0.5, 0.75
      {Compare::never, {false, false, false}},  {Compare::less, {true, false, false}},
      {Compare::equal, {false, true, false}},   {Compare::lequal, {true, true, false}},
      {Compare::greater, {false, false, true}}, {Compare::notequal, {true, false, true}},
      {Compare::gequal, {false, true, true}},   {Compare::always, {true, true, true}}};
  for (const auto& [func, pass] : cases)
    for (int k = 0; k < 3; ++k) {
      clear_color({0, 0, 0, 0});
      s.alpha_func = func;
      dot(s, {1, 1, 1, 0.25 * (k + 1)});
      EXPECT_EQ(pixel(0, 0)[0] == 255, pass[k]) << static_cast<int>(func) << " alpha " << 0.25 * (k + 1);
    }
}

TEST_F(Fragment, DepthTestUsesTheQuantisedDepthAndHonoursTheMask) {
  clear_color({0, 0, 0, 0});  // depth 1
  RasterState s;
  s.depth_test = true;
  dot(s, {1, 0, 0, 1}, 0.5);
  dot(s, {0, 1, 0, 1}, 0.6);  // LESS fails against 0.5
  EXPECT_EQ(pixel(0, 0)[0], 255);
  // 0.5 and 0.5 + 2^-26 are the same 24-bit depth: EQUAL passes.
  s.depth_func = Compare::equal;
  dot(s, {0, 0, 1, 1}, 0.5 + std::ldexp(1.0, -26));
  EXPECT_EQ(pixel(0, 0)[2], 255);
  s.depth_func = Compare::always;
  s.depth_write = false;
  dot(s, {0, 1, 0, 1}, 0.9);
  s.depth_func = Compare::less;
  dot(s, {1, 1, 1, 1}, 0.7);  // depth is still 0.5
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(counts.fragments, 5u);
  EXPECT_EQ(counts.fragments_depth_passed, 3u);
  EXPECT_EQ(counts.fragments_passed, 3u);
  EXPECT_EQ(counts.z_reads, 5u);
  EXPECT_EQ(counts.z_writes, 1u);  // the first dot; EQUAL rewrites the same word
}

TEST_F(Fragment, StencilOpsForFailZfailAndZpass) {
  clear_color({0, 0, 0, 0});
  RasterState s;
  s.stencil.enabled = true;
  s.stencil.func = Compare::always;
  s.stencil.ref = 5;
  s.stencil.zpass = StencilOp::replace;
  dot(s, {1, 1, 1, 1});  // stencil 5
  s.stencil.func = Compare::equal;
  s.stencil.zpass = StencilOp::incr;
  dot(s, {1, 1, 1, 1});  // 6
  s.stencil.func = Compare::less;  // ref 5 < 6 passes
  s.stencil.ref = 5;
  s.depth_test = true;
  s.depth_func = Compare::never;
  s.stencil.zfail = StencilOp::invert;
  dot(s, {1, 1, 1, 1});  // zfail: ~6 & 0xFF = 249
  s.depth_test = false;
  s.stencil.func = Compare::equal;
  s.stencil.ref = 249;
  s.stencil.write_mask = 0x0F;
  s.stencil.zpass = StencilOp::zero;
  dot(s, {0, 0, 1, 1});  // 249 & 0xF0 = 240
  s.stencil.write_mask = 0xFF;
  s.stencil.ref = 240;
  s.stencil.fail = StencilOp::decr;
  s.stencil.func = Compare::notequal;
  dot(s, {1, 0, 0, 1});  // fails: 239, colour stays blue
  s.stencil.func = Compare::equal;
  s.stencil.ref = 239;
  s.stencil.value_mask = 0xF0;  // 239 & F0 = 224 vs 239 & F0 = 224: passes
  s.stencil.zpass = StencilOp::keep;
  dot(s, {0, 1, 0, 1});
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(counts.fragments_stencil_passed, 5u);
}

TEST_F(Fragment, StencilIncrementClampsAndWrapVariantsWrap) {
  clear_color({0, 0, 0, 0});
  RasterState s;
  s.stencil.enabled = true;
  s.stencil.zpass = StencilOp::decr;
  dot(s, {1, 1, 1, 1});  // 0 stays 0
  s.stencil.zpass = StencilOp::decr_wrap;
  dot(s, {1, 1, 1, 1});  // 255
  s.stencil.func = Compare::equal;
  s.stencil.ref = 255;
  s.stencil.zpass = StencilOp::incr;
  dot(s, {1, 1, 1, 1});  // stays 255
  s.stencil.zpass = StencilOp::incr_wrap;
  dot(s, {1, 1, 1, 1});  // 0
  clear_color({0, 0, 0, 0});  // the stencil test is off for clears: 0
  s.stencil.ref = 0;
  s.stencil.zpass = StencilOp::keep;
  dot(s, {0, 0, 1, 1});
  EXPECT_EQ(pixel(0, 0)[2], 255);
  EXPECT_EQ(counts.fragments_stencil_passed, 5u);
}

TEST_F(Fragment, BlendFactorsAndEquations) {
  struct Case {
    BlendFactor src, dst;
    BlendEquation eq;
    std::array<double, 4> want;
  };
  // Source (0.8, 0.4, 0.2, 0.6) over destination (0.2, 0.6, 1.0, 0.5).
  const Case cases[] = {
      {BlendFactor::src_alpha, BlendFactor::one_minus_src_alpha, BlendEquation::add,
       {0.8 * 0.6 + 0.2 * 0.4, 0.4 * 0.6 + 0.6 * 0.4, 0.2 * 0.6 + 1.0 * 0.4, 0.6 * 0.6 + 0.5 * 0.4}},
      {BlendFactor::one, BlendFactor::one, BlendEquation::add, {1, 1, 1, 1}},
      {BlendFactor::dst_color, BlendFactor::zero, BlendEquation::add, {0.16, 0.24, 0.2, 0.3}},
      {BlendFactor::one_minus_dst_color, BlendFactor::src_color, BlendEquation::add,
       {0.8 * 0.8 + 0.2 * 0.8, 0.4 * 0.4 + 0.6 * 0.4, 0.2 * 0 + 1.0 * 0.2, 0.6 * 0.5 + 0.5 * 0.6}},
      {BlendFactor::dst_alpha, BlendFactor::one_minus_dst_alpha, BlendEquation::add,
       {0.8 * 0.5 + 0.2 * 0.5, 0.4 * 0.5 + 0.6 * 0.5, 0.2 * 0.5 + 0.5, 0.6 * 0.5 + 0.25}},
      {BlendFactor::src_alpha_saturate, BlendFactor::one_minus_src_color, BlendEquation::add,
       {0.8 * 0.5 + 0.2 * 0.2, 0.4 * 0.5 + 0.6 * 0.6, 0.2 * 0.5 + 0.8, 0.6 + 0.5 * 0.4}},
      {BlendFactor::one, BlendFactor::one, BlendEquation::subtract, {0.6, 0, 0, 0.1}},
      {BlendFactor::one, BlendFactor::one, BlendEquation::reverse_subtract, {0, 0.2, 0.8, 0}},
  };
  for (const Case& c : cases) {
    clear_color({0.2, 0.6, 1.0, 0.5});
    RasterState s;
    s.blend = BlendState{true, c.src, c.dst, c.src, c.dst, c.eq, c.eq};
    dot(s, {0.8, 0.4, 0.2, 0.6});
    const auto p = pixel_float(0, 0);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(p[k], c.want[k], 1e-6) << static_cast<int>(c.src) << "/" << static_cast<int>(c.dst) << " ch " << k;
  }
  EXPECT_EQ(counts.blends, std::size(cases));
}

TEST_F(Fragment, BlendingReadsTheRoundedWordWhileTheFloatBufferKeepsItsOwn) {
  clear_color({0.3, 0, 0, 1});  // 76.5 -> 77 in the word
  RasterState s;
  s.blend = BlendState{true, BlendFactor::zero, BlendFactor::one, BlendFactor::zero, BlendFactor::one,
                       BlendEquation::add, BlendEquation::add};
  dot(s, {1, 1, 1, 1});
  EXPECT_EQ(pixel(0, 0)[0], 77);
  EXPECT_NEAR(pixel_float(0, 0)[0], 0.3, 1e-7);
}

TEST_F(Fragment, LogicOpsActOnTheStoredWord) {
  const std::pair<LogicOp, uint8_t> cases[] = {  // source 0xCC (0.8), destination 0xAA
      {LogicOp::clear, 0x00},        {LogicOp::and_, 0x88},          {LogicOp::and_reverse, 0x44},
      {LogicOp::copy, 0xCC},         {LogicOp::and_inverted, 0x22},  {LogicOp::noop, 0xAA},
      {LogicOp::xor_, 0x66},         {LogicOp::or_, 0xEE},           {LogicOp::nor, 0x11},
      {LogicOp::equiv, 0x99},        {LogicOp::invert, 0x55},        {LogicOp::or_reverse, 0xDD},
      {LogicOp::copy_inverted, 0x33}, {LogicOp::or_inverted, 0xBB},  {LogicOp::nand, 0x77},
      {LogicOp::set, 0xFF}};
  for (const auto& [op, want] : cases) {
    clear_color({0xAA / 255.0, 0, 0, 1});
    RasterState s;
    s.logic_op = true;
    s.logic_op_mode = op;
    s.blend.enabled = true;  // the logic op replaces blending
    dot(s, {0xCC / 255.0, 0, 0, 1});
    EXPECT_EQ(pixel(0, 0)[0], want) << static_cast<int>(op);
  }
  EXPECT_EQ(counts.logic_ops, 16u);
  EXPECT_EQ(counts.blends, 0u);
}

TEST_F(Fragment, ColourMaskKeepsMaskedChannelsInDrawsAndClears) {
  clear_color({0.2, 0.4, 0.6, 0.8});
  RasterState s;
  s.color_write = {true, false, true, false};
  dot(s, {1, 1, 1, 1});
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{255, 102, 255, 204}));
  ClearRequest r;
  r.color = true;
  r.color_value = {0, 0, 0, 0};
  raster.clear(s, r);
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{0, 102, 0, 204}));
}

class Rgb565 : public Back {
 protected:
  static SurfaceDesc desc() {
    SurfaceDesc d = make_desc(2, 2);
    d.red = 5;
    d.green = 6;
    d.blue = 5;
    d.alpha = 0;
    d.depth = 16;
    d.stencil = 0;
    return d;
  }
  Rgb565() : Back(desc()) {}
};

TEST_F(Rgb565, ColourRoundsToTheBufferBitsAndAlphaReadsOne) {
  rect(RasterState{}, 0, 0, 1, 1, {0.5, 0.5, 0.1, 0.2});
  // 0.5 * 31 = 15.5 -> 16 -> 16 * 255 / 31 = 131.6 -> 132; 0.5 * 63 -> 32 -> 129.5 -> 130; 0.1 * 31 = 3.1 -> 3 -> 25
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{132, 130, 25, 255}));
  const auto f = pixel_float(0, 0);
  EXPECT_FLOAT_EQ(f[0], 0.5f);
  EXPECT_FLOAT_EQ(f[3], 1.0f);
}

TEST(Surfaces, UnsupportedFormatsAreRejectedWithTheirSize) {
  OpCounts counts;
  Rasterizer r(1 << 20, "", &counts);
  SurfaceDesc d;
  d.width = 8;
  d.height = 8;
  d.red = 10;
  EXPECT_THROW(r.create_surface(d), std::invalid_argument);
  d.red = 8;
  d.depth = 32;
  d.stencil = 8;
  EXPECT_THROW(r.create_surface(d), std::invalid_argument);
  d.depth = 24;
  d.width = 1024;
  d.height = 1024;  // 8 MiB of buffers in 1 MiB
  EXPECT_THROW(r.create_surface(d), std::length_error);
}

}  // namespace
}  // namespace simdavid::testing
