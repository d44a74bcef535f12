// sve-trace-bench: throughput of the trace writer and reader on a synthetic
// call stream shaped like a traced frame loop (immediate state calls, a
// matrix load with its 64 bytes, a draw with a client array block, a swap
// per frame). Prints JSON on stdout; the medians go to docs/PERFORMANCE.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <vector>

#include "sve/dispatch_table.h"
#include "sve/trace_reader.h"
#include "sve/trace_writer.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Process CPU seconds: on a shared, loaded host wall time mostly measures
// the other processes.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sve-trace-bench: trace writer/reader throughput (JSON on stdout)"};
  uint64_t frames = 2000;
  std::size_t array_bytes = 4096;
  int runs = 5;
  std::string path = (std::filesystem::temp_directory_path() / "sve-trace-bench.svet").string();
  app.add_option("--frames", frames, "frames of the synthetic stream (100 calls each)")->default_val(frames);
  app.add_option("--array-bytes", array_bytes, "client-array bytes recorded per draw")->default_val(array_bytes);
  app.add_option("--runs", runs, "runs; the JSON gives the median")->default_val(runs)->check(CLI::PositiveNumber);
  app.add_option("--file", path, "scratch trace file (removed at the end)")->default_val(path);
  CLI11_PARSE(app, argc, argv);

  const std::vector<uint8_t> array(array_bytes, 0x3F);
  const float matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const sve::MemoryRef matrix_ref[] = {{0x1000, {reinterpret_cast<const uint8_t*>(matrix), sizeof matrix}}};
  const sve::MemoryRef array_ref[] = {{0x20000, array}};
  std::vector<double> write_s, read_s, write_cpu, read_cpu;
  uint64_t calls = 0, bytes = 0;
  for (int run = 0; run < runs; ++run) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    {
      sve::TraceWriter w(path, "sve-trace-bench");
      for (uint64_t f = 0; f < frames; ++f) {
        for (int d = 0; d < 24; ++d) {
          w.write(sve::make_call(sve::CallId::glColor4f, 1.0f, 0.5f, 0.25f, 1.0f));
          w.write(sve::make_call(sve::CallId::glLoadMatrixf, reinterpret_cast<const GLfloat*>(0x1000)), matrix_ref);
          w.write(sve::make_call(sve::CallId::glVertexPointer, GLint{3}, GLenum{GL_FLOAT}, GLsizei{0},
                                 reinterpret_cast<const void*>(0x20000)));
          w.write(sve::make_call(sve::CallId::glDrawArrays, GLenum{GL_TRIANGLES}, GLint{0},
                                 static_cast<GLsizei>(array_bytes / 12)),
                  array_ref);
        }
        w.write(sve::make_call(sve::CallId::glClear, GLbitfield{GL_COLOR_BUFFER_BIT}));
        w.write(sve::make_call(sve::CallId::glFlush));
        w.write(sve::make_call(sve::CallId::glFinish));
        sve::Call swap = sve::make_call(sve::CallId::eglSwapBuffers, reinterpret_cast<EGLDisplay>(1),
                                        reinterpret_cast<EGLSurface>(2));
        swap.frame = f;
        w.write(swap);
      }
      calls = w.calls_written();
      w.close();
    }
    write_s.push_back(seconds_since(t0));
    write_cpu.push_back(cpu_seconds() - c0);
    bytes = std::filesystem::file_size(path);
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_seconds();
    sve::TraceReader r{std::filesystem::path(path)};
    sve::Call c;
    uint64_t read = 0;
    while (r.next(c)) ++read;
    read_s.push_back(seconds_since(t0));
    read_cpu.push_back(cpu_seconds() - c0);
    if (r.error() || read != calls) {
      std::fprintf(stderr, "sve-trace-bench: read back %llu of %llu calls%s%s\n", static_cast<unsigned long long>(read),
                   static_cast<unsigned long long>(calls), r.error() ? ": " : "", r.error() ? r.error()->what() : "");
      return 1;
    }
    std::fprintf(stderr, "run %d: write %.3f s (cpu %.3f), read %.3f s (cpu %.3f)\n", run + 1, write_s.back(),
                 write_cpu.back(), read_s.back(), read_cpu.back());
  }
  std::filesystem::remove(path);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double mb = static_cast<double>(bytes) / 1e6, n = static_cast<double>(calls);
  auto phase = [&](const char* name, double wall, double cpu, const char* tail) {
    std::printf(" \"%s\": {\"wall_s\": %.4f, \"cpu_s\": %.4f, \"calls_per_cpu_s\": %.0f, \"mb_per_cpu_s\": %.1f}%s\n", name,
                wall, cpu, n / cpu, mb / cpu, tail);
  };
  std::printf("{\"calls\": %llu, \"file_bytes\": %llu, \"bytes_per_call\": %.1f, \"runs\": %d,\n",
              static_cast<unsigned long long>(calls), static_cast<unsigned long long>(bytes),
              static_cast<double>(bytes) / n, runs);
  phase("write", median(write_s), median(write_cpu), ",");
  phase("read", median(read_s), median(read_cpu), "}");
  return 0;
}
