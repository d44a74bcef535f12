// apps/common: the command line and the atomic PNG writer (rows flipped:
// GL's row 0 is the bottom of the image, PNG's the top).
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "apps/common.h"

namespace {

namespace fs = std::filesystem;

apps::Options parse(std::vector<std::string> args) {
  std::vector<char*> argv;
  static std::string prog = "prog";
  argv.push_back(prog.data());
  for (auto& a : args) argv.push_back(a.data());
  apps::Options opt;
  apps::parse_options(static_cast<int>(argv.size()), argv.data(), &opt);
  return opt;
}

TEST(Options, ParsesFramesSizeAndOut) {
  const apps::Options o = parse({"--frames", "7", "--size", "320x200", "--out", "/tmp/x"});
  EXPECT_EQ(o.frames, 7u);
  EXPECT_EQ(o.width, 320u);
  EXPECT_EQ(o.height, 200u);
  EXPECT_EQ(o.out, fs::path("/tmp/x"));
  EXPECT_FALSE(o.help);
  EXPECT_TRUE(parse({"--help"}).help);
}

TEST(Options, RejectsMalformedValuesNamingThem) {
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"--frames", "0"}, {"--frames", "3x"}, {"--size", "640"}, {"--size", "0x10"}, {"--size", "4096x10"},
           {"--frames"}, {"--bogus"}}) {
    try {
      parse(bad);
      ADD_FAILURE() << "accepted " << bad[0] << (bad.size() > 1 ? " " + bad[1] : "");
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad[0].substr(0, 6)), std::string::npos) << e.what();
    }
  }
}

std::vector<uint8_t> read_png(const fs::path& path, uint32_t* w, uint32_t* h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&img, path.c_str()));
  img.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> buf(PNG_IMAGE_SIZE(img));
  EXPECT_TRUE(png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr));
  *w = img.width;
  *h = img.height;
  return buf;
}

TEST(Png, WritesTopRowFirstAndLeavesNoTemporaryFile) {
  const fs::path dir = fs::temp_directory_path() / ("apps_png_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // 2 x 3 image, GL order: row 0 (bottom) red, row 1 green, row 2 (top) blue.
  const uint8_t rgba[] = {255, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255};
  apps::write_png(dir / "f.png", 2, 3, rgba);
  uint32_t w = 0, h = 0;
  const auto px = read_png(dir / "f.png", &w, &h);
  ASSERT_EQ(w, 2u);
  ASSERT_EQ(h, 3u);
  EXPECT_EQ(px[2], 255);      // PNG top row = GL row 2 = blue
  EXPECT_EQ(px[2 * 2 * 4 + 0], 255);  // PNG bottom row = GL row 0 = red
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  fs::remove_all(dir);
}

}  // namespace
