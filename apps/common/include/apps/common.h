// What every demo program shares: the command line (--frames N --size WxH
// --out DIR [--no-png] [--exr] --help), an EGL pbuffer session on the back
// end EMDAVID_BACKEND names, the frame loop that times each frame and reads
// it back, and the atomic writers for PNG, OpenEXR and JSON output
// (temporary file, then rename, so a reader never sees half a file). Needs
// nothing beyond GLES/EGL and the C++ library (OpenEXR when built with
// EMDAVID_APPS_EXR), so the apps cross-build for the boards.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext_emdavid.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace apps {

struct Options {
  uint32_t frames = 2;
  uint32_t width = 640, height = 480;
  std::filesystem::path out = "out";
  bool write_png = true;
  bool write_exr = false;  // only accepted when exr_available()
  bool help = false;
};

// Parses argv into opt (which holds the defaults on entry). Throws
// std::invalid_argument naming the bad argument and the accepted form.
void parse_options(int argc, char** argv, Options* opt);
std::string usage(const char* program, const char* what, const Options& defaults);

// One EGL display + pbuffer + ES 1 context, current on this thread.
class EglSession {
 public:
  EglSession();  // eglInitialize; throws std::runtime_error with the EGL error
  ~EglSession();
  EglSession(const EglSession&) = delete;
  EglSession& operator=(const EglSession&) = delete;

  // (Re)creates the pbuffer at this size (RGBA8888 + depth/stencil) and makes
  // it current with the session's context.
  void make_surface(uint32_t width, uint32_t height);
  void swap();
  EGLFrameStatsEMDAVID frame_stats() const;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLConfig config_ = nullptr;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  PFNEGLQUERYFRAMESTATSEMDAVIDPROC query_stats_ = nullptr;
};

struct FrameRecord {
  double host_ms = 0;  // scene draw + glFinish + eglSwapBuffers; readback excluded
  EGLFrameStatsEMDAVID stats{};
};

struct SceneRun {
  std::string scene;
  uint32_t width = 0, height = 0;
  std::vector<FrameRecord> frames;
};

// Runs frames [0, opt.frames) of the scene in the session; with write_png,
// frame i goes to dir/frame_NNNN.png (with write_exr also frame_NNNN.exr).
// progress(i) is called after each frame. A failed eglSwapBuffers (the
// driver refused to present the frame: link or device error) throws naming
// the scene and frame.
SceneRun run_scene(scenes::Scene& scene, const Options& opt, EglSession& egl, const std::filesystem::path& dir,
                   const std::function<void(uint32_t)>& progress = {});

// stats.json of a run: {"scene", "width", "height", "frames": [per frame:
// host_ms, frame_index, clock_hz, device{counters}, driver{...}, tnl{...}]}.
std::string run_json(const SceneRun& run);

// rgba: width x height RGBA8888 rows bottom-up (GL order); written top-down.
void write_png(const std::filesystem::path& path, uint32_t width, uint32_t height, const uint8_t* rgba);
// The same as half-float RGBA OpenEXR (values / 255); throws when the build
// has no OpenEXR (exr_available() false).
bool exr_available();
void write_exr(const std::filesystem::path& path, uint32_t width, uint32_t height, const uint8_t* rgba);
void write_bytes(const std::filesystem::path& path, const void* data, size_t size);
void write_text(const std::filesystem::path& path, const std::string& text);

// A unique sibling of `path` to write before the rename (commit_file).
std::filesystem::path temp_for(const std::filesystem::path& path);
// Renames tmp to path; on failure removes tmp and throws naming both.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

// main() of a single-scene app: options, session, run, DIR/stats.json, for
// the scene `make` makes (the app's only one: scenes/catalog.h).
int scene_main(int argc, char** argv, std::unique_ptr<scenes::Scene> (*make)());

}  // namespace apps
