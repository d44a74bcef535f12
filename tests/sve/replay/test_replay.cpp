// The replay on written traces: frames at each swap in GL row order, the
// frame / draw selections, snapshots, the perturbation knob and a damaged
// trace, on the mesa and emdavid targets (each TEST is its own process
// under ctest: one target per process); simdavid's float colour buffer
// (TargetOptions::float_colour).
#include <gtest/gtest.h>

#include <GLES/gl.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sve/replay.h"
#include "sve/verify/image.h"
#include "trace_builder.h"

namespace fs = std::filesystem;

// Under ASan the mesa target's dlopened (uninstrumented, then dlclosed) Mesa
// leaves two 56-byte process-lifetime blocks that LeakSanitizer reports at
// exit against this binary's name or "<unknown module>", as it can no longer
// see Mesa's module, so no suppression matches them reliably. LeakSanitizer is
// therefore off in this binary, as in the conformance suite's Mesa runs; the
// replay's own code is leak-checked through the round-trip tests'
// sve-replay processes and simdavid_front_tests.
extern "C" int __lsan_is_turned_off() { return 1; }

using replay_test::TraceBuilder;

namespace {

constexpr int kSize = 32;
// The lower-left half of the window (GL's y points up).
const std::vector<float> kLowerLeft = {-1, -1, 1, -1, -1, 1};

struct Captured {
  std::vector<sve::FrameSink::FrameInfo> infos;
  std::vector<sve::Frame> frames;
  std::vector<std::vector<sve::Counter>> counters;  // per frame
  std::vector<std::pair<sve::FrameSink::SnapshotInfo, sve::Frame>> snapshots;
};

class CaptureSink final : public sve::FrameSink {
 public:
  Captured got;
  void frame(const FrameInfo& info, const sve::Frame& f, std::span<const sve::Counter> counters) override {
    got.infos.push_back(info);
    got.frames.push_back(f);
    got.counters.emplace_back(counters.begin(), counters.end());
  }
  void snapshot(const SnapshotInfo& info, const sve::Frame& f, std::string_view) override {
    got.snapshots.push_back({info, f});
  }
};

// RGBA of pixel (x, y), y counted from the bottom row.
std::array<int, 4> pixel(const sve::Frame& f, int x, int y) {
  const uint8_t* p = f.rgba8.data() + (size_t(y) * size_t(f.width) + size_t(x)) * 4;
  return {p[0], p[1], p[2], p[3]};
}
constexpr std::array<int, 4> kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255};

// Two frames on a blue clear: frame 0 draws the lower-left half red (draw
// 0), frame 1 green (draw 1). Blended: the two triangles are translucent
// (alpha 0.37 and 0.61) and blended over the clear (the float colour
// buffer keeps the unrounded blend).
fs::path two_frame_trace(const std::string& name, bool blended = false) {
  const fs::path path = fs::path(testing::TempDir()) / (name + ".svetrace");
  TraceBuilder t(path);
  t.egl_setup(kSize, kSize);
  if (blended) {
    t.call("glEnable", {GL_BLEND});
    t.call("glBlendFunc", {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA});
  }
  t.clear(0, 0, 1, 1);
  t.triangles(kLowerLeft, 1, 0, 0, blended ? 0.37f : 1);
  t.swap(0);
  t.clear(0, 0, 1, 1);
  t.triangles(kLowerLeft, 0, 1, 0, blended ? 0.61f : 1);
  t.swap(1);
  t.close();
  return path;
}

// One target per process (target.h): Mesa's and our libraries share the
// SONAMEs, so once one pair is loaded the other's libEGL binds to it. ctest
// runs every TEST in its own process; a direct run of the whole binary skips
// the targets after the first.
bool first_target_of_process(const std::string& name) {
  static const std::string first = name;
  return first == name;
}

sve::ReplayStats play(const std::string& target_name, const fs::path& trace, const sve::ReplayOptions& options,
                      Captured* out, const sve::TargetOptions& target_options = {}) {
  const auto target = sve::make_target(target_name, target_options);
  CaptureSink sink;
  const sve::ReplayStats s = sve::replay(trace.string(), *target, options, sink);
  *out = std::move(sink.got);
  return s;
}

class ReplayOn : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() != "simdavid" && !first_target_of_process(GetParam()))
      GTEST_SKIP() << "another GL library pair is loaded in this process (run each test alone, as ctest does)";
  }
};

TEST_P(ReplayOn, WritesAFrameAtEachSwapWithRowZeroAtTheBottom) {
  Captured c;
  const sve::ReplayStats s = play(GetParam(), two_frame_trace("frames_" + GetParam()), {}, &c);
  EXPECT_EQ(s.trace_error, "");
  EXPECT_EQ(s.frames, 2u);
  EXPECT_EQ(s.draws, 2u);
  EXPECT_EQ(s.primitives, 2u);
  EXPECT_EQ(s.memory_missing, 0u);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0].width, kSize);
  EXPECT_EQ(pixel(c.frames[0], 2, 2), kRed);
  EXPECT_EQ(pixel(c.frames[0], kSize - 3, kSize - 3), kBlue);
  EXPECT_EQ(pixel(c.frames[1], 2, 2), kGreen);
  EXPECT_EQ(c.infos[1].index, 1u);
  EXPECT_EQ(c.infos[1].first_draw, 1u);
  EXPECT_EQ(c.infos[1].draw_count, 1u);
}

TEST_P(ReplayOn, FrameRangeHandsOutOnlyTheSelectedFramesWithTheirState) {
  sve::ReplayOptions o;
  o.frames = sve::parse_range("1:");
  Captured c;
  play(GetParam(), two_frame_trace("range_" + GetParam()), o, &c);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.infos[0].index, 1u);
  EXPECT_EQ(pixel(c.frames[0], 2, 2), kGreen);
}

TEST_P(ReplayOn, SkippedDrawsLeaveTheStateCallsAroundThemRunning) {
  sve::ReplayOptions o;
  o.draws = sve::parse_range("1");  // only frame 1's triangle; both clears run
  Captured c;
  const sve::ReplayStats s = play(GetParam(), two_frame_trace("draws_" + GetParam()), o, &c);
  EXPECT_EQ(s.draws_skipped, 1u);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(pixel(c.frames[0], 2, 2), kBlue);
  EXPECT_EQ(pixel(c.frames[1], 2, 2), kGreen);
}

TEST_P(ReplayOn, SnapshotAfterDrawShowsThatDrawAndStops) {
  sve::ReplayOptions o;
  o.snapshot_after_draw = 1;
  Captured c;
  const sve::ReplayStats s = play(GetParam(), two_frame_trace("snapshot_" + GetParam()), o, &c);
  ASSERT_EQ(c.snapshots.size(), 1u);
  EXPECT_EQ(c.snapshots[0].first.draw, 1u);
  EXPECT_EQ(c.snapshots[0].first.frame, 1u);
  EXPECT_EQ(c.snapshots[0].first.call.rfind("#", 0), 0u) << c.snapshots[0].first.call;
  EXPECT_NE(c.snapshots[0].first.call.find("glDrawArrays"), std::string::npos) << c.snapshots[0].first.call;
  EXPECT_EQ(pixel(c.snapshots[0].second, 2, 2), kGreen);
  EXPECT_EQ(s.frames, 1u);  // stopped before the second swap
}

TEST_P(ReplayOn, PerturbedDrawIsTheOnlyDifference) {
  sve::ReplayOptions o;
  o.perturb_draw = 0;
  Captured c;
  play(GetParam(), two_frame_trace("perturb_" + GetParam()), o, &c);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(pixel(c.frames[0], 2, 2), kBlue);
  EXPECT_EQ(pixel(c.frames[1], 2, 2), kGreen);
}

TEST_P(ReplayOn, DamagedTraceReplaysItsIntactPrefixAndNamesTheOffset) {
  const fs::path path = fs::path(testing::TempDir()) / ("damaged_" + GetParam() + ".svetrace");
  uint64_t intact = 0;
  {
    TraceBuilder t(path);
    t.egl_setup(kSize, kSize);
    t.clear(0, 0, 1, 1);
    t.triangles(kLowerLeft, 1, 0, 0, 1);
    t.swap(0);
    t.flush();
    intact = fs::file_size(path);
    t.clear(0, 1, 0, 1);
    t.swap(1);
    t.close();
  }
  fs::resize_file(path, intact + 6);  // the second frame's chunk cut short
  Captured c;
  const sve::ReplayStats s = play(GetParam(), path, {}, &c);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(pixel(c.frames[0], 2, 2), kRed);
  EXPECT_NE(s.trace_error.find("offset " + std::to_string(intact)), std::string::npos) << s.trace_error;
}

INSTANTIATE_TEST_SUITE_P(Targets, ReplayOn, testing::Values("mesa", "emdavid", "simdavid"),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(SimdavidFloatColour, OffGivesTheSameFramesAndCountersWithoutFloatFrames) {
  const fs::path trace = two_frame_trace("float_colour", true);
  sve::TargetOptions off;
  off.float_colour = false;
  Captured with, without;
  play("simdavid", trace, {}, &with);
  play("simdavid", trace, {}, &without, off);
  ASSERT_EQ(with.frames.size(), 2u);
  ASSERT_EQ(without.frames.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(with.frames[i].rgba8, without.frames[i].rgba8) << "frame " << i;
    EXPECT_EQ(with.frames[i].rgba_float.size(), with.frames[i].rgba8.size()) << "frame " << i;
    EXPECT_TRUE(without.frames[i].rgba_float.empty()) << "frame " << i;
    ASSERT_EQ(with.counters[i].size(), without.counters[i].size());
    for (size_t k = 0; k < with.counters[i].size(); ++k) {
      EXPECT_EQ(with.counters[i][k].name, without.counters[i][k].name);
      EXPECT_EQ(with.counters[i][k].value, without.counters[i][k].value) << with.counters[i][k].name;
    }
  }
  // 0.37 red over blue (alpha blends too: 0.37^2 + 0.63): 94.35 / 255 in
  // the float buffer, 94 in the byte.
  EXPECT_EQ(pixel(with.frames[0], 2, 2), (std::array<int, 4>{94, 0, 161, 196}));
  EXPECT_NEAR(with.frames[0].rgba_float[(2 * size_t{kSize} + 2) * 4], 0.37f, 1e-6f);

  sve::ReplayOptions snapshot;
  snapshot.snapshot_after_draw = 0;
  play("simdavid", trace, snapshot, &with);
  play("simdavid", trace, snapshot, &without, off);
  ASSERT_EQ(with.snapshots.size(), 1u);
  ASSERT_EQ(without.snapshots.size(), 1u);
  EXPECT_EQ(with.snapshots[0].second.rgba8, without.snapshots[0].second.rgba8);
  EXPECT_FALSE(with.snapshots[0].second.rgba_float.empty());
  EXPECT_TRUE(without.snapshots[0].second.rgba_float.empty());
}

// sve-replay as a user runs it (a subprocess): EXR files, and on simdavid
// the float colour buffer behind them, only with --exr, snapshots included.
TEST(SveReplayCli, WritesExrFramesFromTheFloatBufferOnlyWithExr) {
  const fs::path trace = two_frame_trace("cli_exr", true);
  const fs::path dir = fs::path(testing::TempDir()) / "cli_exr";
  fs::remove_all(dir);
  const auto replay = [&](const std::string& out, const std::string& args) {
    const std::string command = std::string(SVE_REPLAY) + " " + trace.string() + " --target simdavid --quiet --out " +
                                (dir / out).string() + " " + args;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  };
  replay("png", "");
  replay("exr", "--exr");
  replay("snapshot", "--exr --snapshot-after-draw 0");
  if (HasFatalFailure()) return;
  ASSERT_TRUE(fs::exists(dir / "png" / "frame_0001.png"));
  for (const auto& e : fs::directory_iterator(dir / "png")) EXPECT_NE(e.path().extension(), ".exr") << e.path();
  EXPECT_EQ(sve::verify::load_png(dir / "png" / "frame_0000.png").rgba,
            sve::verify::load_png(dir / "exr" / "frame_0000.png").rgba);
  // GL pixel (2, 2) is image row kSize - 3; 0.37 is the float buffer's red
  // (the byte is 94, 94 / 255 = 0.3686).
  const size_t red = ((size_t{kSize} - 3) * kSize + 2) * 4;
  for (const fs::path& exr : {dir / "exr" / "frame_0000.exr", dir / "snapshot" / "snapshot_draw_000000.exr"}) {
    const sve::verify::Image img = sve::verify::load_exr(exr);
    ASSERT_TRUE(img.has_float()) << exr;
    EXPECT_NEAR(img.rgba_float[red], 0.37f, 1e-6f) << exr;
  }
}

TEST(Range, ParsesHalfOpenRangesAndSingleIndices) {
  EXPECT_EQ(sve::parse_range("2:5"), (sve::Range{2, 5}));
  EXPECT_EQ(sve::parse_range("7"), (sve::Range{7, 8}));
  EXPECT_EQ(sve::parse_range(":3"), (sve::Range{0, 3}));
  EXPECT_EQ(sve::parse_range("4:").begin, 4u);
  EXPECT_FALSE(sve::parse_range("4:").contains(3));
  EXPECT_TRUE(sve::parse_range("4:").contains(1u << 30));
  EXPECT_THROW(sve::parse_range("5:2"), std::invalid_argument);
  EXPECT_THROW(sve::parse_range("x"), std::invalid_argument);
  EXPECT_THROW(sve::parse_range("1:2:3"), std::invalid_argument);
}

TEST(Targets, UnknownNameListsTheKnownOnes) {
  try {
    sve::make_target("softpipe", {});
    FAIL();
  } catch (const sve::TargetError& e) {
    EXPECT_NE(std::string(e.what()).find("mesa, emdavid, simdavid"), std::string::npos) << e.what();
  }
}

TEST(Targets, MissingLibraryIsNamed) {
  sve::TargetOptions o;
  o.gles_library = "/nonexistent/libGLESv1_CM.so.1";
  try {
    sve::make_target("mesa", o);
    FAIL();
  } catch (const sve::TargetError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/libGLESv1_CM.so.1"), std::string::npos) << e.what();
  }
}

}  // namespace
