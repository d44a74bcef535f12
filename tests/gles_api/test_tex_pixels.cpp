// glReadPixels (RGBA/UNSIGNED_BYTE, the OES_read_format pair of RGBA8888
// and RGB565 buffers with Mesa's answers, pack alignment, rectangles partly
// outside, errors) and glCopyTexImage2D / glCopyTexSubImage2D from the
// colour buffer (formats, the component-subset rule, partial sources).
#include <utility>

#include "tex_fixture.h"

namespace {

namespace em = hw::emdavid;

class Pixels : public TexTest {
 protected:
  // Left half red, right half (x >= 32) blue with alpha 128, by scissored clears.
  void paint() {
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(32, 0, 32, 64);
    glClearColor(0, 0, 1, 128.0f / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  // GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES / _TYPE_OES.
  std::pair<GLint, GLint> read_format() {
    GLint format = 0, type = 0;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &format);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &type);
    return {format, type};
  }
};

class Pixels565 : public Pixels {
 protected:
  Pixels565() : Pixels() { color_ = em::ColorFormat::RGB565; }
};

TEST_F(Pixels, ReadsRgbaBytesAndTheBgraReadFormatMesaReports) {
  paint();
  EXPECT_EQ(read_format(), std::make_pair(GL_BGRA_EXT, GL_UNSIGNED_BYTE));
  uint8_t px[2 * 4] = {};
  glReadPixels(31, 5, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ((std::vector<uint8_t>(px, px + 8)), (std::vector<uint8_t>{255, 0, 0, 255, 0, 0, 255, 128}));
  glReadPixels(31, 5, 2, 1, GL_BGRA_EXT, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ((std::vector<uint8_t>(px, px + 8)), (std::vector<uint8_t>{0, 0, 255, 255, 255, 0, 0, 128}));
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px);  // not this buffer's pair
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
}

TEST_F(Pixels565, ReadsTheRgb565ReadFormatExactly) {
  paint();
  EXPECT_EQ(read_format(), std::make_pair(GL_RGB, GL_UNSIGNED_SHORT_5_6_5));
  uint16_t px[2] = {};
  glReadPixels(31, 5, 2, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(px[0], 0xF800);
  EXPECT_EQ(px[1], 0x001F);
  uint32_t rgba8 = 0;
  glReadPixels(40, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &rgba8);
  EXPECT_EQ(rgba8, rgba(0, 0, 255, 255));  // no alpha in the buffer: 1
  glReadPixels(40, 5, 1, 1, GL_BGRA_EXT, GL_UNSIGNED_SHORT_1_5_5_5_REV_EXT, px);  // EXT_read_format_bgra
  EXPECT_EQ(px[0], 0x801F);  // A in bit 15, B in the low bits
  glReadPixels(40, 5, 1, 1, GL_BGRA_EXT, GL_UNSIGNED_SHORT_4_4_4_4_REV_EXT, px);
  EXPECT_EQ(px[0], 0xF00F);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  glReadPixels(0, 0, 1, 1, GL_BGRA_EXT, GL_UNSIGNED_SHORT_5_6_5, px);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
}

TEST_F(Pixels, PackAlignmentAndRectanglesPartlyOutsideLeaveTheRestUntouched) {
  paint();
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  std::vector<uint8_t> px(8 * 3, 0xEE);  // 3 rows of 1 BGRA texel, padded to 8 bytes
  glReadPixels(63, 62, 1, 3, GL_BGRA_EXT, GL_UNSIGNED_BYTE, px.data());  // the top row lies outside
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  const std::vector<uint8_t> blue = {255, 0, 0, 128, 0xEE, 0xEE, 0xEE, 0xEE};  // B, G, R, A
  EXPECT_EQ((std::vector<uint8_t>(px.begin(), px.begin() + 8)), blue);
  EXPECT_EQ((std::vector<uint8_t>(px.begin() + 8, px.begin() + 16)), blue);
  EXPECT_EQ((std::vector<uint8_t>(px.begin() + 16, px.end())), std::vector<uint8_t>(8, 0xEE));
  std::vector<uint32_t> wide(4, 0xDEADBEEF);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(-2, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, wide.data());
  EXPECT_EQ(wide, (std::vector<uint32_t>{0xDEADBEEF, 0xDEADBEEF, rgba(255, 0, 0), rgba(255, 0, 0)}));
  glReadPixels(1000, 1000, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, wide.data());  // wholly outside: nothing
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(Pixels, ReadPixelsErrors) {
  uint32_t px = 0;
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glPixelStorei(GL_PACK_ALIGNMENT, 3);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glPixelStorei(0x1234, 4);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
}

TEST_F(Pixels, CopyTexImageTakesTheBaseFormatAtTheBuffersPrecision) {
  paint();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 30, 10, 4, 2, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::RGBA8888);
  const std::vector<uint8_t> red = {255, 0, 0, 255}, blue = {0, 0, 255, 128};
  std::vector<uint8_t> row;
  for (const auto* c : {&red, &red, &blue, &blue}) row.insert(row.end(), c->begin(), c->end());
  std::vector<uint8_t> want = row;
  want.insert(want.end(), row.begin(), row.end());
  EXPECT_EQ(texels(bound(), 0), want);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 31, 0, 2, 1, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::LA88);
  EXPECT_EQ(texels(bound(), 0), (std::vector<uint8_t>{255, 255, 0, 128}));  // L = R
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 32, 0, 1, 1, 0);
  EXPECT_EQ(texels(bound(), 0), (std::vector<uint8_t>{128}));
}

TEST_F(Pixels, CopyTexImagePartlyOutsideTheBufferZeroesTheRest) {
  paint();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, -1, 0, 2, 1, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::RGB888);
  EXPECT_EQ(texels(bound(), 0), (std::vector<uint8_t>{0, 0, 0, 255, 0, 0}));
}

TEST_F(Pixels, CopyTexSubImageUpdatesARectangleAndChecksItsRange) {
  paint();
  const std::vector<uint8_t> zeros(4 * 4 * 3, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, zeros.data());
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 40, 40, 1, 1);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  std::vector<uint8_t> want = zeros;
  want[15 * 3 + 2] = 255;
  EXPECT_EQ(texels(bound(), 0), want);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 40, 40, 2, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);  // level 1 undefined
  glCopyTexSubImage2D(0x1234, 0, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(texels(bound(), 0), want);
}

TEST_F(Pixels, CopyTexImageErrors) {
  glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB565_OES, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 3, 4, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGB, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCopyTexImage2D(0x1234, 0, GL_RGB, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(bound().bytes, 0u);
}

TEST_F(Pixels565, CopyNeedingAlphaFromABufferWithoutItIsInvalidOperation) {
  paint();
  for (GLenum f : {GL_RGBA, GL_ALPHA, GL_LUMINANCE_ALPHA}) {
    glCopyTexImage2D(GL_TEXTURE_2D, 0, f, 0, 0, 4, 4, 0);
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION) << std::hex << f;
  }
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::RGB565);  // the buffer's precision
  const std::vector<uint8_t> t = texels(bound(), 0);
  EXPECT_EQ(t[0] | t[1] << 8, 0xF800);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 1, 1, 0);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

}  // namespace
