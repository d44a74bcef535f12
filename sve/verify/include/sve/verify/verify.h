// sve-verify's work: replay a trace on the target under test (emDavid) and
// on the reference (simDavid), compare every frame and its counters, bisect
// each frame beyond tolerance to its first differing draw call, and write
// the report (report.json, report.md) and heat maps to one directory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sve/verify/metrics.h"

namespace sve::verify {

struct VerifyOptions {
  std::filesystem::path trace;
  std::filesystem::path out = "out/sve-verify";
  std::string frames;                        // sve-replay --frames text; "" = every frame
  Tolerance tolerance = default_tolerance();
  std::filesystem::path replay = "sve-replay";
  std::string test_target = "emdavid";
  std::string reference_target = "simdavid";
  std::optional<std::string> backend;        // EMDAVID_BACKEND of the test run (else inherited)
  // Passed to every sve-replay run of the test target, e.g. {"--perturb-draw",
  // "5"}: the fault injection that tests the bisection.
  std::vector<std::string> test_replay_args;
  // A directory where the reference target has already been replayed with
  // --exr --json DIR/replay.json (e.g. by an earlier sve-verify: OUT/reference):
  // its frames are reused instead of replaying the reference again.
  std::optional<std::filesystem::path> reference_dir;
  bool bisect = true;
  bool heatmaps = true;
  int heatmap_scale = 0;                     // LSB at white; 0: each frame's own max_abs
};

struct VerifyResult {
  nlohmann::json report;  // as written to report.json
  bool frames_ok = true;  // every frame within tolerance
  bool counters_ok = true;
};

// Throws std::runtime_error for what stops the comparison itself (a replay
// that fails, a missing frame, frames of different sizes).
VerifyResult verify_trace(const VerifyOptions& options);

}  // namespace sve::verify
