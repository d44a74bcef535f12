#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "sve/verify/heatmap.h"
#include "scratch_dir.h"
#include "sve/verify/image.h"

namespace fs = std::filesystem;
using namespace sve::verify;

namespace {

class ImageIo : public ScratchDirTest {
 protected:
  static Image gradient(int w, int h) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * size_t(h) * 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        uint8_t* p = &img.rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
        p[0] = uint8_t(x * 40);
        p[1] = uint8_t(y * 60);
        p[2] = uint8_t(x + y);
        p[3] = uint8_t(255 - x);
      }
    return img;
  }

  bool no_temporaries() const {
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().string().find(".tmp.") != std::string::npos) return false;
    return true;
  }
};

}  // namespace

TEST_F(ImageIo, PngRoundTripKeepsEveryByteAndLeavesNoTemporary) {
  const Image img = gradient(5, 3);
  save_png(dir_ / "a.png", img);
  const Image back = load_png(dir_ / "a.png");
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_TRUE(no_temporaries());
}

TEST_F(ImageIo, ExrRoundTripKeepsFloatsExactlyAndRoundsTheBytes) {
  Image img = gradient(3, 2);
  img.rgba_float.resize(img.rgba.size());
  for (size_t i = 0; i < img.rgba_float.size(); ++i) img.rgba_float[i] = float(i) / 37.0f;
  save_exr(dir_ / "a.exr", img);
  const Image back = load_exr(dir_ / "a.exr");
  EXPECT_EQ(back.rgba_float, img.rgba_float);
  EXPECT_EQ(back.rgba[1], 7);                      // 1/37 * 255 = 6.9 -> 7
  EXPECT_EQ(back.rgba[back.rgba.size() - 1], 159);  // 23/37 * 255 = 158.51 -> 159
}

TEST_F(ImageIo, LoadFrameTakesTheFloatValuesFromTheExrBesideThePng) {
  Image img = gradient(2, 2);
  save_png(dir_ / "frame_0000.png", img);
  img.rgba_float.assign(img.rgba.size(), 0.5f);
  save_exr(dir_ / "frame_0000.exr", img);
  const Image both = load_frame(dir_ / "frame_0000.png");
  EXPECT_EQ(both.rgba, gradient(2, 2).rgba);
  ASSERT_TRUE(both.has_float());
  EXPECT_EQ(both.rgba_float[0], 0.5f);
}

TEST_F(ImageIo, DamagedFilesAreReportedWithTheirPath) {
  std::ofstream(dir_ / "bad.png") << "not a png";
  std::ofstream(dir_ / "bad.exr") << "not an exr";
  for (const char* name : {"bad.png", "bad.exr", "missing.png"}) {
    try {
      load_frame(dir_ / name);
      FAIL() << name;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_frame(dir_ / "x.bmp"), std::runtime_error);
}

TEST_F(ImageIo, HeatMapIsBlackWithoutErrorAndWhiteAtTheScale) {
  Image ref = gradient(2, 1), test = ref;
  test.rgba[4] = uint8_t(test.rgba[4] + 8);  // pixel 1, red +8
  EXPECT_EQ(write_heatmap_png(dir_ / "h.png", test, ref, 8), 8);
  const Image map = load_png(dir_ / "h.png");
  EXPECT_EQ((std::vector<uint8_t>(map.rgba.begin(), map.rgba.begin() + 4)), (std::vector<uint8_t>{0, 0, 0, 255}));
  EXPECT_EQ((std::vector<uint8_t>(map.rgba.begin() + 4, map.rgba.end())), (std::vector<uint8_t>{255, 255, 255, 255}));
  write_heatmap_exr(dir_ / "h.exr", test, ref);
  const Image err = load_exr(dir_ / "h.exr");
  EXPECT_FLOAT_EQ(err.rgba_float[4], 8.0f / 255.0f);
  EXPECT_FLOAT_EQ(err.rgba_float[0], 0.0f);
}
