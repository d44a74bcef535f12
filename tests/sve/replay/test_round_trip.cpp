// The round trip: a real GLES 1.1 program (sve-scenes, the demo
// scenes of apps/scenes linked against the system SONAMEs) runs on Mesa
// under the tracer shim and writes its own frames; the trace replayed on
// mesa must give those frames byte for byte, and replayed on simdavid and
// on emdavid frames within the conformance suite's tolerance class for the
// scene (tests/conformance/tolerances.cpp, compiled into this test; the
// figures are sve_verify's compare()). Every step is a subprocess, as a
// user runs it: the program under the shim, then sve-replay.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../conformance/scene.h"
#include "../tracer/probe_scene.h"  // tracer_probe's frame size
#include "sve/verify/image.h"
#include "sve/verify/metrics.h"

namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 2;

struct Case {
  const char* scene;
  const conform::Tolerance* tolerance;  // for simdavid and emdavid against the live Mesa frames
};

const Case kCases[] = {
    {"flat_shaded", &conform::kEdges},
    {"gouraud", &conform::kSmooth},
    {"textured", &conform::kMipmap},
    {"lit_mesh", &conform::kLit},
};

// Mesa as the conformance suite runs it: llvmpipe, one thread
// (deterministic); under ASan without leak checks (Mesa's process-lifetime
// allocations; tests/conformance/CMakeLists.txt).
std::string mesa_env() {
  std::string env = "GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 EGL_PLATFORM=surfaceless";
  if (SVE_ROUND_TRIP_SANITIZE) env += " ASAN_OPTIONS=detect_leaks=0";
  return env;
}

void run(const std::string& command) {
  SCOPED_TRACE(command);
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// The live run: the scene on Mesa under the shim, its own frames in dir/live.
fs::path trace_live_run(const std::string& scene, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir / "live");
  const fs::path trace = dir / (scene + ".svetrace");
  run("env " + mesa_env() + " SVE_TRACE=" + trace.string() + " SVE_REAL_GLES=" SVE_MESA_GLES
      " SVE_REAL_EGL=" SVE_MESA_EGL " LD_LIBRARY_PATH=" SVE_SHIM_DIR " " SVE_SCENES " --scene " + scene +
      " --size 64x64 --frames " + std::to_string(kFrames) + " --out " + (dir / "live").string());
  return trace;
}

fs::path replay_on(const std::string& target, const fs::path& trace, const fs::path& dir) {
  const fs::path out = dir / target;
  run("env " + mesa_env() + " " SVE_REPLAY " " + trace.string() + " --target " + target + " --out " + out.string() +
      " --quiet");
  return out;
}

std::string frame_name(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", i);
  return name;
}

class RoundTrip : public testing::TestWithParam<Case> {
 protected:
  fs::path dir() const { return fs::path(testing::TempDir()) / (std::string("round_trip_") + GetParam().scene); }
};

TEST_P(RoundTrip, ReplayOnMesaGivesTheLiveFramesByteForByte) {
  const fs::path d = dir() / "mesa";
  const fs::path trace = trace_live_run(GetParam().scene, d);
  if (HasFatalFailure()) return;
  const fs::path out = replay_on("mesa", trace, d);
  if (HasFatalFailure()) return;
  for (int i = 0; i < kFrames; ++i) {
    const auto live = sve::verify::load_png(d / "live" / frame_name(i));
    const auto replayed = sve::verify::load_png(out / frame_name(i));
    ASSERT_EQ(replayed.width, live.width);
    ASSERT_EQ(replayed.height, live.height);
    EXPECT_TRUE(replayed.rgba == live.rgba) << "frame " << i << " differs from the live run";
  }
}

void expect_within_tolerance(const std::string& target, const Case& c, const fs::path& d) {
  const fs::path trace = trace_live_run(c.scene, d);
  if (testing::Test::HasFatalFailure()) return;
  const fs::path out = replay_on(target, trace, d);
  if (testing::Test::HasFatalFailure()) return;
  const conform::Tolerance& t = *c.tolerance;
  const sve::verify::Tolerance tolerance{t.name, t.min_psnr_db, t.channel_threshold, t.max_fraction, t.why};
  for (int i = 0; i < kFrames; ++i) {
    const auto live = sve::verify::load_png(d / "live" / frame_name(i));
    const auto replayed = sve::verify::load_png(out / frame_name(i));
    const sve::verify::FrameMetrics m = sve::verify::compare(replayed, live, t.channel_threshold);
    EXPECT_TRUE(sve::verify::within(m, tolerance))
        << target << " frame " << i << " against the live Mesa frame: PSNR " << m.psnr_rgba << " dB (min "
        << t.min_psnr_db << "), " << 100 * m.frac_over_threshold << "% of pixels off by more than "
        << t.channel_threshold << " (max " << 100 * t.max_fraction << "%), class '" << t.name << "'";
    std::printf("%s %s frame %d: PSNR %.1f dB, max %d, %.2f%% > %d LSB (class %s)\n", c.scene, target.c_str(), i,
                m.psnr_rgba, m.max_abs, 100 * m.frac_over_threshold, t.channel_threshold, t.name);
  }
}

TEST_P(RoundTrip, ReplayOnSimdavidIsWithinTheConformanceTolerance) {
  expect_within_tolerance("simdavid", GetParam(), dir() / "simdavid");
}

TEST_P(RoundTrip, ReplayOnEmdavidIsWithinTheConformanceTolerance) {
  expect_within_tolerance("emdavid", GetParam(), dir() / "emdavid");
}

// tracer_probe (tests/sve/tracer) exercises what the demo scenes do not:
// interleaved client arrays drawn from first > 0, client and element-buffer
// indices, a VBO, a mipmapped RGB texture at UNPACK_ALIGNMENT 1, lighting
// and glDrawTexiOES. Its frames are raw glReadPixels rows (bottom first).
TEST(ProbeRoundTrip, ReplayOnMesaGivesTheProbesFramesByteForByte) {
  const fs::path d = fs::path(testing::TempDir()) / "round_trip_probe";
  fs::remove_all(d);
  fs::create_directories(d);
  const fs::path trace = d / "probe.svetrace", live = d / "live.rgba";
  run("env " + mesa_env() + " SVE_TRACE=" + trace.string() + " SVE_REAL_GLES=" SVE_MESA_GLES
      " SVE_REAL_EGL=" SVE_MESA_EGL " LD_LIBRARY_PATH=" SVE_SHIM_DIR " " SVE_TRACER_PROBE " --out " + live.string());
  if (HasFatalFailure()) return;
  const fs::path out = replay_on("mesa", trace, d);
  if (HasFatalFailure()) return;
  std::ifstream in(live, std::ios::binary);
  const std::vector<uint8_t> frames((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t row = size_t(probe::kWidth) * 4, frame_bytes = row * probe::kHeight;
  ASSERT_EQ(frames.size(), 2 * frame_bytes);
  for (int i = 0; i < 2; ++i) {
    const auto replayed = sve::verify::load_png(out / frame_name(i));
    ASSERT_EQ(replayed.rgba.size(), frame_bytes);
    size_t differing_rows = 0;
    for (int y = 0; y < probe::kHeight; ++y)  // the PNG's row y is GL row height - 1 - y
      differing_rows += std::memcmp(replayed.rgba.data() + size_t(y) * row,
                                    frames.data() + size_t(i) * frame_bytes + size_t(probe::kHeight - 1 - y) * row,
                                    row) != 0;
    EXPECT_EQ(differing_rows, 0u) << "frame " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, RoundTrip, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& i) { return std::string(i.param.scene); });

}  // namespace
