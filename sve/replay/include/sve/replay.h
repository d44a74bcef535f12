// sve::replay: plays a trace (sve_trace reader) on a Target. Every traced
// call runs in order; the selections below only decide which frames are
// handed out and which draw calls are skipped, so the state a selected
// frame or draw sees is the state of the traced program at that point.
//
// Numbering (also what sve-replay's --frames/--draws/--snapshot-after-draw
// take): frame i is the one ended by the i-th eglSwapBuffers of the trace,
// draw i the i-th draw call (glDrawArrays, glDrawElements, glDrawTex*),
// both counted from 0 over the whole trace. Ranges are half-open, A:B =
// A <= i < B; "A:" runs to the end, ":B" starts at 0, "N" is N:N+1.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "sve/target.h"

namespace sve {

struct Range {
  uint64_t begin = 0;
  uint64_t end = std::numeric_limits<uint64_t>::max();
  bool contains(uint64_t i) const { return i >= begin && i < end; }
  bool operator==(const Range&) const = default;
};
// "A:B", "A:", ":B", "N"; throws std::invalid_argument naming the text.
Range parse_range(std::string_view text);

struct ReplayOptions {
  Range frames;  // frames handed to FrameSink::frame (the others are not read back)
  Range draws;   // draw calls executed (the others are skipped; state calls still run)
  // Hand the colour buffer to FrameSink::snapshot right after this draw
  // call runs (a skipped draw is still snapshotted, after being skipped).
  std::optional<uint64_t> snapshot_after_draw;
  // Stop after the snapshot (bisection needs nothing after it).
  bool stop_after_snapshot = true;
  // Skip this draw call (a test aid: a replay that differs in exactly one
  // draw, for verify's bisection tests).
  std::optional<uint64_t> perturb_draw;
  // Progress line on stderr about every this many seconds (0: none).
  double progress_seconds = 2.0;
};

// Where the replay puts what it reads back.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Frame `index` (ReplayOptions::frames), the counters of that frame, the
  // draws it contains [first_draw, first_draw + draw_count) and the host time
  // from the end of the previous frame to the end of its swap.
  struct FrameInfo {
    uint64_t index = 0;
    uint64_t first_draw = 0;
    uint64_t draw_count = 0;
    double host_ms = 0;
  };
  virtual void frame(const FrameInfo& info, const Frame& f, std::span<const Counter> counters) = 0;
  // The colour buffer right after draw `draw` (ReplayOptions::snapshot_after_draw),
  // which call of the trace that draw is, as sve-dump prints it, and the
  // target's GL state there (Target::dump_state(); empty where it has none).
  struct SnapshotInfo {
    uint64_t draw = 0;
    uint64_t frame = 0;       // the frame the draw belongs to
    uint64_t call_index = 0;  // as sve-dump's #K
    std::string call;         // sve::format_call
  };
  virtual void snapshot(const SnapshotInfo& info, const Frame& f, std::string_view state) = 0;
};

// The replay's own speed and what it did; reported on every run.
struct ReplayStats {
  uint64_t calls = 0;            // trace calls read
  uint64_t calls_unsupported = 0;  // gl* the target lacks, EGL calls with no replay meaning
  uint64_t frames = 0;           // eglSwapBuffers replayed
  uint64_t frames_written = 0;   // handed to the sink
  uint64_t draws = 0;            // draw calls seen
  uint64_t draws_skipped = 0;    // outside ReplayOptions::draws
  uint64_t primitives = 0;       // triangles + lines + points of the executed draws
  // Pointers with no recorded memory (replayed on zeros) and client arrays
  // with none at a draw (left unbound): 0 for a complete trace.
  uint64_t memory_missing = 0;
  // glGen* calls whose live names differ from the traced ones (names are
  // replayed as traced, so the replay is then wrong): 0 normally.
  uint64_t names_differ = 0;
  double wall_seconds = 0;       // whole replay incl. trace reading and readback
  // CPU time of the process over the same span (all threads): on a loaded
  // host the figure that says what the replay costs.
  double cpu_seconds = 0;
  // Empty when the trace was read to its end; else the reader's error (byte
  // offset, last good call): the intact prefix has been replayed.
  std::string trace_error;

  double frames_per_second() const { return wall_seconds > 0 ? double(frames) / wall_seconds : 0; }
  double primitives_per_second() const { return wall_seconds > 0 ? double(primitives) / wall_seconds : 0; }
};

// Plays the trace at `trace_path` on `target`. Throws std::runtime_error
// when the file cannot be opened or is not a trace, TargetError when the
// target refuses what the trace needs (the message names the call index);
// a damaged trace is not an exception (see ReplayStats::trace_error).
ReplayStats replay(const std::string& trace_path, Target& target, const ReplayOptions& options, FrameSink& sink);

}  // namespace sve
