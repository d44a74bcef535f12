#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "host_emu/board.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"

namespace {

namespace bm = hw::board::map;
namespace br = hw::board;
using host_emu::Board;
using host_emu::BoardParams;
using host_emu::BusError;

BoardParams small(uint32_t gmem = 1u << 20) {
  BoardParams p;
  p.gmem_bytes = gmem;
  return p;
}

TEST(Board, UnmappedAddressesAreBusErrorsCarryingTheAddress) {
  Board b(small());
  uint32_t v = 0;
  for (uint32_t addr : {0xE0000000u, bm::kEmdavidBase + hw::emdavid::kWindowBytes, bm::kShaderBase,
                        bm::kVolumeBase + 8, bm::kBoardBase + br::kWindowBytes, 0xFFFFFFFCu}) {
    const auto r = b.read32(addr, &v);
    EXPECT_EQ(r.error, BusError::unmapped) << std::hex << addr;
    EXPECT_EQ(r.addr, addr);
    EXPECT_EQ(b.write32(addr, 1).error, BusError::unmapped) << std::hex << addr;
  }
}

TEST(Board, MisalignedRegisterAndWordAccessesAreBusErrors) {
  Board b(small());
  uint32_t v = 0;
  const auto r = b.read32(bm::kBoardBase + br::SCRATCH::kOffset + 2, &v);
  EXPECT_EQ(r.error, BusError::misaligned);
  EXPECT_EQ(r.addr, bm::kBoardBase + br::SCRATCH::kOffset + 2);
  EXPECT_EQ(b.write32(bm::kEmdavidBase + 1, 0).error, BusError::misaligned);
  EXPECT_EQ(b.read32(0x101, &v).error, BusError::misaligned);
  // A burst may start anywhere in memory.
  uint8_t byte = 0x5A;
  EXPECT_TRUE(b.burst_write(0x101, &byte, 1).ok());
  EXPECT_EQ(b.gmem()[0x101], 0x5A);
}

TEST(Board, MemoryPastTheConfiguredSizeIsOutOfRangeIncludingWrappingBursts) {
  const uint32_t size = 1u << 20;
  Board b(small(size));
  uint32_t v = 0;
  EXPECT_TRUE(b.read32(size - 4, &v).ok());
  auto r = b.read32(size, &v);
  EXPECT_EQ(r.error, BusError::out_of_range);
  EXPECT_EQ(r.addr, size);
  std::vector<uint8_t> buf(64);
  r = b.burst_read(size - 32, buf.data(), 64);
  EXPECT_EQ(r.error, BusError::out_of_range);
  EXPECT_EQ(r.addr, size) << "the first byte that does not exist";
  // addr + bytes wraps past 2^32: must not look like a short, valid burst.
  r = b.burst_write(0x100, buf.data(), 0xFFFFFFF8u);
  EXPECT_EQ(r.error, BusError::out_of_range);
  EXPECT_EQ(r.addr, size);
  r = b.burst_read(size + 0x1000, buf.data(), 4);
  EXPECT_EQ(r.error, BusError::out_of_range);
  EXPECT_EQ(r.addr, size + 0x1000);
}

TEST(Board, BurstsIntoRegisterWindowsAreRefused) {
  Board b(small());
  uint32_t words[2] = {0, 0};
  const auto r = b.burst_write(bm::kEmdavidBase + 0x20, words, 8);
  EXPECT_EQ(r.error, BusError::register_burst);
  EXPECT_EQ(r.addr, bm::kEmdavidBase + 0x20);
  EXPECT_EQ(b.burst_read(bm::kShaderBase, words, 8).error, BusError::unmapped);
}

TEST(Board, ControlRegistersReportIdentitySizeAndClock) {
  BoardParams p = small(2u << 20);
  p.emdavid.clock_hz = 50e6;
  Board b(p);
  uint32_t v = 0;
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::BOARD_ID::kOffset, &v).ok());
  EXPECT_EQ(br::BOARD_ID::CODE.get(v), br::kDeviceId);
  EXPECT_EQ(br::BOARD_ID::KIND.get(v), br::BoardKind::EMULATED);
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::BOARD_VERSION::kOffset, &v).ok());
  EXPECT_EQ(v, br::BOARD_VERSION::kReset);
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::GMEM_SIZE::kOffset, &v).ok());
  EXPECT_EQ(v, 2u << 20);
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::CLOCK_HZ::kOffset, &v).ok());
  EXPECT_EQ(v, 50'000'000u);
  // Read-only registers ignore writes.
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::GMEM_SIZE::kOffset, 7).ok());
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::GMEM_SIZE::kOffset, &v).ok());
  EXPECT_EQ(v, 2u << 20);
}

TEST(Board, ScratchHoldsAValueUntilBoardReset) {
  Board b(small());
  uint32_t v = 0;
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCRATCH::kOffset, 0xCAFEF00D).ok());
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::SCRATCH::kOffset, &v).ok());
  EXPECT_EQ(v, 0xCAFEF00Du);
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::BOARD_RESET::kOffset, br::BOARD_RESET::ALL.put(1)).ok());
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::SCRATCH::kOffset, &v).ok());
  EXPECT_EQ(v, br::SCRATCH::kReset);
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::BOARD_RESET::kOffset, &v).ok());
  EXPECT_EQ(v, 0u) << "write-only reads 0";
}

TEST(Board, IrqSourcesFollowTheEmDavidInterruptLine) {
  namespace em = hw::emdavid;
  Board b(small());
  uint32_t v = 1;
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::IRQ_SOURCES::kOffset, &v).ok());
  EXPECT_EQ(v, 0u);
  EXPECT_FALSE(b.irq());
  // A clear command completes with CMD_DONE; with it enabled the line rises.
  ASSERT_TRUE(b.write32(bm::kEmdavidBase + em::INT_ENABLE::kOffset, em::INT_STATUS::CMD_DONE.mask()).ok());
  ASSERT_TRUE(b.write32(bm::kEmdavidBase + em::COMMAND::kOffset, em::COMMAND::FLUSH.put(1)).ok());
  EXPECT_TRUE(b.irq());
  ASSERT_TRUE(b.read32(bm::kBoardBase + br::IRQ_SOURCES::kOffset, &v).ok());
  EXPECT_EQ(br::IRQ_SOURCES::EMDAVID.get(v), 1u);
}

TEST(Board, RejectsAGraphicsMemorySizeThatIsNotAMultipleOf4K) {
  EXPECT_THROW(Board(small(4096 + 1)), std::invalid_argument);
  EXPECT_THROW(Board(small(0)), std::invalid_argument);
  EXPECT_NE(host_emu::check(small(1000)).find("gmem_bytes = 1000"), std::string::npos);
  EXPECT_EQ(host_emu::check(small(8192)), "");
}

TEST(Board, TheEmDavidWindowReachesTheModel) {
  namespace em = hw::emdavid;
  Board b(small());
  uint32_t v = 0;
  ASSERT_TRUE(b.read32(bm::kEmdavidBase + em::ID::kOffset, &v).ok());
  EXPECT_EQ(em::ID::DEVICE.get(v), em::kDeviceId);
}

}  // namespace

namespace {

uint32_t board_read(Board& b, uint32_t offset) {
  uint32_t v = 0;
  EXPECT_TRUE(b.read32(bm::kBoardBase + offset, &v).ok());
  return v;
}

TEST(BoardDisplay, FlipShowsTheBufferWritesItToTheSinkAndRefusesOneOutsideMemory) {
  const std::string dir = ::testing::TempDir() + "board_display_sink";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  BoardParams p = small(4u << 20);
  p.display_dir = dir;
  Board b(p);
  const uint32_t mode = board_read(b, br::DISPLAY_MODE::kOffset);
  const uint32_t w = br::DISPLAY_MODE::WIDTH.get(mode), h = br::DISPLAY_MODE::HEIGHT.get(mode);
  EXPECT_EQ(w, 640u);
  EXPECT_EQ(h, 480u);
  // An RGB565 buffer at 64 K whose bottom row is red, the rest blue.
  const uint32_t base = 64u << 10, stride = w * 2;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const uint16_t px = y == 0 ? 0xF800 : 0x001F;
      std::memcpy(b.gmem() + base + y * stride + x * 2, &px, 2);
    }
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCANOUT_BASE::kOffset, base).ok());
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCANOUT_STRIDE::kOffset, stride).ok());
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCANOUT_FORMAT::kOffset,
                        br::SCANOUT_FORMAT::FORMAT.put(br::ScanoutFormat::RGB565)).ok());
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCANOUT_FLIP::kOffset, 1).ok());
  uint32_t status = board_read(b, br::SCANOUT_STATUS::kOffset);
  EXPECT_EQ(br::SCANOUT_STATUS::FRAMES.get(status), 1u);
  EXPECT_EQ(br::SCANOUT_STATUS::ERROR.get(status), 0u);
  std::ifstream ppm(dir + "/frame_000000.ppm", std::ios::binary);
  std::string magic;
  uint32_t pw = 0, ph = 0, maxval = 0;
  ASSERT_TRUE(ppm >> magic >> pw >> ph >> maxval);
  EXPECT_EQ(magic, "P6");
  EXPECT_EQ(pw, w);
  EXPECT_EQ(ph, h);
  ppm.get();
  std::vector<unsigned char> rgb(size_t{w} * h * 3);
  ASSERT_TRUE(ppm.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size())));
  EXPECT_EQ(rgb[0], 0);  // the top row of the PPM is the top of the screen: blue
  EXPECT_EQ(rgb[2], 255);
  const size_t last = (size_t{h} - 1) * w * 3;  // the buffer's first row is the bottom: red
  EXPECT_EQ(rgb[last], 255);
  EXPECT_EQ(rgb[last + 2], 0);
  // A buffer reaching past graphics memory is refused and not shown.
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCANOUT_BASE::kOffset, b.gmem_bytes() - stride).ok());
  ASSERT_TRUE(b.write32(bm::kBoardBase + br::SCANOUT_FLIP::kOffset, 1).ok());
  status = board_read(b, br::SCANOUT_STATUS::kOffset);
  EXPECT_EQ(br::SCANOUT_STATUS::FRAMES.get(status), 1u);
  EXPECT_EQ(br::SCANOUT_STATUS::ERROR.get(status), 1u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_000001.ppm"));
  std::filesystem::remove_all(dir);
}

}  // namespace
