// Writes small traces call by call with sve_trace's writer, the way the
// tracer shim records a program: arguments by kind, the memory a call reads
// before it, outputs and surface-info records after it. The replay tests
// build their programs with it, so they do not need the shim.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "sve/call.h"
#include "sve/trace_writer.h"

namespace replay_test {

class TraceBuilder {
 public:
  explicit TraceBuilder(const std::filesystem::path& path) : writer_(path, "replay_tests") {}

  // A call with `values` assigned to its parameters in order by their kind
  // (floats to f, signed kinds to i, the rest, incl. addresses and handles,
  // to u) and `ret` as its return value.
  sve::Call make(std::string_view name, std::initializer_list<double> values, double ret = 0) const;
  void write(const sve::Call& call) { writer_.write(call); }
  void call(std::string_view name, std::initializer_list<double> values, double ret = 0) { write(make(name, values, ret)); }

  // The EGL set-up of a headless program: display, an RGBA8888 pbuffer of
  // width x height (with its surface-info record) and an ES 1 context made
  // current; the handles are kDisplay, kSurface, kContext.
  void egl_setup(int width, int height, int depth_bits = 0);
  // glClearColor + glClear, and a glDrawArrays(GL_TRIANGLES) of `xy`
  // (2 floats per vertex, a client array at kArrayAddress) in `rgba`.
  void clear(float r, float g, float b, float a);
  void triangles(const std::vector<float>& xy, float r, float g, float b, float a);
  void swap(uint64_t frame);

  void flush() { writer_.flush(); }
  void close() { writer_.close(); }

  static constexpr uint64_t kDisplay = 0xd1, kConfig = 0xc1, kSurface = 0x51, kContext = 0xc7;
  static constexpr uint64_t kArrayAddress = 0x7f0000001000;

 private:
  sve::TraceWriter writer_;
};

}  // namespace replay_test
