// tracer_probe run under the shim, with Mesa and with our libraries behind
// it: the trace (read back through sve_trace's reader) holds every call in
// order with its arguments, the memory each call read, the outputs, surface
// and frame records; the program's frames are the same as without the shim;
// the SVE_TRACE_STATS table agrees with the trace.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <EGL/egl.h>
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "probe_scene.h"
#include "sve/trace_reader.h"

extern char** environ;

namespace fs = std::filesystem;

namespace {

enum class Real { kMesa, kOurs };

struct TracedRun {
  std::vector<sve::Call> calls;
  std::optional<std::vector<sve::CallCount>> stats;
  std::string frames;
  std::string stderr_text;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the probe in a child with `env` added to (and overriding) ours; it
// must exit 0 (or, with `abort_after_first_frame`, die by SIGABRT).
void spawn_probe(const std::vector<std::string>& env, const fs::path& frames, const fs::path& err,
                 bool abort_after_first_frame = false) {
  std::vector<std::string> vars = env;
  for (char** e = environ; *e; ++e) {
    const std::string_view v(*e);
    const std::string key(v.substr(0, v.find('=') + 1));
    bool overridden = false;
    for (const std::string& mine : env) overridden = overridden || mine.starts_with(key);
    if (!overridden) vars.emplace_back(v);
  }
  std::vector<char*> envp;
  for (std::string& v : vars) envp.push_back(v.data());
  envp.push_back(nullptr);
  std::string exe = SVE_TRACER_PROBE, flag = "--out", out = frames.string(), crash = "--abort-after-first-frame";
  char* argv[] = {exe.data(), flag.data(), out.data(), abort_after_first_frame ? crash.data() : nullptr, nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, envp.data()), 0) << exe;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  if (abort_after_first_frame) {
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT) << "tracer_probe did not abort:\n" << slurp(err);
  } else {
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "tracer_probe failed:\n" << slurp(err);
  }
}

std::vector<std::string> base_env(Real real) {
  if (real == Real::kMesa) {
    std::vector<std::string> env = {"EGL_PLATFORM=surfaceless", "GALLIUM_DRIVER=llvmpipe", "LP_NUM_THREADS=1"};
#if SVE_TRACER_SANITIZE
    env.push_back("ASAN_OPTIONS=detect_leaks=0");  // Mesa's process-lifetime allocations (tests/conformance)
#endif
    return env;
  }
  return {"EMDAVID_BACKEND=inproc:gmem=8M"};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("sve_tracer_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The probe without the shim: its frames.
std::string run_direct(Real real) {
  std::vector<std::string> env = base_env(real);
  env.push_back(real == Real::kOurs ? "LD_LIBRARY_PATH=" SVE_TRACER_OURS_DIR : "LD_LIBRARY_PATH=");
  const fs::path frames = scratch("direct.frames"), err = scratch("direct.err");
  spawn_probe(env, frames, err);
  return slurp(frames);
}

// The probe under the shim with `env` (which says how the real library is
// found); the trace read back, its frames and stderr.
TracedRun run_traced(std::vector<std::string> env, bool abort_after_first_frame = false) {
  const fs::path trace = scratch("probe.svetrace"), frames = scratch("traced.frames"), err = scratch("traced.err");
  env.push_back("SVE_TRACE=" + trace.string());
  env.push_back("SVE_TRACE_STATS=1");
  spawn_probe(env, frames, err, abort_after_first_frame);
  TracedRun run;
  run.frames = slurp(frames);
  run.stderr_text = slurp(err);
  sve::TraceReader reader(trace);
  sve::Call call;
  while (reader.next(call)) run.calls.push_back(call);
  EXPECT_FALSE(reader.error()) << reader.error()->what();
  run.stats = reader.stats();
  return run;
}

// Mesa named by SVE_REAL_*; ours as the next library on the path.
std::vector<std::string> shim_env(Real real) {
  std::vector<std::string> env = base_env(real);
  if (real == Real::kOurs) {
    env.push_back("LD_LIBRARY_PATH=" SVE_TRACER_SHIM_DIR ":" SVE_TRACER_OURS_DIR);
  } else {
    env.push_back("LD_LIBRARY_PATH=" SVE_TRACER_SHIM_DIR);
    env.push_back("SVE_REAL_GLES=" SVE_TRACER_MESA_GLES);
    env.push_back("SVE_REAL_EGL=" SVE_TRACER_MESA_EGL);
  }
  return env;
}

const std::vector<std::string> kExpectedCalls = {
    "eglGetProcAddress", "eglGetPlatformDisplayEXT", "eglInitialize", "eglChooseConfig", "eglCreatePbufferSurface",
    "eglBindAPI", "eglCreateContext", "eglMakeCurrent",
    // frame 0
    "glViewport", "glClearColor", "glClear", "glEnable", "glMatrixMode", "glLoadMatrixf", "glEnableClientState",
    "glEnableClientState", "glVertexPointer", "glColorPointer", "glDrawArrays",
    "glEnable", "glEnable", "glLightfv", "glMaterialfv", "glEnableClientState", "glNormalPointer", "glDrawElements",
    "glDisable", "glDisableClientState",
    "glGenTextures", "glBindTexture", "glPixelStorei", "glTexImage2D", "glTexImage2D", "glTexImage2D", "glTexImage2D",
    "glTexParameteri", "glEnable", "glClientActiveTexture", "glEnableClientState", "glTexCoordPointer",
    "glGenBuffers", "glBindBuffer", "glBufferData", "glVertexPointer", "glBindBuffer", "glBindBuffer", "glBufferData",
    "glDrawElements", "glReadPixels", "eglSwapBuffers",
    // frame 1
    "glClear", "glTexParameteriv", "eglGetProcAddress", "eglGetProcAddress", "glDrawTexiOES", "glDeleteBuffers", "glVertexPointer",
    "glDrawElements", "glReadPixels", "eglSwapBuffers",
    "eglQueryAPI", "eglMakeCurrent", "eglDestroyContext", "eglDestroySurface", "eglTerminate"};

class ShimTrace : public ::testing::TestWithParam<Real> {
 protected:
  void SetUp() override {
    run_ = run_traced(shim_env(GetParam()));
    ASSERT_EQ(run_.calls.size(), kExpectedCalls.size()) << names();
  }
  void TearDown() override { fs::remove_all(scratch("").parent_path()); }

  std::string names() const {
    std::string s;
    for (const sve::Call& c : run_.calls) s += std::string(sve::call_info(c.id).name) + " ";
    return s;
  }
  // The n-th (0-based) call named `name`.
  const sve::Call& nth(std::string_view name, int n = 0) const {
    for (const sve::Call& c : run_.calls)
      if (sve::call_info(c.id).name == name && n-- == 0) return c;
    throw std::runtime_error("no such call: " + std::string(name));
  }

  TracedRun run_;
};

std::vector<uint8_t> bytes_of(const void* p, std::size_t n) {
  const auto* b = static_cast<const uint8_t*>(p);
  return {b, b + n};
}

const sve::MemoryBlock& block_at(const sve::Call& c, uint64_t address) {
  for (const sve::MemoryBlock& m : c.memory)
    if (m.address == address) return m;
  throw std::runtime_error("no memory block at the address");
}

TEST_P(ShimTrace, RecordsEveryCallInOrderFromTheThreadThatMadeIt) {
  for (std::size_t k = 0; k < run_.calls.size(); ++k) {
    EXPECT_EQ(sve::call_info(run_.calls[k].id).name, kExpectedCalls[k]) << "call " << k;
    EXPECT_EQ(run_.calls[k].index, k);
    EXPECT_EQ(run_.calls[k].thread, kExpectedCalls[k] == "eglQueryAPI" ? 1u : 0u) << kExpectedCalls[k];
  }
}

TEST_P(ShimTrace, ArgumentsAreTheValuesTheProgramPassed) {
  const sve::Call& clear = nth("glClearColor");
  EXPECT_FLOAT_EQ(clear.args[0].f, 0.1f);
  EXPECT_FLOAT_EQ(clear.args[2].f, 0.3f);
  const sve::Call& draw = nth("glDrawArrays");
  EXPECT_EQ(draw.args[0].u, GLenum{GL_TRIANGLES});
  EXPECT_EQ(draw.args[1].i, 2);
  EXPECT_EQ(draw.args[2].i, 3);
  const sve::Call& pointer = nth("glVertexPointer");
  EXPECT_EQ(pointer.args[0].i, 3);
  EXPECT_EQ(pointer.args[1].u, GLenum{GL_FLOAT});
  EXPECT_EQ(pointer.args[2].i, static_cast<int64_t>(sizeof(probe::Vertex)));
  EXPECT_NE(pointer.args[3].u, 0u);
  EXPECT_EQ(nth("glVertexPointer", 1).args[3].u, 0u);  // a buffer offset stays an offset
  EXPECT_EQ(nth("glDrawTexiOES").args[3].i, 16);
  EXPECT_EQ(nth("eglGetProcAddress", 1).args[0].text, "glDrawTexiOES");
  EXPECT_NE(nth("eglGetProcAddress", 1).ret.u, 0u);
  // A name the shim does not trace: the real library's answer (none).
  EXPECT_EQ(nth("eglGetProcAddress", 2).args[0].text, "eglNotAnEntryPointEXT");
  EXPECT_EQ(nth("eglGetProcAddress", 2).ret.u, 0u);
  const std::vector<int64_t> config_attribs = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                               EGL_DEPTH_SIZE, 24, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                               EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
  EXPECT_EQ(nth("eglChooseConfig").args[1].list, config_attribs);
  EXPECT_EQ(nth("eglMakeCurrent").ret.u, unsigned{EGL_TRUE});
  EXPECT_NE(nth("eglCreateContext").ret.u, 0u);
}

TEST_P(ShimTrace, ClientArraysAreRecordedFromTheirPointerToTheLastVertexDrawn) {
  const uint64_t vertices = nth("glVertexPointer").args[3].u;
  const uint64_t colors = nth("glColorPointer").args[3].u;
  const std::size_t stride = sizeof(probe::Vertex);
  // glDrawArrays(first 2, count 3): vertices 0..4 from the pointer.
  const sve::Call& arrays = nth("glDrawArrays");
  ASSERT_EQ(arrays.memory.size(), 2u);
  EXPECT_EQ(block_at(arrays, vertices).bytes, bytes_of(probe::kVertices.data(), 4 * stride + 12));
  EXPECT_EQ(block_at(arrays, colors).bytes, bytes_of(probe::kVertices[0].color, 4 * stride + 4));
  // Client indices (max 6): three arrays to vertex 6 and the 12 index bytes.
  const sve::Call& indexed = nth("glDrawElements");
  ASSERT_EQ(indexed.memory.size(), 4u);
  EXPECT_EQ(block_at(indexed, vertices).bytes.size(), 6 * stride + 12);
  EXPECT_EQ(block_at(indexed, nth("glNormalPointer").args[2].u).bytes, bytes_of(probe::kNormals.data(), 7 * 12));
  EXPECT_EQ(block_at(indexed, indexed.args[3].u).bytes, bytes_of(probe::kIndices.data(), 12));
  // Indices from the element array buffer (max 7, known from its data):
  // colours and texture coordinates to vertex 7, positions are in the VBO.
  const sve::Call& buffered = nth("glDrawElements", 1);
  ASSERT_EQ(buffered.memory.size(), 2u);
  EXPECT_EQ(block_at(buffered, colors).bytes.size(), 7 * stride + 4);
  EXPECT_EQ(block_at(buffered, nth("glTexCoordPointer").args[3].u).bytes.size(), 7 * stride + 8);
  // After glDeleteBuffers the element array buffer is unbound: client indices again.
  const sve::Call& after_delete = nth("glDrawElements", 2);
  EXPECT_EQ(block_at(after_delete, after_delete.args[3].u).bytes.size(), 6u);
  EXPECT_EQ(block_at(after_delete, vertices).bytes.size(), 4 * stride + 12);
}

TEST_P(ShimTrace, TextureLevelsBufferDataAndVectorsAreRecordedAtTheirCall) {
  for (int level = 0; level < probe::kTextureLevels; ++level) {
    const sve::Call& tex = nth("glTexImage2D", level);
    ASSERT_EQ(tex.memory.size(), 1u) << "level " << level;
    EXPECT_EQ(tex.memory[0].bytes, probe::texture_level(level)) << "level " << level << " (UNPACK_ALIGNMENT 1)";
  }
  EXPECT_EQ(nth("glBufferData").memory.at(0).bytes, bytes_of(probe::kVertices.data(), sizeof(probe::kVertices)));
  EXPECT_EQ(nth("glBufferData", 1).memory.at(0).bytes, bytes_of(probe::kBufferIndices.data(), 3));
  EXPECT_EQ(nth("glLoadMatrixf").memory.at(0).bytes, bytes_of(probe::kModelview.data(), 64));
  EXPECT_EQ(nth("glLightfv").memory.at(0).bytes, bytes_of(probe::kLightPosition.data(), 16));
  EXPECT_EQ(nth("glMaterialfv").memory.at(0).bytes, bytes_of(probe::kMaterial.data(), 16));
  EXPECT_EQ(nth("glTexParameteriv").memory.at(0).bytes.size(), 16u);  // the crop rectangle
  EXPECT_EQ(nth("glDeleteBuffers").memory.at(0).bytes.size(), 8u);
  EXPECT_TRUE(nth("glDrawTexiOES").memory.empty());
}

TEST_P(ShimTrace, OutputsNamesSurfacesAndFramesAreRecordedAfterTheirCall) {
  const sve::Call& gen = nth("glGenTextures");
  ASSERT_EQ(gen.outputs.size(), 1u);
  EXPECT_EQ(gen.outputs[0].bytes.size(), 4u);
  EXPECT_EQ(nth("glGenBuffers").outputs.at(0).bytes.size(), 8u);
  EXPECT_TRUE(nth("glReadPixels").outputs.empty());  // a frame (12 KiB) is above the default output limit
  const sve::Call& pbuffer = nth("eglCreatePbufferSurface");
  ASSERT_EQ(pbuffer.surfaces.size(), 1u);
  const sve::SurfaceInfo& s = pbuffer.surfaces[0];
  EXPECT_EQ(s.surface, pbuffer.ret.u);
  EXPECT_EQ(s.width, uint32_t{probe::kWidth});
  EXPECT_EQ(s.height, uint32_t{probe::kHeight});
  std::map<int32_t, int32_t> config;
  for (std::size_t k = 0; k + 1 < s.config_attribs.size(); k += 2) config[s.config_attribs[k]] = s.config_attribs[k + 1];
  EXPECT_EQ(s.config_attribs.back(), EGL_NONE);
  EXPECT_EQ(config[EGL_RED_SIZE], 8);
  EXPECT_EQ(config[EGL_ALPHA_SIZE], 8);
  EXPECT_GE(config[EGL_DEPTH_SIZE], 24);
  EXPECT_EQ(nth("eglSwapBuffers").frame, std::optional<uint64_t>(0));
  EXPECT_EQ(nth("eglSwapBuffers", 1).frame, std::optional<uint64_t>(1));
  EXPECT_FALSE(nth("glDrawArrays").frame);
}

TEST_P(ShimTrace, TheProgramsFramesAreTheSameWithoutTheShim) {
  ASSERT_EQ(run_.frames.size(), std::size_t{2} * probe::kWidth * probe::kHeight * 4);
  EXPECT_TRUE(run_.frames == run_direct(GetParam())) << "the frames differ from the run without the shim";
}

TEST_P(ShimTrace, TheStatsTableOnStderrAndInTheTraceCountTheCallsRecorded) {
  std::map<std::string, uint64_t> counted;
  for (const sve::Call& c : run_.calls) ++counted[std::string(sve::call_info(c.id).name)];
  ASSERT_TRUE(run_.stats);
  std::map<std::string, uint64_t> in_trace;
  for (const sve::CallCount& c : *run_.stats)
    if (c.count) in_trace[std::string(sve::call_info(c.id).name)] = c.count;
  EXPECT_EQ(in_trace, counted);
  // stderr: "<count> <percent>%  <name>" rows after the header line.
  std::map<std::string, uint64_t> printed;
  std::istringstream lines(run_.stderr_text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream row(line);
    uint64_t count = 0;
    std::string percent, name;
    if (row >> count >> percent >> name && percent.ends_with('%')) printed[name] = count;
  }
  EXPECT_EQ(printed, counted) << run_.stderr_text;
}

// The other two ways in: nothing but the shim's directory on the path (the
// system's Mesa behind it), and LD_PRELOAD of both shim libraries with our
// libraries on the path.
TEST(ShimLoading, WithOnlyTheShimOnThePathTheSystemLibraryIsBehindIt) {
  std::vector<std::string> env = base_env(Real::kMesa);
  env.push_back("LD_LIBRARY_PATH=" SVE_TRACER_SHIM_DIR);
  env.push_back("SVE_REAL_GLES=");
  env.push_back("SVE_REAL_EGL=");
  const TracedRun run = run_traced(env);
  EXPECT_NE(run.stderr_text.find("(real " SVE_TRACER_MESA_GLES ", " SVE_TRACER_MESA_EGL ")"), std::string::npos)
      << run.stderr_text;
  EXPECT_EQ(run.calls.size(), kExpectedCalls.size());
  EXPECT_TRUE(run.frames == run_direct(Real::kMesa));
  fs::remove_all(scratch("").parent_path());
}

TEST(ShimLoading, PreloadedShimTracesAProgramRunningOnOurs) {
  std::vector<std::string> env = base_env(Real::kOurs);
  env.push_back("LD_PRELOAD=" SVE_TRACER_SHIM_DIR "/libGLESv1_CM.so.1 " SVE_TRACER_SHIM_DIR "/libEGL.so.1");
  env.push_back("LD_LIBRARY_PATH=" SVE_TRACER_OURS_DIR);
#if SVE_TRACER_SANITIZE
  // The preloaded (instrumented) shim comes before the executable's ASan
  // runtime in the library list; the runtime is loaded all the same.
  env.push_back("ASAN_OPTIONS=verify_asan_link_order=0");
#endif
  const TracedRun run = run_traced(env);
  EXPECT_NE(run.stderr_text.find("(real " SVE_TRACER_OURS_DIR "/libGLESv1_CM.so.1"), std::string::npos)
      << run.stderr_text;
  EXPECT_EQ(run.calls.size(), kExpectedCalls.size());
  EXPECT_TRUE(run.frames == run_direct(Real::kOurs));
  fs::remove_all(scratch("").parent_path());
}

// A crash loses at most the open chunk: the writer ends one at every frame,
// so everything up to the first eglSwapBuffers is in the file, intact.
TEST(ShimCrash, AProgramKilledAfterItsFirstFrameLeavesThatFrameInTheTrace) {
  const TracedRun run = run_traced(shim_env(Real::kOurs), /*abort_after_first_frame=*/true);
  ASSERT_FALSE(run.calls.empty());
  EXPECT_EQ(sve::call_info(run.calls.back().id).name, "eglSwapBuffers");
  EXPECT_EQ(run.calls.back().frame, std::optional<uint64_t>(0));
  const auto first_swap = std::find(kExpectedCalls.begin(), kExpectedCalls.end(), "eglSwapBuffers");
  EXPECT_EQ(run.calls.size(), static_cast<std::size_t>(first_swap - kExpectedCalls.begin()) + 1);
  EXPECT_FALSE(run.stats);  // written at exit, which never came
  fs::remove_all(scratch("").parent_path());
}

INSTANTIATE_TEST_SUITE_P(Real, ShimTrace, ::testing::Values(Real::kMesa, Real::kOurs),
                         [](const auto& p) { return p.param == Real::kMesa ? "Mesa" : "Ours"; });

}  // namespace
