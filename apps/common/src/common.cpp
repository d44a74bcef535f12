// Shared pieces of the demo programs; see apps/common.h.
#include "apps/common.h"

#include <GLES/gl.h>
#include <png.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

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

// A unique sibling of `path` to write before the rename.
fs::path temp_for(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

void commit(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

std::string egl_error(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", what, static_cast<unsigned>(eglGetError()));
  return buf;
}

}  // namespace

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
    } else {
      throw std::invalid_argument("unknown argument '" + a + "' (try --help)");
    }
  }
}

std::string usage(const char* program, const char* what, const Options& d) {
  return std::string("usage: ") + program + " [--frames N] [--size WxH] [--out DIR] [--no-png] [--help]\n" + what +
         "\n\n"
         "  --frames N   frames to render (default " + std::to_string(d.frames) + ")\n"
         "  --size WxH   surface size, each side 1..2048 (default " + std::to_string(d.width) + "x" +
         std::to_string(d.height) + ")\n"
         "  --out DIR    output directory (default " + d.out.string() + ")\n"
         "  --no-png     skip the per-frame PNGs (timing and statistics only)\n"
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
  if (opt.write_png) fs::create_directories(dir);
  std::vector<uint8_t> pixels(static_cast<size_t>(opt.width) * opt.height * 4);
  for (uint32_t f = 0; f < opt.frames; ++f) {
    const auto t0 = clock::now();
    scene.draw(f);
    glFinish();
    const auto t1 = clock::now();
    if (opt.write_png)
      glReadPixels(0, 0, static_cast<GLsizei>(opt.width), static_cast<GLsizei>(opt.height), GL_RGBA, GL_UNSIGNED_BYTE,
                   pixels.data());
    const auto t2 = clock::now();
    egl.swap();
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
    if (opt.write_png) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04u.png", f);
      write_png(dir / name, opt.width, opt.height, pixels.data());
    }
    if (progress) progress(f);
  }
  return run;
}

nlohmann::json frame_json(const FrameRecord& f) {
  const EGLFrameStatsEMDAVID& s = f.stats;
  nlohmann::json counters = nlohmann::json::object();
  static const char* const kCounterNames[EGL_EMDAVID_COUNTER_COUNT] = {
      "cycles", "stall_cycles", "triangles_in", "triangles_culled", "triangles_drawn", "fragments",
      "fragments_passed", "texels", "tcache_hits", "tcache_misses", "ccache_hits", "ccache_misses",
      "zcache_hits", "zcache_misses", "mem_read_bytes", "mem_write_bytes", "vertices", "state_writes"};
  for (uint32_t i = 0; i < s.counter_count && i < EGL_EMDAVID_COUNTER_COUNT; ++i)
    counters[kCounterNames[i]] = s.counters[i];
  return {{"host_ms", f.host_ms},
          {"frame_index", s.frame_index},
          {"clock_hz", s.clock_hz},
          {"device", counters},
          {"driver",
           {{"vbs_submitted", s.vbs_submitted},
            {"vb_bytes", s.vb_bytes},
            {"triangles_sent", s.triangles_sent},
            {"state_writes", s.state_writes},
            {"state_writes_saved", s.state_writes_saved},
            {"dropped_triangles", s.dropped_triangles}}},
          {"tnl",
           {{"vertices_transformed", s.vertices_transformed},
            {"vertex_references", s.vertex_references},
            {"triangles_clipped", s.triangles_clipped},
            {"triangles_rejected", s.triangles_rejected},
            {"triangles_culled", s.triangles_culled}}}};
}

nlohmann::json run_json(const SceneRun& run) {
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameRecord& f : run.frames) frames.push_back(frame_json(f));
  return {{"scene", run.scene}, {"width", run.width}, {"height", run.height}, {"frames", frames}};
}

// libpng reports errors by longjmp: this function holds no C++ objects
// whose destructors the jump would skip.
static bool encode_png(FILE* fp, uint32_t width, uint32_t height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void write_png(const fs::path& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
  const fs::path tmp = temp_for(path);
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot create " + tmp.string());
  // GL row 0 is the bottom of the image; PNG starts at the top.
  std::vector<png_bytep> rows(height);
  for (uint32_t y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(rgba + static_cast<size_t>(height - 1 - y) * width * 4);
  const bool ok = encode_png(fp, width, height, rows.data());
  const bool closed = std::fclose(fp) == 0;
  if (!ok || !closed) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("writing PNG " + path.string() + " failed");
  }
  commit(tmp, path);
}

void write_text(const fs::path& path, const std::string& text) {
  const fs::path tmp = temp_for(path);
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  commit(tmp, path);
}

int scene_main(int argc, char** argv, const char* scene_name) {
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
    auto scene = scenes::make(scene_name);
    if (!scene) throw std::logic_error(std::string("no scene named ") + scene_name);
    EglSession egl;
    const SceneRun run = run_scene(*scene, opt, egl, opt.out, [&](uint32_t f) {
      std::cerr << "\r" << scene_name << ": frame " << f + 1 << "/" << opt.frames << std::flush;
    });
    std::cerr << "\n";
    fs::create_directories(opt.out);
    write_text(opt.out / "stats.json", run_json(run).dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "\n" << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace apps
