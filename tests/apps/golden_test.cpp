// Golden frames: each demo scene rendered through the whole stack (GLES ->
// ddi -> in-process board -> model) must equal its reviewed reference image
// bit for bit. The pipeline is integer from the VB on and the T&L is IEEE
// float without contraction, so any difference is a behaviour change to look
// at, not noise.
//
// Goldens live in tests/golden/<scene>-<W>x<H>-f<frame>.png (the name is the
// configuration tag). They are regenerated only on request:
//   build/tests/apps/golden_tests --regenerate
// which rewrites them in the source tree; review the images and the git diff
// before committing. On a mismatch the test writes <tag>.actual.png and
// <tag>.diff.png (differing pixels white) into the build directory.
#include <GLES/gl.h>
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/common.h"
#include "scenes/scene.h"

namespace {

namespace fs = std::filesystem;

bool g_regenerate = false;

constexpr uint32_t kWidth = 160, kHeight = 120;
constexpr uint32_t kFrame = 3;  // a few frames in: animation and state changes have run

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // rows bottom-up, as glReadPixels gives them
};

// Reads an 8-bit RGBA PNG written by apps::write_png (rows top-down in the
// file) back into GL row order.
bool read_png(const fs::path& path, Image* img, std::string* why) {
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) {
    *why = "cannot read " + path.string() + ": " + im.message;
    return false;
  }
  im.format = PNG_FORMAT_RGBA;
  img->width = im.width;
  img->height = im.height;
  img->rgba.assign(PNG_IMAGE_SIZE(im), 0);
  // A negative row stride makes libpng fill the buffer bottom-up.
  if (!png_image_finish_read(&im, nullptr, img->rgba.data(), -static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(im)),
                             nullptr)) {
    *why = "cannot decode " + path.string() + ": " + im.message;
    return false;
  }
  return true;
}

Image render(const std::string& name) {
  apps::EglSession egl;
  egl.make_surface(kWidth, kHeight);
  auto scene = scenes::make(name);
  scene->init(kWidth, kHeight);
  Image img{kWidth, kHeight, std::vector<uint8_t>(size_t{4} * kWidth * kHeight)};
  for (uint32_t f = 0; f <= kFrame; ++f) {
    scene->draw(f);
    if (f == kFrame) glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    egl.swap();
  }
  return img;
}

std::string tag(const std::string& scene) {
  return scene + "-" + std::to_string(kWidth) + "x" + std::to_string(kHeight) + "-f" + std::to_string(kFrame);
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, SceneFrameEqualsTheReviewedGoldenImage) {
  const std::string name = GetParam();
  const fs::path golden = fs::path(EMDAVID_GOLDEN_DIR) / (tag(name) + ".png");
  const Image actual = render(name);
  if (g_regenerate) {
    apps::write_png(golden, actual.width, actual.height, actual.rgba.data());
    std::printf("regenerated %s: review it and the git diff before committing\n", golden.c_str());
    return;
  }
  Image expect;
  std::string why;
  ASSERT_TRUE(read_png(golden, &expect, &why)) << why << " (regenerate with --regenerate, then review)";
  ASSERT_EQ(expect.width, actual.width);
  ASSERT_EQ(expect.height, actual.height);
  uint32_t differing = 0, max_delta = 0, first = UINT32_MAX;
  std::vector<uint8_t> diff(actual.rgba.size(), 0);
  for (uint32_t p = 0; p < kWidth * kHeight; ++p) {
    uint32_t d = 0;
    for (int c = 0; c < 4; ++c) {
      const int delta = std::abs(int{actual.rgba[4 * p + c]} - int{expect.rgba[4 * p + c]});
      d = std::max<uint32_t>(d, static_cast<uint32_t>(delta));
    }
    if (d) {
      ++differing;
      max_delta = std::max(max_delta, d);
      if (first == UINT32_MAX) first = p;
      std::memset(&diff[4 * p], 0xFF, 4);
    } else {
      diff[4 * p + 3] = 0xFF;
    }
  }
  if (differing) {
    const fs::path out = fs::current_path();
    apps::write_png(out / (tag(name) + ".actual.png"), kWidth, kHeight, actual.rgba.data());
    apps::write_png(out / (tag(name) + ".diff.png"), kWidth, kHeight, diff.data());
    ADD_FAILURE() << tag(name) << ": " << differing << " of " << kWidth * kHeight
                  << " pixels differ (max channel delta " << max_delta << "), first at x=" << first % kWidth
                  << " y=" << first / kWidth << " (GL rows); actual and diff images in " << out;
  }
}

std::vector<std::string> scene_names() {
  std::vector<std::string> v;
  for (const auto n : scenes::names()) v.emplace_back(n);
  return v;
}

INSTANTIATE_TEST_SUITE_P(DemoScenes, Golden, ::testing::ValuesIn(scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--regenerate") == 0) g_regenerate = true;
  return RUN_ALL_TESTS();
}
