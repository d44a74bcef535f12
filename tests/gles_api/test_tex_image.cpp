// 2D texture images on the real driver: every ES 1.1 format/type pair
// stored byte for byte in its hardware format, unpack alignment, the errors
// of glTexImage2D / glTexSubImage2D with state unchanged, sub-images of
// another type converted, re-specification, GL_GENERATE_MIPMAP's box
// filter, parameters in every form, names beyond the pool size and
// completeness.
#include <cstring>

#include "tex_fixture.h"

namespace {

namespace em = hw::emdavid;

struct Pair {
  GLenum format, type;
  em::TexFormat stored;
  uint32_t bpp;
};

constexpr Pair kPairs[] = {
    {GL_RGBA, GL_UNSIGNED_BYTE, em::TexFormat::RGBA8888, 4},
    {GL_RGB, GL_UNSIGNED_BYTE, em::TexFormat::RGB888, 3},
    {GL_LUMINANCE, GL_UNSIGNED_BYTE, em::TexFormat::L8, 1},
    {GL_ALPHA, GL_UNSIGNED_BYTE, em::TexFormat::A8, 1},
    {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, em::TexFormat::LA88, 2},
    {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, em::TexFormat::RGB565, 2},
    {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, em::TexFormat::RGBA4444, 2},
    {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, em::TexFormat::RGBA5551, 2},
};

std::vector<uint8_t> pattern(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 37 + 11);
  return v;
}

using TexImage = TexTest;

TEST_F(TexImage, EveryFormatTypePairIsStoredByteForByteInItsHardwareFormat) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const Pair& p : kPairs) {
    const std::vector<uint8_t> src = pattern(8 * 4 * p.bpp);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(p.format), 8, 4, 0, p.format, p.type, src.data());
    ASSERT_EQ(glGetError(), GL_NO_ERROR) << std::hex << p.format << " " << p.type;
    EXPECT_EQ(bound().format, p.stored);
    EXPECT_EQ(texels(bound(), 0), src) << std::hex << p.format << " " << p.type;
  }
}

TEST_F(TexImage, UnpackAlignmentSkipsTheRowPadding) {
  // 3-byte RGB rows of 2 texels = 6 bytes, padded to 8 under alignment 4.
  const uint8_t src[] = {1, 2, 3, 4, 5, 6, 0xEE, 0xEE, 7, 8, 9, 10, 11, 12, 0xEE, 0xEE};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(texels(bound(), 0), (std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
}

struct ImageCase {
  const char* what;
  GLenum target;
  GLint level, internalformat;
  GLsizei w, h;
  GLint border;
  GLenum format, type;
  GLenum error;
};

TEST_F(TexImage, TexImageErrorsAreTheSpecsAndLeaveTheTextureAlone) {
  const uint8_t data[64 * 4] = {};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  const ImageCase cases[] = {
      {"bad target", 0x1234, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {"unknown format", GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {"unknown type", GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_FLOAT, GL_INVALID_ENUM},
      {"565 with RGBA", GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION},
      {"4444 with RGB", GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, GL_INVALID_OPERATION},
      {"5551 with L", GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT_5_5_5_1,
       GL_INVALID_OPERATION},
      {"internalformat != format", GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_OPERATION},
      {"internalformat 3 (GL 1.0 style)", GL_TEXTURE_2D, 0, 3, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"sized internalformat", GL_TEXTURE_2D, 0, GL_RGBA8_OES, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"negative level", GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"level past log2(max)", GL_TEXTURE_2D, 12, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"border 1", GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"negative width", GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"non power of two", GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"wider than max", GL_TEXTURE_2D, 0, GL_RGBA, 4096, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"absurd", GL_TEXTURE_2D, 0, GL_RGBA, 1 << 30, 1 << 30, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {"level 3 wider than max >> 3", GL_TEXTURE_2D, 3, GL_RGBA, 512, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
       GL_INVALID_VALUE},
      {"non-square cube face", GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE,
       GL_INVALID_VALUE},
  };
  const gles::TextureObject before = bound();
  for (const ImageCase& c : cases) {
    glTexImage2D(c.target, c.level, c.internalformat, c.w, c.h, c.border, c.format, c.type, data);
    EXPECT_EQ(glGetError(), c.error) << c.what;
    EXPECT_EQ(bound().addr, before.addr) << c.what;
    EXPECT_EQ(bound().levels_defined[0], before.levels_defined[0]) << c.what;
    EXPECT_EQ(bound().format, before.format) << c.what;
  }
}

TEST_F(TexImage, NullDataAllocatesTheLevelWithUndefinedContents) {
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 8, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, nullptr);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_NE(bound().bytes, 0u);
  EXPECT_EQ(bound().levels_defined[0], 1u);
  EXPECT_EQ(bound().format, em::TexFormat::RGB565);
}

TEST_F(TexImage, MoreThanGraphicsMemoryHoldsIsOutOfMemoryAndNoCrash) {
  // 2048 x 2048 RGBA with its chain is 22 MiB; the board has 8 MiB.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY);
  EXPECT_EQ(bound().bytes, 0u);
}

TEST_F(TexImage, RespecifyingWithAnotherSizeOrFormatReallocatesTheChain) {
  const std::vector<uint8_t> src = pattern(16 * 16 * 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
  EXPECT_EQ(bound().levels_defined[0], 3u);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, src.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::L8);
  EXPECT_EQ(bound().log2_w, 2);
  EXPECT_EQ(bound().log2_h, 1);
  EXPECT_EQ(bound().levels_defined[0], 1u);  // the old level 1 belonged to the old chain
  EXPECT_EQ(texels(bound(), 0), std::vector<uint8_t>(src.begin(), src.begin() + 8));
  // A level that fits the chain uploads in place and keeps the others.
  glTexImage2D(GL_TEXTURE_2D, 2, GL_LUMINANCE, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, src.data());
  EXPECT_EQ(bound().levels_defined[0], 5u);
}

// A 1x1 level 2 "matches" a 1x2 level 0 once sizes clamp at 1, but the chain
// of a 1x2 texture has two levels: level 2 lies past its end and must start a
// larger chain, not be written beyond the allocation (found by the seeded
// random-call test, seed 1).
TEST_F(TexImage, ALevelPastTheEndOfTheChainStartsALargerChain) {
  const std::vector<uint8_t> src = pattern(16);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 1, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, src.data());
  glTexImage2D(GL_TEXTURE_2D, 2, GL_LUMINANCE_ALPHA, 1, 1, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, src.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().levels_defined[0], 4u);
  EXPECT_EQ(texels(bound(), 2), std::vector<uint8_t>(src.begin(), src.begin() + 2));
}

TEST_F(TexImage, SubImageReplacesOnlyItsRectangle) {
  std::vector<uint8_t> base(4 * 4 * 4, 0x10);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, base.data());
  const std::vector<uint8_t> patch = pattern(2 * 2 * 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, patch.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  std::vector<uint8_t> want = base;
  for (int y = 0; y < 2; ++y) std::memcpy(&want[((2 + y) * 4 + 1) * 4], &patch[y * 8], 8);
  EXPECT_EQ(texels(bound(), 0), want);
}

TEST_F(TexImage, SubImageOfAnotherTypeIsConvertedToTheStoredFormat) {
  std::vector<uint8_t> base(2 * 2 * 4, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, base.data());
  // RGBA4444 0xF8C1: R 15 -> 255, G 8 -> 136, B 12 -> 204, A 1 -> 17.
  const uint16_t patch = 0xF8C1;
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &patch);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  const std::vector<uint8_t> t = texels(bound(), 0);
  EXPECT_EQ((std::vector<uint8_t>(t.begin() + 4, t.begin() + 8)), (std::vector<uint8_t>{255, 136, 204, 17}));
  EXPECT_EQ(t[0], 0);
}

TEST_F(TexImage, SubImageErrorsAreTheSpecs) {
  std::vector<uint8_t> data(4 * 4 * 4, 0x33);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);  // no level 0 yet
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const std::vector<uint8_t> before = texels(bound(), 0);
  struct Case {
    GLint level, x, y;
    GLsizei w, h;
    GLenum format, type, error;
  } cases[] = {
      {0, 1, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {0, 0, 3, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {-1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_OPERATION},  // level 1 undefined
      {0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, GL_INVALID_OPERATION},   // not the texture's format
      {0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION},
      {0, 0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {0, 0, 0, 1, 1, GL_RGBA, 0x1234, GL_INVALID_ENUM},
  };
  const uint8_t other[64] = {0xAA};
  for (const Case& c : cases) {
    glTexSubImage2D(GL_TEXTURE_2D, c.level, c.x, c.y, c.w, c.h, c.format, c.type, other);
    EXPECT_EQ(glGetError(), c.error) << c.level << " " << c.x << " " << c.y << " " << c.w << "x" << c.h;
  }
  glTexSubImage2D(0x1234, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, other);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, other);  // empty, at the edge
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(texels(bound(), 0), before);
}

TEST_F(TexImage, GenerateMipmapBoxFiltersEveryLevelOnEachLevelZeroChange) {
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  // 4 x 2 luminance: level 1 is 2 x 1 of 2x2 averages, level 2 the 1 x 1
  // average of those (rounded half up at each step).
  const uint8_t l0[] = {0, 10, 100, 200, 20, 31, 50, 51};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().levels_defined[0], 7u);
  EXPECT_EQ(texels(bound(), 1), (std::vector<uint8_t>{15, 100}));  // (0+10+20+31+2)/4, (100+200+50+51+2)/4
  EXPECT_EQ(texels(bound(), 2), (std::vector<uint8_t>{58}));       // (15+100+15+100+2)/4
  // A sub-image of level 0 rebuilds the chain too.
  const uint8_t patch[] = {255, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, patch);
  EXPECT_EQ(texels(bound(), 1), (std::vector<uint8_t>{140, 100}));  // (255+255+20+31+2)/4
  GLint v = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v);
  EXPECT_EQ(v, GL_TRUE);
}

TEST_F(TexImage, GenerateMipmapOesFiltersRgbaChannelsIndependently) {
  const uint32_t l0[] = {rgba(255, 0, 0, 0), rgba(0, 255, 0, 64), rgba(0, 0, 255, 128), rgba(1, 1, 1, 255)};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, l0);
  glGenerateMipmapOES(GL_TEXTURE_2D);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(texels(bound(), 1), (std::vector<uint8_t>{64, 64, 64, 112}));
  glGenerateMipmapOES(0x1234);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  GLuint empty = 0;
  glGenTextures(1, &empty);
  glBindTexture(GL_TEXTURE_2D, empty);
  glGenerateMipmapOES(GL_TEXTURE_2D);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);  // no level 0
}

TEST_F(TexImage, ParametersInEveryFormAndTheirErrors) {
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLfloat>(GL_LINEAR_MIPMAP_NEAREST));
  glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // enums unscaled in the x form
  const GLint clamp = GL_CLAMP_TO_EDGE;
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &clamp);
  const GLfixed wrap_t = GL_CLAMP_TO_EDGE;
  glTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &wrap_t);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  GLint iv[4] = {};
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv);
  EXPECT_EQ(iv[0], GL_LINEAR_MIPMAP_NEAREST);
  GLfloat fv[4] = {};
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, fv);
  EXPECT_EQ(fv[0], static_cast<GLfloat>(GL_NEAREST));
  GLfixed xv[4] = {};
  glGetTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, xv);
  EXPECT_EQ(xv[0], GL_CLAMP_TO_EDGE);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, iv);
  EXPECT_EQ(iv[0], GL_CLAMP_TO_EDGE);

  // The crop rectangle: integers as given, floats and fixed truncated (Mesa).
  const GLint crop[4] = {1, 2, -3, 4};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, iv);
  EXPECT_EQ((std::vector<GLint>(iv, iv + 4)), (std::vector<GLint>{1, 2, -3, 4}));
  const GLfloat cropf[4] = {1.5f, 2.5f, 3.7f, -4.2f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, cropf);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, iv);
  EXPECT_EQ((std::vector<GLint>(iv, iv + 4)), (std::vector<GLint>{1, 2, 3, -4}));
  const GLfixed cropx[4] = {65536, 2 * 65536 + 32768, 3, -65536};
  glTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, cropx);
  glGetTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, xv);
  EXPECT_EQ((std::vector<GLfixed>(xv, xv + 4)), (std::vector<GLfixed>{65536, 2 * 65536, 0, -65536}));
  ASSERT_EQ(glGetError(), GL_NO_ERROR);

  const gles::TextureObject before = bound();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, 1);  // only the v forms take it
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, 0x1234);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 0x2900);  // GL_CLAMP is not ES
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT_OES);  // not claimed
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, 9729.5f);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glGetTexParameteriv(GL_TEXTURE_2D, 0x1234, iv);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(bound().min_filter, before.min_filter);
  EXPECT_EQ(bound().mag_filter, before.mag_filter);
  EXPECT_EQ(bound().wrap_s, before.wrap_s);
  EXPECT_EQ(bound().crop_rect[0], before.crop_rect[0]);
}

TEST_F(TexImage, AnyNameBindsAndTheLowestFreeNamesAreGenerated) {
  glBindTexture(GL_TEXTURE_2D, 100000);  // names are not pool indices
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_TRUE(glIsTexture(100000));
  GLint b = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
  EXPECT_EQ(b, 100000);
  glBindTexture(GL_TEXTURE_2D, 2);
  GLuint names[3] = {};
  glGenTextures(3, names);
  EXPECT_EQ(names[0], 1u);
  EXPECT_EQ(names[1], 3u);
  EXPECT_EQ(names[2], 4u);
  EXPECT_FALSE(glIsTexture(3));  // generated, not yet bound: no object (GL, Mesa)
  glBindTexture(GL_TEXTURE_2D, 3);
  EXPECT_TRUE(glIsTexture(3));
  glBindTexture(GL_TEXTURE_2D, 2);
  EXPECT_FALSE(glIsTexture(0));
  EXPECT_FALSE(glIsTexture(5));
  glBindTexture(GL_TEXTURE_CUBE_MAP_OES, 2);  // 2 is a 2D texture now
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glDeleteTextures(1, names + 0);
  glDeleteTextures(1, names + 0);  // deleting an unused name is ignored
  const GLuint two = 2;
  glDeleteTextures(1, &two);  // the bound texture: the unit falls back to 0
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
  EXPECT_EQ(b, 0);
  EXPECT_FALSE(glIsTexture(2));
  glGenTextures(-1, names);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glDeleteTextures(-1, names);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glBindTexture(0x1234, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
}

TEST_F(TexImage, AFullPoolIsOutOfMemoryForGenAndBind) {
  std::vector<GLuint> names(gles::kMaxTextures - 1);
  glGenTextures(static_cast<GLsizei>(names.size()), names.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  GLuint one = 0;
  glGenTextures(1, &one);
  EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY);
  glBindTexture(GL_TEXTURE_2D, 77777);
  EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY);
  glDeleteTextures(1, &names[10]);
  glBindTexture(GL_TEXTURE_2D, 77777);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TexImage, AnIncompleteTextureTurnsTexturingOffForItsUnit) {
  const uint32_t texel[4 * 4] = {};
  glEnable(GL_TEXTURE_2D);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  gles::validate(ctx());
  EXPECT_FALSE(ctx().derived.tex_active[0]);  // NEAREST_MIPMAP_LINEAR needs levels 1 and 2
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  gles::validate(ctx());
  EXPECT_TRUE(ctx().derived.tex_active[0]);
  EXPECT_EQ(ctx().derived.raster.tex[0].levels, 3);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gles::validate(ctx());
  EXPECT_TRUE(ctx().derived.tex_active[0]);
  EXPECT_EQ(ctx().derived.raster.tex[0].levels, 1);
  // A level of another format restarts the chain: level 0 is gone.
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texel);
  gles::validate(ctx());
  EXPECT_FALSE(ctx().derived.tex_active[0]);
  glDisable(GL_TEXTURE_2D);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texel);
  gles::validate(ctx());
  EXPECT_FALSE(ctx().derived.tex_active[0]);  // complete, but the unit is off
}

TEST_F(TexImage, SampledTextureColoursTheQuad) {
  const uint32_t texel[2 * 2] = {rgba(255, 0, 0), rgba(0, 255, 0), rgba(0, 0, 255), rgba(255, 255, 255)};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  draw_textured_quad();
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(pixel(8, 8), rgba(255, 0, 0));
  EXPECT_EQ(pixel(56, 8), rgba(0, 255, 0));
  EXPECT_EQ(pixel(8, 56), rgba(0, 0, 255));
  EXPECT_EQ(pixel(56, 56), rgba(255, 255, 255));
}

}  // namespace
