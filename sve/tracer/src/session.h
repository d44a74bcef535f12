// The one tracing session of a process: the real libraries behind the shim,
// the trace writer, the tracked GL state and the per-call statistics. It is
// created by the first traced call (never in a library constructor: Mesa and
// the program may not be ready then) and lives until exit; an atexit handler
// closes the trace. Every recorded call runs under one mutex, so the trace
// holds the calls of all threads in the order they reached the real library.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>

#include "client_state.h"
#include "sve/call.h"
#include "sve/dispatch.h"
#include "sve/trace_writer.h"

namespace sve::tracer {

// Inputs one call can reference: every client array, its indices and its
// own pointer parameters.
inline constexpr std::size_t kMaxInputs = 32;

class Session {
 public:
  static Session& instance();

  const GlesDispatch& gl() const { return gl_; }
  const EglDispatch& egl() const { return egl_; }
  template <typename T> T real(T GlesDispatch::*member) const { return gl_.*member; }
  template <typename T> T real(T EglDispatch::*member) const { return egl_.*member; }

  // The real library lacks the entry point the program called (reported once).
  void missing(CallId id);

  // What the program gets from eglGetProcAddress(name): the shim's wrapper
  // for a traced name the real library has, else the real library's answer.
  void* proc_address(const char* name, void* real_answer) const;

  // Recording one call: begin() locks and returns the scratch Call with the
  // argument kinds set (nullptr when this thread is already inside a traced
  // call, i.e. the real library called back into the shim, or the trace is
  // closed: then the call is forwarded unrecorded). before() records the
  // input memory and the draw-time arrays; after() the outputs, state
  // changes, surfaces and frame markers, writes the call and unlocks.
  Call* begin(CallId id);
  void before(Call& call);
  void after(Call& call);

  // Closes the trace (atexit); later calls are forwarded unrecorded.
  void close();

 private:
  Session();
  class LiveState;

  ContextState& current_state();
  void record_pointer_inputs(const Call& call);
  void record_draw_arrays(const Call& call);
  void track_state(Call& call);
  void record_surface(Call& call, uint64_t display, uint64_t config, uint64_t surface);
  void record_resize(Call& call, uint64_t display, uint64_t surface);
  std::pair<uint32_t, uint32_t> surface_size(uint64_t display, uint64_t surface) const;
  void fail(const std::exception& e);
  void print_stats() const;

  GlesDispatch gl_{};
  EglDispatch egl_{};
  std::unique_ptr<TraceWriter> writer_;
  std::timed_mutex mutex_;  // timed: close() at exit must not hang on a thread stuck in the real library
  std::unique_lock<std::timed_mutex> held_;  // the lock of the call being recorded
  std::array<std::unique_ptr<Call>, kCallCount> scratch_{};  // one per CallId, made on first use
  std::array<MemoryRef, kMaxInputs> inputs_{};
  std::size_t input_count_ = 0;
  std::array<MemoryRef, 4> outputs_{};
  std::size_t output_count_ = 0;
  std::size_t max_output_bytes_ = 4096;
  std::array<uint64_t, kCallCount> counts_{};
  std::array<bool, kCallCount> reported_missing_{};
  std::unordered_map<uint64_t, ContextState> contexts_;  // by traced EGLContext
  ContextState no_context_;
  ElementBuffers element_buffers_;
  std::unordered_map<uint64_t, SurfaceInfo> surfaces_;  // last recorded, by traced EGLSurface
  struct PendingOutput {
    std::size_t param;
    std::size_t bytes;
  };
  std::array<PendingOutput, 4> pending_outputs_{};
  std::size_t pending_count_ = 0;
  uint64_t frames_ = 0;
  uint32_t threads_ = 0;
  bool print_stats_ = false;
  bool closed_ = false;
};

}  // namespace sve::tracer
