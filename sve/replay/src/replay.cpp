// The replay loop: reads a trace call by call and plays it on a Target.
//
// Strategy. Almost every gl* call goes through sve_trace's generated
// invoke(), with an ArgResolver that turns traced pointers into live ones:
// input memory resolves against the blocks recorded with the call itself
// (the tracer writes every block a call reads immediately before it,
// .coord/tracer.md), outputs go to grow-only scratch buffers, buffer offsets
// pass through. What invoke() cannot do alone is kept in a per-call-id role
// table built once, so the loop never looks at a name:
// - client arrays: gl*Pointer with no array buffer bound is remembered and
//   the array is rebound at each draw to the bytes recorded with that draw;
// - EGL: the traced program's displays, configs, surfaces and contexts map
//   onto the target's own (window surfaces become pbuffers of the traced
//   size; a context is made at its first eglMakeCurrent, with the config of
//   the surface it is made current on, so the two always match);
// - draws and swaps: numbering, range selection, snapshots, frames.
// Traced calls from several threads are replayed in trace order on one.
#include "sve/replay.h"

#include <EGL/egl.h>
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "sve/call_text.h"
#include "sve/dispatch.h"
#include "sve/invoke.h"
#include "sve/memory_size.h"
#include "sve/trace_reader.h"

namespace sve {

namespace {

uint64_t parse_index(std::string_view text, std::string_view whole) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::invalid_argument(fmt::format("bad range '{}' (want A:B, A:, :B or N with 0-based indices)", whole));
  return v;
}

}  // namespace

Range parse_range(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) {
    const uint64_t n = parse_index(text, text);
    return {n, n + 1};
  }
  Range r;
  if (colon > 0) r.begin = parse_index(text.substr(0, colon), text);
  if (colon + 1 < text.size()) r.end = parse_index(text.substr(colon + 1), text);
  if (r.end < r.begin) throw std::invalid_argument(fmt::format("bad range '{}': end before begin", text));
  return r;
}

namespace {

using Clock = std::chrono::steady_clock;

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// What the loop does with a call besides (or instead of) invoking it.
enum class Role : uint8_t {
  Plain,                // invoke on the target
  DrawArrays,           // a draw reading client arrays: rebind them first
  DrawElements,
  DrawTex,              // glDrawTex*OES: a draw that reads no arrays
  ArrayPointer,         // gl*Pointer
  EnableClientState,
  DisableClientState,
  ClientActiveTexture,
  BindBuffer,
  DeleteBuffers,
  PixelStore,
  GenNames,             // glGen*: the live names must be the traced ones (names are replayed as traced)
  EglChooseConfig,
  EglCreateSurface,     // window, pixmap, pbuffer, platform window/pixmap
  EglCreateContext,
  EglMakeCurrent,
  EglSwapBuffers,
  EglDestroySurface,
  EglDestroyContext,
  EglIgnored,           // the target's own EGL already did it (initialise, queries, swap interval)
  EglUnsupported,       // client buffers, images, copies: counted, not replayed
};

std::vector<Role> make_roles() {
  static constexpr std::pair<std::string_view, Role> kSpecial[] = {
      {"glDrawArrays", Role::DrawArrays},
      {"glDrawElements", Role::DrawElements},
      {"glVertexPointer", Role::ArrayPointer},
      {"glNormalPointer", Role::ArrayPointer},
      {"glColorPointer", Role::ArrayPointer},
      {"glTexCoordPointer", Role::ArrayPointer},
      {"glPointSizePointerOES", Role::ArrayPointer},
      {"glMatrixIndexPointerOES", Role::ArrayPointer},
      {"glWeightPointerOES", Role::ArrayPointer},
      {"glEnableClientState", Role::EnableClientState},
      {"glDisableClientState", Role::DisableClientState},
      {"glClientActiveTexture", Role::ClientActiveTexture},
      {"glBindBuffer", Role::BindBuffer},
      {"glDeleteBuffers", Role::DeleteBuffers},
      {"glPixelStorei", Role::PixelStore},
      {"glGenTextures", Role::GenNames},
      {"glGenBuffers", Role::GenNames},
      {"glGenFramebuffersOES", Role::GenNames},
      {"glGenRenderbuffersOES", Role::GenNames},
      {"eglChooseConfig", Role::EglChooseConfig},
      {"eglCreateWindowSurface", Role::EglCreateSurface},
      {"eglCreatePixmapSurface", Role::EglCreateSurface},
      {"eglCreatePbufferSurface", Role::EglCreateSurface},
      {"eglCreatePlatformWindowSurface", Role::EglCreateSurface},
      {"eglCreatePlatformPixmapSurface", Role::EglCreateSurface},
      {"eglCreateContext", Role::EglCreateContext},
      {"eglMakeCurrent", Role::EglMakeCurrent},
      {"eglSwapBuffers", Role::EglSwapBuffers},
      {"eglDestroySurface", Role::EglDestroySurface},
      {"eglDestroyContext", Role::EglDestroyContext},
      {"eglBindTexImage", Role::EglUnsupported},
      {"eglReleaseTexImage", Role::EglUnsupported},
      {"eglCopyBuffers", Role::EglUnsupported},
      {"eglCreatePbufferFromClientBuffer", Role::EglUnsupported},
      {"eglCreateImage", Role::EglUnsupported},
      {"eglDestroyImage", Role::EglUnsupported},
  };
  std::vector<Role> roles;
  for (const CallInfo& info : all_calls()) {
    const size_t i = static_cast<size_t>(info.id);
    if (roles.size() <= i) roles.resize(i + 1, Role::Plain);
    Role r = info.egl ? Role::EglIgnored : Role::Plain;
    if (info.name.starts_with("glDrawTex")) r = Role::DrawTex;
    for (const auto& [name, role] : kSpecial)
      if (info.name == name) r = role;
    roles[i] = r;
  }
  return roles;
}

uint64_t primitives_of(uint32_t mode, int64_t count) {
  if (count <= 0) return 0;
  const auto n = static_cast<uint64_t>(count);
  switch (mode) {
    case GL_POINTS: return n;
    case GL_LINES: return n / 2;
    case GL_LINE_STRIP: return n - 1;
    case GL_LINE_LOOP: return n >= 2 ? n : 0;
    case GL_TRIANGLES: return n / 3;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: return n >= 3 ? n - 2 : 0;
    default: return 0;
  }
}

// Sizes of an EGL config from (attribute, value) pairs; EGL_DONT_CARE and
// attributes that are not sizes leave `spec` as it was.
template <typename T>
ConfigSpec config_from(std::span<const T> pairs, ConfigSpec spec) {
  for (size_t i = 0; i + 1 < pairs.size() && pairs[i] != EGL_NONE; i += 2) {
    const auto v = static_cast<int>(pairs[i + 1]);
    if (v == EGL_DONT_CARE) continue;
    switch (static_cast<EGLint>(pairs[i])) {
      case EGL_RED_SIZE: spec.red = v; break;
      case EGL_GREEN_SIZE: spec.green = v; break;
      case EGL_BLUE_SIZE: spec.blue = v; break;
      case EGL_ALPHA_SIZE: spec.alpha = v; break;
      case EGL_DEPTH_SIZE: spec.depth = v; break;
      case EGL_STENCIL_SIZE: spec.stencil = v; break;
      case EGL_SAMPLES: spec.samples = v; break;
      default: break;
    }
  }
  return spec;
}

// One client array of the traced program: its last gl*Pointer call while
// no array buffer was bound, and whether it is enabled.
struct ClientArray {
  bool enabled = false;
  bool client = false;  // the pointer is client memory (rebound per draw), not a buffer offset
  ClientArrayCall call;
};
constexpr uint32_t kTextureUnits = 8;
constexpr size_t kFixedArrays = 6;  // vertex, normal, colour, point size, matrix index, weight

class Player final : public ArgResolver, public GlState {
 public:
  Player(Target& target, const ReplayOptions& options, FrameSink& sink)
      : target_(target), gl_(target.gl()), options_(options), sink_(sink), roles_(make_roles()) {
    available_.resize(roles_.size());
    for (const CallInfo& info : all_calls())
      available_[static_cast<size_t>(info.id)] = info.egl || dispatch_entry(gl_, info.id) != nullptr;
  }

  ReplayStats run(const std::string& path) {
    const Clock::time_point start = Clock::now();
    const double cpu_start = process_cpu_seconds();
    last_frame_end_ = start;
    TraceReader reader{std::filesystem::path(path)};
    Clock::time_point next_progress = start + progress_interval();
    Call call;
    while (!done_ && reader.next(call)) {
      ++stats_.calls;
      play(call);
      if (options_.progress_seconds > 0 && (stats_.calls & 4095) == 0 && Clock::now() >= next_progress) {
        std::fprintf(stderr, "sve-replay: %s: frame %llu, draw %llu, call %llu (%.0f%% of the file)\n",
                     std::string(target_.name()).c_str(), static_cast<unsigned long long>(stats_.frames),
                     static_cast<unsigned long long>(stats_.draws), static_cast<unsigned long long>(stats_.calls),
                     100.0 * double(reader.offset()) / double(std::max<uint64_t>(reader.file_size(), 1)));
        next_progress = Clock::now() + progress_interval();
      }
    }
    if (const auto& err = reader.error())
      stats_.trace_error = fmt::format("{}: {} (bad chunk at byte offset {}; {} calls before it replayed)", path,
                                       err->what(), err->offset, err->calls_read);
    stats_.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    stats_.cpu_seconds = process_cpu_seconds() - cpu_start;
    stats_.memory_missing = missing_memory_;
    return stats_;
  }

  // ArgResolver: traced pointers of a call invoked on the target.
  void* pointer(const Call& call, size_t param) override {
    const uint64_t traced = call.args[param].u;
    const PointerExtent ext = pointer_extent(call, param, *this);
    switch (ext.use) {
      case PointerUse::Null: return nullptr;
      case PointerUse::BufferOffset: return reinterpret_cast<void*>(static_cast<uintptr_t>(traced));
      case PointerUse::ClientArray: return nullptr;  // rebound at draw time
      case PointerUse::Output: return scratch(param, ext.bytes);
      case PointerUse::Input:
        if (const MemoryBlock* b = call.find_memory(traced, ext.bytes))
          return const_cast<uint8_t*>(b->bytes.data() + (traced - b->address));
        // Not recorded (an older tracer, a damaged block): zeros, so the
        // call still runs on defined memory; counted.
        ++missing_memory_;
        return zeroed_scratch(param, ext.bytes);
    }
    return nullptr;
  }

  // GlState: what pointer_extent needs, from the state the replay tracks
  // itself, else from the target.
  int32_t integer(uint32_t pname) const override {
    switch (pname) {
      case GL_ARRAY_BUFFER_BINDING: return static_cast<int32_t>(array_buffer_);
      case GL_ELEMENT_ARRAY_BUFFER_BINDING: return static_cast<int32_t>(element_buffer_);
      case GL_UNPACK_ALIGNMENT: return unpack_alignment_;
      case GL_PACK_ALIGNMENT: return pack_alignment_;
      default: {
        GLint v = 0;
        if (gl_.glGetIntegerv) gl_.glGetIntegerv(pname, &v);
        return v;
      }
    }
  }

 private:
  Clock::duration progress_interval() const {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.progress_seconds));
  }

  void play(const Call& call) {
    const auto id = static_cast<size_t>(call.id);
    const Role role = id < roles_.size() ? roles_[id] : Role::Plain;
    if (id >= roles_.size() || !available_[id]) {
      ++stats_.calls_unsupported;
      return;
    }
    switch (role) {
      case Role::Plain: return invoke_gl(call);
      case Role::DrawArrays:
      case Role::DrawElements:
      case Role::DrawTex: return draw(call, role);
      case Role::ArrayPointer: return array_pointer(call);
      case Role::EnableClientState:
      case Role::DisableClientState:
        if (ClientArray* a = array_slot(static_cast<uint32_t>(call.args[0].u), client_active_unit_))
          a->enabled = role == Role::EnableClientState;
        return invoke_gl(call);
      case Role::ClientActiveTexture:
        client_active_unit_ = static_cast<uint32_t>(call.args[0].u) - GL_TEXTURE0;
        return invoke_gl(call);
      case Role::BindBuffer:
        if (call.args[0].u == GL_ARRAY_BUFFER) array_buffer_ = static_cast<uint32_t>(call.args[1].u);
        if (call.args[0].u == GL_ELEMENT_ARRAY_BUFFER) element_buffer_ = static_cast<uint32_t>(call.args[1].u);
        return invoke_gl(call);
      case Role::DeleteBuffers: return delete_buffers(call);
      case Role::PixelStore:
        if (call.args[0].u == GL_UNPACK_ALIGNMENT) unpack_alignment_ = static_cast<int32_t>(call.args[1].i);
        if (call.args[0].u == GL_PACK_ALIGNMENT) pack_alignment_ = static_cast<int32_t>(call.args[1].i);
        return invoke_gl(call);
      case Role::GenNames: return gen_names(call);
      case Role::EglChooseConfig: return choose_config(call);
      case Role::EglCreateSurface: return create_surface(call);
      case Role::EglCreateContext:
        if (call.ret.u) contexts_[call.ret.u] = {0, call.args[1].u, call.args[2].u};
        return;
      case Role::EglMakeCurrent: return make_current(call);
      case Role::EglSwapBuffers: return swap(call);
      case Role::EglDestroySurface: return destroy_surface(call);
      case Role::EglDestroyContext: return destroy_context(call);
      case Role::EglIgnored: return;
      case Role::EglUnsupported: ++stats_.calls_unsupported; return;
    }
  }

  void invoke_gl(const Call& call) {
    try {
      invoke(gl_, call, *this);
    } catch (const InvokeError& e) {
      throw TargetError(fmt::format("call #{} {}: {}", call.index, format_call(call), e.what()));
    }
  }

  // --- draws -------------------------------------------------------------

  void draw(const Call& call, Role role) {
    const uint64_t n = stats_.draws++;
    const bool run = options_.draws.contains(n) && options_.perturb_draw != n;
    if (run) {
      if (role != Role::DrawTex) bind_client_arrays(call);
      invoke_gl(call);
      if (role == Role::DrawTex)
        stats_.primitives += 2;  // a screen-aligned rectangle
      else
        stats_.primitives +=
            primitives_of(static_cast<uint32_t>(call.args[0].u), role == Role::DrawArrays ? call.args[2].i : call.args[1].i);
    } else {
      ++stats_.draws_skipped;
    }
    if (options_.snapshot_after_draw == n) {
      sink_.snapshot({n, stats_.frames, call.index, format_call(call)}, target_.read_frame(), target_.dump_state());
      if (options_.stop_after_snapshot) done_ = true;
    }
  }

  // Points every enabled client array at its bytes recorded with this draw.
  void bind_client_arrays(const Call& call) {
    for (uint32_t slot = 0; slot < arrays_.size(); ++slot) {
      const ClientArray& a = arrays_[slot];
      if (!a.enabled || !a.client) continue;
      const void* host = array_memory(call, a.call.pointer);
      if (!host) {
        ++missing_memory_;
        continue;
      }
      set_array_pointer(a.call, slot, host);
    }
  }

  // The array's own block: the tracer records each client array from its
  // pointer up to the last element the draw reads. Interleaved arrays give
  // overlapping blocks, and another array's block may hold this pointer
  // without reaching this array's last element, so a block that merely
  // contains the pointer is only the fallback.
  static const void* array_memory(const Call& call, uint64_t pointer) {
    const MemoryBlock* containing = nullptr;
    for (const MemoryBlock& b : call.memory) {
      if (b.address == pointer && !b.bytes.empty()) return b.bytes.data();
      if (!containing && b.contains(pointer, 1)) containing = &b;
    }
    return containing ? containing->bytes.data() + (pointer - containing->address) : nullptr;
  }

  void set_array_pointer(const ClientArrayCall& a, uint32_t slot, const void* p) {
    const auto type = static_cast<GLenum>(a.type);
    switch (a.array) {
      case GL_VERTEX_ARRAY: gl_.glVertexPointer(a.size, type, a.stride, p); break;
      case GL_NORMAL_ARRAY: gl_.glNormalPointer(type, a.stride, p); break;
      case GL_COLOR_ARRAY: gl_.glColorPointer(a.size, type, a.stride, p); break;
      case GL_POINT_SIZE_ARRAY_OES: gl_.glPointSizePointerOES(type, a.stride, p); break;
      case GL_MATRIX_INDEX_ARRAY_OES: gl_.glMatrixIndexPointerOES(a.size, type, a.stride, p); break;
      case GL_WEIGHT_ARRAY_OES: gl_.glWeightPointerOES(a.size, type, a.stride, p); break;
      case GL_TEXTURE_COORD_ARRAY: {
        const uint32_t unit = slot - kFixedArrays;
        if (unit != client_active_unit_) gl_.glClientActiveTexture(GL_TEXTURE0 + unit);
        gl_.glTexCoordPointer(a.size, type, a.stride, p);
        if (unit != client_active_unit_) gl_.glClientActiveTexture(GL_TEXTURE0 + client_active_unit_);
        break;
      }
      default: break;
    }
  }

  ClientArray* array_slot(uint32_t array, uint32_t unit) {
    switch (array) {
      case GL_VERTEX_ARRAY: return &arrays_[0];
      case GL_NORMAL_ARRAY: return &arrays_[1];
      case GL_COLOR_ARRAY: return &arrays_[2];
      case GL_POINT_SIZE_ARRAY_OES: return &arrays_[3];
      case GL_MATRIX_INDEX_ARRAY_OES: return &arrays_[4];
      case GL_WEIGHT_ARRAY_OES: return &arrays_[5];
      case GL_TEXTURE_COORD_ARRAY: return unit < kTextureUnits ? &arrays_[kFixedArrays + unit] : nullptr;
      default: return nullptr;
    }
  }

  void array_pointer(const Call& call) {
    const std::optional<ClientArrayCall> ca = client_array(call);
    if (!ca) return invoke_gl(call);
    if (ClientArray* a = array_slot(ca->array, client_active_unit_)) {
      a->call = *ca;
      a->client = array_buffer_ == 0 && ca->pointer != 0;
    }
    invoke_gl(call);
  }

  void delete_buffers(const Call& call) {
    const auto n = static_cast<size_t>(std::max<int64_t>(call.args[0].i, 0));
    if (const MemoryBlock* b = call.find_memory(call.args[1].u, n * sizeof(GLuint))) {
      for (size_t i = 0; i < n; ++i) {
        GLuint name;
        std::memcpy(&name, b->bytes.data() + (call.args[1].u - b->address) + i * sizeof name, sizeof name);
        if (name == array_buffer_) array_buffer_ = 0;
        if (name == element_buffer_) element_buffer_ = 0;
      }
    }
    invoke_gl(call);
  }

  // glGenX(n, names): object names are replayed as traced, which holds when
  // the target hands out the same names as the traced implementation did
  // (every GL here counts 1, 2, 3, ...); a difference is counted.
  void gen_names(const Call& call) {
    invoke_gl(call);
    const auto n = static_cast<size_t>(std::max<int64_t>(call.args[0].i, 0));
    const MemoryBlock* traced = find_output(call, call.args[1].u, n * sizeof(GLuint));
    if (traced && scratch_[1].size() >= n * sizeof(GLuint) &&
        std::memcmp(scratch_[1].data(), traced->bytes.data() + (call.args[1].u - traced->address),
                              n * sizeof(GLuint)) != 0)
      ++stats_.names_differ;
  }

  // --- EGL ---------------------------------------------------------------

  void choose_config(const Call& call) {
    // eglChooseConfig(dpy, attrib_list, configs, config_size, num_config):
    // every config it returned gets the requested sizes until a surface-info
    // record tells the real ones.
    const ConfigSpec requested = config_from(std::span<const int64_t>(call.args[1].list), ConfigSpec{0, 0, 0, 0, 0, 0, 0});
    const MemoryBlock* n = call.outputs.empty() ? nullptr : find_output(call, call.args[4].u, sizeof(EGLint));
    EGLint count = 0;
    if (n) std::memcpy(&count, n->bytes.data() + (call.args[4].u - n->address), sizeof count);
    const MemoryBlock* list = count > 0 ? find_output(call, call.args[2].u, size_t(count) * sizeof(EGLConfig)) : nullptr;
    for (EGLint i = 0; list && i < count; ++i) {
      uint64_t traced = 0;
      std::memcpy(&traced, list->bytes.data() + (call.args[2].u - list->address) + size_t(i) * sizeof(EGLConfig),
                  sizeof(EGLConfig));
      configs_.try_emplace(traced, requested);
    }
  }

  static const MemoryBlock* find_output(const Call& call, uint64_t addr, size_t len) {
    for (const MemoryBlock& b : call.outputs)
      if (b.contains(addr, len)) return &b;
    return nullptr;
  }

  ConfigSpec config_of(uint64_t traced_config) const {
    const auto it = configs_.find(traced_config);
    return it == configs_.end() ? ConfigSpec{} : it->second;
  }

  void create_surface(const Call& call) {
    if (call.ret.u == 0) return;  // failed in the traced run
    const uint64_t config = call.args[1].u;
    ConfigSpec spec = config_of(config);
    int width = 0, height = 0;
    bool known = false;
    for (const SurfaceInfo& s : call.surfaces) {
      if (s.surface != call.ret.u) continue;
      spec = config_from(std::span<const int32_t>(s.config_attribs), spec);
      width = static_cast<int>(s.width);
      height = static_cast<int>(s.height);
      known = true;
    }
    if (!known) {
      // A pbuffer's size is in its attribute list (args[2]); other surfaces
      // need the surface-info record.
      const Arg& attribs = call.args.back();
      for (size_t i = 0; attribs.kind == ArgKind::AttribList && i + 1 < attribs.list.size(); i += 2) {
        if (attribs.list[i] == EGL_WIDTH) width = static_cast<int>(attribs.list[i + 1]);
        if (attribs.list[i] == EGL_HEIGHT) height = static_cast<int>(attribs.list[i + 1]);
      }
      if (width <= 0 || height <= 0)
        throw TargetError(fmt::format("call #{} {}: no surface-info record, so the surface size is unknown",
                                      call.index, call_info(call.id).name));
    }
    configs_[config] = spec;  // a context made for this config must match the surface
    surfaces_[call.ret.u] = target_.create_surface(spec, width, height);
    surface_configs_[call.ret.u] = config;
  }

  SurfaceId live_surface(uint64_t traced, const Call& call) const {
    if (traced == 0) return 0;
    const auto it = surfaces_.find(traced);
    if (it == surfaces_.end())
      throw TargetError(fmt::format("call #{} {}: surface 0x{:x} was never created in the trace", call.index,
                                    call_info(call.id).name, traced));
    return it->second;
  }

  ContextId live_context(uint64_t traced, uint64_t config_hint, const Call& call) {
    if (traced == 0) return 0;
    const auto it = contexts_.find(traced);
    if (it == contexts_.end())
      throw TargetError(fmt::format("call #{} {}: context 0x{:x} was never created in the trace", call.index,
                                    call_info(call.id).name, traced));
    if (!it->second.live) {
      const uint64_t config = config_hint ? config_hint : it->second.config;
      const ContextId share = it->second.share ? live_context(it->second.share, config, call) : 0;
      it->second.live = target_.create_context(config_of(config), share);
    }
    return it->second.live;
  }

  void make_current(const Call& call) {
    if (call.ret.kind == ArgKind::Boolean && call.ret.u == 0) return;  // failed in the traced run
    const SurfaceId draw = live_surface(call.args[1].u, call);
    const SurfaceId read = live_surface(call.args[2].u, call);
    const auto cfg = surface_configs_.find(call.args[1].u);
    const ContextId ctx = live_context(call.args[3].u, cfg == surface_configs_.end() ? 0 : cfg->second, call);
    target_.make_current(draw, read, ctx);
  }

  void swap(const Call& call) {
    const uint64_t index = stats_.frames++;
    const SurfaceId s = live_surface(call.args[1].u, call);
    const bool wanted = options_.frames.contains(index);
    if (wanted) {
      target_.swap(s, &frame_);
    } else {
      target_.swap(s, nullptr);
    }
    const Clock::time_point now = Clock::now();
    if (wanted) {
      FrameSink::FrameInfo info{index, frame_first_draw_, stats_.draws - frame_first_draw_,
                                std::chrono::duration<double, std::milli>(now - last_frame_end_).count()};
      sink_.frame(info, frame_, target_.frame_counters());
      ++stats_.frames_written;
    }
    last_frame_end_ = now;
    frame_first_draw_ = stats_.draws;
    const bool pending = options_.snapshot_after_draw && *options_.snapshot_after_draw >= stats_.draws;
    if (index + 1 >= options_.frames.end && !pending) done_ = true;
  }

  void destroy_surface(const Call& call) {
    const auto it = surfaces_.find(call.args[1].u);
    if (it == surfaces_.end()) return;
    target_.destroy_surface(it->second);
    surfaces_.erase(it);
  }

  void destroy_context(const Call& call) {
    const auto it = contexts_.find(call.args[1].u);
    if (it == contexts_.end()) return;
    if (it->second.live) target_.destroy_context(it->second.live);
    contexts_.erase(it);
  }

  // --- scratch memory ----------------------------------------------------

  void* scratch(size_t param, size_t bytes) {
    std::vector<uint8_t>& s = scratch_.at(param);
    if (s.size() < bytes) s.resize(bytes);
    return s.data();
  }
  void* zeroed_scratch(size_t param, size_t bytes) {
    void* p = scratch(param, std::max<size_t>(bytes, 1));
    std::memset(p, 0, bytes);
    return p;
  }

  struct TracedContext {
    ContextId live = 0;  // made at the first eglMakeCurrent
    uint64_t config = 0;
    uint64_t share = 0;
  };

  Target& target_;
  const GlesDispatch& gl_;
  const ReplayOptions& options_;
  FrameSink& sink_;
  const std::vector<Role> roles_;
  std::vector<bool> available_;  // per call id: the target has the function (or the replay handles it)
  ReplayStats stats_;
  bool done_ = false;
  uint64_t missing_memory_ = 0;

  std::array<ClientArray, kFixedArrays + kTextureUnits> arrays_{};
  uint32_t client_active_unit_ = 0;
  uint32_t array_buffer_ = 0, element_buffer_ = 0;
  int32_t unpack_alignment_ = 4, pack_alignment_ = 4;
  std::array<std::vector<uint8_t>, 16> scratch_;  // per pointer parameter; grow only

  std::unordered_map<uint64_t, ConfigSpec> configs_;         // traced EGLConfig
  std::unordered_map<uint64_t, SurfaceId> surfaces_;         // traced EGLSurface
  std::unordered_map<uint64_t, uint64_t> surface_configs_;   // traced EGLSurface -> its EGLConfig
  std::unordered_map<uint64_t, TracedContext> contexts_;     // traced EGLContext

  Frame frame_;  // reused: the frame buffers keep their capacity
  uint64_t frame_first_draw_ = 0;
  Clock::time_point last_frame_end_;
};

}  // namespace

ReplayStats replay(const std::string& trace_path, Target& target, const ReplayOptions& options, FrameSink& sink) {
  Player player(target, options, sink);
  return player.run(trace_path);
}

}  // namespace sve
