// ddi::Device: the emDavid device driver as the API layer sees it.
//
// gles_api hands over post-T&L triangles (window coordinates, floats) and the
// per-fragment state in hardware terms; the driver packs vertex records into
// 4 KB vertex buffers in the hardware's fixed-point layout, writes only the
// state registers whose value changed (as STATE packets inside the VB), and
// runs the handshake with the board: VB to graphics memory, VB_ADDR/VB_LEN,
// doorbell, wait for VB_DONE; at frame end, pixel-cache flush and FRAME_END.
// One VB fills on the host while the device renders the previous one.
//
// Firmware style: every pool is sized in init(); no allocation afterwards;
// every call returns a Status and keeps an ErrorContext for the caller.
#pragma once

#include <cstdint>

#include "ddi/link.h"
#include "ddi/status.h"
#include "ddi/texture_heap.h"
#include "hw_regs/emdavid_regs.h"

namespace ddi {

namespace em = hw::emdavid;

inline constexpr uint32_t kVbBytes = 4096;
inline constexpr uint32_t kMaxVbs = 8;
inline constexpr uint32_t kTexUnits = 2;
// INT_STATUS bits a finished wait acknowledges (W1C): everything rung so far is
// done once the device is idle. ERROR is not among them; recovery clears it.
inline constexpr uint32_t kDoneBits =
    em::INT_STATUS::VB_DONE.mask() | em::INT_STATUS::FRAME_DONE.mask() | em::INT_STATUS::CMD_DONE.mask();
inline constexpr uint16_t kScissorOpen = static_cast<uint16_t>(em::SCISSOR_MAX::X.get(em::SCISSOR_MAX::kReset));

// A post-T&L vertex. Window coordinates as GL defines them: x right, y up,
// row 0 of every buffer at y = 0, pixel centres at .5.
struct Vertex {
  float x, y;
  float z;           // window depth in [0, 1]
  float inv_w;       // 1 / w_clip, > 0 after clipping
  float color[4];    // RGBA in [0, 1], lit and clamped
  float fog;         // fog factor in [0, 1], 1 = no fog
  // (s, t, r, q) per unit as the texture matrix leaves them: not divided by
  // q, not multiplied by 1/w. q = 1 (and r ignored) for plain 2D texturing;
  // the device divides by q per pixel where q varies across a triangle.
  float tex[kTexUnits][4];
};

struct CombinerState {
  em::CombineFunc func = em::CombineFunc::MODULATE;
  em::CombineSource src[3] = {em::CombineSource::TEXTURE, em::CombineSource::PREVIOUS,
                              em::CombineSource::CONSTANT};
  em::CombineOperand op[3] = {em::CombineOperand::SRC_COLOR, em::CombineOperand::SRC_COLOR,
                              em::CombineOperand::SRC_ALPHA};
};

struct TextureUnitState {
  bool enable = false;
  uint32_t base = 0;  // graphics-memory address from Device::texture_alloc
  em::TexFormat format = em::TexFormat::RGBA8888;
  uint8_t log2_w = 0, log2_h = 0;
  uint8_t levels = 1;
  // Cube map (OES_texture_cube_map): six square faces +X,-X,+Y,-Y,+Z,-Z,
  // each a full mip chain, consecutive from base (face_offset() in
  // hw_regs/texture_layout.h); (s, t, r) is the direction; wrap is
  // clamp-to-edge within a face whatever wrap_s/wrap_t say.
  bool cube = false;
  em::TexWrap wrap_s = em::TexWrap::REPEAT, wrap_t = em::TexWrap::REPEAT;
  em::TexMinFilter min_filter = em::TexMinFilter::NEAREST_MIPMAP_LINEAR;
  em::TexMagFilter mag_filter = em::TexMagFilter::LINEAR;
  em::TexEnvMode env_mode = em::TexEnvMode::MODULATE;
  uint32_t env_color = 0;  // RGBA8888, R in the low byte
  CombinerState combine_rgb;
  CombinerState combine_alpha{em::CombineFunc::MODULATE,
                              {em::CombineSource::TEXTURE, em::CombineSource::PREVIOUS,
                               em::CombineSource::CONSTANT},
                              {em::CombineOperand::SRC_ALPHA, em::CombineOperand::SRC_ALPHA,
                               em::CombineOperand::SRC_ALPHA}};
  uint8_t rgb_scale_log2 = 0, alpha_scale_log2 = 0;  // 0, 1, 2 = x1, x2, x4
};

// Per-fragment state in hardware terms; defaults are GL's initial state.
struct RasterState {
  bool gouraud = true;
  bool cull_enable = false;
  em::CullFace cull_face = em::CullFace::BACK;
  bool front_cw = false;

  bool depth_test = false;
  em::CompareFunc depth_func = em::CompareFunc::LESS;
  bool depth_write = true;

  bool stencil_test = false;
  em::CompareFunc stencil_func = em::CompareFunc::ALWAYS;
  uint8_t stencil_ref = 0, stencil_mask = 0xFF, stencil_writemask = 0xFF;
  em::StencilOp stencil_sfail = em::StencilOp::KEEP;
  em::StencilOp stencil_zfail = em::StencilOp::KEEP;
  em::StencilOp stencil_zpass = em::StencilOp::KEEP;

  bool alpha_test = false;
  em::CompareFunc alpha_func = em::CompareFunc::ALWAYS;
  uint8_t alpha_ref = 0;

  bool blend = false;
  em::BlendFactor blend_src_rgb = em::BlendFactor::ONE, blend_dst_rgb = em::BlendFactor::ZERO;
  em::BlendFactor blend_src_alpha = em::BlendFactor::ONE, blend_dst_alpha = em::BlendFactor::ZERO;
  em::BlendEquation blend_eq_rgb = em::BlendEquation::ADD, blend_eq_alpha = em::BlendEquation::ADD;

  bool fog = false;
  uint32_t fog_color = 0;  // RGBA8888

  bool mask_r = true, mask_g = true, mask_b = true, mask_a = true;
  bool dither = true;

  bool scissor = false;
  // [x0, x1); the reset bound lies past every target, i.e. "to the edge".
  uint16_t scissor_x0 = 0, scissor_y0 = 0, scissor_x1 = kScissorOpen, scissor_y1 = kScissorOpen;

  bool logic_op = false;
  em::LogicOp logic_op_mode = em::LogicOp::COPY;

  TextureUnitState tex[kTexUnits];
};

// Pixel size of a colour-buffer format in bytes.
constexpr uint32_t color_bytes(em::ColorFormat f) { return f == em::ColorFormat::RGBA8888 ? 4u : 2u; }

// A colour buffer in graphics memory: row 0 is GL window y = 0. The pixel
// words are the texel words of the same-named TexFormat (RGBA8888 bytes R, G,
// B, A; RGB565 / RGBA4444 / RGBA5551 as GL's UNSIGNED_SHORT_* in a
// little-endian 16-bit word), so a texture level can be rendered to and then
// sampled: addr = base + level_offset(), stride = width * color_bytes().
struct ColorBuffer {
  uint32_t addr = 0;    // multiple of color_bytes(format)
  uint32_t stride = 0;  // bytes per row, >= width * color_bytes(format), a multiple of it
  em::ColorFormat format = em::ColorFormat::RGBA8888;
};

// A depth(/stencil) buffer: 32-bit words, Z32 or Z24 with stencil in the low byte.
struct DepthBuffer {
  uint32_t addr = 0;    // 4-byte aligned
  uint32_t stride = 0;  // bytes per row, >= width * 4, a multiple of 4
  em::DepthFormat format = em::DepthFormat::Z24S8;
};

// What draws, clears and read_pixels work on: a colour buffer and/or a
// depth buffer of one size. Every buffer must lie inside one block the
// driver allocated (a surface buffer or a texture_alloc block).
struct RenderTarget {
  uint16_t width = 0, height = 0;
  bool has_color = false, has_depth = false;
  ColorBuffer color;
  DepthBuffer depth;
};

struct SurfaceConfig {
  uint16_t width = 640, height = 480;
  em::ColorFormat color_format = em::ColorFormat::RGBA8888;
  bool depth = true;
  em::DepthFormat depth_format = em::DepthFormat::Z24S8;
  uint8_t buffers = 2;  // 2: double-buffered window surface; 1: pbuffer (swap does not flip)
};

// An EGL surface's buffers, allocated by Device::surface_create from the
// graphics-memory heap; the caller owns the struct, the device the memory.
struct Surface {
  SurfaceConfig config;
  uint32_t color[2] = {0, 0};  // color[back] is rendered, color[back ^ 1] shown (double-buffered)
  uint32_t color_stride = 0;
  uint32_t depth = 0;  // valid when config.depth
  uint32_t depth_stride = 0;
  uint32_t back = 0;
  bool allocated = false;

  // The buffer being rendered, with the depth buffer.
  RenderTarget back_target() const;
  // The buffer last swapped (the back buffer of a single-buffered surface).
  ColorBuffer front() const;
};

struct DeviceParams {
  uint32_t vb_count = 4;                   // VB slots in graphics memory, 2..kMaxVbs
  uint32_t timeout_us = 2'000'000;         // every wait on the device
  uint32_t texture_blocks = 256;           // texture-heap allocation records
  uint32_t pipes = 1;                      // CONTROL.PIPES
};

enum ClearBits : uint32_t { kClearColor = 1, kClearDepth = 2, kClearStencil = 4 };

// Driver-side counters (the device's own counters come from read_counters).
struct DriverStats {
  uint64_t vbs_submitted = 0;
  uint64_t vb_bytes = 0;
  uint64_t triangles = 0;
  uint64_t state_writes = 0;        // register words the driver sent
  uint64_t state_writes_saved = 0;  // words skipped because the value had not changed
  uint64_t waits = 0;
  uint64_t frames = 0;
  uint64_t tex_coords_saturated = 0;  // s/t words beyond s15.16 after the REPEAT reduction
};

// Where init() put things in graphics memory: the VB slots at the top, the
// heap (surfaces, render targets, textures) below them.
struct MemoryLayout {
  uint32_t gmem_bytes = 0;
  uint32_t vb_area = 0;  // vb_count slots of kVbBytes at the top of graphics memory
  uint32_t vb_count = 0;
};

struct DeviceCounters {
  uint64_t value[em::kCounterCount];
  uint64_t operator[](em::Counter c) const { return value[static_cast<uint32_t>(c)]; }
};

class Device {
 public:
  Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  // Checks ID and VERSION, resets the device, lays out graphics memory and
  // creates and binds the default surface (params: SurfaceConfig{}).
  Status init(Link* link, const DeviceParams& params);
  // Re-creates the default surface with `surface` and binds its back buffer.
  Status configure_surface(const SurfaceConfig& surface);

  // Allocates the buffers of a surface from the heap (out_of_memory names
  // the sizes and the heap's free bytes); *out must not hold buffers yet.
  Status surface_create(const SurfaceConfig& config, Surface* out);
  // Frees the buffers (finishing first if they are bound; the device then
  // has no target until the next bind). A surface without buffers is a no-op.
  Status surface_destroy(Surface* surface);
  // Ends the surface's frame: submit, flush the pixel caches, FRAME_END,
  // wait; a double-buffered surface then renders to its other buffer (and
  // is rebound if it was the bound target).
  Status swap(Surface* surface);

  // Makes `target` what draws, clears and read_pixels use. Validates it
  // (sizes, formats, alignment, strides, each buffer inside one allocated
  // block), renders what is queued for the old target and flushes the pixel
  // caches so its pixels are in memory, then writes only the FB_* / ZB_*
  // registers that change. Binding the bound target again costs nothing.
  Status bind_target(const RenderTarget& target);
  const RenderTarget& target() const { return target_; }

  Status set_state(const RasterState& state);
  // count is a multiple of 3; triangles with a non-finite coordinate are
  // dropped (counted in dropped_triangles()).
  Status draw_triangles(const Vertex* vertices, uint32_t count);
  // Like glClear on the bound target: honours the current scissor and
  // colour/stencil write masks; buffers the target lacks are not cleared.
  Status clear(uint32_t bits, uint32_t rgba, float depth, uint8_t stencil);
  // Submit the VB being filled and wait until the device is idle.
  Status finish();
  // swap() of the default surface.
  Status end_frame();
  // Reads a rectangle as RGBA8888 rows bottom-up (R in the low byte), of
  // the bound target's colour buffer (back = true; renders what is queued
  // and flushes the pixel caches first) or of the default surface's front
  // buffer (back = false, the last frame ended).
  Status read_pixels(uint32_t x, uint32_t y, uint32_t w, uint32_t h, uint32_t* rgba, bool back);
  // Reads `w` x `h` pixels at (x, y) of any colour buffer `width` x `height`
  // (e.g. a surface's front()); the caller makes sure it is not being rendered.
  Status read_buffer(const ColorBuffer& buffer, uint32_t width, uint32_t height, uint32_t x, uint32_t y,
                     uint32_t w, uint32_t h, uint32_t* rgba);

  Status texture_alloc(uint32_t bytes, uint32_t* addr);
  void texture_free(uint32_t addr);
  Status texture_upload(uint32_t addr, const void* data, uint32_t bytes);
  // Reads `bytes` of one allocated block (a texture, possibly rendered to)
  // back to the host, after rendering what is queued and flushing the pixel
  // caches; e.g. for GL_GENERATE_MIPMAP of any texel format.
  Status texture_download(uint32_t addr, void* dst, uint32_t bytes);

  Status read_counters(DeviceCounters* out);
  Status reset_counters();

  const DriverStats& stats() const { return stats_; }
  uint64_t dropped_triangles() const { return dropped_; }
  const ErrorContext& last_error() const { return error_; }
  const SurfaceConfig& surface() const { return default_.config; }
  const Surface& default_surface() const { return default_; }
  const MemoryLayout& layout() const { return layout_; }
  const TextureHeap& heap() const { return heap_; }

 private:
  // Implementation in ddi/src; members below are the fixed pools.
  static constexpr uint32_t kVbWords = kVbBytes / 4;
  static constexpr uint32_t kStateWords = 13 + 7 * kTexUnits;  // checked in device.cpp
  static constexpr uint32_t kMaxRowPixels = em::kMaxTargetSide;

  struct InFlight {
    uint64_t seq = 0;
    uint32_t slot = 0, bytes = 0, addr = 0;
  };

  Status fail(Status s, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
  Status reg_write(uint32_t offset, uint32_t value);
  Status reg_read(uint32_t offset, uint32_t* value);
  Status submit_vb();
  Status wait_vb();
  Status wait_idle(const char* what, uint32_t want_int_bits);
  Status judge_wait(const char* what, const DeviceState& st);
  Status device_failed(const char* what, const DeviceState& snap);
  Status command(uint32_t bits, uint32_t want_int_bits, const char* what);
  Status reserve(uint32_t words);
  Status emit_state(bool all);
  void open_vb();
  void describe_in_flight(char* buf, uint32_t bytes) const;
  Status flush_pixels(const char* what);
  bool overlaps_target(uint32_t addr, uint32_t bytes) const;
  Status check_target_buffer(const char* which, uint32_t addr, uint32_t stride, uint32_t bpp, uint32_t max_stride,
                             const RenderTarget& t);
  bool is_surface_buffer(uint32_t addr) const;

  Link* link_ = nullptr;
  DeviceParams params_{};
  Surface default_{};
  RenderTarget target_{};
  bool target_bound_ = false;
  bool target_dirty_ = false;  // pixels drawn to target_ may still sit in the pixel caches
  // FB_BASE, FB_STRIDE, FB_FORMAT, FB_SIZE, ZB_BASE, ZB_STRIDE, ZB_FORMAT as
  // last written (the device keeps a detached buffer's address and stride).
  uint32_t target_regs_[7] = {};
  bool target_regs_valid_[7] = {};
  ErrorContext error_{};
  DriverStats stats_{};
  uint64_t dropped_ = 0;
  MemoryLayout layout_{};

  // VB being filled, in host memory; written to slot vb_slot_ at submit.
  uint32_t vb_[kVbWords] = {};
  uint32_t vb_words_ = 0;
  uint32_t vb_slot_ = 0;
  bool device_busy_ = false;  // a doorbelled VB not yet seen done
  InFlight in_flight_{};
  uint64_t vb_seq_ = 0;

  // Packed words of the current state and the record layout it selects.
  uint32_t state_words_[kStateWords] = {};
  uint32_t record_attrs_ = 0;
  bool repeat_[kTexUnits][2] = {};

  // Shadow of every vb-writable register as the device holds it (or will,
  // once the VB being filled has run), indexed by register word offset.
  static constexpr uint32_t kShadowWords = em::kWindowBytes / 4;
  uint32_t shadow_[kShadowWords] = {};
  bool shadow_valid_[kShadowWords] = {};
  // Attribute mask of the TRIANGLES packet open at the end of vb_, or -1.
  int32_t open_attrs_ = -1;
  uint32_t open_packet_ = 0;  // word index of its header
  uint32_t open_count_ = 0;   // vertices in it

  TextureHeap heap_;
  // read_pixels stages whole rows here, as many per burst as fit (a remote
  // link cuts a burst into its largest payloads): at least one row.
  static constexpr uint32_t kReadStageWords = 8192;
  static_assert(kReadStageWords >= kMaxRowPixels);
  uint32_t stage_[kReadStageWords] = {};  // rows of read_pixels in device format
};

}  // namespace ddi
