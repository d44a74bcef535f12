// Texture sampling: texel expansion per format, wrap modes far outside
// [0, 1], nearest/bilinear/mipmap filtering and level addresses, all against
// values worked out by hand (the comments show the arithmetic).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "cache.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/texture_layout.h"
#include "texture.h"
#include "timing.h"

namespace emdavid {
namespace {

using hw::emdavid::ErrorCode;
using hw::emdavid::TexFormat;
using hw::emdavid::TexMagFilter;
using hw::emdavid::TexMinFilter;
using hw::emdavid::TexWrap;

constexpr uint32_t kF = 16;               // coordinate fraction bits used by most tests
constexpr int64_t kOne = int64_t{1} << kF;

// Records every texel address the sampler reports.
struct RecordingSink {
  std::vector<uint32_t> addrs;
  void texel(uint32_t addr, uint32_t) { addrs.push_back(addr); }
};

struct TestTexture {
  std::vector<uint8_t> gmem = std::vector<uint8_t>(4096, 0);
  TextureState state;

  TestTexture(TexFormat f, uint32_t log2_w, uint32_t log2_h, uint32_t levels = 1, uint32_t base = 256) {
    namespace c = hw::emdavid::TEX_CTRL;
    namespace z = hw::emdavid::TEX_SIZE;
    state = TextureState::decode(c::ENABLE.put(1) | c::FORMAT.put(f) | c::LEVELS.put(levels),
                                 z::LOG2_W.put(log2_w) | z::LOG2_H.put(log2_h), base);
  }
  uint8_t* texel(uint32_t level, uint32_t x, uint32_t y) {
    const uint32_t lw = hw::emdavid::level_log2(state.log2_w, level);
    return &gmem[state.level_addr[level] + ((y << lw) + x) * hw::emdavid::texel_bytes(state.format)];
  }
  void filters(TexMinFilter min, TexMagFilter mag) {
    state.min_filter = min;
    state.mag_filter = mag;
  }
  void wrap(TexWrap w) { state.wrap_s = state.wrap_t = w; }
  Rgba8 sample(int64_t s, int64_t t, int32_t lod = 0, uint32_t f = kF) {
    EXPECT_EQ(validate_texture(state, static_cast<uint32_t>(gmem.size())), ErrorCode::NONE);
    return emdavid::sample(state, gmem.data(), s, t, f, lod, sink);
  }
  RecordingSink sink;
};

// A 1x1 texture holding `bytes`, sampled.
Rgba8 one_texel(TexFormat f, std::vector<uint8_t> bytes) {
  TestTexture tex(f, 0, 0);
  for (size_t i = 0; i < bytes.size(); ++i) tex.texel(0, 0, 0)[i] = bytes[i];
  tex.filters(TexMinFilter::NEAREST, TexMagFilter::NEAREST);
  return tex.sample(kOne / 2, kOne / 2);
}

TEST(TextureFormats, EachFormatExpandsAsGlDoes) {
  EXPECT_EQ(one_texel(TexFormat::RGBA8888, {1, 2, 3, 4}), (Rgba8{1, 2, 3, 4}));
  EXPECT_EQ(one_texel(TexFormat::RGB888, {1, 2, 3}), (Rgba8{1, 2, 3, 255}));
  // 0xB5A3 = R 10110, G 101101, B 00011 -> 10110101, 10110110, 00011000
  EXPECT_EQ(one_texel(TexFormat::RGB565, {0xA3, 0xB5}), (Rgba8{181, 182, 24, 255}));
  // 0x1A2F = R 1, G 10, B 2, A 15 -> times 17
  EXPECT_EQ(one_texel(TexFormat::RGBA4444, {0x2F, 0x1A}), (Rgba8{17, 170, 34, 255}));
  // 0xF821 = R 11111, G 00000, B 10000, A 1 -> 255, 0, 10000100, 255
  EXPECT_EQ(one_texel(TexFormat::RGBA5551, {0x21, 0xF8}), (Rgba8{255, 0, 132, 255}));
  EXPECT_EQ(one_texel(TexFormat::RGBA5551, {0x20, 0xF8}), (Rgba8{255, 0, 132, 0}));
  EXPECT_EQ(one_texel(TexFormat::L8, {0x5A}), (Rgba8{90, 90, 90, 255}));
  EXPECT_EQ(one_texel(TexFormat::A8, {0x5A}), (Rgba8{0, 0, 0, 90}));
  EXPECT_EQ(one_texel(TexFormat::LA88, {0x40, 0xC0}), (Rgba8{64, 64, 64, 192}));
}

TEST(TextureFormats, FullScaleChannelsExpandToFullScale) {
  EXPECT_EQ(one_texel(TexFormat::RGB565, {0xFF, 0xFF}), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(one_texel(TexFormat::RGBA4444, {0xFF, 0xFF}), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(one_texel(TexFormat::RGB565, {0x00, 0x00}), (Rgba8{0, 0, 0, 255}));
}

TEST(TextureState, DecodesTheRegisterFieldsAndLevelAddresses) {
  namespace c = hw::emdavid::TEX_CTRL;
  const uint32_t ctrl = c::FORMAT.put(TexFormat::RGB888) | c::WRAP_T.put(TexWrap::CLAMP_TO_EDGE) |
                        c::MIN_FILTER.put(TexMinFilter::LINEAR_MIPMAP_LINEAR) |
                        c::MAG_FILTER.put(TexMagFilter::NEAREST) | c::LEVELS.put(4);
  const TextureState ts = TextureState::decode(ctrl, 0x23, 0x1000);
  EXPECT_EQ(ts.format, TexFormat::RGB888);
  EXPECT_EQ(ts.wrap_s, TexWrap::REPEAT);
  EXPECT_EQ(ts.wrap_t, TexWrap::CLAMP_TO_EDGE);
  EXPECT_EQ(ts.min_filter, TexMinFilter::LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(ts.mag_filter, TexMagFilter::NEAREST);
  EXPECT_EQ(ts.log2_w, 3u);
  EXPECT_EQ(ts.log2_h, 2u);
  EXPECT_EQ(ts.levels, 4u);
  // 8x4x3 = 96 bytes, 4x2x3 = 24 -> 32, 2x1x3 = 6 -> 16, then 1x1.
  EXPECT_EQ(ts.level_addr[0], 0x1000u);
  EXPECT_EQ(ts.level_addr[1], 0x1000u + 96);
  EXPECT_EQ(ts.level_addr[2], 0x1000u + 128);
  EXPECT_EQ(ts.level_addr[3], 0x1000u + 144);
  for (uint32_t l = 0; l < 4; ++l)
    EXPECT_EQ(ts.level_addr[l], 0x1000u + hw::emdavid::level_offset(TexFormat::RGB888, 3, 2, l));
}

TEST(TextureState, ResetRegistersDecodeToALevelZeroSafeTexture) {
  const TextureState ts = TextureState::decode(hw::emdavid::TEX_CTRL::kReset, hw::emdavid::TEX_SIZE::kReset, 0);
  EXPECT_EQ(ts.min_filter, TexMinFilter::NEAREST_MIPMAP_NEAREST);
  EXPECT_EQ(ts.mag_filter, TexMagFilter::LINEAR);
  EXPECT_EQ(ts.levels, 1u);
  EXPECT_EQ(validate_texture(ts, 4096), ErrorCode::NONE);
}

TEST(TextureState, ValidationRejectsBadConfigurationsAndRanges) {
  TestTexture tex(TexFormat::RGBA8888, 3, 2, 4, 256);  // 128 + 32 + 16 + 16 = 192 bytes
  TextureState ts = tex.state;
  EXPECT_EQ(validate_texture(ts, 256 + 192), ErrorCode::NONE);
  EXPECT_EQ(validate_texture(ts, 256 + 191), ErrorCode::TEX_ADDRESS_RANGE);
  ts.levels = 5;  // max(3, 2) + 1 = 4 levels exist
  EXPECT_EQ(validate_texture(ts, 1u << 20), ErrorCode::BAD_TEX_CONFIG);
  ts.levels = 0;
  EXPECT_EQ(validate_texture(ts, 1u << 20), ErrorCode::BAD_TEX_CONFIG);
  ts = tex.state;
  ts.log2_w = 12;
  EXPECT_EQ(validate_texture(ts, 1u << 30), ErrorCode::BAD_TEX_CONFIG);
  ts = tex.state;
  ts.min_filter = static_cast<TexMinFilter>(6);
  EXPECT_EQ(validate_texture(ts, 1u << 20), ErrorCode::BAD_TEX_CONFIG);
  ts = tex.state;
  ts.base = 264;  // not 16-byte aligned
  EXPECT_EQ(validate_texture(ts, 1u << 20), ErrorCode::BAD_TEX_CONFIG);
  ts = TestTexture(TexFormat::RGBA8888, 11, 11, 12, 0xFFFFFF00u).state;  // the end would wrap 32 bits
  EXPECT_EQ(validate_texture(ts, 0xFFFFFFFFu), ErrorCode::TEX_ADDRESS_RANGE);
}

// A 4x4 L8 texture whose texel (x, y) holds 16 * y + x.
TestTexture grid4x4() {
  TestTexture tex(TexFormat::L8, 2, 2);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) *tex.texel(0, x, y) = static_cast<uint8_t>(16 * y + x);
  tex.filters(TexMinFilter::NEAREST, TexMagFilter::NEAREST);
  return tex;
}

TEST(TextureSampling, NearestPicksTheTexelContainingTheCoordinate) {
  TestTexture tex = grid4x4();
  EXPECT_EQ(tex.sample(kOne / 2, 0).r, 2);              // u = 2.0 exactly: texel 2
  EXPECT_EQ(tex.sample(kOne / 2 - 1, 0).r, 1);          // just below
  EXPECT_EQ(tex.sample(3 * kOne / 8, 5 * kOne / 8).r, 16 * 2 + 1);  // u 1.5, v 2.5
  ASSERT_EQ(tex.sink.addrs.size(), 3u);
  EXPECT_EQ(tex.sink.addrs[2], 256u + 2 * 4 + 1);
}

TEST(TextureSampling, RepeatWrapsCoordinatesTenThousandTexturesAway) {
  TestTexture tex = grid4x4();
  const int64_t far = 10000 * kOne;
  EXPECT_EQ(tex.sample(far + 3 * kOne / 8, 0).r, 1);    // frac 0.375 -> u 1.5
  EXPECT_EQ(tex.sample(-far + 3 * kOne / 8, 0).r, 1);   // -9999.625 has frac 0.375 too
  EXPECT_EQ(tex.sample(-far - 3 * kOne / 8, 0).r, 2);   // -10000.375: frac 0.625 -> u 2.5
  EXPECT_EQ(tex.sample(0, -far - kOne / 8).r, 16 * 3);  // t frac 0.875 -> v 3.5
}

TEST(TextureSampling, ClampToEdgeHoldsTheEdgeTexelTenThousandTexturesAway) {
  TestTexture tex = grid4x4();
  tex.wrap(TexWrap::CLAMP_TO_EDGE);
  const int64_t far = 10000 * kOne + kOne / 3;
  EXPECT_EQ(tex.sample(far, far).r, 16 * 3 + 3);
  EXPECT_EQ(tex.sample(-far, -far).r, 0);
  EXPECT_EQ(tex.sample(-far, far).r, 16 * 3);
  tex.filters(TexMinFilter::LINEAR, TexMagFilter::LINEAR);
  EXPECT_EQ(tex.sample(far, far).r, 16 * 3 + 3);  // all four taps clamp to the corner
  EXPECT_EQ(tex.sample(-far, -far).r, 0);
}

TEST(TextureSampling, ExtremeCoordinatesNeitherOverflowNorLeaveTheTexture) {
  TestTexture tex = grid4x4();
  constexpr int64_t kMin = std::numeric_limits<int64_t>::min(), kMax = std::numeric_limits<int64_t>::max();
  for (TexWrap w : {TexWrap::REPEAT, TexWrap::CLAMP_TO_EDGE}) {
    tex.wrap(w);
    for (TexMagFilter mag : {TexMagFilter::NEAREST, TexMagFilter::LINEAR}) {
      tex.filters(TexMinFilter::NEAREST, mag);
      for (int64_t s : {kMin, kMax, kMin + 1, kMax - 1})
        for (uint32_t f : {8u, 16u, 24u, 32u}) tex.sample(s, ~s, 0, f);  // ~s = -s - 1 without overflow
    }
  }
  for (uint32_t a : tex.sink.addrs) {
    EXPECT_GE(a, 256u);
    EXPECT_LT(a, 256u + 16);
  }
  // REPEAT of INT64_MIN: fraction 0 -> texel 0; CLAMP of INT64_MAX: the last texel.
  tex.wrap(TexWrap::REPEAT);
  tex.filters(TexMinFilter::NEAREST, TexMagFilter::NEAREST);
  EXPECT_EQ(tex.sample(kMin, kMin).r, 0);
  tex.wrap(TexWrap::CLAMP_TO_EDGE);
  EXPECT_EQ(tex.sample(kMax, kMax).r, 16 * 3 + 3);
}

TEST(TextureSampling, WorksWithTwentyFourCoordinateFractionBitsFarOut) {
  TestTexture tex = grid4x4();
  const int64_t one = int64_t{1} << 24;
  EXPECT_EQ(tex.sample(10000 * one + 3 * one / 8, -10000 * one + 5 * one / 8, 0, 24).r, 16 * 2 + 1);
}

TEST(TextureSampling, BilinearWeightsTheFourNearestTexels) {
  TestTexture tex(TexFormat::RGBA8888, 1, 1);
  const uint8_t v[4] = {0, 100, 200, 40};  // (0,0), (1,0), (0,1), (1,1)
  for (uint32_t i = 0; i < 4; ++i) {
    uint8_t* p = tex.texel(0, i % 2, i / 2);
    p[0] = v[i];
    p[1] = static_cast<uint8_t>(255 - v[i]);
    p[2] = 77;
    p[3] = 255;
  }
  tex.filters(TexMinFilter::NEAREST, TexMagFilter::LINEAR);
  tex.wrap(TexWrap::CLAMP_TO_EDGE);
  // s 0.375 -> u - 1/2 = 0.25: i0 0, a = 64/256; t 0.625 -> v - 1/2 = 0.75: j0 0, b = 192/256.
  // weights 192*64, 64*64, 192*192, 64*192 (of 65536):
  // red (100*4096 + 200*36864 + 40*12288) / 65536 = 126.25 -> 126,
  // green (255*12288 + 155*4096 + 55*36864 + 215*12288) / 65536 = 128.75 -> 129.
  const Rgba8 c = tex.sample(3 * kOne / 8, 5 * kOne / 8);
  EXPECT_EQ(c, (Rgba8{126, 129, 77, 255}));
  EXPECT_EQ(tex.sink.addrs.size(), 4u);
}

TEST(TextureSampling, BilinearRepeatBlendsAcrossTheSeam) {
  TestTexture tex(TexFormat::L8, 1, 0);  // 2x1: 0, 200
  *tex.texel(0, 1, 0) = 200;
  tex.filters(TexMinFilter::NEAREST, TexMagFilter::LINEAR);
  EXPECT_EQ(tex.sample(kOne / 2, 0).r, 100);  // u - 1/2 = 0.5 between texel 0 and 1
  EXPECT_EQ(tex.sample(0, 0).r, 100);         // u - 1/2 = -0.5: texel 1 (wrapped) and texel 0
  EXPECT_EQ(tex.sample(kOne / 8, 0).r, 50);   // u - 1/2 = -0.25: x0 = texel 1, a = 0.75 toward texel 0
  tex.wrap(TexWrap::CLAMP_TO_EDGE);
  EXPECT_EQ(tex.sample(0, 0).r, 0);           // both taps clamp to texel 0
}

// 4x4 L8 with 3 levels; every texel of level l holds 10 * (l + 1).
TestTexture mip_pyramid() {
  TestTexture tex(TexFormat::L8, 2, 2, 3);
  for (uint32_t l = 0; l < 3; ++l) {
    const uint32_t n = 4u >> l;
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) *tex.texel(l, x, y) = static_cast<uint8_t>(10 * (l + 1));
  }
  return tex;
}

TEST(TextureMipmaps, NearestMipmapPicksLevelCeilLodPlusHalfMinusOne) {
  TestTexture tex = mip_pyramid();
  tex.filters(TexMinFilter::NEAREST_MIPMAP_NEAREST, TexMagFilter::NEAREST);
  const int32_t one = 1 << kLodFracBits;
  EXPECT_EQ(tex.sample(0, 0, -one).r, 10);           // magnification
  EXPECT_EQ(tex.sample(0, 0, 0).r, 10);              // c = 0: still magnification
  EXPECT_EQ(tex.sample(0, 0, one / 4).r, 10);
  EXPECT_EQ(tex.sample(0, 0, one / 2).r, 10);        // up to 1/2: level 0
  EXPECT_EQ(tex.sample(0, 0, one / 2 + 1).r, 20);
  EXPECT_EQ(tex.sample(0, 0, 3 * one / 2).r, 20);    // up to 3/2: level 1
  EXPECT_EQ(tex.sample(0, 0, 3 * one / 2 + 1).r, 30);
  EXPECT_EQ(tex.sample(0, 0, 40 * one).r, 30);       // past the last stored level
  tex.filters(TexMinFilter::LINEAR_MIPMAP_NEAREST, TexMagFilter::NEAREST);
  EXPECT_EQ(tex.sample(0, 0, one).r, 20);
}

TEST(TextureMipmaps, MipmapLinearBlendsNeighbouringLevelsByTheLodFraction) {
  TestTexture tex = mip_pyramid();
  const int32_t one = 1 << kLodFracBits;
  tex.filters(TexMinFilter::LINEAR_MIPMAP_LINEAR, TexMagFilter::NEAREST);
  EXPECT_EQ(tex.sample(0, 0, one / 4).r, 13);        // (10 * 192 + 20 * 64 + 128) / 256 = 13.0
  EXPECT_EQ(tex.sample(0, 0, 3 * one / 2).r, 25);    // (20 + 30) / 2
  EXPECT_EQ(tex.sample(0, 0, one + 3 * one / 4).r, 28);  // (20 * 64 + 30 * 192 + 128) / 256 = 28.0
  EXPECT_EQ(tex.sample(0, 0, 2 * one).r, 30);        // the last level alone
  EXPECT_EQ(tex.sample(0, 0, 9 * one).r, 30);
  tex.filters(TexMinFilter::NEAREST_MIPMAP_LINEAR, TexMagFilter::NEAREST);
  EXPECT_EQ(tex.sample(0, 0, one / 4).r, 13);
}

TEST(TextureMipmaps, TexelCountsPerFilter) {
  TestTexture tex = mip_pyramid();
  const int32_t one = 1 << kLodFracBits;
  const auto count = [&](TexMinFilter min, int32_t lod) {
    tex.filters(min, TexMagFilter::LINEAR);
    tex.sink.addrs.clear();
    tex.sample(kOne / 3, kOne / 5, lod);
    return tex.sink.addrs.size();
  };
  EXPECT_EQ(count(TexMinFilter::NEAREST, one), 1u);
  EXPECT_EQ(count(TexMinFilter::LINEAR, one), 4u);
  EXPECT_EQ(count(TexMinFilter::NEAREST, 0), 4u);  // magnification uses MAG_FILTER = LINEAR
  EXPECT_EQ(count(TexMinFilter::NEAREST_MIPMAP_NEAREST, one), 1u);
  EXPECT_EQ(count(TexMinFilter::LINEAR_MIPMAP_NEAREST, one), 4u);
  EXPECT_EQ(count(TexMinFilter::NEAREST_MIPMAP_LINEAR, 3 * one / 4), 2u);
  // GL's c = 1/2 for mag LINEAR with NEAREST_MIPMAP_*: LOD 1/2 still magnifies (bilinear),
  // while LINEAR_MIPMAP_LINEAR (c = 0) minifies at the same LOD.
  EXPECT_EQ(count(TexMinFilter::NEAREST_MIPMAP_LINEAR, one / 2), 4u);
  EXPECT_EQ(count(TexMinFilter::NEAREST_MIPMAP_NEAREST, one / 2), 4u);
  EXPECT_EQ(count(TexMinFilter::LINEAR_MIPMAP_LINEAR, one / 2), 8u);
  EXPECT_EQ(count(TexMinFilter::LINEAR_MIPMAP_LINEAR, 5 * one), 4u);  // clamped to one level
}

TEST(TextureMipmaps, TrilinearFiltersInsideEachLevelBeforeBlending) {
  // 2x2 level 0 with a 0/200 column pattern, 1x1 level 1 holding 50.
  TestTexture tex(TexFormat::L8, 1, 1, 2);
  *tex.texel(0, 1, 0) = 200;
  *tex.texel(0, 1, 1) = 200;
  *tex.texel(1, 0, 0) = 50;
  tex.filters(TexMinFilter::LINEAR_MIPMAP_LINEAR, TexMagFilter::NEAREST);
  // s 0.5: level 0 bilinear (0 + 200) / 2 = 100; LOD 0.25: (100 * 192 + 50 * 64 + 128) / 256 = 88.
  EXPECT_EQ(tex.sample(kOne / 2, kOne / 2, 64).r, 88);
}

TEST(TextureMipmaps, FetchesLieAtTheLevelAddressesOfTextureLayout) {
  TestTexture tex(TexFormat::RGB888, 3, 2, 4, 512);
  tex.filters(TexMinFilter::NEAREST_MIPMAP_NEAREST, TexMagFilter::NEAREST);
  const int32_t one = 1 << kLodFracBits;
  for (uint32_t l = 0; l < 4; ++l) tex.sample(0, 0, static_cast<int32_t>(l) * one + (l ? 0 : -one));
  ASSERT_EQ(tex.sink.addrs.size(), 4u);
  for (uint32_t l = 0; l < 4; ++l)
    EXPECT_EQ(tex.sink.addrs[l], 512u + hw::emdavid::level_offset(TexFormat::RGB888, 3, 2, l)) << "level " << l;
  // Inside level 0: texel (5, 2) of the 8-wide level is (2 * 8 + 5) * 3 bytes in.
  tex.sink.addrs.clear();
  tex.sample(5 * kOne / 8 + 1, 2 * kOne / 4 + 1, -one);
  ASSERT_EQ(tex.sink.addrs.size(), 1u);
  EXPECT_EQ(tex.sink.addrs[0], 512u + 63);
}

TEST(TextureLod, LodIsLog2OfTexelsPerPixel) {
  const int64_t texel = kOne / 256;  // one texel of a 256-wide level 0
  EXPECT_EQ(lod_from_derivatives(8, 8, texel, 0, 0, texel, kF), 0);
  EXPECT_EQ(lod_from_derivatives(8, 8, 4 * texel, 0, 0, texel, kF), 2 << kLodFracBits);  // larger of x and y
  EXPECT_EQ(lod_from_derivatives(8, 8, 0, texel, 0, -4 * texel, kF), 2 << kLodFracBits);
  EXPECT_EQ(lod_from_derivatives(8, 8, texel, texel, 0, 0, kF), 128);  // log2(sqrt 2) = 1/2
  EXPECT_EQ(lod_from_derivatives(8, 8, 3 * texel, 0, 0, 0, kF), 405);  // log2 3 = 1.58496 * 256 = 405.7
  EXPECT_EQ(lod_from_derivatives(8, 8, texel / 2, 0, 0, 0, kF), -256);  // magnification
  EXPECT_EQ(lod_from_derivatives(8, 4, 0, kOne / 16, 0, 0, kF), 0);     // t scales by the height
  EXPECT_EQ(lod_from_derivatives(8, 8, 0, 0, 0, 0, kF), kLodMagnifyAll);
}

TEST(TextureLod, HugeDerivativesGiveAHugeFiniteLod) {
  constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
  const int32_t lod = lod_from_derivatives(11, 11, kMin, kMin, kMin, kMin, kF);
  // |rho| = sqrt(2) * 2^63 * 2^11 / 2^16: log2 = 58.5
  EXPECT_EQ(lod, 58 * 256 + 128);
}

TEST(TextureCacheSink, CountsTexelsAndChargesMissesToTheCycleModel) {
  TestTexture tex(TexFormat::RGBA8888, 1, 1, 1, 256);  // 16 bytes: one 32-byte line
  tex.filters(TexMinFilter::NEAREST, TexMagFilter::LINEAR);
  Cache cache(CacheGeometry{true, 10, 5, 1});
  CycleCounter cycles({24, 4}, {20, 8}, 1);
  TexelFetchSink sink{&cache, &cycles};
  sample(tex.state, tex.gmem.data(), kOne / 3, kOne / 3, kF, 0, sink);
  EXPECT_EQ(sink.texels, 4u);
  EXPECT_EQ(cache.stats().misses, 1u);
  EXPECT_EQ(cache.stats().hits, 3u);
  EXPECT_EQ(cycles.stall_cycles(), 24u);
  TexelFetchSink count_only;
  sample(tex.state, tex.gmem.data(), kOne / 3, kOne / 3, kF, 0, count_only);
  EXPECT_EQ(count_only.texels, 4u);
}

}  // namespace
}  // namespace emdavid
