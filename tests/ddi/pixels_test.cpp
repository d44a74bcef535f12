#include "common.h"

namespace {

namespace em = hw::emdavid;

struct PixelsTest : fake::DriverFixture {
  void configure(em::ColorFormat f, uint16_t w, uint16_t h) {
    ddi::SurfaceConfig sc;
    sc.width = w;
    sc.height = h;
    sc.color_format = f;
    ASSERT_EQ(dev.configure_surface(sc), ddi::Status::ok) << msg();
  }
  // Address of pixel (x, y) of colour buffer i.
  uint8_t* pixel(uint32_t i, uint32_t x, uint32_t y, uint32_t bpp) {
    return board.gmem() + dev.default_surface().color[i] + y * dev.default_surface().color_stride + x * bpp;
  }
};

TEST_F(PixelsTest, Rgb565IsExpandedToRgba8888WithFullRangeAndOpaqueAlpha) {
  configure(em::ColorFormat::RGB565, 8, 4);
  const uint32_t front = dev.default_surface().back ^ 1u;
  const uint16_t px[4] = {0xF800, 0x07E0, 0x001F, 0x8410};  // red, green, blue, mid grey
  for (uint32_t i = 0; i < 4; ++i) std::memcpy(pixel(front, i, 0, 2), &px[i], 2);
  uint32_t out[4];
  ASSERT_EQ(dev.read_pixels(0, 0, 4, 1, out, false), ddi::Status::ok) << msg();
  EXPECT_EQ(out[0], 0xFF0000FFu);
  EXPECT_EQ(out[1], 0xFF00FF00u);
  EXPECT_EQ(out[2], 0xFFFF0000u);
  EXPECT_EQ(out[3], 0xFF848284u);  // r5 = b5 = 16 -> 0x84, g6 = 32 -> 0x82
}

TEST_F(PixelsTest, RowsComeBackBottomUpFromTheRequestedOrigin) {
  configure(em::ColorFormat::RGBA8888, 16, 16);
  const uint32_t back = dev.default_surface().back;
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x) {
      const uint32_t v = (y << 8) | x;
      std::memcpy(pixel(back, x, y, 4), &v, 4);
    }
  // A depth clear leaves the colour intact but makes the target dirty: the
  // caches may hold its lines.
  ASSERT_EQ(dev.clear(ddi::kClearDepth, 0, 1.0f, 0), ddi::Status::ok) << msg();
  board.commands = 0;
  uint32_t out[3 * 2];
  ASSERT_EQ(dev.read_pixels(5, 9, 3, 2, out, true), ddi::Status::ok) << msg();
  for (uint32_t r = 0; r < 2; ++r)
    for (uint32_t c = 0; c < 3; ++c) EXPECT_EQ(out[r * 3 + c], ((9 + r) << 8) | (5 + c));
  EXPECT_TRUE(board.commands & em::COMMAND::FLUSH.mask()) << "reading the back buffer flushes the colour cache";
  board.commands = 0;
  ASSERT_EQ(dev.read_pixels(5, 9, 3, 2, out, true), ddi::Status::ok) << msg();
  EXPECT_FALSE(board.commands & em::COMMAND::FLUSH.mask()) << "nothing rendered since the last flush";
}

TEST_F(PixelsTest, ARectangleOutsideTheSurfaceIsRejected) {
  configure(em::ColorFormat::RGBA8888, 16, 16);
  uint32_t out[4];
  EXPECT_EQ(dev.read_pixels(14, 0, 4, 1, out, false), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("16x16"), std::string::npos) << msg();
}

}  // namespace
