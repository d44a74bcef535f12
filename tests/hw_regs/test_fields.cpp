// The field helpers and the texture layout that driver and model share.
#include <gtest/gtest.h>

#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/emdavid_regs_table.h"
#include "hw_regs/texture_layout.h"
#include "hw_regs/vb_packet.h"

namespace em = hw::emdavid;

TEST(Field, PutGetSetRoundTripWithoutTouchingNeighbours) {
  uint32_t w = 0xFFFFFFFFu;
  w = em::STENCIL::REF.set(w, 0x5A);
  EXPECT_EQ(em::STENCIL::REF.get(w), 0x5Au);
  EXPECT_EQ(w & ~em::STENCIL::REF.mask(), 0xFFFFFFFFu & ~em::STENCIL::REF.mask());
  EXPECT_EQ(em::STENCIL::FUNC.get(em::STENCIL::FUNC.put(em::CompareFunc::GEQUAL)), em::CompareFunc::GEQUAL);
  EXPECT_EQ(em::ERROR_INFO::VALUE.mask(), 0xFFFFFFFFu);
}

TEST(Field, FitsRejectsValuesWiderThanTheField) {
  EXPECT_TRUE(em::FB_SIZE::WIDTH.fits(4095));
  EXPECT_FALSE(em::FB_SIZE::WIDTH.fits(4096));
}

TEST(RegisterTable, ResetValuesAgreeWithTheGeneratedConstants) {
  for (const auto& r : em::kRegisters) {
    if (r.offset == em::DEPTH::kOffset) {
      EXPECT_EQ(r.reset, em::DEPTH::kReset) << r.name;
    }
    if (r.offset == em::TEX_CTRL::offset(1)) {
      EXPECT_EQ(r.reset, em::TEX_CTRL::kReset) << r.name;
    }
    EXPECT_EQ(r.reset & ~r.defined_bits, 0u) << r.name << " resets undefined bits";
  }
  EXPECT_EQ(em::ID::kReset >> 16, em::kDeviceId);
}

TEST(RegisterTable, OffsetsAreStrictlyIncreasingAndInsideTheWindow) {
  uint32_t prev = 0;
  bool first = true;
  for (const auto& r : em::kRegisters) {
    if (!first) {
      EXPECT_GT(r.offset, prev) << r.name;
    }
    EXPECT_LT(r.offset, em::kWindowBytes) << r.name;
    prev = r.offset;
    first = false;
  }
}

TEST(BoardMap, WindowsLieAboveTheLargestGraphicsMemory) {
  namespace m = hw::board::map;
  EXPECT_LE(m::kGmemBase + m::kGmemMaxBytes, m::kEmdavidBase);
  EXPECT_LT(m::kEmdavidBase, m::kShaderBase);
  EXPECT_LT(m::kShaderBase, m::kVolumeBase);
  EXPECT_LT(m::kVolumeBase, m::kBoardBase);
}

TEST(TextureLayout, LevelsFollowLevelZeroOnSixteenByteBoundaries) {
  // 8x4 RGBA8888: level 0 = 128 B, level 1 (4x2) = 32 B, level 2 (2x1) = 8 B -> 16, level 3 (1x1) = 4 B.
  const auto f = em::TexFormat::RGBA8888;
  EXPECT_EQ(em::level_offset(f, 3, 2, 0), 0u);
  EXPECT_EQ(em::level_offset(f, 3, 2, 1), 128u);
  EXPECT_EQ(em::level_offset(f, 3, 2, 2), 160u);
  EXPECT_EQ(em::level_offset(f, 3, 2, 3), 176u);
  EXPECT_EQ(em::texture_bytes(f, 3, 2, 4), 192u);
  // L8 1x1 levels are one byte each but still start 16 bytes apart.
  EXPECT_EQ(em::level_offset(em::TexFormat::L8, 0, 0, 2), 32u);
}

TEST(VbPacket, RecordWordsCountEveryAttribute) {
  namespace vb = em::vb;
  EXPECT_EQ(vb::record_words(0), 3u);
  EXPECT_EQ(vb::record_words(vb::kAttrAll), 14u);
  EXPECT_EQ(vb::record_words(vb::kAttrQ | vb::kAttrTex1), 6u);
  EXPECT_EQ(vb::record_words(vb::kAttrTex0 | vb::kAttrR0), 6u);
  EXPECT_EQ(vb::record_words(vb::kAttrTex1 | vb::kAttrQ1 | vb::kAttrR1), 7u);
  // A unit's R or Q word without its S, T is malformed.
  EXPECT_TRUE(vb::attrs_consistent(vb::kAttrAll));
  EXPECT_FALSE(vb::attrs_consistent(vb::kAttrQ0));
  EXPECT_FALSE(vb::attrs_consistent(vb::kAttrTex0 | vb::kAttrR1));
  EXPECT_FALSE(vb::attrs_consistent(vb::kAttrAll << 1));
  const uint32_t p = vb::packet(em::Opcode::TRIANGLES, vb::kAttrColor, 9);
  EXPECT_EQ(em::PKT_HEADER::OPCODE.get(p), em::Opcode::TRIANGLES);
  EXPECT_EQ(em::PKT_HEADER::ATTRS.get(p), vb::kAttrColor);
  EXPECT_EQ(em::PKT_HEADER::COUNT.get(p), 9u);
}
