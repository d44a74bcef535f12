// The emulated NOR chip: erase and program semantics, range checks, the
// power-cut budget and the backing file, including a file that refuses writes.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "host_emu/flash.h"
#include "wire/crc32.h"

namespace {

using host_emu::Flash;
using host_emu::FlashError;
using host_emu::FlashParams;
using host_emu::FlashResult;

constexpr FlashParams kSmall{4096, 9};

TEST(FlashNor, ParamsOutsideTheirRangeAreRejectedWithTheValue) {
  EXPECT_NE(host_emu::check({3000, 9}).find("3000"), std::string::npos);
  EXPECT_NE(host_emu::check({4096, 2}).find("sector_count 2"), std::string::npos);
  EXPECT_EQ(host_emu::check({}), "");
  EXPECT_THROW(Flash({4096, 5000}), std::invalid_argument);
}

TEST(FlashNor, ANewChipIsErased) {
  const Flash f(kSmall);
  ASSERT_EQ(f.bytes(), 9u * 4096u);
  for (uint8_t b : f.contents()) ASSERT_EQ(b, 0xFF);
}

TEST(FlashNor, ProgramClearsBitsAndReadsBack) {
  Flash f(kSmall);
  const uint8_t data[4] = {0x12, 0x34, 0xFF, 0x00};
  ASSERT_TRUE(f.program(4096 + 10, data, 4).ok());
  uint8_t back[4];
  ASSERT_TRUE(f.read(4096 + 10, back, 4).ok());
  EXPECT_EQ(0, std::memcmp(back, data, 4));
  // Clearing more bits of a programmed byte is what NOR allows.
  const uint8_t fewer = 0x10;
  EXPECT_TRUE(f.program(4096 + 10, &fewer, 1).ok());
}

TEST(FlashNor, ProgramNeedingAZeroToOneBitIsRefusedAndWritesNothing) {
  Flash f(kSmall);
  const uint8_t first[2] = {0xF0, 0xF0};
  ASSERT_TRUE(f.program(8192, first, 2).ok());
  const uint8_t second[2] = {0x00, 0x0F};  // byte 1 needs bits set again
  const auto r = f.program(8192, second, 2);
  EXPECT_EQ(r.error, FlashError::not_erased);
  EXPECT_EQ(r.addr, 8193u);
  EXPECT_EQ(f.contents()[8192], 0xF0);  // byte 0 untouched too
}

TEST(FlashNor, EraseSetsWholeSectorsToFFAndOnlyThose) {
  Flash f(kSmall);
  std::vector<uint8_t> zeros(3 * 4096, 0);
  ASSERT_TRUE(f.program(4096, zeros.data(), static_cast<uint32_t>(zeros.size())).ok());
  ASSERT_TRUE(f.erase(8192, 4096).ok());
  EXPECT_EQ(f.contents()[8191], 0x00);
  EXPECT_EQ(f.contents()[8192], 0xFF);
  EXPECT_EQ(f.contents()[12287], 0xFF);
  EXPECT_EQ(f.contents()[12288], 0x00);
}

TEST(FlashNor, EraseOffSectorBoundariesIsMisaligned) {
  Flash f(kSmall);
  EXPECT_EQ(f.erase(100, 4096).error, FlashError::misaligned);
  const auto r = f.erase(4096, 100);
  EXPECT_EQ(r.error, FlashError::misaligned);
  EXPECT_EQ(r.addr, 4196u);
}

TEST(FlashNor, AccessesOffTheChipAreOutOfRangeIncludingWrapAround) {
  Flash f(kSmall);
  uint8_t b = 0;
  EXPECT_EQ(f.read(f.bytes(), &b, 1).error, FlashError::out_of_range);
  EXPECT_EQ(f.program(0xFFFFFFFFu, &b, 2).error, FlashError::out_of_range);
  EXPECT_EQ(f.erase(8 * 4096, 2 * 4096).error, FlashError::out_of_range);
  EXPECT_TRUE(f.read(f.bytes() - 1, &b, 1).ok());
}

TEST(FlashNor, PowerCutAfterNOperationsStopsEveryLaterWrite) {
  Flash f(kSmall);
  f.set_power_budget({2, UINT64_MAX});
  const uint8_t z = 0;
  EXPECT_TRUE(f.program(4096, &z, 1).ok());
  EXPECT_TRUE(f.erase(8192, 4096).ok());
  EXPECT_FALSE(f.powered());
  EXPECT_EQ(f.program(4097, &z, 1).error, FlashError::power_lost);
  EXPECT_EQ(f.erase(4096, 4096).error, FlashError::power_lost);
  EXPECT_EQ(f.contents()[4096], 0x00);  // the erase above never happened
  EXPECT_EQ(f.contents()[4097], 0xFF);
}

TEST(FlashNor, PowerCutInsideAProgramWritesOnlyItsFirstBytes) {
  Flash f(kSmall);
  f.set_power_budget({UINT32_MAX, 3});
  const uint8_t data[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const auto r = f.program(4096, data, 8);
  EXPECT_EQ(r.error, FlashError::power_lost);
  EXPECT_EQ(r.addr, 4096u + 3u);
  EXPECT_EQ(f.contents()[4098], 0x00);
  EXPECT_EQ(f.contents()[4099], 0xFF);
}

TEST(FlashNor, PowerCutInsideAnEraseLeavesThatSectorHalfErased) {
  Flash f(kSmall);
  std::vector<uint8_t> zeros(2 * 4096, 0);
  ASSERT_TRUE(f.program(4096, zeros.data(), 2 * 4096).ok());
  f.set_power_budget({UINT32_MAX, 4096 + 1000});
  const auto r = f.erase(4096, 2 * 4096);
  EXPECT_EQ(r.error, FlashError::power_lost);
  EXPECT_EQ(r.addr, 8192u + 1000u);
  EXPECT_EQ(f.contents()[8191], 0xFF);       // first sector erased whole
  EXPECT_EQ(f.contents()[8192 + 999], 0xFF);  // second one only in part
  EXPECT_EQ(f.contents()[8192 + 1000], 0x00);
}

TEST(FlashNor, WithContentsIsAPoweredRebootOfTheSameArray) {
  Flash f(kSmall);
  f.set_power_budget({0, 0});
  Flash rebooted = Flash::with_contents(kSmall, f.contents());
  const uint8_t z = 0;
  EXPECT_TRUE(rebooted.program(4096, &z, 1).ok());
  EXPECT_THROW(Flash::with_contents(kSmall, std::vector<uint8_t>(10)), std::invalid_argument);
}

class FlashFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("flash_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(FlashFile, ANewFileIsCreatedFormattedAndKeepsWritesAcrossReopen) {
  const std::string p = path("flash.bin");
  {
    Flash f = Flash::open_file(p, kSmall);
    EXPECT_EQ(host_emu::check_format(f), "");
    const uint8_t data[3] = {1, 2, 3};
    ASSERT_TRUE(f.program(5 * 4096, data, 3).ok());
  }
  EXPECT_EQ(std::filesystem::file_size(p), 9u * 4096u);
  Flash again = Flash::open_file(p, kSmall);
  EXPECT_EQ(again.contents()[5 * 4096 + 2], 3);
  // No temporary file is left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()), 1);
}

TEST_F(FlashFile, AFileOfAnotherSizeOrLayoutIsRefusedNamingTheFile) {
  const std::string p = path("flash.bin");
  { Flash::open_file(p, kSmall); }
  try {
    Flash::open_file(p, {4096, 17});
    FAIL() << "opened a 9-sector file as 17 sectors";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs"), std::string::npos) << e.what();
  }
  const std::string junk = path("junk.bin");
  std::ofstream(junk, std::ios::binary) << std::string(9 * 4096, '\0');
  try {
    Flash::open_file(junk, kSmall);
    FAIL() << "opened a file without a slot table";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no slot table"), std::string::npos) << e.what();
  }
}

TEST_F(FlashFile, AnUnwritableDirectoryIsReportedNotIgnored) {
  EXPECT_THROW(Flash::open_file(path("missing/dir/flash.bin"), kSmall), std::runtime_error);
}

// A file-size limit (RLIMIT_FSIZE) on this test process while it lives: the
// kernel fails a write at or past `bytes` with EFBIG and cuts one crossing
// it short, which is how a full disk looks to pwrite (short write, then an
// errno) without root, a mount or a stand-in for the file. SIGXFSZ, which
// such a write raises, is ignored, as emdavid-board ignores it.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{bytes, saved_.rlim_max};
    EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0) << std::strerror(errno);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

std::vector<uint8_t> file_bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(FlashFile, AWriteTheFileRefusesIsAnIoErrorWithOffsetAndErrnoAndLeavesTheChipUnchanged) {
  const std::string p = path("flash.bin");
  Flash f = Flash::open_file(p, kSmall);
  const std::vector<uint8_t> zeros(4096, 0);
  ASSERT_TRUE(f.program(3 * 4096, zeros.data(), 4096).ok());
  const std::vector<uint8_t> before = f.contents();
  {
    const FileSizeLimit limit(2 * 4096 + 100);
    const std::vector<uint8_t> data(300, 0x5A);
    // Crossing the limit: the file takes 100 bytes, then EFBIG.
    FlashResult r = f.program(2 * 4096, data.data(), 300);
    EXPECT_EQ(r.error, FlashError::io);
    EXPECT_EQ(r.addr, 2u * 4096 + 100);
    EXPECT_EQ(r.os_error, EFBIG);
    // Past it, an erase: nothing is written.
    r = f.erase(3 * 4096, 4096);
    EXPECT_EQ(r.error, FlashError::io);
    EXPECT_EQ(r.addr, 3u * 4096);
    EXPECT_EQ(r.os_error, EFBIG);
  }
  EXPECT_EQ(f.contents(), before) << "a failed write changed the chip";
  // The file holds at most a prefix of the failed program, as after a power
  // cut during it; the refused erase did not reach it.
  const std::vector<uint8_t> on_disk = file_bytes(p);
  ASSERT_EQ(on_disk.size(), before.size());
  for (uint32_t i = 0; i < 100; ++i) EXPECT_EQ(on_disk[2 * 4096 + i], 0x5A) << i;
  for (uint32_t i = 100; i < 300; ++i) EXPECT_EQ(on_disk[2 * 4096 + i], 0xFF) << i;
  EXPECT_TRUE(std::equal(on_disk.begin() + 3 * 4096, on_disk.begin() + 4 * 4096, zeros.begin()));
  // With room again, the same program succeeds and file and chip agree.
  const std::vector<uint8_t> data(300, 0x5A);
  ASSERT_TRUE(f.program(2 * 4096, data.data(), 300).ok());
  EXPECT_EQ(file_bytes(p), f.contents());
}

// The seal is the one write that changes what boots. If the file refuses it,
// neither the running board (the chip) nor a reboot (the file) may boot the
// new image; once the file takes writes again the same activation succeeds.
TEST_F(FlashFile, ASealTheFileRefusesLeavesThePreviousImageBootingInTheChipAndInTheFile) {
  constexpr uint32_t kBoard = 0xB0A20000;
  const std::string p = path("flash.bin");
  Flash f = Flash::open_file(p, kSmall);
  auto install = [&](uint32_t slot, uint32_t version) {
    const std::vector<uint8_t> payload(2000, static_cast<uint8_t>(version));
    const std::vector<uint8_t> img = host_emu::make_image(kBoard, version, "v", payload.data(), 2000);
    const host_emu::SlotRange r = host_emu::slot_range(kSmall, slot);
    EXPECT_TRUE(f.erase(r.offset, kSmall.sector_bytes).ok());  // the image's sector; the seal's is still erased
    EXPECT_TRUE(f.program(r.offset, img.data(), static_cast<uint32_t>(img.size())).ok());
    uint32_t seq = 0;
    return host_emu::activate(f, kBoard, slot, static_cast<uint32_t>(img.size()),
                              wire::crc32(img.data(), img.size()), &seq);
  };
  ASSERT_TRUE(install(0, 1).ok());
  const host_emu::SlotRange slot1 = host_emu::slot_range(kSmall, 1);
  {
    // Everything but the seal reaches the file.
    const FileSizeLimit limit(slot1.seal_offset());
    const FlashResult r = install(1, 2);
    EXPECT_EQ(r.error, FlashError::io);
    EXPECT_EQ(r.addr, slot1.seal_offset());
    EXPECT_EQ(r.os_error, EFBIG);
  }
  EXPECT_EQ(host_emu::scan_slots(f, kBoard).boot_slot, 0u) << "the running board boots an image whose seal failed";
  EXPECT_EQ(host_emu::scan_slots(Flash::open_file(p, kSmall), kBoard).boot_slot, 0u);
  // Retried with room: slot 1 is written but not sealed, so it activates.
  uint32_t seq = 0;
  const host_emu::SlotStatus written = host_emu::scan_slots(f, kBoard).slots[1];
  ASSERT_EQ(written.state, host_emu::SlotState::written);
  ASSERT_TRUE(host_emu::activate(f, kBoard, 1, written.header.image_bytes(), written.image_crc, &seq).ok());
  EXPECT_EQ(host_emu::scan_slots(Flash::open_file(p, kSmall), kBoard).boot_slot, 1u);
}

}  // namespace
