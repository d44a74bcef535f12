// The whole GLES stack in another process against emdavid-board: every demo
// app renders the same frames over the socket as over the in-process link,
// bit for bit; the board serves the apps one after another; a second client
// is turned away while one is connected; and for each injected fault the
// driver either retries it away (the frames are still bit-identical) or
// reports it to the app (non-zero exit, the message naming the operation and
// sequence number) without presenting the damaged frame.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <map>
#include <thread>
#include <sstream>

#include "board_process.h"
#include "raw_client.h"

namespace {

using board_test::AppRun;
using board_test::BoardProcess;
using board_test::fs::path;
using board_test::run_app;
using board_test::ScratchDir;
using board_test::slurp;

constexpr const char* kSize = "96x64";
constexpr uint32_t kFrames = 3;

std::vector<std::string> split(const char* list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, '|');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> apps() { return split(EMDAVID_APP_EXES); }

std::string app_name(const std::string& exe) { return path(exe).filename().string(); }

// frame_NNNN.png name -> bytes, for every frame an app wrote.
std::map<std::string, std::string> frames_in(const path& dir) {
  std::map<std::string, std::string> out;
  if (!board_test::fs::exists(dir)) return out;
  for (const auto& e : board_test::fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".png") out[n] = slurp(e.path());
  }
  return out;
}

// stats.json without the host times: the device, driver and T&L counters of
// every frame. Equal counters mean the board executed each VB and register
// write exactly once (a doorbell run twice would double triangles_in and cycles).
// (No std::regex: GCC 12 warns falsely inside <regex> under ASan, see 772a4a6.)
std::string device_counters(const path& dir) {
  std::string s = slurp(dir / "stats.json");
  const std::string key = "\"host_ms\": ";
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at)) {
    const size_t end = s.find(", ", at);
    if (end == std::string::npos) break;
    s.erase(at, end + 2 - at);
  }
  return s;
}

struct Reference {
  std::map<std::string, std::string> frames;
  std::string counters;
};

// One app over the in-process link, rendered once per test program.
const Reference& inproc(const std::string& exe) {
  static std::map<std::string, Reference> cache;
  static ScratchDir dir;
  auto it = cache.find(exe);
  if (it != cache.end()) return it->second;
  const path out = dir / app_name(exe);
  const AppRun r = run_app(exe, "inproc", out, kFrames, kSize);
  EXPECT_TRUE(r.ok()) << app_name(exe) << " inproc: " << r.err;
  return cache[exe] = {frames_in(out), device_counters(out)};
}

const std::map<std::string, std::string>& inproc_frames(const std::string& exe) { return inproc(exe).frames; }

// The app the fault tests drive: textured exercises texture uploads (bursts),
// state, draws and the read-back.
std::string fault_app() {
  for (const std::string& a : apps())
    if (app_name(a) == "emdavid-textured") return a;
  return apps().front();
}

TEST(BoardStack, EveryDemoAppRendersTheSameFramesOverTheSocketAsInProcess) {
  ASSERT_FALSE(apps().empty()) << "no demo apps in EMDAVID_APPS";
  ScratchDir d;
  BoardProcess board(d.path());
  for (const std::string& exe : apps()) {
    const auto& want = inproc_frames(exe);
    ASSERT_EQ(want.size(), kFrames) << app_name(exe);
    const path out = d / app_name(exe);
    const AppRun r = run_app(exe, board.backend(), out, kFrames, kSize);
    ASSERT_TRUE(r.ok()) << app_name(exe) << " over the socket: " << r.err << "\nboard: " << board.log();
    const auto got = frames_in(out);
    ASSERT_EQ(got.size(), want.size()) << app_name(exe);
    for (const auto& [name, bytes] : want) EXPECT_TRUE(got.at(name) == bytes) << app_name(exe) << " " << name;
    EXPECT_EQ(device_counters(out), inproc(exe).counters) << app_name(exe);
  }
  // One board, the apps in turn: each was a new client.
  const std::string log = board.log();
  EXPECT_NE(log.find("client " + std::to_string(apps().size()) + " connected"), std::string::npos) << log;
}

// The reviewed goldens (tests/golden/<scene>-256x256-f3.png, written by the
// in-process runs of tests/apps) over the socket: frame 3 of each app at
// the ARM9 board's LCD size, byte for byte (the apps' PNGs are deterministic).
TEST(BoardStack, EveryDemoAppOverTheSocketMatchesItsGolden) {
  const std::vector<std::string> exes = apps(), scenes = split(EMDAVID_APP_SCENES);
  ASSERT_EQ(exes.size(), scenes.size());
  ScratchDir d;
  BoardProcess board(d.path());
  for (size_t i = 0; i < exes.size(); ++i) {
    const path golden = path(EMDAVID_GOLDEN_DIR) / (scenes[i] + "-256x256-f3.png");
    ASSERT_TRUE(board_test::fs::exists(golden)) << golden;
    const path out = d / scenes[i];
    const AppRun r = run_app(exes[i], board.backend(), out, 4, "256x256");
    ASSERT_TRUE(r.ok()) << app_name(exes[i]) << ": " << r.err;
    EXPECT_TRUE(slurp(out / "frame_0003.png") == slurp(golden)) << app_name(exes[i]) << " differs from " << golden;
  }
}

TEST(BoardStack, TcpLoopbackGivesTheSameFrames) {
  ScratchDir d;
  BoardProcess board(d.path(), {"--listen", "tcp:127.0.0.1:0"});
  const std::string exe = fault_app();
  const AppRun r = run_app(exe, board.backend(), d / "tcp", kFrames, kSize);
  ASSERT_TRUE(r.ok()) << r.err;
  EXPECT_TRUE(frames_in(d / "tcp") == inproc_frames(exe));
}

TEST(BoardStack, AppIsRejectedClearlyWhileAnotherClientHoldsTheBoard) {
  ScratchDir d;
  BoardProcess board(d.path());
  const std::string exe = fault_app();
  {
    board_test::RawClient holder(board.socket_path());
    holder.hello();
    const AppRun r = run_app(exe, board.backend(), d / "rejected", kFrames, kSize);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.err.find("busy"), std::string::npos) << r.err;
    EXPECT_TRUE(frames_in(d / "rejected").empty());
  }
  // Once the holder has gone, the board serves the app.
  const AppRun r = run_app(exe, board.backend(), d / "after", kFrames, kSize);
  ASSERT_TRUE(r.ok()) << r.err;
  EXPECT_TRUE(frames_in(d / "after") == inproc_frames(exe));
}

TEST(BoardStack, SigtermWhileAnAppRendersEndsBothCleanly) {
  ScratchDir d;
  BoardProcess board(d.path(), {"--faults", "delay@op=burst_write,at=5,ms=300"});  // keep the app mid-frame
  const std::string exe = fault_app();
  board_test::fs::create_directories(d / "cut");
  board_test::Child app({exe, "--frames", "50", "--size", kSize, "--out", (d / "cut").string()},
                        {{"EMDAVID_BACKEND", board.backend()}}, d / "cut" / "app");
  // Wait until the board has taken the delayed request, then stop it.
  for (int i = 0; i < 500 && board.log().find("fault delay") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const int status = board.terminate();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NE(board.log().find("SIGTERM while serving client 1"), std::string::npos) << board.log();
  EXPECT_FALSE(board_test::fs::exists(board.socket_path()));
  int app_status = 0;
  ASSERT_TRUE(app.wait(std::chrono::seconds(20), &app_status)) << "the app hung after the board went away";
  EXPECT_FALSE(WIFEXITED(app_status) && WEXITSTATUS(app_status) == 0);
}

// A fault the driver must retry away: the app succeeds, its frames equal the
// in-process ones bit for bit and its device counters too (nothing ran twice);
// the board's log shows the fault fired.
void expect_retried(const std::string& faults, const std::string& link_options = "timeout_ms=150",
                    const char* board_says = "fault ") {
  ScratchDir d;
  BoardProcess board(d.path(), {"--faults", faults});
  const std::string exe = fault_app();
  const AppRun r = run_app(exe, board.backend(link_options), d / "out", kFrames, kSize);
  ASSERT_TRUE(r.ok()) << faults << ": " << r.err << "\nboard: " << board.log();
  EXPECT_TRUE(frames_in(d / "out") == inproc_frames(exe)) << faults;
  EXPECT_EQ(device_counters(d / "out"), inproc(exe).counters) << faults;
  EXPECT_NE(board.log().find(board_says), std::string::npos) << board.log();
}

// A fault the driver must report: the app fails, its message says what and
// which request, the frames before the failing one were written and are the
// good ones, and the failing frame was not written. The faults below are
// placed in frame 1 of emdavid-textured at 96x64 (frame 0 takes 32 BURST_WRITEs
// (the texture), 16 WAIT_IDLEs, 2 SUBMIT_VBs (VB 0, 1), 2 BURST_READs (the
// read-back) and 1 READ_MULTI (the counters); each later frame 4 WAIT_IDLEs,
// 1 SUBMIT_VB, 2 BURST_READs, 1 READ_MULTI: 8 requests).
void expect_reported(const std::string& faults, const std::vector<std::string>& says,
                     const std::string& link_options = "timeout_ms=150") {
  ScratchDir d;
  BoardProcess board(d.path(), {"--faults", faults});
  const std::string exe = fault_app();
  const AppRun r = run_app(exe, board.backend(link_options), d / "out", kFrames, kSize);
  EXPECT_FALSE(r.ok()) << faults << " went unnoticed";
  for (const std::string& s : says) EXPECT_NE(r.err.find(s), std::string::npos) << "'" << s << "' in: " << r.err;
  EXPECT_NE(r.err.find("frame 1 was not presented"), std::string::npos) << r.err;
  const auto got = frames_in(d / "out");
  const auto& want = inproc_frames(exe);
  ASSERT_EQ(got.size(), 1u) << faults;
  EXPECT_TRUE(got.at("frame_0000.png") == want.at("frame_0000.png"));
}

TEST(BoardFaults, DroppedRepliesAreRetransmittedAndAnsweredFromTheCache) {
  expect_retried("drop@op=burst_write,at=3;drop@op=submit_vb,at=2;drop@op=read_multi,every=2,count=2",
                 "timeout_ms=150", "answered from the reply cache");
}

TEST(BoardFaults, DroppedRequestsAreRetransmitted) {
  expect_retried("drop_request@op=write_batch,at=2;drop_request@op=submit_vb,at=3");
}

TEST(BoardFaults, CorruptedRepliesAreDetectedByCrcAndRetried) {
  expect_retried("corrupt@op=burst_read,at=1;corrupt@op=submit_vb,at=1;corrupt@op=read_multi,every=2,count=2");
}

TEST(BoardFaults, DuplicatedRepliesAreDiscarded) {
  expect_retried("duplicate@op=wait_idle,every=3,count=10;duplicate@op=submit_vb,every=2");
}

// (A WAIT_IDLE's reply may take as long as the device wait it asks for, so
// the delays are placed on requests that do not wait.)
TEST(BoardFaults, DelayBeyondTheLinkTimeoutIsRetried) {
  expect_retried("delay@op=read_multi,at=1,ms=400;delay@op=submit_vb,at=3,ms=400");
}

TEST(BoardFaults, SeededRandomCorruptionAndLossAreRetried) {
  expect_retried("corrupt@p=0.02;drop@p=0.02", "timeout_ms=100,retries=6");
}

TEST(BoardFaults, DisconnectMidFrameIsReportedAsLinkDown) {
  expect_reported("disconnect@op=submit_vb,at=3", {"link down", "SUBMIT_VB seq"});
}

TEST(BoardFaults, BusErrorReplyIsReportedWithTheAddress) {
  expect_reported("bus_error@op=burst_read,at=3", {"bus error", "BURST_READ", "seq"});
}

TEST(BoardFaults, FailedVbUploadIsReportedWithItsVbAndNothingIsRung) {
  expect_reported("bus_error@op=submit_vb,at=3", {"upload of VB 2", "bus error", "SUBMIT_VB", "seq"});
}

TEST(BoardFaults, DeviceErrorStatusIsReported) {
  expect_reported("device_error@at=3", {"VB 2 (slot", "device error", "BAD_MAGIC"});
}

TEST(BoardFaults, RetriesAreBoundedWhenEveryReplyIsLost) {
  expect_reported("drop@op=burst_read,at=3,count=1000", {"timeout", "no reply to BURST_READ seq", "after 3 tries"},
                  "timeout_ms=40");
}

}  // namespace
