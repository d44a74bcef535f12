// EGL 1.4 for the emDavid board: one display (the board behind
// links::open_link, chosen by EMDAVID_BACKEND), four configs, pbuffer
// surfaces, ES 1.x contexts, and the private EGL_EMDAVID_frame_stats
// extension. Every object lives in a fixed table in the display; handles are
// pointers into it. Only one surface is configured on the device at a time:
// making another current re-lays out the frame buffers (its old contents are
// not kept, which pbuffer rendering in this project never needs).
//
// eglSwapBuffers is the driver's frame end: batched triangles go out, the
// device flushes its pixel caches and ends the frame, the rendered buffer
// becomes the front buffer, and the frame's counters are read and reset.
#include <EGL/egl.h>
#include <EGL/eglext_emdavid.h>
#include <GLES/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "../src/context.h"
#include "../src/tnl.h"
#include "ddi/device.h"
#include "hw_regs/board_regs.h"
#include "links/open.h"

namespace {

namespace em = hw::emdavid;

static_assert(EGL_EMDAVID_COUNTER_COUNT == em::kCounterCount, "eglext_emdavid.h lags emdavid.toml");
static_assert(EGL_EMDAVID_COUNTER_STATE_WRITES == static_cast<int>(em::Counter::STATE_WRITES));
static_assert(EGL_EMDAVID_COUNTER_ZCACHE_MISSES == static_cast<int>(em::Counter::ZCACHE_MISSES));
static_assert(em::kCounterCount <= EGL_EMDAVID_MAX_COUNTERS);

struct Config {
  EGLint id;
  EGLint red, green, blue, alpha, depth, stencil;
  em::ColorFormat color_format;
};

// Sorted as eglChooseConfig returns them for a request without colour sizes.
constexpr Config kConfigs[] = {
    {1, 8, 8, 8, 8, 24, 8, em::ColorFormat::RGBA8888},
    {2, 8, 8, 8, 8, 0, 0, em::ColorFormat::RGBA8888},
    {3, 5, 6, 5, 0, 24, 8, em::ColorFormat::RGB565},
    {4, 5, 6, 5, 0, 0, 0, em::ColorFormat::RGB565},
};
constexpr EGLint kConfigCount = sizeof kConfigs / sizeof kConfigs[0];
constexpr EGLint kMaxPbuffer = static_cast<EGLint>(hw::emdavid::kMaxTargetSide);

struct Surface {
  bool used = false;
  const Config* config = nullptr;
  EGLint width = 0, height = 0;
  EGLFrameStatsEMDAVID last{};
};

struct ContextSlot {
  bool used = false;
  const Config* config = nullptr;
  gles::Context* gl = nullptr;
};

constexpr uint32_t kMaxSurfaces = 8, kMaxContexts = 4;

// Driver and T&L totals at the previous swap, to report one frame's worth.
struct Totals {
  ddi::DriverStats driver{};
  uint64_t dropped = 0;
  gles::TnlStats tnl{};
};

struct Display {
  bool initialized = false;
  ddi::Link* link = nullptr;
  ddi::Device* device = nullptr;  // constructed in device_storage
  alignas(ddi::Device) unsigned char device_storage[sizeof(ddi::Device)];
  Surface surfaces[kMaxSurfaces];
  ContextSlot contexts[kMaxContexts];
  const Surface* configured = nullptr;  // the surface the device's frame buffers belong to
  double clock_hz = 0;
  uint64_t frames = 0;
  Totals totals;
  bool device_failure_reported = false;
};

Display g_display;

thread_local EGLint t_error = EGL_SUCCESS;
thread_local ContextSlot* t_context = nullptr;
thread_local Surface* t_surface = nullptr;

EGLBoolean fail(EGLint err) {
  t_error = err;
  return EGL_FALSE;
}

template <typename T>
T fail_with(EGLint err, T value) {
  t_error = err;
  return value;
}

Display* display(EGLDisplay dpy, bool need_init) {
  if (dpy != static_cast<EGLDisplay>(&g_display)) {
    t_error = EGL_BAD_DISPLAY;
    return nullptr;
  }
  if (need_init && !g_display.initialized) {
    t_error = EGL_NOT_INITIALIZED;
    return nullptr;
  }
  return &g_display;
}

const Config* config(EGLConfig c) {
  for (const Config& k : kConfigs)
    if (static_cast<const void*>(&k) == c) return &k;
  return nullptr;
}

Surface* surface(Display* d, EGLSurface s) {
  for (Surface& k : d->surfaces)
    if (&k == s && k.used) return &k;
  return nullptr;
}

ContextSlot* context(Display* d, EGLContext c) {
  for (ContextSlot& k : d->contexts)
    if (&k == c && k.used) return &k;
  return nullptr;
}

// The value of one attribute of a config; false for an unknown attribute.
bool config_attrib(const Config& c, EGLint attribute, EGLint* value) {
  switch (attribute) {
    case EGL_BUFFER_SIZE: *value = c.red + c.green + c.blue + c.alpha; return true;
    case EGL_RED_SIZE: *value = c.red; return true;
    case EGL_GREEN_SIZE: *value = c.green; return true;
    case EGL_BLUE_SIZE: *value = c.blue; return true;
    case EGL_ALPHA_SIZE: *value = c.alpha; return true;
    case EGL_LUMINANCE_SIZE:
    case EGL_ALPHA_MASK_SIZE:
    case EGL_LEVEL:
    case EGL_SAMPLES:
    case EGL_SAMPLE_BUFFERS:
    case EGL_NATIVE_VISUAL_ID:
      *value = 0;
      return true;
    case EGL_DEPTH_SIZE: *value = c.depth; return true;
    case EGL_STENCIL_SIZE: *value = c.stencil; return true;
    case EGL_CONFIG_ID: *value = c.id; return true;
    case EGL_CONFIG_CAVEAT: *value = EGL_NONE; return true;
    case EGL_COLOR_BUFFER_TYPE: *value = EGL_RGB_BUFFER; return true;
    case EGL_SURFACE_TYPE: *value = EGL_PBUFFER_BIT; return true;
    case EGL_RENDERABLE_TYPE:
    case EGL_CONFORMANT: *value = EGL_OPENGL_ES_BIT; return true;
    case EGL_NATIVE_RENDERABLE:
    case EGL_BIND_TO_TEXTURE_RGB:
    case EGL_BIND_TO_TEXTURE_RGBA: *value = EGL_FALSE; return true;
    case EGL_NATIVE_VISUAL_TYPE: *value = EGL_NONE; return true;
    case EGL_TRANSPARENT_TYPE: *value = EGL_NONE; return true;
    case EGL_TRANSPARENT_RED_VALUE:
    case EGL_TRANSPARENT_GREEN_VALUE:
    case EGL_TRANSPARENT_BLUE_VALUE: *value = 0; return true;
    case EGL_MAX_PBUFFER_WIDTH:
    case EGL_MAX_PBUFFER_HEIGHT: *value = kMaxPbuffer; return true;
    case EGL_MAX_PBUFFER_PIXELS: *value = kMaxPbuffer * kMaxPbuffer; return true;
    case EGL_MIN_SWAP_INTERVAL:
    case EGL_MAX_SWAP_INTERVAL: *value = 1; return true;
    default: return false;
  }
}

// EGL's matching rule per attribute: at least, exact, or mask.
enum class Match { at_least, exact, mask, ignore };
Match match_rule(EGLint attribute) {
  switch (attribute) {
    case EGL_BUFFER_SIZE:
    case EGL_RED_SIZE:
    case EGL_GREEN_SIZE:
    case EGL_BLUE_SIZE:
    case EGL_ALPHA_SIZE:
    case EGL_LUMINANCE_SIZE:
    case EGL_ALPHA_MASK_SIZE:
    case EGL_DEPTH_SIZE:
    case EGL_STENCIL_SIZE:
    case EGL_SAMPLES:
    case EGL_SAMPLE_BUFFERS: return Match::at_least;
    case EGL_SURFACE_TYPE:
    case EGL_RENDERABLE_TYPE:
    case EGL_CONFORMANT: return Match::mask;
    case EGL_MAX_PBUFFER_WIDTH:
    case EGL_MAX_PBUFFER_HEIGHT:
    case EGL_MAX_PBUFFER_PIXELS:
    case EGL_NATIVE_VISUAL_ID: return Match::ignore;  // EGL ignores these in eglChooseConfig
    default: return Match::exact;
  }
}

bool matches(const Config& c, const EGLint* attribs, EGLint* bad_attribute) {
  if (!attribs) return true;
  for (const EGLint* a = attribs; a[0] != EGL_NONE; a += 2) {
    EGLint have = 0;
    if (!config_attrib(c, a[0], &have)) {
      *bad_attribute = a[0];
      return false;
    }
    const EGLint want = a[1];
    if (want == EGL_DONT_CARE) continue;
    switch (match_rule(a[0])) {
      case Match::at_least:
        if (have < want) return false;
        break;
      case Match::mask:
        if ((have & want) != want) return false;
        break;
      case Match::exact:
        if (have != want) return false;
        break;
      case Match::ignore: break;
    }
  }
  return true;
}

// EGL sorts by the colour bits the request asked for (more first), then by
// buffer size, depth and stencil (fewer first), then config id.
void sort_configs(const Config** list, EGLint n, const EGLint* attribs) {
  bool want[4] = {};
  for (const EGLint* a = attribs; a && a[0] != EGL_NONE; a += 2) {
    if (a[1] == 0 || a[1] == EGL_DONT_CARE) continue;
    want[0] = want[0] || a[0] == EGL_RED_SIZE;
    want[1] = want[1] || a[0] == EGL_GREEN_SIZE;
    want[2] = want[2] || a[0] == EGL_BLUE_SIZE;
    want[3] = want[3] || a[0] == EGL_ALPHA_SIZE;
  }
  auto key = [&](const Config* c, int level) -> long {
    switch (level) {
      case 0: return -((want[0] ? c->red : 0) + (want[1] ? c->green : 0) + (want[2] ? c->blue : 0) +
                       (want[3] ? c->alpha : 0));
      case 1: return c->red + c->green + c->blue + c->alpha;
      case 2: return c->depth;
      case 3: return c->stencil;
      default: return c->id;
    }
  };
  auto less = [&](const Config* a, const Config* b) {
    for (int level = 0; level < 5; ++level) {
      const long ka = key(a, level), kb = key(b, level);
      if (ka != kb) return ka < kb;
    }
    return false;
  };
  for (EGLint i = 1; i < n; ++i)  // at most four entries: insertion sort
    for (EGLint j = i; j > 0 && less(list[j], list[j - 1]); --j) {
      const Config* t = list[j];
      list[j] = list[j - 1];
      list[j - 1] = t;
    }
}

void report_device_failure(Display* d, const char* what) {
  if (d->device_failure_reported) return;
  d->device_failure_reported = true;
  const ddi::ErrorContext& e = d->device->last_error();
  std::fprintf(stderr, "emdavid EGL: %s failed: %s: %s\n", what, ddi::to_string(e.status), e.message);
}

// Frame figures since the previous swap.
void capture_frame(Display* d, Surface* s, const gles::Context* gl) {
  EGLFrameStatsEMDAVID& f = s->last;
  f = EGLFrameStatsEMDAVID{};
  f.frame_index = ++d->frames;
  f.clock_hz = d->clock_hz;
  ddi::DeviceCounters counters{};
  if (d->device->read_counters(&counters) == ddi::Status::ok) {
    f.counter_count = em::kCounterCount;
    for (uint32_t i = 0; i < em::kCounterCount; ++i) f.counters[i] = counters.value[i];
  }
  if (d->device->reset_counters() != ddi::Status::ok) report_device_failure(d, "reset_counters");
  const ddi::DriverStats& now = d->device->stats();
  const ddi::DriverStats& was = d->totals.driver;
  f.vbs_submitted = now.vbs_submitted - was.vbs_submitted;
  f.vb_bytes = now.vb_bytes - was.vb_bytes;
  f.triangles_sent = now.triangles - was.triangles;
  f.state_writes = now.state_writes - was.state_writes;
  f.state_writes_saved = now.state_writes_saved - was.state_writes_saved;
  f.dropped_triangles = d->device->dropped_triangles() - d->totals.dropped;
  d->totals.driver = now;
  d->totals.dropped = d->device->dropped_triangles();
  if (gl) {
    const gles::TnlStats& t = gl->pipeline->stats;
    f.vertices_transformed = t.vertices_transformed - d->totals.tnl.vertices_transformed;
    f.vertex_references = t.vertex_references - d->totals.tnl.vertex_references;
    f.triangles_clipped = t.triangles_clipped - d->totals.tnl.triangles_clipped;
    f.triangles_rejected = t.triangles_rejected - d->totals.tnl.triangles_rejected;
    f.triangles_culled = t.triangles_culled - d->totals.tnl.triangles_culled;
    d->totals.tnl = t;
  }
}

EGLBoolean query_frame_stats(EGLDisplay dpy, EGLSurface surf, EGLFrameStatsEMDAVID* stats) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  Surface* s = surface(d, surf);
  if (!s) return fail(EGL_BAD_SURFACE);
  if (!stats) return fail(EGL_BAD_PARAMETER);
  *stats = s->last;
  return EGL_TRUE;
}

void release_current(Display* d) {
  if (t_context) {
    gles::flush_vertices(*t_context->gl);
    gles::set_current_context(nullptr);
  }
  (void)d;
  t_context = nullptr;
  t_surface = nullptr;
}

}  // namespace

extern "C" {

EGLAPI EGLint EGLAPIENTRY eglGetError(void) {
  const EGLint e = t_error;
  t_error = EGL_SUCCESS;
  return e;
}

EGLAPI EGLDisplay EGLAPIENTRY eglGetDisplay(EGLNativeDisplayType display_id) {
  if (display_id != EGL_DEFAULT_DISPLAY) return EGL_NO_DISPLAY;
  return static_cast<EGLDisplay>(&g_display);
}

EGLAPI EGLBoolean EGLAPIENTRY eglInitialize(EGLDisplay dpy, EGLint* major, EGLint* minor) {
  Display* d = display(dpy, false);
  if (!d) return EGL_FALSE;
  if (!d->initialized) {
    char err[256] = {};
    const char* spec = std::getenv("EMDAVID_BACKEND");
    d->link = links::open_link(spec, err, sizeof err);
    if (!d->link) {
      static bool reported = false;  // once per process, however often the application retries
      if (!reported)
        std::fprintf(stderr, "emdavid EGL: cannot open back end '%s': %s\n", spec ? spec : "(default)", err);
      reported = true;
      return fail(EGL_NOT_INITIALIZED);
    }
    d->device = new (d->device_storage) ddi::Device();
    const ddi::Status s = d->device->init(d->link, ddi::DeviceParams{});
    if (s != ddi::Status::ok) {
      std::fprintf(stderr, "emdavid EGL: device init on %s failed: %s: %s\n", d->link->name(), ddi::to_string(s),
                   d->device->last_error().message);
      d->device->~Device();
      d->device = nullptr;
      links::close_link(d->link);
      d->link = nullptr;
      return fail(EGL_NOT_INITIALIZED);
    }
    uint32_t hz = 0;
    d->clock_hz = d->link->read32(hw::board::map::kBoardBase + hw::board::CLOCK_HZ::kOffset, &hz) == ddi::Status::ok
                      ? static_cast<double>(hz)
                      : 0.0;
    d->configured = nullptr;
    d->frames = 0;
    d->totals = Totals{};
    d->device_failure_reported = false;
    d->initialized = true;
  }
  if (major) *major = 1;
  if (minor) *minor = 4;
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglTerminate(EGLDisplay dpy) {
  Display* d = display(dpy, false);
  if (!d) return EGL_FALSE;
  if (!d->initialized) return EGL_TRUE;
  release_current(d);
  for (ContextSlot& c : d->contexts)
    if (c.used) {
      gles::destroy_context(c.gl);
      c = ContextSlot{};
    }
  for (Surface& s : d->surfaces) s = Surface{};
  d->device->~Device();
  d->device = nullptr;
  links::close_link(d->link);
  d->link = nullptr;
  d->initialized = false;
  return EGL_TRUE;
}

EGLAPI const char* EGLAPIENTRY eglQueryString(EGLDisplay dpy, EGLint name) {
  if (dpy == EGL_NO_DISPLAY && name == EGL_EXTENSIONS) return "";  // no client extensions
  Display* d = display(dpy, true);
  if (!d) return nullptr;
  switch (name) {
    case EGL_VENDOR: return "emDavid project";
    case EGL_VERSION: return "1.4 emDavid";
    case EGL_EXTENSIONS: return "EGL_EMDAVID_frame_stats";
    case EGL_CLIENT_APIS: return "OpenGL_ES";
    default: return fail_with<const char*>(EGL_BAD_PARAMETER, nullptr);
  }
}

EGLAPI EGLBoolean EGLAPIENTRY eglGetConfigs(EGLDisplay dpy, EGLConfig* configs, EGLint config_size,
                                            EGLint* num_config) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  if (!num_config) return fail(EGL_BAD_PARAMETER);
  if (!configs) {
    *num_config = kConfigCount;
    return EGL_TRUE;
  }
  EGLint n = 0;
  for (; n < config_size && n < kConfigCount; ++n) configs[n] = const_cast<Config*>(&kConfigs[n]);
  *num_config = n;
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglChooseConfig(EGLDisplay dpy, const EGLint* attrib_list, EGLConfig* configs,
                                              EGLint config_size, EGLint* num_config) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  if (!num_config) return fail(EGL_BAD_PARAMETER);
  const Config* found[kConfigCount];
  EGLint n = 0;
  for (const Config& c : kConfigs) {
    EGLint bad = EGL_NONE;
    if (matches(c, attrib_list, &bad)) found[n++] = &c;
    if (bad != EGL_NONE) return fail(EGL_BAD_ATTRIBUTE);
  }
  sort_configs(found, n, attrib_list);
  if (!configs) {
    *num_config = n;
    return EGL_TRUE;
  }
  EGLint out = 0;
  for (; out < n && out < config_size; ++out) configs[out] = const_cast<Config*>(found[out]);
  *num_config = out;
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglGetConfigAttrib(EGLDisplay dpy, EGLConfig cfg, EGLint attribute, EGLint* value) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  const Config* c = config(cfg);
  if (!c) return fail(EGL_BAD_CONFIG);
  if (!value) return fail(EGL_BAD_PARAMETER);
  EGLint v = 0;
  if (!config_attrib(*c, attribute, &v)) return fail(EGL_BAD_ATTRIBUTE);
  *value = v;
  return EGL_TRUE;
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePbufferSurface(EGLDisplay dpy, EGLConfig cfg, const EGLint* attrib_list) {
  Display* d = display(dpy, true);
  if (!d) return EGL_NO_SURFACE;
  const Config* c = config(cfg);
  if (!c) return fail_with(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  EGLint w = 0, h = 0;
  for (const EGLint* a = attrib_list; a && a[0] != EGL_NONE; a += 2) {
    switch (a[0]) {
      case EGL_WIDTH: w = a[1]; break;
      case EGL_HEIGHT: h = a[1]; break;
      case EGL_LARGEST_PBUFFER: break;
      case EGL_TEXTURE_FORMAT:
      case EGL_TEXTURE_TARGET:
        if (a[1] != EGL_NO_TEXTURE) return fail_with(EGL_BAD_MATCH, EGL_NO_SURFACE);
        break;
      case EGL_MIPMAP_TEXTURE: break;
      default: return fail_with(EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
    }
  }
  // The device's frame buffer is 1..2048 on each side; a 0x0 pbuffer, which
  // EGL would allow, has nothing the device could render to.
  if (w < 1 || h < 1 || w > kMaxPbuffer || h > kMaxPbuffer) return fail_with(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
  for (Surface& s : d->surfaces) {
    if (s.used) continue;
    s = Surface{};
    s.used = true;
    s.config = c;
    s.width = w;
    s.height = h;
    return static_cast<EGLSurface>(&s);
  }
  return fail_with(EGL_BAD_ALLOC, EGL_NO_SURFACE);
}

EGLAPI EGLBoolean EGLAPIENTRY eglDestroySurface(EGLDisplay dpy, EGLSurface surf) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  Surface* s = surface(d, surf);
  if (!s) return fail(EGL_BAD_SURFACE);
  if (t_surface == s) release_current(d);
  if (d->configured == s) d->configured = nullptr;
  *s = Surface{};
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglQuerySurface(EGLDisplay dpy, EGLSurface surf, EGLint attribute, EGLint* value) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  Surface* s = surface(d, surf);
  if (!s) return fail(EGL_BAD_SURFACE);
  switch (attribute) {
    case EGL_WIDTH: *value = s->width; return EGL_TRUE;
    case EGL_HEIGHT: *value = s->height; return EGL_TRUE;
    case EGL_CONFIG_ID: *value = s->config->id; return EGL_TRUE;
    default: return fail(EGL_BAD_ATTRIBUTE);
  }
}

EGLAPI EGLBoolean EGLAPIENTRY eglBindAPI(EGLenum api) {
  return api == EGL_OPENGL_ES_API ? EGL_TRUE : fail(EGL_BAD_PARAMETER);
}

EGLAPI EGLenum EGLAPIENTRY eglQueryAPI(void) { return EGL_OPENGL_ES_API; }

EGLAPI EGLContext EGLAPIENTRY eglCreateContext(EGLDisplay dpy, EGLConfig cfg, EGLContext share_context,
                                               const EGLint* attrib_list) {
  Display* d = display(dpy, true);
  if (!d) return EGL_NO_CONTEXT;
  const Config* c = config(cfg);
  if (!c) return fail_with(EGL_BAD_CONFIG, EGL_NO_CONTEXT);
  if (share_context != EGL_NO_CONTEXT) return fail_with(EGL_BAD_MATCH, EGL_NO_CONTEXT);  // no shared objects yet
  for (const EGLint* a = attrib_list; a && a[0] != EGL_NONE; a += 2) {
    if (a[0] != EGL_CONTEXT_CLIENT_VERSION) return fail_with(EGL_BAD_ATTRIBUTE, EGL_NO_CONTEXT);
    if (a[1] != 1) return fail_with(EGL_BAD_MATCH, EGL_NO_CONTEXT);
  }
  for (ContextSlot& slot : d->contexts) {
    if (slot.used) continue;
    gles::Context* gl = gles::create_context();
    if (!gl) return fail_with(EGL_BAD_ALLOC, EGL_NO_CONTEXT);
    slot.used = true;
    slot.config = c;
    slot.gl = gl;
    return static_cast<EGLContext>(&slot);
  }
  return fail_with(EGL_BAD_ALLOC, EGL_NO_CONTEXT);
}

EGLAPI EGLBoolean EGLAPIENTRY eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  ContextSlot* c = context(d, ctx);
  if (!c) return fail(EGL_BAD_CONTEXT);
  if (t_context == c) release_current(d);
  gles::destroy_context(c->gl);
  *c = ContextSlot{};
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  if (ctx == EGL_NO_CONTEXT) {
    if (draw != EGL_NO_SURFACE || read != EGL_NO_SURFACE) return fail(EGL_BAD_MATCH);
    release_current(d);
    return EGL_TRUE;
  }
  ContextSlot* c = context(d, ctx);
  if (!c) return fail(EGL_BAD_CONTEXT);
  if (draw != read) return fail(EGL_BAD_MATCH);  // one surface is drawn and read
  Surface* s = surface(d, draw);
  if (!s) return fail(EGL_BAD_SURFACE);
  if (s->config->color_format != c->config->color_format) return fail(EGL_BAD_MATCH);
  // Batched triangles belong to the surface they were drawn for: flush them
  // before the context or the surface changes.
  if (t_context && (t_context != c || t_surface != s)) gles::flush_vertices(*t_context->gl);
  if (d->configured != s) {
    ddi::SurfaceConfig sc;
    sc.width = static_cast<uint16_t>(s->width);
    sc.height = static_cast<uint16_t>(s->height);
    sc.color_format = s->config->color_format;
    sc.depth = s->config->depth > 0;
    sc.depth_format = em::DepthFormat::Z24S8;
    if (d->device->configure_surface(sc) != ddi::Status::ok) {
      report_device_failure(d, "configure_surface");
      return fail(EGL_BAD_ALLOC);
    }
    d->configured = s;
  }
  gles::bind_surface(*c->gl, d->device, static_cast<uint32_t>(s->width), static_cast<uint32_t>(s->height));
  gles::set_current_context(c->gl);
  t_context = c;
  t_surface = s;
  return EGL_TRUE;
}

EGLAPI EGLContext EGLAPIENTRY eglGetCurrentContext(void) { return t_context ? t_context : EGL_NO_CONTEXT; }

EGLAPI EGLSurface EGLAPIENTRY eglGetCurrentSurface(EGLint readdraw) {
  if (readdraw != EGL_READ && readdraw != EGL_DRAW) return fail_with(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
  return t_surface ? t_surface : EGL_NO_SURFACE;
}

EGLAPI EGLDisplay EGLAPIENTRY eglGetCurrentDisplay(void) {
  return t_context ? static_cast<EGLDisplay>(&g_display) : EGL_NO_DISPLAY;
}

EGLAPI EGLBoolean EGLAPIENTRY eglSwapBuffers(EGLDisplay dpy, EGLSurface surf) {
  Display* d = display(dpy, true);
  if (!d) return EGL_FALSE;
  Surface* s = surface(d, surf);
  if (!s || s != t_surface || !t_context) return fail(EGL_BAD_SURFACE);
  gles::Context* gl = t_context->gl;
  gles::flush_vertices(*gl);
  gl->draws_since_finish = false;
  if (d->device->end_frame() != ddi::Status::ok) {
    report_device_failure(d, "end_frame");
    return fail(EGL_CONTEXT_LOST);
  }
  if (gl->device_status != ddi::Status::ok) report_device_failure(d, "a draw");
  gl->device_status = ddi::Status::ok;
  capture_frame(d, s, gl);
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglSwapInterval(EGLDisplay dpy, EGLint) {
  return display(dpy, true) ? EGL_TRUE : EGL_FALSE;  // pbuffers have no display to sync to
}

EGLAPI EGLBoolean EGLAPIENTRY eglWaitClient(void) {
  if (t_context) glFinish();
  return EGL_TRUE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglWaitGL(void) { return eglWaitClient(); }
EGLAPI EGLBoolean EGLAPIENTRY eglWaitNative(EGLint) { return EGL_TRUE; }

EGLAPI EGLBoolean EGLAPIENTRY eglReleaseThread(void) {
  release_current(&g_display);
  t_error = EGL_SUCCESS;
  return EGL_TRUE;
}

EGLAPI __eglMustCastToProperFunctionPointerType EGLAPIENTRY eglGetProcAddress(const char* procname) {
  if (procname && std::strcmp(procname, "eglQueryFrameStatsEMDAVID") == 0)
    return reinterpret_cast<__eglMustCastToProperFunctionPointerType>(&query_frame_stats);
  return nullptr;
}

}  // extern "C"
