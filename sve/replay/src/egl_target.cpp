// The mesa and emdavid targets: a GLES 1.1 + EGL library pair loaded with
// dlopen (RTLD_LOCAL, so two implementations never interpose each other's
// symbols and sve-replay itself links no GL), a surfaceless-platform display
// as tests/conformance/egl_session.cpp opens it, and pbuffers for every
// traced surface. emdavid additionally reads its per-frame device counters
// through eglQueryFrameStatsEMDAVID.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <EGL/eglext_emdavid.h>
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <map>
#include <string>
#include <vector>

#include "hw_regs/emdavid_regs.h"
#include "sve/dispatch.h"
#include "targets.h"

namespace sve {
namespace {

// Never dlclosed: Mesa registers atexit handlers and thread-local
// destructors that run after main and would be left dangling.
class Library {
 public:
  explicit Library(const std::string& path) : handle_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) throw TargetError(fmt::format("cannot load {}: {}", path, dlerror()));
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  void* symbol(const char* name) const { return dlsym(handle_, name); }

 private:
  void* handle_;
};

struct Libraries {
  Library gles;
  Library egl;
  EglDispatch egl_fns;
};

void* resolve_egl(const char* name, void* ctx) {
  auto* libs = static_cast<Libraries*>(ctx);
  return libs->egl.symbol(name);
}

// gl* names: the GLES library's export, else eglGetProcAddress (extension
// entry points: Mesa's libGLESv1_CM exports only part of them).
void* resolve_gles(const char* name, void* ctx) {
  auto* libs = static_cast<Libraries*>(ctx);
  if (void* p = libs->gles.symbol(name)) return p;
  return reinterpret_cast<void*>(libs->egl_fns.eglGetProcAddress(name));
}

class EglTarget final : public Target {
 public:
  EglTarget(std::string_view name, const std::string& gles_path, const std::string& egl_path)
      : name_(name), libs_{Library(gles_path), Library(egl_path), {}} {
    libs_.egl_fns = load_egl(resolve_egl, &libs_);
    egl_ = &libs_.egl_fns;
    require(egl_->eglGetProcAddress, "eglGetProcAddress", egl_path);
    require(egl_->eglInitialize, "eglInitialize", egl_path);
    gl_ = load_gles(resolve_gles, &libs_);
    open_display();
    query_stats_ = reinterpret_cast<PFNEGLQUERYFRAMESTATSEMDAVIDPROC>(
        egl_->eglGetProcAddress("eglQueryFrameStatsEMDAVID"));
    if (query_stats_) {
      // The device counters by their register names in lower case, then the
      // raw triangle counts the two canonical ones are derived from.
      for (uint32_t i = 0; i < hw::emdavid::kCounterCount; ++i) {
        std::string n = hw::emdavid::to_string(static_cast<hw::emdavid::Counter>(i));
        std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
        counter_names_.push_back(std::move(n));
      }
      counter_names_.push_back("device_triangles_in");
      counter_names_.push_back("device_triangles_culled");
      counters_.resize(counter_names_.size());
      for (size_t i = 0; i < counters_.size(); ++i) counters_[i].name = counter_names_[i];
    }
  }

  ~EglTarget() override {
    if (display_ == EGL_NO_DISPLAY) return;
    egl_->eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    for (EGLContext c : contexts_)
      if (c != EGL_NO_CONTEXT) egl_->eglDestroyContext(display_, c);
    for (const Surface& s : surfaces_)
      if (s.egl != EGL_NO_SURFACE) egl_->eglDestroySurface(display_, s.egl);
    egl_->eglTerminate(display_);
  }

  std::string_view name() const override { return name_; }
  const GlesDispatch& gl() const override { return gl_; }

  SurfaceId create_surface(const ConfigSpec& spec, int width, int height) override {
    const EGLint attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    EGLSurface s = egl_->eglCreatePbufferSurface(display_, config(spec), attribs);
    if (s == EGL_NO_SURFACE) fail(fmt::format("eglCreatePbufferSurface({}x{})", width, height));
    surfaces_.push_back({s, width, height});
    return static_cast<SurfaceId>(surfaces_.size());
  }

  void destroy_surface(SurfaceId id) override {
    Surface& s = surface(id);
    egl_->eglDestroySurface(display_, s.egl);
    s.egl = EGL_NO_SURFACE;
  }

  ContextId create_context(const ConfigSpec& spec, ContextId share) override {
    const EGLint attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    egl_->eglBindAPI(EGL_OPENGL_ES_API);
    EGLContext c = egl_->eglCreateContext(display_, config(spec), share ? context(share) : EGL_NO_CONTEXT, attribs);
    if (c == EGL_NO_CONTEXT) fail("eglCreateContext");
    contexts_.push_back(c);
    return static_cast<ContextId>(contexts_.size());
  }

  void destroy_context(ContextId id) override {
    egl_->eglDestroyContext(display_, context(id));
    contexts_[id - 1] = EGL_NO_CONTEXT;
  }

  void make_current(SurfaceId draw, SurfaceId read, ContextId c) override {
    EGLSurface d = draw ? surface(draw).egl : EGL_NO_SURFACE;
    EGLSurface r = read ? surface(read).egl : EGL_NO_SURFACE;
    if (!egl_->eglMakeCurrent(display_, d, r, c ? context(c) : EGL_NO_CONTEXT)) fail("eglMakeCurrent");
    current_draw_ = draw;
  }

  Frame read_frame() override {
    Frame f;
    if (!current_draw_) return f;
    const Surface& s = surface(current_draw_);
    f.width = s.width;
    f.height = s.height;
    f.rgba8.resize(size_t(s.width) * size_t(s.height) * 4);
    // The window's colour buffer, whatever framebuffer object and pack
    // alignment the traced program has bound (restored afterwards).
    GLint fbo = 0, alignment = 4;
    const bool fbos = gl_.glBindFramebufferOES != nullptr;
    if (fbos) gl_.glGetIntegerv(GL_FRAMEBUFFER_BINDING_OES, &fbo);
    gl_.glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    if (fbo) gl_.glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
    if (alignment != 4) gl_.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl_.glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, f.rgba8.data());
    if (alignment != 4) gl_.glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    if (fbo) gl_.glBindFramebufferOES(GL_FRAMEBUFFER_OES, static_cast<GLuint>(fbo));
    return f;
  }

  void swap(SurfaceId id, Frame* presented) override {
    if (presented) *presented = read_frame();
    if (!egl_->eglSwapBuffers(display_, surface(id).egl)) fail("eglSwapBuffers");
    if (query_stats_) {
      EGLFrameStatsEMDAVID stats{};
      if (query_stats_(display_, surface(id).egl, &stats)) record(stats);
    }
  }

  std::span<const Counter> frame_counters() const override { return counters_; }

 private:
  struct Surface {
    EGLSurface egl;
    int width, height;
  };

  static void require(void* fn, const char* what, const std::string& lib) {
    if (!fn) throw TargetError(fmt::format("{} has no {}", lib, what));
  }
  template <typename F>
  static void require(F* fn, const char* what, const std::string& lib) {
    require(reinterpret_cast<void*>(fn), what, lib);
  }

  // triangles_in and triangles_culled mean what they mean on simDavid
  // (target.h): after clipping, before face culling. gles_api culls faces on
  // the CPU, so the device sees only the survivors; its own counts stay
  // under device_*.
  void record(const EGLFrameStatsEMDAVID& stats) {
    using hw::emdavid::Counter;
    const size_t n = std::min<size_t>(stats.counter_count, hw::emdavid::kCounterCount);
    for (size_t i = 0; i < n; ++i) counters_[i].value = stats.counters[i];
    const uint64_t in = stats.counters[static_cast<size_t>(Counter::TRIANGLES_IN)];
    const uint64_t culled = stats.counters[static_cast<size_t>(Counter::TRIANGLES_CULLED)];
    counters_[static_cast<size_t>(Counter::TRIANGLES_IN)].value = in + stats.triangles_culled;
    counters_[static_cast<size_t>(Counter::TRIANGLES_CULLED)].value = culled + stats.triangles_culled;
    counters_[hw::emdavid::kCounterCount].value = in;
    counters_[hw::emdavid::kCounterCount + 1].value = culled;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw TargetError(fmt::format("{} target: {} failed (EGL error 0x{:04x})", name_, what, egl_->eglGetError()));
  }

  // The surfaceless platform when the library has it (Mesa and ours), else
  // the default display.
  void open_display() {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl_->eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display)
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) display_ = egl_->eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display_ == EGL_NO_DISPLAY) fail("eglGetDisplay");
    EGLint major = 0, minor = 0;
    if (!egl_->eglInitialize(display_, &major, &minor)) {
      display_ = EGL_NO_DISPLAY;
      fail("eglInitialize");
    }
  }

  // The config with exactly spec's sizes, else the first (EGL sorts by
  // size) that has at least them.
  EGLConfig config(const ConfigSpec& spec) {
    for (const auto& [s, c] : configs_)
      if (s == spec) return c;
    const EGLint want[][2] = {{EGL_RED_SIZE, spec.red},     {EGL_GREEN_SIZE, spec.green},
                              {EGL_BLUE_SIZE, spec.blue},   {EGL_ALPHA_SIZE, spec.alpha},
                              {EGL_DEPTH_SIZE, spec.depth}, {EGL_STENCIL_SIZE, spec.stencil},
                              {EGL_SAMPLES, spec.samples}};
    std::vector<EGLint> attribs;
    for (const auto& w : want) attribs.insert(attribs.end(), {w[0], w[1]});
    attribs.insert(attribs.end(),
                   {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE});
    EGLConfig found[256];
    EGLint count = 0;
    if (!egl_->eglChooseConfig(display_, attribs.data(), found, 256, &count) || count == 0)
      fail(fmt::format("eglChooseConfig(r{} g{} b{} a{} depth {} stencil {} samples {})", spec.red, spec.green,
                       spec.blue, spec.alpha, spec.depth, spec.stencil, spec.samples));
    EGLConfig pick = found[0];
    for (EGLint i = 0; i < count; ++i) {
      bool exact = true;
      for (const auto& w : want) {
        EGLint v = -1;
        exact = exact && egl_->eglGetConfigAttrib(display_, found[i], w[0], &v) && v == w[1];
      }
      if (exact) {
        pick = found[i];
        break;
      }
    }
    configs_.emplace_back(spec, pick);
    return pick;
  }

  Surface& surface(SurfaceId id) {
    if (id == 0 || id > surfaces_.size() || surfaces_[id - 1].egl == EGL_NO_SURFACE)
      throw TargetError(fmt::format("{} target: no surface {}", name_, id));
    return surfaces_[id - 1];
  }
  EGLContext context(ContextId id) const {
    if (id == 0 || id > contexts_.size() || contexts_[id - 1] == EGL_NO_CONTEXT)
      throw TargetError(fmt::format("{} target: no context {}", name_, id));
    return contexts_[id - 1];
  }

  std::string name_;
  Libraries libs_;
  const EglDispatch* egl_ = nullptr;
  GlesDispatch gl_{};
  EGLDisplay display_ = EGL_NO_DISPLAY;
  std::vector<std::pair<ConfigSpec, EGLConfig>> configs_;
  std::vector<Surface> surfaces_;    // SurfaceId - 1
  std::vector<EGLContext> contexts_;  // ContextId - 1
  SurfaceId current_draw_ = 0;
  PFNEGLQUERYFRAMESTATSEMDAVIDPROC query_stats_ = nullptr;
  std::vector<std::string> counter_names_;
  std::vector<Counter> counters_;
};

}  // namespace

std::unique_ptr<Target> make_egl_target(std::string_view name, const std::string& gles_path,
                                        const std::string& egl_path) {
  return std::make_unique<EglTarget>(name, gles_path, egl_path);
}

}  // namespace sve
