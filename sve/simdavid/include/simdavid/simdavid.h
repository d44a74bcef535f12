// simDavid: the float functional reference of the whole GLES 1.1 pipeline
// (dissertation ch. 3), written apart from the emDavid data path. A Device
// owns one GL context, its surfaces and its graphics memory; the GL entry
// points reach it through dispatch(), C-signature functions that act on the
// device made current last (make_current), like a GL library's current
// context. Everything is double (float where GL stores float): no snapping,
// no fixed point, so emDavid's formats can be measured against it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "simdavid/counts.h"
#include "sve/dispatch.h"

namespace simdavid {

// Every field has a default; an empty path turns its output off.
struct Options {
  // Post-T&L geometry trace, one text record per primitive after clipping
  // (format: docs/SIMDAVID.md, "Geometry trace").
  std::string geometry_trace_path;
  // Memory-access trace in Dinero IV din format (docs/SIMDAVID.md, "Memory trace").
  std::string memory_trace_path;
  // Size of the linear graphics memory (colour, depth/stencil, textures), bytes.
  uint64_t memory_bytes = 64ull << 20;
  // The float colour buffer beside the stored words (EXR frames,
  // Frame::rgba_float). false: not kept, Frame::rgba_float stays empty;
  // rgba8 frames, memory traces, geometry trace and counters are unchanged
  // bit for bit. Off saves a clear's fill, a frame's read-back and the
  // buffer's memory (4 floats per pixel) when nobody reads float frames.
  bool float_colour = true;
};

// A surface is a colour buffer plus optional depth and stencil buffers in
// graphics memory. Bits choose the stored precision of the colour buffer
// (e.g. 5/6/5/0); the float colour buffer beside it keeps the unrounded value.
struct SurfaceFormat {
  uint32_t width = 0;
  uint32_t height = 0;
  uint8_t red = 8, green = 8, blue = 8, alpha = 8;
  uint8_t depth = 24, stencil = 8;
};

using SurfaceId = uint32_t;
inline constexpr SurfaceId kNoSurface = 0;

// A frame as glReadPixels returns it: rows bottom to top, RGBA, 4 bytes /
// 4 floats per pixel. rgba_float is the colour before rounding to the
// buffer's bits (clamped to [0,1]); empty without Options::float_colour.
struct Frame {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;
  std::vector<float> rgba_float;
};

class Context;  // the GL state machine (src/context.h)

class Device {
 public:
  explicit Device(const Options& options = {});
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  // One pointer per gl* entry point of sve::GlesDispatch; each acts on the
  // device made current last and does nothing without one.
  static sve::GlesDispatch dispatch();

  // Throws std::invalid_argument for a zero or oversized surface or one
  // that does not fit into graphics memory.
  SurfaceId create_surface(const SurfaceFormat& format);
  void destroy_surface(SurfaceId id);
  // Binds `id` as draw and read surface (kNoSurface: surfaceless; draws are
  // then dropped) and makes this device the target of dispatch()'s functions.
  // The first make_current sets the viewport and scissor to the surface size.
  void make_current(SurfaceId id);
  // Ends the frame (geometry and memory traces get their frame marker and
  // are flushed) and, with `presented`, reads the current surface's frame
  // into it first, reusing its buffers' capacity (a replay that keeps one
  // Frame avoids two fresh multi-megabyte allocations per frame). The image
  // stays: GLES leaves the back buffer undefined after a swap, simDavid keeps it.
  void swap(Frame* presented);
  Frame swap();
  void read_frame(Frame& out) const;
  Frame read_frame() const;

  const OpCounts& counts() const;
  void reset_counts();

  // The GL state vector as JSON (an object per state group), for reports of
  // the first draw that differs.
  std::string dump_state() const;

  Context& context();

 private:
  std::unique_ptr<Context> context_;
};

}  // namespace simdavid
