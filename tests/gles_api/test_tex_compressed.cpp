// Compressed textures: ETC1 blocks against texels decoded by hand from the
// OES_compressed_ETC1_RGB8_texture rules, paletted chains (negative levels)
// stored as their palette entries, the size and level errors, and the
// GL_INVALID_OPERATION of every sub-image update of a compressed texture.
#include <algorithm>
#include <cstring>
#include <initializer_list>

#include "compressed.h"
#include "tex_fixture.h"

namespace {

namespace em = hw::emdavid;

// Individual mode, no flip: base colours 4:4:4 (x17), tables 1 and 2, every
// pixel index 0 (+small modifier: +5 left, +9 right).
constexpr uint8_t kIndividual[8] = {0x12, 0x34, 0x56, 0x28, 0, 0, 0, 0};
// Differential mode, flipped (top/bottom halves): R 16 / 16-1, G 0 / 0,
// B 31 / 31-4 (5-bit, expanded by replication: 132/123, 0/0, 255/222);
// tables 7 (top) and 0 (bottom). Texel (0,0): index 3 (-183); texel (3,3):
// index 1 (+8); all others index 0 (+47 top, +2 bottom).
constexpr uint8_t kDifferential[8] = {0x87, 0x00, 0xFC, 0xE3, 0x00, 0x01, 0x80, 0x01};

TEST(Etc1, IndividualModeBlockDecodesToTheHandComputedTexels) {
  uint32_t t[16];
  gles::decode_etc1_block(kIndividual, t);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(t[y * 4 + x], x < 2 ? rgba(17 + 5, 51 + 5, 85 + 5) : rgba(34 + 9, 68 + 9, 102 + 9)) << x << "," << y;
}

TEST(Etc1, DifferentialFlippedBlockClampsAndPicksTheTableOfEachHalf) {
  uint32_t t[16];
  gles::decode_etc1_block(kDifferential, t);
  EXPECT_EQ(t[0], rgba(0, 0, 72));             // 132-183, 0-183, 255-183
  EXPECT_EQ(t[3 * 4 + 3], rgba(131, 8, 230));  // 123+8, 0+8, 222+8
  EXPECT_EQ(t[0 * 4 + 1], rgba(179, 47, 255));  // top half +47, B clamped
  EXPECT_EQ(t[1 * 4 + 3], rgba(179, 47, 255));
  EXPECT_EQ(t[2 * 4 + 0], rgba(125, 2, 224));  // bottom half +2
}

TEST(Etc1, AnOutOfRangeDifferentialColourFollowsMesasByteArithmetic) {
  // G base 0 with delta -4: -4 is no 5-bit value (undefined in the spec);
  // Mesa's uint8_t arithmetic gives 255, which the table then offsets.
  const uint8_t block[8] = {0xDC, 0x04, 0x65, 0xAA, 0x1F, 0xAD, 0x1D, 0x5A};
  uint32_t t[16];
  gles::decode_etc1_block(block, t);
  // Texel (2, 0): right sub-block, table 2, index 3 (-29): G = 255 - 29.
  EXPECT_EQ((t[2] >> 8) & 255, 226u);
}

using Compressed = TexTest;

TEST_F(Compressed, Etc1UploadStoresDecodedRgb888IncludingAPartialBlock) {
  // 8 x 2: two blocks in a row, only their top two texel rows used.
  uint8_t data[16];
  std::memcpy(data, kIndividual, 8);
  std::memcpy(data + 8, kDifferential, 8);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 8, 2, 0, sizeof data, data);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::RGB888);
  const std::vector<uint8_t> t = texels(bound(), 0);
  ASSERT_EQ(t.size(), 8u * 2u * 3u);
  const uint8_t* first = &t[0];
  EXPECT_EQ((std::vector<uint8_t>(first, first + 3)), (std::vector<uint8_t>{22, 56, 90}));
  const uint8_t* fifth = &t[4 * 3];  // texel (4, 0) = (0, 0) of the second block
  EXPECT_EQ((std::vector<uint8_t>(fifth, fifth + 3)), (std::vector<uint8_t>{0, 0, 72}));
  const uint8_t* row1 = &t[(8 + 2) * 3];  // texel (2, 1): right half of the first block
  EXPECT_EQ((std::vector<uint8_t>(row1, row1 + 3)), (std::vector<uint8_t>{43, 77, 111}));
}

TEST_F(Compressed, Etc1SizeErrorsAndNoSubImage) {
  uint8_t data[32] = {};
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 4, 4, 0, 9, data);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);  // one block is 8 bytes
  glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_ETC1_RGB8_OES, 4, 4, 0, 8, data);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 6, 6, 0, 32, data);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);  // no NPOT
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 4, 4, 1, 8, data);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  EXPECT_EQ(bound().bytes, 0u);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 4096, 4, 0, 1024 * 8, data);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);  // wider than the maximum
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 4, 4, 0, 8, nullptr);  // storage, contents undefined
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().levels_defined[0], 1u);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 2, 2, 0, 8, data);  // one partial block
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_ETC1_RGB8_OES, 8, data);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
}

TEST_F(Compressed, Palette4ChainFromANegativeLevelStoresPaletteEntries) {
  // PALETTE4_RGBA8, 4 x 2, level -2: levels 4x2 (4 bytes), 2x1 (1), 1x1 (1).
  std::vector<uint8_t> data(16 * 4 + 4 + 1 + 1);
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 4; ++c) data[i * 4 + c] = static_cast<uint8_t>(i * 16 + c);
  const uint8_t indices[] = {0x12, 0x34, 0x56, 0x7F, 0xA5, 0xE0};  // first texel in the high nibble
  std::memcpy(&data[64], indices, sizeof indices);
  glCompressedTexImage2D(GL_TEXTURE_2D, -2, GL_PALETTE4_RGBA8_OES, 4, 2, 0, static_cast<GLsizei>(data.size()),
                         data.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::RGBA8888);
  EXPECT_EQ(bound().levels_defined[0], 7u);
  auto entries = [&](std::initializer_list<int> idx) {
    std::vector<uint8_t> out;
    for (int i : idx)
      for (int c = 0; c < 4; ++c) out.push_back(data[i * 4 + c]);
    return out;
  };
  EXPECT_EQ(texels(bound(), 0), entries({1, 2, 3, 4, 5, 6, 7, 15}));
  EXPECT_EQ(texels(bound(), 1), entries({10, 5}));
  EXPECT_EQ(texels(bound(), 2), entries({14}));
}

TEST_F(Compressed, Palette8Rgb565StoresTheSixteenBitEntries) {
  std::vector<uint8_t> data(256 * 2 + 2);
  for (int i = 0; i < 256; ++i) {
    data[i * 2] = static_cast<uint8_t>(i);
    data[i * 2 + 1] = static_cast<uint8_t>(255 - i);
  }
  data[512] = 200;
  data[513] = 3;
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE8_R5_G6_B5_OES, 2, 1, 0, static_cast<GLsizei>(data.size()),
                         data.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(bound().format, em::TexFormat::RGB565);
  EXPECT_EQ(texels(bound(), 0), (std::vector<uint8_t>{200, 55, 3, 252}));
}

TEST_F(Compressed, PalettedErrorsAreTheExtensions) {
  std::vector<uint8_t> data(1024, 0);
  const GLsizei rgb8_4x4 = 16 * 3 + 8;
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, rgb8_4x4 - 1, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, rgb8_4x4 + 1, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_PALETTE4_RGB8_OES, 4, 4, 0, rgb8_4x4, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);  // positive levels do not exist
  glCompressedTexImage2D(GL_TEXTURE_2D, -3, GL_PALETTE4_RGB8_OES, 4, 4, 0, rgb8_4x4 + 2 + 1 + 1, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);  // 4x4 has 3 levels, not 4
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE8_RGBA8_OES, 3, 4, 0, 256 * 4 + 12, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, rgb8_4x4, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, rgb8_4x4, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glCompressedTexImage2D(0x1234, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, rgb8_4x4, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(bound().bytes, 0u);
  glCompressedTexImage2D(GL_TEXTURE_2D, -2, GL_PALETTE4_RGB8_OES, 4, 4, 0, rgb8_4x4 + 2 + 1, data.data());
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_PALETTE4_RGB8_OES, rgb8_4x4, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, 0x1234, rgb8_4x4, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, data.data());
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
}

TEST_F(Compressed, TheFormatQueryListsTheTenPalettedFormatsAndEtc1) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
  ASSERT_EQ(n, 11);
  GLint f[16] = {};
  glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, f);
  const std::vector<GLint> got(f, f + n);
  for (GLint want = GL_PALETTE4_RGB8_OES; want <= GL_PALETTE8_RGB5_A1_OES; ++want)
    EXPECT_NE(std::find(got.begin(), got.end(), want), got.end()) << std::hex << want;
  EXPECT_NE(std::find(got.begin(), got.end(), GL_ETC1_RGB8_OES), got.end());
}

}  // namespace
