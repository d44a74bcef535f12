// Texture storage, wrapping, filtering, lambda and mipmap selection, texel
// counts and the texture environments against hand-computed values.
#include <cmath>

#include "back_fixture.h"
#include "texenv.h"
#include "texture.h"

namespace simdavid::testing {
namespace {

TEST(TextureMath, WrapModesMapTexelIndices) {
  EXPECT_EQ(wrap_index(Wrap::repeat, -1, 4), 3);
  EXPECT_EQ(wrap_index(Wrap::repeat, 9, 4), 1);
  EXPECT_EQ(wrap_index(Wrap::clamp_to_edge, -3, 4), 0);
  EXPECT_EQ(wrap_index(Wrap::clamp_to_edge, 7, 4), 3);
  // MIRRORED_REPEAT: 0 1 2 3 | 3 2 1 0 | 0 1 ...; -1 -> 0, -5 -> 3.
  EXPECT_EQ(wrap_index(Wrap::mirrored_repeat, 4, 4), 3);
  EXPECT_EQ(wrap_index(Wrap::mirrored_repeat, 7, 4), 0);
  EXPECT_EQ(wrap_index(Wrap::mirrored_repeat, 8, 4), 0);
  EXPECT_EQ(wrap_index(Wrap::mirrored_repeat, -1, 4), 0);
  EXPECT_EQ(wrap_index(Wrap::mirrored_repeat, -5, 4), 3);
}

TEST(TextureMath, LambdaIsLog2OfTheLargerDerivativeLengthInTexels) {
  // 64 texels, 1/32 of the texture per pixel in x: 2 texels per pixel.
  EXPECT_DOUBLE_EQ(texture_lambda(64, 64, 1.0 / 32, 0, 0, 1.0 / 128), 1.0);
  // Diagonal: |(3, 4)| texels = 5 per pixel.
  EXPECT_DOUBLE_EQ(texture_lambda(64, 64, 3.0 / 64, 4.0 / 64, 0, 0), std::log2(5.0));
  EXPECT_EQ(texture_lambda(64, 64, 0, 0, 0, 0), -INFINITY);
}

class Texturing : public Back {
 protected:
  // A texture whose level l is the solid grey 10 * (l + 1) (chain down to 1x1).
  TextureId graded(int size) {
    const TextureId id = raster.texture_create();
    for (int l = 0; (size >> l) > 0; ++l) {
      const int n = size >> l;
      std::vector<uint8_t> texels(static_cast<size_t>(n) * n * 4, static_cast<uint8_t>(10 * (l + 1)));
      raster.texture_image(id, 0, l, n, n, BaseFormat::rgba, texels.data());
    }
    return id;
  }
  RasterState textured(TextureId id, Filter min, Filter mag) {
    RasterState s;
    s.units[0].enabled = true;
    s.units[0].texture = id;
    s.units[0].min_filter = min;
    s.units[0].mag_filter = mag;
    s.units[0].env.mode = EnvMode::replace;
    return s;
  }
  // A draw-texture rectangle of 4x4 pixels showing `texels` x `texels` of unit 0.
  void minified(const RasterState& s, double texels_per_pixel) {
    DrawTexRect r;
    r.x = 0;
    r.y = 0;
    r.width = 4;
    r.height = 4;
    r.z = 0.5;
    r.st[0] = {0, 0, texels_per_pixel * 4 / 16, texels_per_pixel * 4 / 16};
    raster.draw_tex(s, r);
  }
};

TEST_F(Texturing, MipmapNearestPicksCeilOfLambdaPlusHalfMinusOne) {
  const TextureId id = graded(16);
  minified(textured(id, Filter::nearest_mipmap_nearest, Filter::nearest), 2);  // lambda 1 -> level 1
  EXPECT_EQ(pixel(1, 1)[0], 20);
  minified(textured(id, Filter::nearest_mipmap_nearest, Filter::nearest), std::exp2(1.6));  // -> level 2
  EXPECT_EQ(pixel(1, 1)[0], 30);
}

TEST_F(Texturing, TrilinearBlendsTheTwoLevelsAroundLambdaAndFetchesEightTexels) {
  const TextureId id = graded(16);
  minified(textured(id, Filter::linear_mipmap_linear, Filter::linear), std::exp2(1.25));  // levels 1 and 2, 1/4
  EXPECT_NEAR(pixel_float(1, 1)[0], (0.75 * 20 + 0.25 * 30) / 255.0, 1e-6);
  EXPECT_EQ(counts.texels, 16u * 8);
}

TEST_F(Texturing, LambdaPastTheLastLevelUsesItAlone) {
  const TextureId id = graded(4);  // levels 0..2
  minified(textured(id, Filter::nearest_mipmap_linear, Filter::nearest), 64);  // lambda 4 > 2
  EXPECT_EQ(pixel(0, 0)[0], 30);
  EXPECT_EQ(counts.texels, 16u);
}

TEST_F(Texturing, MagnificationSwitchIsOneHalfForLinearMagWithNearestMipmaps) {
  const TextureId id = graded(16);
  // lambda 0.4: c = 1/2 -> still magnified (level 0 with LINEAR, 4 texels).
  minified(textured(id, Filter::nearest_mipmap_nearest, Filter::linear), std::exp2(0.4));
  EXPECT_EQ(pixel(0, 0)[0], 10);
  EXPECT_EQ(counts.texels, 16u * 4);
}

TEST_F(Texturing, BilinearWeightsFollowTheTexelCentres) {
  // 2x1 texture, black and white; magnified 8x over 16 pixels.
  const TextureId id = raster.texture_create();
  const uint8_t texels[8] = {0, 0, 0, 255, 255, 255, 255, 255};
  raster.texture_image(id, 0, 0, 2, 1, BaseFormat::rgba, texels);
  RasterState s = textured(id, Filter::linear, Filter::linear);
  s.units[0].wrap_s = s.units[0].wrap_t = Wrap::clamp_to_edge;
  DrawTexRect r;
  r.width = 16;
  r.height = 1;
  r.st[0] = {0, 0, 1, 1};
  raster.draw_tex(s, r);
  // Pixel i: s = (i + 1/2) / 16, u = 2 s - 1/2; white weight = clamp(u, 0, 1)
  for (int i = 0; i < 16; ++i) {
    const double u = 2 * (i + 0.5) / 16 - 0.5;
    EXPECT_NEAR(pixel_float(i, 0)[0], std::clamp(u, 0.0, 1.0), 1e-6) << i;
  }
  EXPECT_EQ(counts.texels, 16u * 4);
}

TEST_F(Texturing, IncompleteTextureDisablesTheUnit) {
  const TextureId id = raster.texture_create();
  std::vector<uint8_t> texels(8 * 8 * 4, 0);
  raster.texture_image(id, 0, 0, 8, 8, BaseFormat::rgb, texels.data());
  EXPECT_FALSE(raster.texture_complete(id, Filter::linear_mipmap_linear));
  EXPECT_TRUE(raster.texture_complete(id, Filter::linear));
  rect(textured(id, Filter::linear_mipmap_linear, Filter::linear), 0, 0, 2, 2, {0.2, 0.4, 0.6, 1});
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{51, 102, 153, 255}));
  EXPECT_EQ(counts.texels, 0u);
  raster.texture_generate_mipmap(id);
  EXPECT_TRUE(raster.texture_complete(id, Filter::linear_mipmap_linear));
  EXPECT_NE(raster.texture_level_address(id, 0, 3), 0u);
}

TEST_F(Texturing, CubeMapSelectsTheFaceOfTheMajorAxis) {
  const TextureId id = raster.texture_create();
  for (int face = 0; face < 6; ++face) {
    std::vector<uint8_t> texels(2 * 2 * 4, static_cast<uint8_t>(40 * face + 5));
    raster.texture_image(id, face, 0, 2, 2, BaseFormat::rgba, texels.data());
  }
  ASSERT_TRUE(raster.texture_is_cube(id));
  RasterState s = textured(id, Filter::nearest, Filter::nearest);
  const std::array<std::array<double, 3>, 6> dirs{{{1, 0.2, 0.1}, {-1, 0.3, 0}, {0.1, 1, 0.2}, {0, -1, 0.5}, {0.2, 0.1, 1}, {0, 0, -1}}};
  for (int face = 0; face < 6; ++face) {
    Vertex v = vertex(face + 0.5, 0.5);
    v.tex[0] = {dirs[face][0], dirs[face][1], dirs[face][2], 1};
    raster.point(s, v);
    EXPECT_EQ(pixel(face, 0)[0], 40 * face + 5) << face;
  }
}

TEST_F(Texturing, ProjectiveCoordinatesAreDividedPerFragment) {
  // (s, t, q) = (q/2, q/2, q): s/q = 1/2 whatever q does across the triangle.
  const TextureId id = raster.texture_create();
  const uint8_t texels[16] = {0, 0, 0, 255, 100, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255};
  raster.texture_image(id, 0, 0, 2, 2, BaseFormat::rgba, texels);
  RasterState s = textured(id, Filter::nearest, Filter::nearest);
  Vertex v[3] = {vertex(0, 0), vertex(16, 0), vertex(0, 16)};
  const double q[3] = {1, 3, 7};
  for (int k = 0; k < 3; ++k) v[k].tex[0] = {0.75 * q[k], 0.25 * q[k], 0, q[k]};
  raster.triangle(s, v[0], v[1], v[2]);
  EXPECT_EQ(pixel(2, 2)[0], 100);
  EXPECT_EQ(pixel(10, 3)[0], 100);
}

// Texture environments on one fragment: primary (0.8, 0.6, 0.4, 0.5),
// texel (0.5, 0.25, 1, 0.5), env colour (0.1, 0.2, 0.3, 0.4).
constexpr Rgba kPrimary{0.8, 0.6, 0.4, 0.5}, kTexel{0.5, 0.25, 1, 0.5};

Rgba env(EnvMode mode, BaseFormat f) {
  TexEnv e;
  e.mode = mode;
  e.color = {0.1, 0.2, 0.3, 0.4};
  return apply_env(e, f, kPrimary, kPrimary, kTexel, {kTexel, kTexel});
}

void expect_rgba(const Rgba& got, const Rgba& want) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-12) << "channel " << c;
}

TEST(TexEnv, FixedModesFollowTheBaseFormatTables) {
  expect_rgba(env(EnvMode::replace, BaseFormat::rgba), kTexel);
  expect_rgba(env(EnvMode::replace, BaseFormat::rgb), {0.5, 0.25, 1, 0.5});
  expect_rgba(env(EnvMode::replace, BaseFormat::alpha), {0.8, 0.6, 0.4, 0.5});
  expect_rgba(env(EnvMode::modulate, BaseFormat::rgba), {0.4, 0.15, 0.4, 0.25});
  expect_rgba(env(EnvMode::modulate, BaseFormat::luminance), {0.4, 0.15, 0.4, 0.5});
  expect_rgba(env(EnvMode::modulate, BaseFormat::alpha), {0.8, 0.6, 0.4, 0.25});
  expect_rgba(env(EnvMode::decal, BaseFormat::rgba), {0.65, 0.425, 0.7, 0.5});
  expect_rgba(env(EnvMode::decal, BaseFormat::rgb), {0.5, 0.25, 1, 0.5});
  expect_rgba(env(EnvMode::blend, BaseFormat::rgba), {0.45, 0.5, 0.3, 0.25});
  expect_rgba(env(EnvMode::blend, BaseFormat::luminance_alpha), {0.45, 0.5, 0.3, 0.25});
  expect_rgba(env(EnvMode::add, BaseFormat::rgba), {1, 0.85, 1, 0.25});
  expect_rgba(env(EnvMode::add, BaseFormat::rgb), {1, 0.85, 1, 0.5});
}

Rgba combine(CombineFunc rgb, CombineFunc alpha, double scale = 1) {
  TexEnv e;
  e.mode = EnvMode::combine;
  e.combine_rgb = rgb;
  e.combine_alpha = alpha;
  e.color = {0.1, 0.2, 0.3, 0.4};
  e.src_rgb = {CombineSource::texture, CombineSource::primary_color, CombineSource::constant};
  e.src_alpha = {CombineSource::texture, CombineSource::primary_color, CombineSource::constant};
  e.rgb_scale = scale;
  return apply_env(e, BaseFormat::rgba, kPrimary, kPrimary, kTexel, {kTexel, kTexel});
}

TEST(TexEnv, EveryCombineFunction) {
  expect_rgba(combine(CombineFunc::replace, CombineFunc::replace), kTexel);
  expect_rgba(combine(CombineFunc::modulate, CombineFunc::modulate), {0.4, 0.15, 0.4, 0.25});
  expect_rgba(combine(CombineFunc::add, CombineFunc::add), {1, 0.85, 1, 1});
  expect_rgba(combine(CombineFunc::add_signed, CombineFunc::add_signed), {0.8, 0.35, 0.9, 0.5});
  // a0 * a2 + a1 * (1 - a2) with operand 2 = constant's alpha 0.4 (SRC_ALPHA default).
  expect_rgba(combine(CombineFunc::interpolate, CombineFunc::interpolate),
              {0.5 * 0.4 + 0.8 * 0.6, 0.25 * 0.4 + 0.6 * 0.6, 1 * 0.4 + 0.4 * 0.6, 0.5 * 0.4 + 0.5 * 0.6});
  expect_rgba(combine(CombineFunc::subtract, CombineFunc::subtract), {0, 0, 0.6, 0});
  // 4 * ((0.5-.5)(.8-.5) + (.25-.5)(.6-.5) + (1-.5)(.4-.5)) = -0.3 -> 0; scaled
  // dot3 of other inputs below.
  expect_rgba(combine(CombineFunc::dot3_rgb, CombineFunc::replace), {0, 0, 0, 0.5});
  expect_rgba(combine(CombineFunc::modulate, CombineFunc::modulate, 2), {0.8, 0.3, 0.8, 0.25});
  expect_rgba(combine(CombineFunc::modulate, CombineFunc::modulate, 4), {1, 0.6, 1, 0.25});
}

TEST(TexEnv, Dot3RgbaWritesTheDotProductToAlphaAndOperandsComplement) {
  TexEnv e;
  e.mode = EnvMode::combine;
  e.combine_rgb = CombineFunc::dot3_rgba;
  e.src_rgb = {CombineSource::texture, CombineSource::texture, CombineSource::constant};
  e.operand_rgb = {CombineOperand::src_color, CombineOperand::one_minus_src_color, CombineOperand::src_alpha};
  // 4 * ((.5-.5)(.5-.5) + (.25-.5)(.75-.5) + (1-.5)(0-.5)) = 4 * (-0.0625 - 0.25) < 0 -> 0
  expect_rgba(apply_env(e, BaseFormat::rgba, kPrimary, kPrimary, kTexel, {kTexel, kTexel}), {0, 0, 0, 0});
  e.operand_rgb = {CombineOperand::src_color, CombineOperand::src_color, CombineOperand::src_alpha};
  // 4 * (0 + 0.0625 + 0.25) = 1.25 -> 1
  expect_rgba(apply_env(e, BaseFormat::rgba, kPrimary, kPrimary, kTexel, {kTexel, kTexel}), {1, 1, 1, 1});
  e.operand_alpha = {CombineOperand::one_minus_src_alpha, CombineOperand::src_alpha, CombineOperand::src_alpha};
  e.combine_rgb = CombineFunc::replace;
  e.combine_alpha = CombineFunc::replace;
  e.src_alpha = {CombineSource::previous, CombineSource::texture, CombineSource::constant};
  expect_rgba(apply_env(e, BaseFormat::rgba, kPrimary, {0, 0, 0, 0.2}, kTexel, {kTexel, kTexel}), {0.5, 0.25, 1, 0.8});
}

TEST_F(Texturing, CrossbarSourcesReadTheOtherUnitsTexel) {
  // Unit 0 holds red, unit 1 green; unit 0 REPLACEs with TEXTURE1's texel and
  // unit 1 adds TEXTURE0's: (1, 1, 0) although unit 1 never reads its own.
  const TextureId red = raster.texture_create(), green = raster.texture_create();
  const uint8_t r[4] = {255, 0, 0, 255}, g[4] = {0, 255, 0, 255};
  raster.texture_image(red, 0, 0, 1, 1, BaseFormat::rgba, r);
  raster.texture_image(green, 0, 0, 1, 1, BaseFormat::rgba, g);
  RasterState s = textured(red, Filter::nearest, Filter::nearest);
  s.units[1] = s.units[0];
  s.units[1].texture = green;
  for (auto& u : s.units) {
    u.env.mode = EnvMode::combine;
    u.env.combine_rgb = u.env.combine_alpha = CombineFunc::replace;
  }
  s.units[0].env.src_rgb[0] = CombineSource::texture1;
  s.units[1].env.combine_rgb = CombineFunc::add;
  s.units[1].env.src_rgb = {CombineSource::previous, CombineSource::texture0, CombineSource::constant};
  rect(s, 0, 0, 1, 1, {0, 0, 1, 1});
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{255, 255, 0, 255}));
}

TEST_F(Texturing, TwoUnitsChainPreviousThroughTheEnvironments) {
  const TextureId id = raster.texture_create();
  const uint8_t half[4] = {128, 128, 128, 255};
  raster.texture_image(id, 0, 0, 1, 1, BaseFormat::rgb, half);
  RasterState s = textured(id, Filter::nearest, Filter::nearest);
  s.units[0].env.mode = EnvMode::modulate;
  s.units[1] = s.units[0];
  rect(s, 0, 0, 1, 1, {1, 0.5, 0.25, 1});
  const auto p = pixel_float(0, 0);
  const double t = 128 / 255.0;
  EXPECT_NEAR(p[0], t * t, 1e-6);
  EXPECT_NEAR(p[1], 0.5 * t * t, 1e-6);
  EXPECT_EQ(counts.texels, 2u);
}

}  // namespace
}  // namespace simdavid::testing
