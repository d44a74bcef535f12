// Runs sve-replay as a subprocess (one target per process, as the replay
// requires) and reads what it wrote: the frames and its --json report
// (sve/replay/README.md, "CLI").
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sve/verify/counters.h"

namespace sve::verify {

struct ReplayFrame {
  uint64_t index = 0;
  std::filesystem::path png, exr;  // exr empty when not written
  uint64_t first_draw = 0, draw_count = 0;
  double host_ms = 0;
  Counters counters;
};

// What --snapshot-after-draw N adds to the report.
struct ReplaySnapshot {
  uint64_t draw = 0, frame = 0, call_index = 0;
  std::string call;   // the call as sve-dump prints it
  std::string state;  // the target's GL state at the call ("" when it has no dump)
  std::filesystem::path png;
};

struct ReplayResult {
  std::filesystem::path dir;
  std::vector<ReplayFrame> frames;
  std::optional<ReplaySnapshot> snapshot;
  std::string trace_error;   // "" when the trace was read to its end
  nlohmann::json speed;      // the replay's own speed figures, as reported
};

struct ReplayCommand {
  std::filesystem::path replay;  // the sve-replay executable
  std::filesystem::path trace;
  std::string target;            // mesa | emdavid | simdavid
  std::optional<std::string> backend;  // EMDAVID_BACKEND for this run (else inherited)
};

// Runs `cmd` with `args` after the target, writing into `out_dir` (created;
// the replay's stderr goes to out_dir/replay.log). Exit status 1 (damaged
// trace, prefix replayed) is a result with trace_error set; any other
// failure throws std::runtime_error with the command line and the log's tail.
ReplayResult run_replay(const ReplayCommand& cmd, const std::filesystem::path& out_dir,
                        const std::vector<std::string>& args);

// Reads out_dir/replay.json as run_replay wrote it (for --reference reuse).
ReplayResult read_replay_report(const std::filesystem::path& out_dir);

// The sve-replay next to this program, else the build's, else "sve-replay" on PATH.
std::filesystem::path default_replay_path();

}  // namespace sve::verify
