#include "common.h"

namespace {

using ddi::TextureHeap;

TEST(TextureHeap, AllocatesFirstFitOn16ByteBoundaries) {
  TextureHeap h;
  ASSERT_TRUE(h.init(0x1000, 0x2000, 16));
  uint32_t a = 0, b = 0;
  ASSERT_EQ(h.alloc(1, &a), TextureHeap::Result::ok);
  ASSERT_EQ(h.alloc(100, &b), TextureHeap::Result::ok);
  EXPECT_EQ(a, 0x1000u);
  EXPECT_EQ(b, 0x1010u);
  EXPECT_EQ(h.free_bytes(), 0x1000u - 16 - 112);
  EXPECT_TRUE(h.contains(b, 112));
  EXPECT_FALSE(h.contains(b, 113));
}

TEST(TextureHeap, FreeingCoalescesWithBothNeighbours) {
  TextureHeap h;
  ASSERT_TRUE(h.init(0, 0x300, 16));
  uint32_t a, b, c;
  ASSERT_EQ(h.alloc(0x100, &a), TextureHeap::Result::ok);
  ASSERT_EQ(h.alloc(0x100, &b), TextureHeap::Result::ok);
  ASSERT_EQ(h.alloc(0x100, &c), TextureHeap::Result::ok);
  EXPECT_EQ(h.largest_free(), 0u);
  EXPECT_TRUE(h.free(a));
  EXPECT_TRUE(h.free(c));
  EXPECT_EQ(h.largest_free(), 0x100u);
  EXPECT_EQ(h.block_count(), 3u);
  EXPECT_TRUE(h.free(b));
  EXPECT_EQ(h.block_count(), 1u);
  EXPECT_EQ(h.largest_free(), 0x300u);
  uint32_t all;
  EXPECT_EQ(h.alloc(0x300, &all), TextureHeap::Result::ok);
  EXPECT_EQ(all, 0u);
}

TEST(TextureHeap, RefusesDoubleFreeAndUnknownAddresses) {
  TextureHeap h;
  ASSERT_TRUE(h.init(0, 0x100, 4));
  uint32_t a;
  ASSERT_EQ(h.alloc(0x20, &a), TextureHeap::Result::ok);
  EXPECT_FALSE(h.free(a + 16));
  EXPECT_TRUE(h.free(a));
  EXPECT_FALSE(h.free(a));
}

TEST(TextureHeap, ExhaustionOfSpaceAndOfBlockRecordsAreDistinct) {
  TextureHeap h;
  ASSERT_TRUE(h.init(0, 0x100, 3));
  uint32_t a;
  EXPECT_EQ(h.alloc(0x110, &a), TextureHeap::Result::no_space);
  ASSERT_EQ(h.alloc(0x10, &a), TextureHeap::Result::ok);
  ASSERT_EQ(h.alloc(0x10, &a), TextureHeap::Result::ok);
  // Two used blocks and the free rest fill the three records.
  EXPECT_EQ(h.alloc(0x10, &a), TextureHeap::Result::no_record);
  EXPECT_EQ(h.alloc(0xE0, &a), TextureHeap::Result::ok) << "an exact fit needs no new record";
  EXPECT_EQ(h.alloc(0x10, &a), TextureHeap::Result::no_space);
}

TEST(DeviceTextures, OutOfMemoryNamesTheSizes) {
  fake::FakeBoard board(4u << 20);
  ddi::Device dev;
  ASSERT_EQ(dev.init(&board, fake::short_timeouts()), ddi::Status::ok);
  uint32_t addr;
  EXPECT_EQ(dev.texture_alloc(8u << 20, &addr), ddi::Status::out_of_memory);
  const std::string m = dev.last_error().message;
  EXPECT_NE(m.find("8388608 bytes"), std::string::npos) << m;
  EXPECT_NE(m.find(std::to_string(dev.heap().largest_free())), std::string::npos) << m;
}

TEST(DeviceTextures, UploadGoesToGraphicsMemoryAndFlushesTheTextureCache) {
  fake::FakeBoard board;
  ddi::Device dev;
  ASSERT_EQ(dev.init(&board, fake::short_timeouts()), ddi::Status::ok);
  uint32_t addr = 0;
  ASSERT_EQ(dev.texture_alloc(64, &addr), ddi::Status::ok);
  EXPECT_EQ(addr % 16, 0u);
  uint8_t texels[64];
  for (int i = 0; i < 64; ++i) texels[i] = static_cast<uint8_t>(i * 3);
  ASSERT_EQ(dev.texture_upload(addr, texels, 64), ddi::Status::ok) << dev.last_error().message;
  EXPECT_EQ(std::memcmp(board.gmem() + addr, texels, 64), 0);
  EXPECT_TRUE(board.commands & hw::emdavid::COMMAND::FLUSH.mask());
  EXPECT_EQ(dev.texture_upload(addr + 32, texels, 64), ddi::Status::invalid_argument);
  dev.texture_free(addr);
  EXPECT_EQ(dev.texture_upload(addr, texels, 64), ddi::Status::invalid_argument);
  dev.texture_free(dev.default_surface().color[0]);
  EXPECT_EQ(dev.last_error().status, ddi::Status::invalid_argument) << "a colour buffer is not a texture";
}

}  // namespace
