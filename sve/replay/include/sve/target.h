// sve::Target: one GLES 1.1 implementation a trace is replayed on (mesa,
// emdavid or simdavid; one target per process). The replay issues every
// traced gl* call through gl() and maps the traced EGL calls onto the
// target's own display, configs, surfaces and contexts through the few
// functions below, so a target never sees a traced handle.
//
// Strategy: window surfaces of the traced program become pbuffers of the
// traced size with a config of the traced sizes, so every target renders
// headless and offscreen; frames are read back at eglSwapBuffers (before
// the swap, as EGL leaves the back buffer undefined after it) and, for
// verify's bisection, right after any draw call.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sve {

struct GlesDispatch;  // sve_trace: one typed pointer per gl* entry point

// Raised by a target when the implementation refuses what the trace needs
// (no such config, a library that does not load, an EGL error); the message
// names the call and the EGL error.
class TargetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The sizes of a traced EGL config, in bits (the surface-info record, else
// the eglChooseConfig attribute list). A target takes a config with exactly
// these sizes where it has one, else the smallest one with at least them.
struct ConfigSpec {
  int red = 8, green = 8, blue = 8, alpha = 8;
  int depth = 0, stencil = 0;
  int samples = 0;
  bool operator==(const ConfigSpec&) const = default;
};

// A colour buffer read back from a target.
struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;  // width * height * 4; row 0 is the bottom (GL order)
  // Same layout in [0, 1]: simdavid's float colour buffer; empty on targets
  // that have only the 8-bit buffer and on simdavid without
  // TargetOptions::float_colour (the writers then use rgba8 / 255).
  std::vector<float> rgba_float;
};

// One per-frame counter. Names are the target's own; the ones below mean
// the same on every target that reports them, so verify can compare them.
struct Counter {
  std::string_view name;
  uint64_t value = 0;
};
namespace counter {
inline constexpr std::string_view kTrianglesIn = "triangles_in";        // reached the rasteriser's setup
inline constexpr std::string_view kTrianglesCulled = "triangles_culled";  // face culled or zero area
inline constexpr std::string_view kTrianglesDrawn = "triangles_drawn";  // reached span generation
inline constexpr std::string_view kFragments = "fragments";              // generated inside primitives
inline constexpr std::string_view kFragmentsPassed = "fragments_passed";  // written: every test passed
inline constexpr std::string_view kTexels = "texels";                    // fetched (nearest 1, bilinear 4)
}  // namespace counter

// Handles a target hands out; 0 is "none" (EGL_NO_SURFACE, EGL_NO_CONTEXT).
using SurfaceId = uint32_t;
using ContextId = uint32_t;

class Target {
 public:
  virtual ~Target() = default;

  virtual std::string_view name() const = 0;  // "mesa", "emdavid", "simdavid"
  // The implementation's gl* functions. Entries the implementation lacks
  // are null; the replay skips (and counts) a traced call to one of them.
  virtual const GlesDispatch& gl() const = 0;

  // A pbuffer of width x height with the config of `config` (window and
  // pixmap surfaces of the trace become pbuffers too). Throws TargetError.
  virtual SurfaceId create_surface(const ConfigSpec& config, int width, int height) = 0;
  virtual void destroy_surface(SurfaceId s) = 0;
  // An ES 1 context for `config`, sharing objects with `share` (0: none).
  virtual ContextId create_context(const ConfigSpec& config, ContextId share) = 0;
  virtual void destroy_context(ContextId c) = 0;
  // eglMakeCurrent; all 0 releases the current context.
  virtual void make_current(SurfaceId draw, SurfaceId read, ContextId c) = 0;

  // The colour buffer of the current draw surface as it is now (no swap);
  // the traced GL state is left as it was.
  virtual Frame read_frame() = 0;
  // eglSwapBuffers(s). With `presented`, first reads the colour buffer that
  // the swap presents into it. Then the counters of the frame just ended
  // are what frame_counters() returns.
  virtual void swap(SurfaceId s, Frame* presented) = 0;
  virtual std::span<const Counter> frame_counters() const = 0;

  // The GL state vector as JSON text, for verify's report of the first
  // differing draw; empty where the target cannot tell (mesa, emdavid).
  virtual std::string dump_state() const { return {}; }
};

// What a target is made from; fields a target does not use are ignored.
struct TargetOptions {
  // mesa / emdavid: the libraries to dlopen; empty = the built-in default
  // (Debian's Mesa in /usr/lib/x86_64-linux-gnu; our build/lib, baked in at
  // build time). emdavid's back end comes from EMDAVID_BACKEND as usual.
  std::string gles_library;
  std::string egl_library;
  // simdavid: post-T&L geometry trace and din memory trace paths (empty =
  // not written) and whether to collect operation counts.
  std::string geometry_trace;
  std::string memory_trace;
  bool op_counts = true;
  // simdavid: keep the float colour buffer, so frames carry rgba_float (EXR
  // output). false: rgba_float stays empty; frames, traces and counters are
  // otherwise the same, and the replay skips the buffer's fill and read-back.
  bool float_colour = true;
};

std::span<const std::string_view> target_names();  // {"mesa", "emdavid", "simdavid"}
// Throws TargetError for an unknown name (listing the known ones) or a
// target that cannot start (library path and dlerror, EGL error).
std::unique_ptr<Target> make_target(std::string_view name, const TargetOptions& options);

}  // namespace sve
