// The per-fragment operations on single pixels: fog, alpha test, stencil,
// depth, blending, logic op, colour masks, 16-bit surfaces and clears; and
// that the float colour buffer beside the words is optional (float_colour).
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

// Every per-fragment path that writes a colour word, with blending (which
// reads the float destination for the float buffer and the word for the
// word), a logic op, a colour mask, masked and full clears, and a second
// surface on the first's colour buffer (its float buffer seeded from the words).
void draw_scene(Rasterizer& r, const SurfaceDesc& d) {
  const BackSurfaceId own = r.create_surface(d);
  r.bind_surface(own);
  ClearRequest clear;
  clear.color = clear.depth = clear.stencil = true;
  clear.color_value = {0.3, 0.55, 0.7, 0.45};
  r.clear(RasterState{}, clear);
  RasterState over;
  over.blend = BlendState{true,
                          BlendFactor::src_alpha,
                          BlendFactor::one_minus_src_alpha,
                          BlendFactor::src_alpha,
                          BlendFactor::one_minus_src_alpha,
                          BlendEquation::add,
                          BlendEquation::add};
  const auto rect = [&](const RasterState& s, double x, double y, double size, std::array<double, 4> color) {
    DrawTexRect t;
    t.x = x;
    t.y = y;
    t.width = t.height = size;
    t.color = color;
    r.draw_tex(s, t);
  };
  for (int k = 0; k < 5; ++k) rect(over, k, k, 6, {0.1 + 0.15 * k, 0.9 - 0.1 * k, 0.33, 0.37});
  RasterState depth = over;
  depth.depth_test = true;
  r.triangle(depth, vertex(0, 0, 0.2, {1, 0, 0, 0.5}), vertex(8, 1, 0.4, {0, 1, 0, 0.3}),
             vertex(3, 8, 0.6, {0, 0, 1, 0.7}));
  RasterState logic;
  logic.logic_op = true;
  logic.logic_op_mode = LogicOp::xor_;
  rect(logic, 2, 2, 3, {0.8, 0.2, 0.6, 0.4});
  RasterState masked = over;
  masked.color_write = {true, false, true, false};
  rect(masked, 1, 4, 4, {0.9, 0.9, 0.1, 0.6});
  masked.scissor_test = true;
  masked.scissor_width = masked.scissor_height = 3;
  ClearRequest partial;
  partial.color = true;
  partial.color_value = {0.9, 0.1, 0.5, 0.2};
  r.clear(masked, partial);
  SurfaceDesc colour_only = d;
  colour_only.depth = colour_only.stencil = 0;
  SurfaceBuffers on_own;
  on_own.color_external = true;
  on_own.color_addr = r.color_address(own);
  r.bind_surface(r.create_surface(colour_only, on_own));
  rect(over, 3, 0, 5, {0.2, 0.4, 0.95, 0.61});
}

struct Rendered {
  std::vector<uint8_t> rgba8;
  std::vector<float> rgba_float;  // empty without the float buffer
  OpCounts counts;
  std::string color_din, depth_din;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Rendered render(const SurfaceDesc& d, bool float_colour, const std::string& name) {
  Rendered out;
  const std::string din = ::testing::TempDir() + "float_colour_" + name + (float_colour ? "_on" : "_off");
  {
    Rasterizer r(1 << 20, din, &out.counts, float_colour);
    draw_scene(r, d);
    const auto w = static_cast<int32_t>(d.width), h = static_cast<int32_t>(d.height);
    out.rgba8.resize(size_t{d.width} * d.height * 4);
    r.read_pixels(0, 0, w, h, out.rgba8.data());
    EXPECT_EQ(r.has_float_colour(), float_colour);
    if (float_colour) {
      out.rgba_float.resize(out.rgba8.size());
      r.read_pixels_float(0, 0, w, h, out.rgba_float.data());
    }
  }  // the traces are flushed
  out.color_din = slurp(din + ".color.din");
  out.depth_din = slurp(din + ".depth.din");
  return out;
}

TEST(FloatColour, WithoutTheFloatBufferWordsMemoryTracesAndCountsAreTheSame) {
  const std::pair<const char*, std::array<uint8_t, 4>> formats[] = {
      {"8888", {8, 8, 8, 8}}, {"565", {5, 6, 5, 0}}, {"4444", {4, 4, 4, 4}}, {"5551", {5, 5, 5, 1}}};
  for (const auto& [name, bits] : formats) {
    SurfaceDesc d;
    d.width = d.height = 10;
    d.red = bits[0];
    d.green = bits[1];
    d.blue = bits[2];
    d.alpha = bits[3];
    const Rendered with = render(d, true, name), without = render(d, false, name);
    EXPECT_EQ(with.rgba8, without.rgba8) << name;
    for (const CountField& f : count_fields())
      EXPECT_EQ(with.counts.*f.member, without.counts.*f.member) << name << " " << f.name;
    EXPECT_GT(with.counts.blends, 0u);
    EXPECT_GT(with.color_din.size(), 0u);
    EXPECT_EQ(with.color_din, without.color_din) << name;
    EXPECT_EQ(with.depth_din, without.depth_din) << name;
    // The float buffer did hold unrounded values (the blends read another
    // destination there than the words').
    size_t unrounded = 0;
    for (size_t i = 0; i < with.rgba8.size(); ++i)
      unrounded += std::abs(with.rgba_float[i] - with.rgba8[i] / 255.0f) > 1e-4f;
    EXPECT_GT(unrounded, 0u) << name;
  }
}

TEST(FloatColour, ReadingFloatPixelsWithoutTheBufferIsAnErrorNamingTheOption) {
  OpCounts counts;
  Rasterizer r(1 << 20, "", &counts, false);
  SurfaceDesc d;
  d.width = d.height = 2;
  r.bind_surface(r.create_surface(d));
  std::array<float, 4> p{};
  try {
    r.read_pixels_float(0, 0, 1, 1, p.data());
    FAIL() << "read_pixels_float without a float colour buffer returned";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("float_colour"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simdavid::testing
