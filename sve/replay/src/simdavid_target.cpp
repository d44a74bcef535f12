// The simdavid target: simDavid's Device in this process, through its own
// GlesDispatch. simDavid has one GL context per device, so the trace's
// first context is that one and a second is refused; its counters are the
// device's OpCounts of the frame, reset at every swap.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "simdavid/simdavid.h"
#include "targets.h"

namespace sve {
namespace {

using simdavid::OpCounts;

// The OpCounts fields the replay reports, under the names of target.h
// where one fits, else the field's own name.
struct CountField {
  std::string_view name;
  uint64_t OpCounts::*field;
};
constexpr std::array kCountFields = {
    CountField{"vertices", &OpCounts::vertices},
    CountField{"vertices_lit", &OpCounts::vertices_lit},
    CountField{"primitives", &OpCounts::primitives},
    CountField{"primitives_clipped", &OpCounts::primitives_clipped},
    CountField{"primitives_rejected", &OpCounts::primitives_rejected},
    CountField{"clip_vertices", &OpCounts::clip_vertices},
    CountField{counter::kTrianglesIn, &OpCounts::triangles_in},
    CountField{counter::kTrianglesCulled, &OpCounts::triangles_culled},
    CountField{counter::kTrianglesDrawn, &OpCounts::triangles_drawn},
    CountField{"triangles_snap_sensitive", &OpCounts::triangles_snap_sensitive},
    CountField{"lines_drawn", &OpCounts::lines_drawn},
    CountField{"points_drawn", &OpCounts::points_drawn},
    CountField{"triangles_zero_area", &OpCounts::triangles_zero_area},
    CountField{"triangles_no_centre", &OpCounts::triangles_no_centre},
    CountField{counter::kFragments, &OpCounts::fragments},
    CountField{"edge_fragments", &OpCounts::edge_fragments},
    CountField{"fragments_alpha_passed", &OpCounts::fragments_alpha_passed},
    CountField{"fragments_stencil_passed", &OpCounts::fragments_stencil_passed},
    CountField{"fragments_depth_passed", &OpCounts::fragments_depth_passed},
    CountField{counter::kFragmentsPassed, &OpCounts::fragments_passed},
    CountField{counter::kTexels, &OpCounts::texels},
    CountField{"blends", &OpCounts::blends},
    CountField{"logic_ops", &OpCounts::logic_ops},
    CountField{"z_reads", &OpCounts::z_reads},
    CountField{"z_writes", &OpCounts::z_writes},
    CountField{"color_reads", &OpCounts::color_reads},
    CountField{"color_writes", &OpCounts::color_writes},
    CountField{"mem_read_bytes", &OpCounts::mem_read_bytes},
    CountField{"mem_write_bytes", &OpCounts::mem_write_bytes},
};

Frame to_frame(simdavid::Frame&& f) {
  Frame out;
  out.width = static_cast<int>(f.width);
  out.height = static_cast<int>(f.height);
  out.rgba8 = std::move(f.rgba8);
  out.rgba_float = std::move(f.rgba_float);
  return out;
}

uint8_t bits(int v) { return static_cast<uint8_t>(std::clamp(v, 0, 255)); }

class SimdavidTarget final : public Target {
 public:
  explicit SimdavidTarget(const TargetOptions& o)
      : device_(simdavid::Options{.geometry_trace_path = o.geometry_trace,
                                  .memory_trace_path = o.memory_trace,
                                  .float_colour = o.float_colour}),
        gl_(simdavid::Device::dispatch()) {
    for (size_t i = 0; i < kCountFields.size(); ++i) counters_[i].name = kCountFields[i].name;
  }

  std::string_view name() const override { return "simdavid"; }
  const GlesDispatch& gl() const override { return gl_; }

  SurfaceId create_surface(const ConfigSpec& c, int width, int height) override {
    if (width <= 0 || height <= 0) throw TargetError(fmt::format("simdavid target: surface {}x{}", width, height));
    try {
      return device_.create_surface({.width = static_cast<uint32_t>(width),
                                     .height = static_cast<uint32_t>(height),
                                     .red = bits(c.red),
                                     .green = bits(c.green),
                                     .blue = bits(c.blue),
                                     .alpha = bits(c.alpha),
                                     .depth = bits(c.depth),
                                     .stencil = bits(c.stencil)});
    } catch (const std::invalid_argument& e) {
      throw TargetError(fmt::format("simdavid target: create_surface({}x{}): {}", width, height, e.what()));
    }
  }
  void destroy_surface(SurfaceId s) override { device_.destroy_surface(s); }

  ContextId create_context(const ConfigSpec&, ContextId) override {
    if (context_made_) throw TargetError("simdavid target: the trace creates a second context (simDavid has one)");
    context_made_ = true;
    return 1;
  }
  void destroy_context(ContextId) override { context_made_ = false; }

  void make_current(SurfaceId draw, SurfaceId read, ContextId c) override {
    if (draw != read) throw TargetError("simdavid target: different draw and read surfaces");
    device_.make_current(c ? draw : simdavid::kNoSurface);
  }

  Frame read_frame() override { return to_frame(device_.read_frame()); }

  void swap(SurfaceId, Frame* presented) override {
    // Read back only a frame the replay presents: a 640x480 read-back is
    // 6 MB of float and byte copies, wasted on frames outside --frames.
    // The presented frame's buffers are read into in place: fresh ones
    // would be zeroed and page-faulted in at every swap.
    if (presented) {
      simdavid::Frame f;
      f.rgba8 = std::move(presented->rgba8);
      f.rgba_float = std::move(presented->rgba_float);
      device_.swap(&f);
      *presented = to_frame(std::move(f));
    } else {
      device_.swap(nullptr);
    }
    const OpCounts& counts = device_.counts();
    for (size_t i = 0; i < kCountFields.size(); ++i) counters_[i].value = counts.*kCountFields[i].field;
    device_.reset_counts();
  }

  std::span<const Counter> frame_counters() const override { return counters_; }
  std::string dump_state() const override { return device_.dump_state(); }

 private:
  simdavid::Device device_;
  GlesDispatch gl_;
  bool context_made_ = false;
  std::array<Counter, kCountFields.size()> counters_{};
};

}  // namespace

std::unique_ptr<Target> make_simdavid_target(const TargetOptions& options) {
  return std::make_unique<SimdavidTarget>(options);
}

}  // namespace sve
