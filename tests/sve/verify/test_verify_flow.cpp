// sve-verify's whole flow (replays as subprocesses, comparison, bisection,
// report) against fake_replay, a stand-in with sve-replay's CLI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scratch_dir.h"
#include "sve/verify/verify.h"

namespace fs = std::filesystem;
using namespace sve::verify;

namespace {

class VerifyFlow : public ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    // Frame 0: one draw (0); frame 1: draws 1..10, each a 2x2 square on its own row pair.
    std::ofstream scene(dir_ / "scene.txt");
    scene << "frame\nrect 0 0 16 16 10 20 30 255\nframe\n";
    for (int i = 0; i < 10; ++i) scene << "rect " << i << " " << i << " 2 2 " << 20 * i << " 100 50 255\n";
    o_.trace = dir_ / "scene.txt";
    o_.out = dir_ / "out";
    o_.replay = FAKE_REPLAY_PATH;
    o_.tolerance = parse_tolerance("exact");
  }
  VerifyOptions o_;
};

}  // namespace

TEST_F(VerifyFlow, IdenticalReplaysPassAndWriteTheReportAndHeatMaps) {
  const VerifyResult r = verify_trace(o_);
  EXPECT_TRUE(r.frames_ok);
  EXPECT_TRUE(r.counters_ok);
  ASSERT_EQ(r.report["frames"].size(), 2u);
  EXPECT_TRUE(r.report["frames"][1]["metrics"]["psnr_rgb"].is_null());  // identical: +inf
  EXPECT_FALSE(r.report["frames"][1].contains("bisection"));
  EXPECT_TRUE(fs::exists(o_.out / "report.json"));
  EXPECT_TRUE(fs::exists(o_.out / "report.md"));
  EXPECT_TRUE(fs::exists(o_.out / "heatmaps" / "frame_0001.png"));
  EXPECT_TRUE(fs::exists(o_.out / "heatmaps" / "frame_0001.exr"));
}

TEST_F(VerifyFlow, APerturbedDrawIsFoundByBisectionWithItsCallStateAndFirstPixel) {
  o_.test_replay_args = {"--perturb-draw", "7"};  // frame 1's 7th square: at (6, 6)
  const VerifyResult r = verify_trace(o_);
  EXPECT_FALSE(r.frames_ok);
  const auto& f0 = r.report["frames"][0];
  const auto& f1 = r.report["frames"][1];
  EXPECT_TRUE(f0["within_tolerance"].get<bool>());
  ASSERT_FALSE(f1["within_tolerance"].get<bool>());
  const auto& b = f1["bisection"];
  EXPECT_EQ(b["draw"].get<uint64_t>(), 7u);
  EXPECT_EQ(b["call_index"].get<uint64_t>(), 107u);
  EXPECT_EQ(b["call"].get<std::string>(), "rect 6 6");
  EXPECT_EQ(b["state"].get<std::string>(), "colour 120 100 50 255");  // the reference's state text
  // The square covers image rows 6..7; GL order scans the bottom row (7) first.
  EXPECT_EQ(b["first_pixel"]["x"].get<int>(), 6);
  EXPECT_EQ(b["first_pixel"]["y"].get<int>(), 7);
  EXPECT_EQ(b["first_pixel"]["test"][0].get<int>(), 255 - 120);
  EXPECT_EQ(b["first_pixel"]["reference"][0].get<int>(), 120);
  EXPECT_LE(b["probes"].size(), 5u);  // 10 draws: last + ceil(log2 10)
  std::ifstream md(o_.out / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("draw 7 = trace call #107"), std::string::npos) << text;
}

TEST_F(VerifyFlow, APerturbedFirstDrawIsReportedAsTheFrameStart) {
  o_.test_replay_args = {"--perturb-draw", "1"};
  const VerifyResult r = verify_trace(o_);
  EXPECT_EQ(r.report["frames"][1]["bisection"]["draw"].get<uint64_t>(), 1u);
}

TEST_F(VerifyFlow, AReferenceDirectoryIsReusedInsteadOfReplayingAgain) {
  verify_trace(o_);
  VerifyOptions again = o_;
  again.out = dir_ / "again";
  again.reference_dir = o_.out / "reference";
  again.reference_target = "nonexistent";  // would fail if it were replayed
  again.bisect = false;
  EXPECT_TRUE(verify_trace(again).frames_ok);
  EXPECT_FALSE(fs::exists(again.out / "reference"));
}

TEST_F(VerifyFlow, AFailingReplayNamesTheCommandAndItsLog) {
  o_.trace = dir_ / "missing.txt";
  try {
    verify_trace(o_);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("missing.txt"), std::string::npos) << what;
    EXPECT_NE(what.find("exit status 2"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot open"), std::string::npos) << what;
  }
}

TEST_F(VerifyFlow, CounterDifferencesBeyondTheirRulesAreReported) {
  // Frame 1 with draw 7 skipped would change fragments; here the perturbation
  // keeps coverage, so counters agree while the image does not.
  o_.test_replay_args = {"--perturb-draw", "7"};
  o_.bisect = false;
  const VerifyResult r = verify_trace(o_);
  EXPECT_TRUE(r.counters_ok);
  EXPECT_FALSE(r.frames_ok);
}
