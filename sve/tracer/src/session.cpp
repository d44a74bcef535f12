#include "session.h"

#include <dlfcn.h>
#include <libgen.h>
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "entry_points.h"
#include "real_library.h"
#include "sve/memory_size.h"

#ifndef SVE_SYSTEM_LIBDIR
#error "SVE_SYSTEM_LIBDIR (the directory of the system's libGLESv1_CM.so.1) must be defined by the build"
#endif

namespace sve::tracer {
namespace {

// Per thread: its trace thread number, whether it is inside a traced call
// (a call the real library makes back into the shim is not the program's),
// and the state of its current context.
thread_local uint32_t t_thread = UINT32_MAX;
thread_local bool t_inside = false;
thread_local ContextState* t_state = nullptr;

void anchor() {}  // an address inside the shim, for dladdr

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

struct ShimFiles {
  std::string dir;
  FileId gles;
  FileId egl;
};

ShimFiles shim_files() {
  Dl_info info{};
  if (!::dladdr(reinterpret_cast<void*>(&anchor), &info) || !info.dli_fname)
    throw std::runtime_error("cannot find the shim's own file (dladdr)");
  char resolved[PATH_MAX];
  if (!::realpath(info.dli_fname, resolved)) throw std::runtime_error(std::string("cannot resolve ") + info.dli_fname);
  ShimFiles s;
  std::string path = resolved;
  s.dir = path.substr(0, path.rfind('/'));
  file_id(path, &s.gles);
  file_id(s.dir + "/libEGL.so.1", &s.egl);  // the shim's libEGL is built beside it
  return s;
}

// What sve::load_gles / load_egl resolve names through: the library's own
// exports, then the real eglGetProcAddress (Mesa exports neither
// glDrawTex*OES nor the framebuffer objects; the program gets them that way too).
struct Resolver {
  void* library = nullptr;
  decltype(&::eglGetProcAddress) get_proc = nullptr;
};

void* resolve(const char* name, void* ctx) {
  const Resolver& r = *static_cast<const Resolver*>(ctx);
  if (void* p = ::dlsym(r.library, name)) return p;
  return r.get_proc ? reinterpret_cast<void*>(r.get_proc(name)) : nullptr;
}

std::string default_trace_path() {
  return std::string("./") + program_invocation_short_name + "." + std::to_string(::getpid()) + ".svetrace";
}

// A traced value is this process's own pointer or handle.
template <typename T>
const T* live(uint64_t address) {
  return reinterpret_cast<const T*>(static_cast<uintptr_t>(address));
}
template <typename Handle>
Handle handle(uint64_t traced) {
  return reinterpret_cast<Handle>(static_cast<uintptr_t>(traced));
}

}  // namespace

// pointer_extent()'s view of the GL state: what the shim tracks, else the
// real library (a query the program does not see: it is not traced).
class Session::LiveState final : public GlState {
 public:
  explicit LiveState(Session& s) : s_(s) {}
  int32_t integer(uint32_t pname) const override {
    int32_t v = 0;
    if (s_.current_state().integer(pname, &v)) return v;
    GLint live_value = 0;
    if (s_.gl_.glGetIntegerv) s_.gl_.glGetIntegerv(pname, &live_value);
    return live_value;
  }

 private:
  Session& s_;
};

Session& Session::instance() {
  static Session* session = [] {
    try {
      auto* s = new Session();  // never destroyed: calls may come from other libraries' exit handlers
      std::atexit([] { instance().close(); });
      ::pthread_atfork(nullptr, nullptr, [] { instance().closed_ = true; });  // the child must not write the parent's file
      return s;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sve-tracer: error: %s\n", e.what());
      std::_Exit(EXIT_FAILURE);
    }
  }();
  return *session;
}

Session::Session() {
  const ShimFiles shim = shim_files();
  const std::string ld_path = env("LD_LIBRARY_PATH");
  const std::string gles_override = env("SVE_REAL_GLES"), egl_override = env("SVE_REAL_EGL");
  const std::string gles_path = locate_real_library(
      {"libGLESv1_CM.so.1", gles_override, ld_path, shim.dir, shim.gles, SVE_SYSTEM_LIBDIR});
  const std::string egl_path = locate_real_library(
      {"libEGL.so.1", egl_override, ld_path, shim.dir, shim.egl, SVE_SYSTEM_LIBDIR});
  // The real libGLESv1_CM goes into the global scope (behind the shim, which
  // the program already bound to): a real libEGL may need its symbols, and
  // its DT_NEEDED libGLESv1_CM.so.1 resolves by name to the shim, loaded
  // first. Ours does: the EGL implementation lives in libGLESv1_CM.
  Resolver gles{open_library(gles_path, RTLD_NOW | RTLD_GLOBAL), nullptr};
  Resolver egl{open_library(egl_path, RTLD_NOW | RTLD_LOCAL), nullptr};
  gles.get_proc = egl.get_proc =
      reinterpret_cast<decltype(&::eglGetProcAddress)>(::dlsym(egl.library, "eglGetProcAddress"));
  egl_ = load_egl(&resolve, &egl);
  gl_ = load_gles(&resolve, &gles);

  const std::string path = env("SVE_TRACE").empty() ? default_trace_path() : env("SVE_TRACE");
  writer_ = std::make_unique<TraceWriter>(path, "sve-tracer (real " + gles_path + ", " + egl_path + ")");
  print_stats_ = env("SVE_TRACE_STATS") == "1";
  if (env("SVE_TRACE_OUTPUTS") == "all") max_output_bytes_ = SIZE_MAX;
  std::fprintf(stderr, "sve-tracer: tracing to %s (real %s, %s)\n", path.c_str(), gles_path.c_str(), egl_path.c_str());
}

void Session::missing(CallId id) {
  std::lock_guard lock(mutex_);
  auto& reported = reported_missing_[static_cast<std::size_t>(id)];
  if (!reported)
    std::fprintf(stderr, "sve-tracer: %s is not in the real library; the call does nothing\n",
                 std::string(call_info(id).name).c_str());
  reported = true;
}

void* Session::proc_address(const char* name, void* real_answer) const {
  if (!name) return real_answer;
  const std::optional<CallId> id = find_call(name);
  if (!id) return real_answer;  // not a traced name: the program calls the real function directly
  const bool real_has_it = call_info(*id).egl ? dispatch_entry(egl_, *id) : dispatch_entry(gl_, *id);
  return real_has_it ? wrapper_address(*id) : real_answer;
}

ContextState& Session::current_state() { return t_state ? *t_state : no_context_; }

Call* Session::begin(CallId id) {
  if (t_inside) return nullptr;
  std::unique_lock lock(mutex_);
  if (closed_) return nullptr;
  t_inside = true;
  if (t_thread == UINT32_MAX) t_thread = threads_++;
  std::unique_ptr<Call>& call = scratch_[static_cast<std::size_t>(id)];
  if (!call) call = std::make_unique<Call>(make_call(id));
  call->thread = t_thread;
  call->surfaces.clear();
  call->frame.reset();
  input_count_ = output_count_ = pending_count_ = 0;
  held_ = std::move(lock);
  return call.get();
}

void Session::fail(const std::exception& e) {
  // The program keeps running on the real library; only the trace stops.
  std::fprintf(stderr, "sve-tracer: error: %s; tracing stops here (the trace so far is kept)\n", e.what());
  closed_ = true;
  try {
    writer_->close();
  } catch (const std::exception&) {
  }
}

void Session::before(Call& call) {
  try {
    record_draw_arrays(call);
    record_pointer_inputs(call);
  } catch (const std::exception& e) {
    fail(e);
  }
}

void Session::after(Call& call) {
  try {
    if (!closed_) {
      for (std::size_t k = 0; k < pending_count_; ++k) {
        const PendingOutput& o = pending_outputs_[k];
        const uint64_t address = call.args[o.param].u;
        if (o.bytes <= max_output_bytes_) outputs_[output_count_++] = {address, {live<uint8_t>(address), o.bytes}};
      }
      track_state(call);
      ++counts_[static_cast<std::size_t>(call.id)];
      writer_->write(call, {inputs_.data(), input_count_}, {outputs_.data(), output_count_});
      if (call.id == CallId::eglTerminate || call.frame) writer_->flush();
    }
  } catch (const std::exception& e) {
    fail(e);
  }
  t_inside = false;
  held_.unlock();
}

void Session::record_pointer_inputs(const Call& call) {
  const CallInfo& info = call_info(call.id);
  LiveState state(*this);
  for (std::size_t p = 0; p < info.params.size(); ++p) {
    const ArgKind kind = info.params[p].kind;
    if (kind != ArgKind::ConstPointer && kind != ArgKind::OutPointer) continue;
    const PointerExtent e = pointer_extent(call, p, state);
    if (e.bytes == 0) continue;
    if (e.use == PointerUse::Input && input_count_ < kMaxInputs)
      inputs_[input_count_++] = {call.args[p].u, {live<uint8_t>(call.args[p].u), e.bytes}};
    if (e.use == PointerUse::Output && pending_count_ < pending_outputs_.size())
      pending_outputs_[pending_count_++] = {p, e.bytes};
  }
}

void Session::record_draw_arrays(const Call& call) {
  const ContextState& state = current_state();
  uint32_t max_vertex = 0;
  if (call.id == CallId::glDrawArrays) {
    const int64_t first = call.args[1].i, count = call.args[2].i;
    if (first < 0 || count <= 0) return;
    max_vertex = static_cast<uint32_t>(first + count - 1);
  } else if (call.id == CallId::glDrawElements) {
    const int64_t count = call.args[1].i;
    const uint32_t type = static_cast<uint32_t>(call.args[2].u);
    const std::size_t size = index_bytes(type);
    if (count <= 0 || size == 0 || !state.any_client_array_enabled()) return;
    const std::size_t bytes = static_cast<std::size_t>(count) * size;
    const uint8_t* indices = state.element_array_buffer()
                                 ? element_buffers_.range(state.element_array_buffer(), call.args[3].u, bytes)
                                 : live<uint8_t>(call.args[3].u);
    if (!indices) {
      std::fprintf(stderr, "sve-tracer: glDrawElements reads indices the shim has not seen (element array buffer %u "
                           "filled through another target); its client arrays are not recorded\n",
                   state.element_array_buffer());
      return;
    }
    max_vertex = index_bounds(indices, static_cast<std::size_t>(count), type).max;
  } else {
    return;
  }
  state.for_each_client_range(max_vertex, [&](MemoryRange r) {
    if (input_count_ < kMaxInputs) inputs_[input_count_++] = {r.address, {live<uint8_t>(r.address), r.bytes}};
  });
}

void Session::track_state(Call& call) {
  ContextState& state = current_state();
  const auto& a = call.args;
  switch (call.id) {
    case CallId::glVertexPointer:
    case CallId::glNormalPointer:
    case CallId::glColorPointer:
    case CallId::glTexCoordPointer:
    case CallId::glPointSizePointerOES:
    case CallId::glMatrixIndexPointerOES:
    case CallId::glWeightPointerOES:
      if (const std::optional<ClientArrayCall> c = client_array(call))
        state.set_pointer(c->array, c->size, c->type, c->stride, c->pointer);
      break;
    case CallId::glEnableClientState: state.set_enabled(static_cast<uint32_t>(a[0].u), true); break;
    case CallId::glDisableClientState: state.set_enabled(static_cast<uint32_t>(a[0].u), false); break;
    case CallId::glClientActiveTexture: state.client_active_texture(static_cast<uint32_t>(a[0].u)); break;
    case CallId::glBindBuffer: state.bind_buffer(static_cast<uint32_t>(a[0].u), static_cast<uint32_t>(a[1].u)); break;
    case CallId::glDeleteBuffers:
      if (a[0].i > 0 && a[1].u) {
        const std::span<const uint32_t> names(live<uint32_t>(a[1].u), static_cast<std::size_t>(a[0].i));
        state.buffers_deleted(names);
        element_buffers_.erase(names);
      }
      break;
    case CallId::glBufferData:
      if (a[0].u == GL_ELEMENT_ARRAY_BUFFER && state.element_array_buffer() && a[1].i >= 0)
        element_buffers_.data(state.element_array_buffer(), static_cast<std::size_t>(a[1].i), live<uint8_t>(a[2].u));
      break;
    case CallId::glBufferSubData:
      if (a[0].u == GL_ELEMENT_ARRAY_BUFFER && state.element_array_buffer() && a[1].i >= 0 && a[2].i >= 0)
        element_buffers_.sub_data(state.element_array_buffer(), static_cast<std::size_t>(a[1].i),
                                  static_cast<std::size_t>(a[2].i), live<uint8_t>(a[3].u));
      break;
    case CallId::glPixelStorei: state.pixel_store(static_cast<uint32_t>(a[0].u), static_cast<int32_t>(a[1].i)); break;
    case CallId::eglCreateContext:
      if (call.ret.u) contexts_[call.ret.u] = ContextState{};  // a reused handle starts afresh
      break;
    case CallId::eglMakeCurrent:
      if (call.ret.u == EGL_TRUE) t_state = a[3].u ? &contexts_[a[3].u] : nullptr;
      break;
    case CallId::eglReleaseThread: t_state = nullptr; break;
    case CallId::eglCreateWindowSurface:
    case CallId::eglCreatePbufferSurface:
    case CallId::eglCreatePixmapSurface:
    case CallId::eglCreatePlatformWindowSurface:
    case CallId::eglCreatePlatformPixmapSurface:
      if (call.ret.u) record_surface(call, a[0].u, a[1].u, call.ret.u);
      break;
    case CallId::eglSwapBuffers:
      if (call.ret.u == EGL_TRUE) {
        record_resize(call, a[0].u, a[1].u);
        call.frame = frames_++;
      }
      break;
    default: break;
  }
}

std::pair<uint32_t, uint32_t> Session::surface_size(uint64_t display, uint64_t surface) const {
  EGLint w = 0, h = 0;
  egl_.eglQuerySurface(handle<EGLDisplay>(display), handle<EGLSurface>(surface), EGL_WIDTH, &w);
  egl_.eglQuerySurface(handle<EGLDisplay>(display), handle<EGLSurface>(surface), EGL_HEIGHT, &h);
  return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

void Session::record_surface(Call& call, uint64_t display, uint64_t config, uint64_t surface) {
  const auto [w, h] = surface_size(display, surface);
  SurfaceInfo info{surface, w, h, {}};
  for (EGLint attrib : {EGL_CONFIG_ID, EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE, EGL_DEPTH_SIZE,
                        EGL_STENCIL_SIZE, EGL_SAMPLES, EGL_SURFACE_TYPE}) {
    EGLint value = 0;
    if (egl_.eglGetConfigAttrib(handle<EGLDisplay>(display), handle<EGLConfig>(config), attrib, &value) == EGL_TRUE) info.config_attribs.insert(info.config_attribs.end(), {attrib, value});
  }
  info.config_attribs.push_back(EGL_NONE);
  call.surfaces.push_back(info);
  surfaces_[surface] = std::move(info);
}

void Session::record_resize(Call& call, uint64_t display, uint64_t surface) {
  // A window can change size between frames; the replay's pbuffer follows.
  auto it = surfaces_.find(surface);
  if (it == surfaces_.end()) return;
  const auto [w, h] = surface_size(display, surface);
  if (w == it->second.width && h == it->second.height) return;
  it->second.width = w;
  it->second.height = h;
  call.surfaces.push_back(it->second);
}

void Session::print_stats() const {
  // glTrace's per-call occurrence table: most frequent first.
  std::vector<std::size_t> order;
  uint64_t total = 0;
  for (std::size_t k = 0; k < kCallCount; ++k) {
    if (counts_[k]) order.push_back(k);
    total += counts_[k];
  }
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return counts_[x] != counts_[y] ? counts_[x] > counts_[y] : x < y;
  });
  std::fprintf(stderr, "sve-tracer: %llu calls, %llu frames\n%12s %7s  %s\n", static_cast<unsigned long long>(total),
               static_cast<unsigned long long>(frames_), "calls", "%", "function");
  for (std::size_t k : order)
    std::fprintf(stderr, "%12llu %6.2f%%  %s\n", static_cast<unsigned long long>(counts_[k]),
                 100.0 * static_cast<double>(counts_[k]) / static_cast<double>(total),
                 std::string(all_calls()[k].name).c_str());
}

void Session::close() {
  std::unique_lock lock(mutex_, std::defer_lock);
  if (!lock.try_lock_for(std::chrono::seconds(2))) {
    std::fprintf(stderr, "sve-tracer: a thread is still inside the real library at exit; the open chunk is lost\n");
    return;
  }
  if (closed_) return;
  closed_ = true;
  try {
    writer_->close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sve-tracer: error: closing the trace: %s\n", e.what());
  }
  if (print_stats_) print_stats();
}

}  // namespace sve::tracer
