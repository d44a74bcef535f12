// emdavid-flash against a real emdavid-board process with --flash FILE:
// images written, verified, activated and still there after the board
// restarts; every refusal leaves the flash file as it was; no board is an
// error that says so. Processes are the test's children (board_process.h),
// killed and reaped even when a test fails.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "board_process.h"
#include "wire/crc32.h"

namespace {

using board_test::BoardProcess;
using board_test::ScratchDir;
using board_test::slurp;

using board_test::ToolRun;

bool ok(const ToolRun& r) { return r.exit_code == 0; }
// Exit 1: the tool's "refused / failed, reason on stderr" (not a crash or a usage error).
bool failed_cleanly(const ToolRun& r) { return r.exit_code == 1; }

ToolRun flash_tool(const ScratchDir& dir, std::vector<std::string> args) {
  static int runs = 0;
  args.insert(args.begin(), EMDAVID_FLASH_EXE);
  return board_test::run_tool(args, dir / ("flash_tool_" + std::to_string(runs++)));
}

void write_payload(const std::filesystem::path& p, size_t bytes, uint8_t seed) {
  std::string s(bytes, '\0');
  for (size_t i = 0; i < bytes; ++i) s[i] = static_cast<char>((i * 13 + seed) & 0xFF);
  std::ofstream(p, std::ios::binary) << s;
}

// payload -> image through the tool's own --make-image.
std::string make_image(const ScratchDir& dir, const std::string& name, size_t payload_bytes, uint32_t version,
                       const std::string& board_id = "EMULATED") {
  const auto payload = dir / (name + ".bin");
  write_payload(payload, payload_bytes, static_cast<uint8_t>(version));
  const std::string image = (dir / (name + ".img")).string();
  const ToolRun r = flash_tool(dir, {"--make-image", payload.string(), "--board-id", board_id, "--image-version",
                                 std::to_string(version), "--build-info", name, "-o", image});
  EXPECT_TRUE(ok(r)) << r.err;
  return image;
}

class FlashBoardProcess : public ::testing::Test {
 protected:
  std::string flash_file() const { return (dir_ / "flash.bin").string(); }
  std::unique_ptr<BoardProcess> start_board(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"--flash", flash_file()};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<BoardProcess>(dir_.path(), args);
  }
  ScratchDir dir_;
};

TEST_F(FlashBoardProcess, AnImageIsWrittenVerifiedActivatedAndBootsAfterARestart) {
  const std::string v1 = make_image(dir_, "first", 100000, 1);
  auto board = start_board();
  ToolRun r = flash_tool(dir_, {v1, "--board", board->backend()});
  ASSERT_TRUE(ok(r)) << r.err;
  EXPECT_NE(r.out.find("written to slot 0, verified and activated (generation 1)"), std::string::npos) << r.out;
  for (const char* phase : {"erase 100%", "write 100%", "verify 100%"})
    EXPECT_NE(r.err.find(phase), std::string::npos) << "progress on stderr lacks '" << phase << "': " << r.err;
  EXPECT_EQ(board->terminate(), 0) << board->log();

  // A new board process on the same file: the image is still there and boots.
  board = start_board();
  r = flash_tool(dir_, {"--info", "--board", board->backend()});
  ASSERT_TRUE(ok(r)) << r.err;
  EXPECT_NE(r.out.find("slot 0: offset 0x00010000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("BOOTS: image version 1 \"first\", 100064 bytes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("slot 1: offset"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("empty"), std::string::npos) << r.out;

  // The next image goes to the other slot; the first one stays as the fallback.
  const std::string v2 = make_image(dir_, "second", 50000, 2);
  r = flash_tool(dir_, {v2, "--board", board->backend()});
  ASSERT_TRUE(ok(r)) << r.err;
  EXPECT_NE(r.out.find("slot 1, verified and activated (generation 2)"), std::string::npos) << r.out;
  r = flash_tool(dir_, {"--info", "--board", board->backend()});
  EXPECT_NE(r.out.find("bootable: image version 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("BOOTS: image version 2 \"second\""), std::string::npos) << r.out;

  // Flashing what already boots writes nothing.
  r = flash_tool(dir_, {v2, "--board", board->backend()});
  ASSERT_TRUE(ok(r)) << r.err;
  EXPECT_NE(r.out.find("already boots this image"), std::string::npos) << r.out;
}

// The board process with a chip that loses power after N operations, then
// restarted on the same file without the cut: the old image boots, and the
// update then succeeds. (power_cut_test.cpp cuts at every operation and
// byte in process; this checks a few points through the real processes.)
TEST_F(FlashBoardProcess, APowerCutInTheBoardProcessKeepsTheOldImageBootingAcrossARestart) {
  const std::vector<std::string> chip{"--flash-geometry", "4096:25"};
  const std::string v1 = make_image(dir_, "old", 20000, 1), v2 = make_image(dir_, "new", 40000, 2);
  auto board = start_board(chip);
  ASSERT_TRUE(ok(flash_tool(dir_, {v1, "--board", board->backend()})));
  ASSERT_EQ(board->terminate(), 0);
  const std::string base = slurp(flash_file());
  // The update: 11 sector erases, 3 chunk writes, the seal (15 operations).
  for (const int cut : {0, 6, 11, 13, 14}) {
    const std::string where = "cut after " + std::to_string(cut) + " operations";
    std::ofstream(flash_file(), std::ios::binary | std::ios::trunc) << base;
    auto cut_board = start_board({"--flash-geometry", "4096:25", "--flash-power-cut", std::to_string(cut)});
    ToolRun r = flash_tool(dir_, {v2, "--board", cut_board->backend()});
    EXPECT_TRUE(failed_cleanly(r)) << where << ": " << r.err;
    EXPECT_NE(r.err.find("power lost"), std::string::npos) << where << ": " << r.err;
    ASSERT_EQ(cut_board->terminate(), 0) << where;

    auto rebooted = start_board(chip);
    r = flash_tool(dir_, {"--info", "--board", rebooted->backend()});
    EXPECT_NE(r.out.find("BOOTS: image version 1 \"old\""), std::string::npos) << where << ": " << r.out;
    r = flash_tool(dir_, {v2, "--board", rebooted->backend()});
    EXPECT_TRUE(ok(r)) << where << ": " << r.err;
    r = flash_tool(dir_, {"--info", "--board", rebooted->backend()});
    EXPECT_NE(r.out.find("BOOTS: image version 2 \"new\""), std::string::npos) << where << ": " << r.out;
    ASSERT_EQ(rebooted->terminate(), 0) << where;
  }
}

TEST_F(FlashBoardProcess, TheBoardLogsTheSlotItBootedOnStderrAndInItsStatsJson) {
  const auto stats = dir_ / "stats.json";
  auto board = start_board({"--stats-json", stats.string()});
  const std::string none = "no bootable image (slot 0 empty, slot 1 empty)";
  EXPECT_NE(board->log().find("emdavid-board: boot: " + none + " (flash " + flash_file() + ")\n"), std::string::npos)
      << board->log();
  const std::string img = make_image(dir_, "first", 5000, 3);
  ASSERT_TRUE(ok(flash_tool(dir_, {img, "--board", board->backend()})));
  ASSERT_EQ(board->terminate(), 0);
  // What booted at start-up, not what was activated since (that boots at the next start).
  nlohmann::json j = nlohmann::json::parse(slurp(stats));
  EXPECT_TRUE(j["boot"]["slot"].is_null()) << j.dump();
  EXPECT_EQ(j["boot"]["text"], none);

  board = start_board({"--stats-json", stats.string()});
  const std::string bytes = slurp(img);
  const uint32_t crc = wire::crc32(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  char line[200];
  std::snprintf(line, sizeof line,
                "emdavid-board: boot: slot 0: image version 3 \"first\" for board 0xB0A20000, 5064 bytes, CRC-32 "
                "0x%08X, generation 1 (flash %s)\n",
                crc, flash_file().c_str());
  EXPECT_NE(board->log().find(line), std::string::npos) << "want " << line << "in " << board->log();
  ASSERT_EQ(board->terminate(), 0);
  j = nlohmann::json::parse(slurp(stats));
  EXPECT_EQ(j["boot"]["slot"], 0);
  EXPECT_EQ(j["boot"]["image_version"], 3);
  EXPECT_EQ(j["boot"]["build_info"], "first");
  EXPECT_EQ(j["boot"]["board_id"], 0xB0A20000u);
  EXPECT_EQ(j["boot"]["image_bytes"], 5064);
  EXPECT_EQ(j["boot"]["image_crc"], crc);
  EXPECT_EQ(j["boot"]["generation"], 1);
}

// The soft file-size limit of a running process (prlimit(2) on its pid): the
// kernel then fails the board's writes at or past `bytes` of its flash file
// with EFBIG (a write crossing it is cut short first), a real write error of
// the backing file without root or a full disk. RLIM_INFINITY lifts it.
void limit_file_size(pid_t pid, rlim_t bytes) {
  rlimit now{};
  ASSERT_EQ(prlimit(pid, RLIMIT_FSIZE, nullptr, &now), 0) << std::strerror(errno);
  const rlimit limit{bytes, now.rlim_max};
  ASSERT_EQ(prlimit(pid, RLIMIT_FSIZE, &limit, nullptr), 0) << std::strerror(errno);
}

TEST_F(FlashBoardProcess, AFlashFileWriteErrorFailsTheUpdateWithOffsetAndErrnoAndTheOldImageStillBoots) {
  const std::vector<std::string> chip{"--flash-geometry", "4096:25"};  // slot 1 starts at 0xD000
  const std::string v1 = make_image(dir_, "old", 20000, 1), v2 = make_image(dir_, "new", 40000, 2);
  auto board = start_board(chip);
  ASSERT_TRUE(ok(flash_tool(dir_, {v1, "--board", board->backend()})));
  // The board's writes past 60000 (0xEA60, inside slot 1's second sector) fail.
  limit_file_size(board->pid(), 60000);
  ToolRun r = flash_tool(dir_, {v2, "--board", board->backend()});
  EXPECT_TRUE(failed_cleanly(r)) << r.err;
  EXPECT_NE(r.err.find("failed at 0x0000EA60: flash file: File too large (errno 27)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("slot 0, the image the board boots, was not written"), std::string::npos) << r.err;
  // The board names its file; it is still serving and still boots the old image.
  EXPECT_NE(board->log().find("emdavid-board: flash file " + flash_file() + ": erase 0x0000E000+4096: write at offset "
                              "0x0000EA60 failed: File too large (errno 27)"),
            std::string::npos)
      << board->log();
  r = flash_tool(dir_, {"--info", "--board", board->backend()});
  EXPECT_NE(r.out.find("BOOTS: image version 1 \"old\""), std::string::npos) << r.out;
  // Room again: the same board process completes the update, and it survives a restart.
  limit_file_size(board->pid(), RLIM_INFINITY);
  r = flash_tool(dir_, {v2, "--board", board->backend()});
  EXPECT_TRUE(ok(r)) << r.err;
  ASSERT_EQ(board->terminate(), 0) << board->log();
  board = start_board(chip);
  r = flash_tool(dir_, {"--info", "--board", board->backend()});
  EXPECT_NE(r.out.find("BOOTS: image version 2 \"new\""), std::string::npos) << r.out;
}

// Each refusal: exit 1, the reason on stderr, the flash file untouched.
class FlashRefusal : public FlashBoardProcess {
 protected:
  void expect_refused(const std::string& image, const std::string& reason) {
    auto board = start_board();
    const std::string before = slurp(flash_file());
    const ToolRun r = flash_tool(dir_, {image, "--board", board->backend()});
    EXPECT_TRUE(failed_cleanly(r)) << "exit " << r.exit_code << ", stderr: " << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(image), std::string::npos) << "the message names the image: " << r.err;
    EXPECT_EQ(board->terminate(), 0);
    EXPECT_TRUE(slurp(flash_file()) == before) << "a refused image changed the flash";
  }
};

TEST_F(FlashRefusal, ACorruptImageIsRefusedByItsCrc) {
  const std::string img = make_image(dir_, "damaged", 5000, 1);
  std::string bytes = slurp(img);
  bytes[1000] = static_cast<char>(bytes[1000] ^ 0x04);
  std::ofstream(img, std::ios::binary | std::ios::trunc) << bytes;
  expect_refused(img, "corrupt image (5064 bytes): payload CRC mismatch");
}

TEST_F(FlashRefusal, AnImageForAnotherBoardKindIsRefused) {
  expect_refused(make_image(dir_, "fpga", 5000, 1, "FPGA_I"),
                 "built for board 0xB0A20001 (emDavid FPGA_I), but the board is 0xB0A20000 (emDavid EMULATED)");
}

TEST_F(FlashRefusal, AnImageLargerThanASlotIsRefused) {
  // Default chip: 64 sectors of 64 KiB, slots of 31 sectors less the 16-byte seal.
  expect_refused(make_image(dir_, "huge", 31 * 65536 - 64, 1), "too large for a flash slot (2031600 bytes fit)");
}

TEST_F(FlashRefusal, ATruncatedFileIsNotAnImage) {
  const auto junk = dir_ / "junk.img";
  std::ofstream(junk, std::ios::binary) << "not an image";
  expect_refused(junk.string(), "shorter than the 64-byte image header");
}

TEST(FlashNoBoard, UsbWithoutABoardSaysSoAndFails) {
  ScratchDir dir;
  const std::string img = make_image(dir, "img", 100, 1);
  ToolRun r = flash_tool(dir, {img, "--board", "usb:"});
  EXPECT_TRUE(failed_cleanly(r)) << r.exit_code << " " << r.err;
  EXPECT_NE(r.err.find("board \"usb:\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no emDavid board"), std::string::npos) << r.err;
  r = flash_tool(dir, {"--list"});
  EXPECT_TRUE(failed_cleanly(r)) << r.err;
  EXPECT_NE(r.err.find("no emDavid board"), std::string::npos) << r.err;
}

TEST(FlashNoBoard, AMissingSocketIsNamed) {
  ScratchDir dir;
  const std::string img = make_image(dir, "img", 100, 1);
  const std::string sock = (dir / "nobody.sock").string();
  const ToolRun r = flash_tool(dir, {img, "--board", "socket:" + sock});
  EXPECT_TRUE(failed_cleanly(r)) << r.err;
  EXPECT_NE(r.err.find(sock), std::string::npos) << r.err;
}

TEST(FlashMakeImage, WritesTheImageAtomicallyAndRejectsAnUnknownBoardId) {
  ScratchDir dir;
  const std::string img = make_image(dir, "atomic", 3000, 7);
  EXPECT_EQ(std::filesystem::file_size(img), 3064u);
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
  const ToolRun r = flash_tool(dir, {"--make-image", (dir / "atomic.bin").string(), "--board-id", "FPGA_IX", "-o",
                                 (dir / "x.img").string()});
  EXPECT_TRUE(failed_cleanly(r));
  EXPECT_NE(r.err.find("--board-id FPGA_IX: not a board kind"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.img"));
}

TEST(FlashMakeImage, BuildInfoLongerThanTheHeaderHoldsIsRefusedNotCut) {
  ScratchDir dir;
  write_payload(dir / "p.bin", 100, 1);
  const std::string info(32, 'x');
  const ToolRun r = flash_tool(dir, {"--make-image", (dir / "p.bin").string(), "--board-id", "EMULATED",
                                     "--build-info", info, "-o", (dir / "x.img").string()});
  EXPECT_TRUE(failed_cleanly(r)) << r.err;
  EXPECT_NE(r.err.find("--build-info '" + info + "' is 32 bytes; the image header holds at most 31"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.img"));
}

TEST(FlashCli, HelpAndUsageErrors) {
  ScratchDir dir;
  ToolRun r = flash_tool(dir, {"--help"});
  EXPECT_TRUE(ok(r));
  EXPECT_NE(r.out.find("--make-image"), std::string::npos);
  r = flash_tool(dir, {});
  EXPECT_TRUE(failed_cleanly(r));
  EXPECT_NE(r.err.find("exactly one of"), std::string::npos) << r.err;
}

}  // namespace
