// The whole target path on the in-process board: Device -> InprocLink ->
// Board -> emDavid model, drawing and reading pixels back.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "board_device.h"
#include "ddi/device.h"
#include "hw_regs/emdavid_regs.h"

namespace {

namespace em = hw::emdavid;

ddi::Vertex vertex(float x, float y, const float rgba[4]) {
  ddi::Vertex v{};
  v.x = x;
  v.y = y;
  v.z = 0.5f;
  v.inv_w = 1.0f;
  for (int i = 0; i < 4; ++i) v.color[i] = rgba[i];
  v.fog = 1.0f;
  return v;
}

struct EndToEnd : ::testing::Test, test_common::BoardDevice {
  void SetUp() override {
    open(64, 32, 200'000);
    ASSERT_EQ(dev.set_state(ddi::RasterState{}), ddi::Status::ok) << msg();
  }
  uint32_t pixel(const std::vector<uint32_t>& img, uint32_t x, uint32_t y) const {
    return img[y * dev.surface().width + x];
  }
};

TEST_F(EndToEnd, OneTriangleCoversTheLowerLeftHalfOfTheSurface) {
  ASSERT_EQ(dev.clear(ddi::kClearColor | ddi::kClearDepth, 0xFF000000u, 1.0f, 0), ddi::Status::ok) << msg();
  const float red[4] = {1, 0, 0, 1};
  // Counter-clockwise in GL window coordinates, y up.
  const ddi::Vertex tri[3] = {vertex(0, 0, red), vertex(64, 0, red), vertex(0, 32, red)};
  ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
  ASSERT_EQ(dev.end_frame(), ddi::Status::ok) << msg();
  std::vector<uint32_t> img(64 * 32);
  ASSERT_EQ(dev.read_pixels(0, 0, 64, 32, img.data(), false), ddi::Status::ok) << msg();
  EXPECT_EQ(pixel(img, 2, 2), 0xFF0000FFu) << "inside, near the origin (row 0 = GL y 0)";
  EXPECT_EQ(pixel(img, 60, 29), 0xFF000000u) << "outside, top right keeps the clear colour";
  uint32_t covered = 0;
  for (uint32_t p : img) covered += p == 0xFF0000FFu;
  // Half of 64 x 32, give or take the pixels on the diagonal.
  EXPECT_NEAR(covered, 64 * 32 / 2, 64);
  EXPECT_EQ(dev.stats().frames, 1u);
  ddi::DeviceCounters c{};
  ASSERT_EQ(dev.read_counters(&c), ddi::Status::ok) << msg();
  EXPECT_EQ(c[em::Counter::TRIANGLES_IN], 1u);
  EXPECT_EQ(c[em::Counter::FRAGMENTS_PASSED], covered);
}

TEST_F(EndToEnd, AnRgb565SurfaceReadsBackAsRgba8888) {
  ddi::SurfaceConfig sc;
  sc.width = 16;
  sc.height = 8;
  sc.color_format = em::ColorFormat::RGB565;
  ASSERT_EQ(dev.configure_surface(sc), ddi::Status::ok) << msg();
  // Pure red, pure blue and white are exact in RGB565.
  ASSERT_EQ(dev.clear(ddi::kClearColor, 0xFFFF0000u, 1.0f, 0), ddi::Status::ok) << msg();
  const float red[4] = {1, 0, 0, 1};
  const ddi::Vertex tri[3] = {vertex(0, 0, red), vertex(16, 0, red), vertex(0, 8, red)};
  ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
  std::vector<uint32_t> img(16 * 8);
  ASSERT_EQ(dev.read_pixels(0, 0, 16, 8, img.data(), true), ddi::Status::ok) << msg();
  EXPECT_EQ(pixel(img, 1, 1), 0xFF0000FFu);
  EXPECT_EQ(pixel(img, 15, 7), 0xFFFF0000u);
}

TEST_F(EndToEnd, ManyTrianglesAcrossSeveralVbsAllReachTheDevice) {
  const float green[4] = {0, 1, 0, 1};
  std::vector<ddi::Vertex> v;
  for (int i = 0; i < 400; ++i) {
    const float x = static_cast<float>(i % 60);
    v.push_back(vertex(x, 0, green));
    v.push_back(vertex(x + 4, 0, green));
    v.push_back(vertex(x, 4, green));
  }
  ASSERT_EQ(dev.draw_triangles(v.data(), static_cast<uint32_t>(v.size())), ddi::Status::ok) << msg();
  ASSERT_EQ(dev.finish(), ddi::Status::ok) << msg();
  EXPECT_GE(dev.stats().vbs_submitted, 2u);
  ddi::DeviceCounters c{};
  ASSERT_EQ(dev.read_counters(&c), ddi::Status::ok) << msg();
  EXPECT_EQ(c[em::Counter::TRIANGLES_IN], 400u);
  EXPECT_EQ(c[em::Counter::STATE_WRITES], dev.stats().state_writes);
}

TEST_F(EndToEnd, ABadTextureAddressIsADeviceErrorNamingTheCode) {
  ddi::RasterState s;
  s.tex[0].enable = true;
  s.tex[0].base = 0x7FFFF0;  // the texture runs past the 8 MiB of graphics memory
  s.tex[0].log2_w = 8;
  s.tex[0].log2_h = 8;
  s.tex[0].min_filter = em::TexMinFilter::NEAREST;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
  const float white[4] = {1, 1, 1, 1};
  const ddi::Vertex tri[3] = {vertex(0, 0, white), vertex(8, 0, white), vertex(0, 8, white)};
  ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
  EXPECT_EQ(dev.finish(), ddi::Status::device_error);
  EXPECT_NE(msg().find("device error TEX_ADDRESS_RANGE"), std::string::npos) << msg();
  EXPECT_NE(msg().find("STATUS=0x"), std::string::npos) << msg();
  // The driver recovered: the next frame renders.
  ASSERT_EQ(dev.set_state(ddi::RasterState{}), ddi::Status::ok) << msg();
  ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
  EXPECT_EQ(dev.finish(), ddi::Status::ok) << msg();
}

}  // namespace
