// apps/common: the command line, the atomic PNG writer (rows flipped: GL's
// row 0 is the bottom of the image, PNG's the top), the OpenEXR writer when
// built, and stats.json (hand-written JSON, parsed back here).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#if EMDAVID_APPS_EXR
#include <ImfRgbaFile.h>
#endif

#include "apps/common.h"
#include "png_reader.h"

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

TEST(Png, WritesTopRowFirstAndLeavesNoTemporaryFile) {
  const fs::path dir = fs::temp_directory_path() / ("apps_png_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // 2 x 3 image, GL order: row 0 (bottom) red, row 1 green, row 2 (top) blue.
  const uint8_t rgba[] = {255, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255};
  apps::write_png(dir / "f.png", 2, 3, rgba);
  apps_test::PngImage png;
  std::string why;
  ASSERT_TRUE(apps_test::read_png(dir / "f.png", apps_test::Rows::top_down, &png, &why)) << why;
  ASSERT_EQ(png.width, 2u);
  ASSERT_EQ(png.height, 3u);
  const std::vector<uint8_t>& px = png.rgba;
  EXPECT_EQ(px[2], 255);      // PNG top row = GL row 2 = blue
  EXPECT_EQ(px[2 * 2 * 4 + 0], 255);  // PNG bottom row = GL row 0 = red
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  fs::remove_all(dir);
}

TEST(Exr, OptionIsAcceptedExactlyWhenBuiltWithOpenExr) {
  if (apps::exr_available()) {
    EXPECT_TRUE(parse({"--exr"}).write_exr);
  } else {
    try {
      parse({"--exr"});
      FAIL() << "--exr accepted by a build without OpenEXR";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("OpenEXR"), std::string::npos) << e.what();
    }
  }
}

#if EMDAVID_APPS_EXR
TEST(Exr, WritesTheFramesPixelsTopRowFirstAsHalfFloats) {
  const fs::path dir = fs::temp_directory_path() / ("apps_exr_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // 2 x 2, GL order: bottom row red, top row (0, 128, 255) with alpha 51.
  const uint8_t rgba[] = {255, 0, 0, 255, 255, 0, 0, 255, 0, 128, 255, 51, 0, 128, 255, 51};
  apps::write_exr(dir / "f.exr", 2, 2, rgba);
  Imf::RgbaInputFile in((dir / "f.exr").c_str());
  const Imath::Box2i dw = in.dataWindow();
  ASSERT_EQ(dw.max.x - dw.min.x + 1, 2);
  ASSERT_EQ(dw.max.y - dw.min.y + 1, 2);
  std::vector<Imf::Rgba> px(4);
  in.setFrameBuffer(px.data() - dw.min.x - dw.min.y * 2, 1, 2);
  in.readPixels(dw.min.y, dw.max.y);
  EXPECT_NEAR(float(px[0].g), 128 / 255.0f, 1e-3f);  // EXR row 0 = top = GL row 1
  EXPECT_NEAR(float(px[0].b), 1.0f, 1e-3f);
  EXPECT_NEAR(float(px[0].a), 0.2f, 1e-3f);
  EXPECT_NEAR(float(px[2].r), 1.0f, 1e-3f);
  EXPECT_NEAR(float(px[2].g), 0.0f, 1e-3f);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary left
  fs::remove_all(dir);
}
#endif

TEST(StatsJson, IsValidJsonWithEveryFrame) {
  apps::SceneRun run{"gouraud", 256, 256, {}};
  for (uint64_t i = 1; i <= 3; ++i) {
    apps::FrameRecord f;
    f.host_ms = 1.25 * static_cast<double>(i);
    f.stats.frame_index = i;
    f.stats.counter_count = 2;
    f.stats.counters[0] = 1000 * i;
    f.stats.counters[1] = 7;
    f.stats.clock_hz = 100e6;
    f.stats.vbs_submitted = 4;
    run.frames.push_back(f);
  }
  const nlohmann::json j = nlohmann::json::parse(apps::run_json(run));
  EXPECT_EQ(j["scene"], "gouraud");
  EXPECT_EQ(j["width"], 256);
  ASSERT_EQ(j["frames"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["frames"][2]["host_ms"].get<double>(), 3.75);
  EXPECT_EQ(j["frames"][2]["device"]["cycles"], 3000);
  EXPECT_EQ(j["frames"][2]["device"]["stall_cycles"], 7);
  EXPECT_FALSE(j["frames"][2]["device"].contains("triangles_in"));  // beyond counter_count
  EXPECT_EQ(j["frames"][0]["driver"]["vbs_submitted"], 4);
  EXPECT_DOUBLE_EQ(j["frames"][0]["clock_hz"].get<double>(), 100e6);
  apps::SceneRun empty{"flight", 1, 1, {}};
  EXPECT_TRUE(nlohmann::json::parse(apps::run_json(empty))["frames"].empty());
}

}  // namespace
