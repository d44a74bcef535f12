// Golden frames: each demo scene rendered through the whole stack (GLES ->
// ddi -> in-process board -> model) must equal its reviewed reference image
// bit for bit. The pipeline is integer from the VB on and the T&L is IEEE
// float without contraction, so any difference is a behaviour change to look
// at, not noise.
//
// Goldens live in tests/golden/<scene>-<W>x<H>-f<frame>.png (the name is the
// configuration tag): every demo scene (scenes/catalog.h) at the ARM10
// board's 640x480 and the ARM9 board's 256x256 LCD. They are regenerated
// only on request:
//   build/tests/apps/golden_tests --regenerate
// which rewrites them in the source tree; review the images and the git diff
// before committing. On a mismatch the test writes <tag>.actual.png and
// <tag>.diff.png (differing pixels white) into the build directory.
#include <GLES/gl.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "apps/common.h"
#include "png_reader.h"
#include "scenes/catalog.h"

namespace {

namespace fs = std::filesystem;

bool g_regenerate = false;

constexpr uint32_t kFrame = 3;  // a few frames in: animation and state changes have run

struct Config {
  std::string scene;
  uint32_t width = 0, height = 0;
};
void PrintTo(const Config& c, std::ostream* os) { *os << c.scene << " " << c.width << "x" << c.height; }

using Image = apps_test::PngImage;  // rows bottom-up, as glReadPixels gives them

Image render(const Config& c) {
  apps::EglSession egl;
  egl.make_surface(c.width, c.height);
  auto scene = scenes::make_demo(c.scene);
  scene->init(c.width, c.height);
  Image img{c.width, c.height, std::vector<uint8_t>(size_t{4} * c.width * c.height)};
  for (uint32_t f = 0; f <= kFrame; ++f) {
    scene->draw(f);
    if (f == kFrame)
      glReadPixels(0, 0, static_cast<GLsizei>(c.width), static_cast<GLsizei>(c.height), GL_RGBA, GL_UNSIGNED_BYTE,
                   img.rgba.data());
    egl.swap();
  }
  return img;
}

std::string tag(const Config& c) {
  return c.scene + "-" + std::to_string(c.width) + "x" + std::to_string(c.height) + "-f" + std::to_string(kFrame);
}

class Golden : public ::testing::TestWithParam<Config> {};

TEST_P(Golden, SceneFrameEqualsTheReviewedGoldenImage) {
  const Config& config = GetParam();
  const uint32_t width = config.width, height = config.height;
  const std::string name = tag(config);
  const fs::path golden = fs::path(EMDAVID_GOLDEN_DIR) / (name + ".png");
  const Image actual = render(config);
  if (g_regenerate) {
    apps::write_png(golden, actual.width, actual.height, actual.rgba.data());
    std::printf("regenerated %s: review it and the git diff before committing\n", golden.c_str());
    return;
  }
  Image expect;
  std::string why;
  ASSERT_TRUE(apps_test::read_png(golden, apps_test::Rows::bottom_up, &expect, &why))
      << why << " (regenerate with --regenerate, then review)";
  ASSERT_EQ(expect.width, actual.width);
  ASSERT_EQ(expect.height, actual.height);
  uint32_t differing = 0, max_delta = 0, first = UINT32_MAX;
  std::vector<uint8_t> diff(actual.rgba.size(), 0);
  for (uint32_t p = 0; p < width * height; ++p) {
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
    apps::write_png(out / (name + ".actual.png"), width, height, actual.rgba.data());
    apps::write_png(out / (name + ".diff.png"), width, height, diff.data());
    ADD_FAILURE() << name << ": " << differing << " of " << width * height
                  << " pixels differ (max channel delta " << max_delta << "), first at x=" << first % width
                  << " y=" << first / width << " (GL rows); actual and diff images in " << out;
  }
}

std::vector<Config> configs() {
  std::vector<Config> v;
  for (const auto n : scenes::demo_names())
    for (const auto& [w, h] : {std::pair{640u, 480u}, std::pair{256u, 256u}}) v.push_back({std::string(n), w, h});
  return v;
}

INSTANTIATE_TEST_SUITE_P(DemoScenes, Golden, ::testing::ValuesIn(configs()),
                         [](const ::testing::TestParamInfo<Config>& i) {
                           return i.param.scene + "_" + std::to_string(i.param.width) + "x" +
                                  std::to_string(i.param.height);
                         });

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--regenerate") == 0) g_regenerate = true;
  return RUN_ALL_TESTS();
}
