#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sve/verify/metrics.h"

using namespace sve::verify;

namespace {

Image solid(int w, int h, uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = r;
    img.rgba[i + 1] = g;
    img.rgba[i + 2] = b;
    img.rgba[i + 3] = a;
  }
  return img;
}

uint8_t* px(Image& img, int x, int y) { return &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4]; }

}  // namespace

TEST(FrameMetrics, IdenticalFramesHaveInfinitePsnrAndNoDifference) {
  const Image a = solid(8, 4, 10, 20, 30);
  const FrameMetrics m = compare(a, a, 0);
  EXPECT_TRUE(std::isinf(m.psnr_rgb));
  EXPECT_TRUE(std::isinf(m.psnr_rgba));
  EXPECT_EQ(m.max_abs, 0);
  EXPECT_EQ(m.frac_over_1, 0.0);
  EXPECT_FALSE(m.first_diff.has_value());
  EXPECT_TRUE(within(m, parse_tolerance("exact")));
}

TEST(FrameMetrics, OnePixelOffByTenGivesTheHandComputedFigures) {
  const Image ref = solid(10, 10, 100, 100, 100);
  Image test = ref;
  px(test, 3, 7)[1] = 110;  // green +10 at one of 100 pixels
  const FrameMetrics m = compare(test, ref, 2);
  // MSE over RGB = 100 / 300; PSNR = 10 log10(255^2 * 3)
  EXPECT_NEAR(m.psnr_rgb, 10 * std::log10(255.0 * 255.0 * 3.0), 1e-9);
  EXPECT_NEAR(m.psnr_channel[1], 10 * std::log10(255.0 * 255.0), 1e-9);
  EXPECT_TRUE(std::isinf(m.psnr_channel[0]));
  EXPECT_NEAR(m.psnr_rgba, 10 * std::log10(255.0 * 255.0 * 4.0), 1e-9);
  EXPECT_EQ(m.max_abs, 10);
  EXPECT_EQ(m.max_abs_channel[1], 10);
  EXPECT_NEAR(m.mean_abs_rgb, 10.0 / 300.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.frac_over_1, 0.01);
  EXPECT_DOUBLE_EQ(m.frac_over_2, 0.01);
  ASSERT_TRUE(m.first_diff.has_value());
  EXPECT_EQ(m.first_diff->x, 3);
  EXPECT_EQ(m.first_diff->y, 7);
  EXPECT_EQ(m.first_diff->test[1], 110);
  EXPECT_EQ(m.first_diff->reference[1], 100);
}

TEST(FrameMetrics, LsbFractionsCountOneAndTwoStepPixelsApart) {
  const Image ref = solid(4, 1, 50, 50, 50);
  Image test = ref;
  px(test, 0, 0)[0] = 51;  // 1 LSB: neither fraction
  px(test, 1, 0)[2] = 52;  // 2 LSB: > 1 only
  px(test, 2, 0)[3] = 250; // alpha off: > 2
  const FrameMetrics m = compare(test, ref, 1);
  EXPECT_DOUBLE_EQ(m.frac_over_1, 0.5);
  EXPECT_DOUBLE_EQ(m.frac_over_2, 0.25);
  EXPECT_DOUBLE_EQ(m.frac_over_threshold, 0.5);
}

TEST(FrameMetrics, FirstDifferenceIsInGlOrderBottomRowFirst) {
  const Image ref = solid(4, 4, 0, 0, 0);
  Image test = ref;
  px(test, 3, 0)[0] = 200;  // top row (GL y 3)
  px(test, 2, 3)[0] = 200;  // bottom row (GL y 0)
  const FrameMetrics m = compare(test, ref, 0);
  ASSERT_TRUE(m.first_diff.has_value());
  EXPECT_EQ(m.first_diff->x, 2);
  EXPECT_EQ(m.first_diff->y, 3);
}

TEST(FrameMetrics, FloatReferenceMeasuresTheErrorBeforeRounding) {
  Image ref = solid(2, 1, 128, 128, 128);
  ref.rgba_float.assign(8, 128.4f / 255.0f);
  const FrameMetrics m = compare(ref, ref, 0);
  ASSERT_TRUE(m.max_abs_float.has_value());
  EXPECT_NEAR(*m.max_abs_float, 0.4, 1e-4);
  EXPECT_NEAR(*m.psnr_rgb_float, psnr_from_mse(0.16), 1e-3);
  EXPECT_TRUE(std::isinf(m.psnr_rgb));
}

TEST(FrameMetrics, DifferentSizesAreRefused) {
  EXPECT_THROW(compare(solid(2, 2, 0, 0, 0), solid(2, 3, 0, 0, 0), 0), std::invalid_argument);
}

TEST(Tolerance, ClassesParseByNameAndCustomSpecsOverrideTheDefault) {
  EXPECT_EQ(parse_tolerance("edges").channel_threshold, 2);
  const Tolerance t = parse_tolerance("psnr=30,fraction=0.1");
  EXPECT_EQ(t.min_psnr_db, 30);
  EXPECT_EQ(t.max_fraction, 0.1);
  EXPECT_EQ(t.channel_threshold, default_tolerance().channel_threshold);
  EXPECT_TRUE(std::isinf(parse_tolerance("psnr=inf").min_psnr_db));
}

TEST(Tolerance, BadSpecsNameTheBadPart) {
  try {
    parse_tolerance("psnr=30,thresold=2");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thresold"), std::string::npos);
  }
  EXPECT_THROW(parse_tolerance("nosuchclass"), std::invalid_argument);
  EXPECT_THROW(parse_tolerance("fraction=2"), std::invalid_argument);
  EXPECT_THROW(parse_tolerance("threshold=1.5"), std::invalid_argument);
  EXPECT_THROW(parse_tolerance("psnr=-1"), std::invalid_argument);
}

TEST(Tolerance, WithinNeedsBothPsnrAndFraction) {
  const Image ref = solid(10, 10, 100, 100, 100);
  Image test = ref;
  for (int x = 0; x < 10; ++x) px(test, x, 0)[0] = 104;  // 10% of pixels off by 4
  const FrameMetrics m = compare(test, ref, 3);
  EXPECT_TRUE(within(m, parse_tolerance("psnr=30,threshold=3,fraction=0.1")));
  EXPECT_FALSE(within(m, parse_tolerance("psnr=30,threshold=3,fraction=0.09")));
  EXPECT_FALSE(within(m, parse_tolerance("psnr=60,threshold=3,fraction=0.5")));
}

TEST(FirstNewDifference, SkipsPixelsThatDifferedBeforeTheDraw) {
  const Image ref = solid(4, 1, 0, 0, 0);
  Image before = ref, after = ref;
  px(before, 0, 0)[0] = 90;
  px(after, 0, 0)[0] = 90;
  px(after, 2, 0)[1] = 90;
  const auto d = first_new_difference(after, ref, &before, &ref, 1);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->x, 2);
  EXPECT_FALSE(first_new_difference(before, ref, &before, &ref, 1).has_value());
  EXPECT_EQ(first_new_difference(after, ref, nullptr, nullptr, 1)->x, 0);
}
