// Shared pieces of the demo programs; see apps/common.h.
#include "apps/common.h"

#include <GLES/gl.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

#include "apps/png.h"

namespace apps {

namespace fs = std::filesystem;

namespace {

uint32_t parse_uint(const std::string& flag, const std::string& v, uint32_t lo, uint32_t hi) {
  size_t used = 0;
  unsigned long n = 0;
  try {
    n = std::stoul(v, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || n < lo || n > hi)
    throw std::invalid_argument(flag + " takes an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                                ", got '" + v + "'");
  return static_cast<uint32_t>(n);
}

std::string egl_error(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", what, static_cast<unsigned>(eglGetError()));
  return buf;
}

}  // namespace

fs::path temp_for(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

void commit_file(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void parse_options(int argc, char** argv, Options* opt) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      opt->help = true;
    } else if (a == "--frames") {
      opt->frames = parse_uint(a, value(), 1, 100000);
    } else if (a == "--size") {
      const std::string v = value();
      const size_t x = v.find('x');
      if (x == std::string::npos) throw std::invalid_argument("--size takes WxH, e.g. 640x480, got '" + v + "'");
      opt->width = parse_uint("--size width", v.substr(0, x), 1, 2048);
      opt->height = parse_uint("--size height", v.substr(x + 1), 1, 2048);
    } else if (a == "--out") {
      opt->out = value();
    } else if (a == "--no-png") {
      opt->write_png = false;
    } else if (a == "--exr") {
      if (!exr_available())
        throw std::invalid_argument("--exr: this build has no OpenEXR (configure with -DEMDAVID_APPS_EXR=ON)");
      opt->write_exr = true;
    } else {
      throw std::invalid_argument("unknown argument '" + a + "' (try --help)");
    }
  }
}

std::string usage(const char* program, const char* what, const Options& d) {
  return std::string("usage: ") + program + " [--frames N] [--size WxH] [--out DIR] [--no-png]" +
         (exr_available() ? " [--exr]" : "") + " [--help]\n" + what +
         "\n\n"
         "  --frames N   frames to render (default " + std::to_string(d.frames) + ")\n"
         "  --size WxH   surface size, each side 1..2048 (default " + std::to_string(d.width) + "x" +
         std::to_string(d.height) + ")\n"
         "  --out DIR    output directory (default " + d.out.string() + ")\n"
         "  --no-png     skip the per-frame PNGs (timing and statistics only)\n" +
         (exr_available() ? "  --exr        also write each frame as OpenEXR (half float RGBA)\n" : "") +
         "  --help       this text\n\n"
         "The back end comes from EMDAVID_BACKEND (default: the in-process emulated board),\n"
         "e.g. EMDAVID_BACKEND=inproc:gmem=32M.\n";
}

EglSession::EglSession() {
  display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
    throw std::runtime_error(egl_error("eglInitialize"));
  const EGLint attribs[] = {EGL_RED_SIZE,     8, EGL_GREEN_SIZE,   8, EGL_BLUE_SIZE,       8,
                            EGL_ALPHA_SIZE,   8, EGL_DEPTH_SIZE,   24, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                            EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
  EGLint n = 0;
  if (!eglChooseConfig(display_, attribs, &config_, 1, &n) || n < 1)
    throw std::runtime_error(egl_error("eglChooseConfig (RGBA8888, depth 24)"));
  const EGLint ctx_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  context_ = eglCreateContext(display_, config_, EGL_NO_CONTEXT, ctx_attribs);
  if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("eglCreateContext"));
  query_stats_ = reinterpret_cast<PFNEGLQUERYFRAMESTATSEMDAVIDPROC>(eglGetProcAddress("eglQueryFrameStatsEMDAVID"));
}

EglSession::~EglSession() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

void EglSession::make_surface(uint32_t width, uint32_t height) {
  if (surface_ != EGL_NO_SURFACE) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(display_, surface_);
  }
  const EGLint attribs[] = {EGL_WIDTH, static_cast<EGLint>(width), EGL_HEIGHT, static_cast<EGLint>(height), EGL_NONE};
  surface_ = eglCreatePbufferSurface(display_, config_, attribs);
  if (surface_ == EGL_NO_SURFACE)
    throw std::runtime_error(egl_error(("eglCreatePbufferSurface " + std::to_string(width) + "x" +
                                        std::to_string(height)).c_str()));
  if (!eglMakeCurrent(display_, surface_, surface_, context_)) throw std::runtime_error(egl_error("eglMakeCurrent"));
}

void EglSession::swap() {
  if (!eglSwapBuffers(display_, surface_)) throw std::runtime_error(egl_error("eglSwapBuffers"));
}

EGLFrameStatsEMDAVID EglSession::frame_stats() const {
  EGLFrameStatsEMDAVID s{};
  if (query_stats_) query_stats_(display_, surface_, &s);
  return s;
}

SceneRun run_scene(scenes::Scene& scene, const Options& opt, EglSession& egl, const fs::path& dir,
                   const std::function<void(uint32_t)>& progress) {
  using clock = std::chrono::steady_clock;
  SceneRun run{scene.name(), opt.width, opt.height, {}};
  egl.make_surface(opt.width, opt.height);
  scene.init(opt.width, opt.height);
  if (opt.write_png || opt.write_exr) fs::create_directories(dir);
  std::vector<uint8_t> pixels(static_cast<size_t>(opt.width) * opt.height * 4);
  for (uint32_t f = 0; f < opt.frames; ++f) {
    const auto t0 = clock::now();
    scene.draw(f);
    glFinish();
    const auto t1 = clock::now();
    if (opt.write_png || opt.write_exr)
      glReadPixels(0, 0, static_cast<GLsizei>(opt.width), static_cast<GLsizei>(opt.height), GL_RGBA, GL_UNSIGNED_BYTE,
                   pixels.data());
    const auto t2 = clock::now();
    try {
      egl.swap();
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("scene ") + scene.name() + " frame " + std::to_string(f) +
                               " was not presented: " + e.what());
    }
    const auto t3 = clock::now();
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "scene %s frame %u left GL error 0x%04X", scene.name(), f, e);
      throw std::runtime_error(buf);
    }
    FrameRecord rec;
    rec.host_ms = std::chrono::duration<double, std::milli>((t1 - t0) + (t3 - t2)).count();
    rec.stats = egl.frame_stats();
    run.frames.push_back(rec);
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame_%04u", f);
    if (opt.write_png) write_png(dir / (std::string(stem) + ".png"), opt.width, opt.height, pixels.data());
    if (opt.write_exr) write_exr(dir / (std::string(stem) + ".exr"), opt.width, opt.height, pixels.data());
    if (progress) progress(f);
  }
  return run;
}

namespace {

// The JSON of stats.json, written by hand: the apps cross-build without a
// JSON library. Every value is a number or a plain identifier.
class JsonObject {
 public:
  JsonObject& num(const char* key, double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return raw(key, buf);
  }
  JsonObject& num(const char* key, uint64_t v) { return raw(key, std::to_string(v)); }
  JsonObject& str(const char* key, const std::string& v) { return raw(key, "\"" + v + "\""); }
  JsonObject& raw(const char* key, const std::string& json) {
    text_ += (text_.empty() ? "{" : ", ") + std::string("\"") + key + "\": " + json;
    return *this;
  }
  std::string done() const { return text_.empty() ? "{}" : text_ + "}"; }

 private:
  std::string text_;
};

std::string frame_json(const FrameRecord& f) {
  const EGLFrameStatsEMDAVID& s = f.stats;
  static const char* const kCounterNames[EGL_EMDAVID_COUNTER_COUNT] = {
      "cycles", "stall_cycles", "triangles_in", "triangles_culled", "triangles_drawn", "fragments",
      "fragments_passed", "texels", "tcache_hits", "tcache_misses", "ccache_hits", "ccache_misses",
      "zcache_hits", "zcache_misses", "mem_read_bytes", "mem_write_bytes", "vertices", "state_writes"};
  JsonObject counters;
  for (uint32_t i = 0; i < s.counter_count && i < EGL_EMDAVID_COUNTER_COUNT; ++i)
    counters.num(kCounterNames[i], uint64_t{s.counters[i]});
  return JsonObject()
      .num("host_ms", f.host_ms)
      .num("frame_index", uint64_t{s.frame_index})
      .num("clock_hz", static_cast<double>(s.clock_hz))
      .raw("device", counters.done())
      .raw("driver", JsonObject()
                         .num("vbs_submitted", uint64_t{s.vbs_submitted})
                         .num("vb_bytes", uint64_t{s.vb_bytes})
                         .num("triangles_sent", uint64_t{s.triangles_sent})
                         .num("state_writes", uint64_t{s.state_writes})
                         .num("state_writes_saved", uint64_t{s.state_writes_saved})
                         .num("dropped_triangles", uint64_t{s.dropped_triangles})
                         .done())
      .raw("tnl", JsonObject()
                      .num("vertices_transformed", uint64_t{s.vertices_transformed})
                      .num("vertex_references", uint64_t{s.vertex_references})
                      .num("triangles_clipped", uint64_t{s.triangles_clipped})
                      .num("triangles_rejected", uint64_t{s.triangles_rejected})
                      .num("triangles_culled", uint64_t{s.triangles_culled})
                      .done())
      .done();
}

}  // namespace

std::string run_json(const SceneRun& run) {
  std::string frames;
  for (const FrameRecord& f : run.frames) frames += (frames.empty() ? "\n  " : ",\n  ") + frame_json(f);
  return JsonObject()
             .str("scene", run.scene)
             .num("width", uint64_t{run.width})
             .num("height", uint64_t{run.height})
             .raw("frames", "[" + frames + (frames.empty() ? "]" : "\n]"))
             .done() +
         "\n";
}

void write_png(const fs::path& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
  const std::vector<uint8_t> file = png::encode_rgba(width, height, rgba, png::RowOrder::bottom_up);
  write_bytes(path, file.data(), file.size());
}

void write_bytes(const fs::path& path, const void* data, size_t size) {
  const fs::path tmp = temp_for(path);
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot create " + tmp.string());
  const bool written = std::fwrite(data, 1, size, fp) == size;
  const bool closed = std::fclose(fp) == 0;
  if (!written || !closed) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("writing " + path.string() + " failed");
  }
  commit_file(tmp, path);
}

void write_text(const fs::path& path, const std::string& text) { write_bytes(path, text.data(), text.size()); }

int scene_main(int argc, char** argv, std::unique_ptr<scenes::Scene> (*make)()) {
  const std::unique_ptr<scenes::Scene> scene = make();
  const char* const scene_name = scene->name();
  Options opt;
  try {
    parse_options(argc, argv, &opt);
  } catch (const std::invalid_argument& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 2;
  }
  if (opt.help) {
    std::cout << usage(argv[0], (std::string("Renders the emDavid demo scene '") + scene_name + "'.").c_str(), opt);
    return 0;
  }
  try {
    EglSession egl;
    const SceneRun run = run_scene(*scene, opt, egl, opt.out, [&](uint32_t f) {
      std::cerr << "\r" << scene_name << ": frame " << f + 1 << "/" << opt.frames << std::flush;
    });
    std::cerr << "\n";
    fs::create_directories(opt.out);
    write_text(opt.out / "stats.json", run_json(run));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "\n" << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace apps
