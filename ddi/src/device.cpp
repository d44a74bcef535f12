// ddi::Device: the handshake with the board, the VB pool and the shadow of
// the device's state registers. Packing lives in state_words.cpp (state) and
// vertex_pack.cpp (vertex records); this file decides when words go where.
//
// Strategy: the VB being filled lives in host memory (vb_). submit_vb()
// uploads it into the next graphics-memory slot while the previous VB may
// still be rendering, and only then waits for that previous VB before
// ringing the doorbell, so filling and uploading overlap with rendering.
// Every wait is one Link call (ddi::Link::wait_idle / submit_vb: polling
// STATUS/INT_STATUS with sleeps on the IRQ, or one request to a remote
// board), bounded by params.timeout_us; a failure snapshots STATUS,
// INT_STATUS and ERROR_INFO into the ErrorContext.
#include "ddi/device.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "hw_regs/board_regs.h"
#include "hw_regs/vb_packet.h"
#include "state_words.h"
#include "vertex_pack.h"

namespace ddi {
namespace {

namespace bm = hw::board::map;
namespace vb = hw::emdavid::vb;
using namespace hw::emdavid;

static_assert(detail::kStateWords == 13 + 7 * kTexUnits);
static_assert(kVbBytes == vb::kMaxBytes);

constexpr uint32_t kAllInts = kDoneBits | INT_STATUS::ERROR.mask();
constexpr uint32_t kMaxSurface = kMaxTargetSide;

// "BUSY|VB_DONE" etc. for messages.
void status_flags(uint32_t st, char* buf, size_t bytes) {
  buf[0] = '\0';
  size_t n = 0;
  const struct {
    hw::Field<uint32_t> f;
    const char* name;
  } flags[] = {{STATUS::BUSY, "BUSY"},
               {STATUS::VB_DONE, "VB_DONE"},
               {STATUS::FRAME_DONE, "FRAME_DONE"},
               {STATUS::ERROR, "ERROR"}};
  for (const auto& fl : flags) {
    if (!fl.f.get(st) || n >= bytes) continue;
    n += static_cast<size_t>(std::snprintf(buf + n, bytes - n, "%s%s", n ? "|" : "", fl.name));
  }
  if (n == 0) std::snprintf(buf, bytes, "idle");
}

uint32_t align16(uint32_t v) { return (v + 15u) & ~15u; }

// A 16-bit pixel word -> RGBA8888. Bit replication maps 0 -> 0 and the
// maximum -> 255 exactly, as the device's texel expansion does.
uint32_t pixel16_to_rgba8888(ColorFormat f, uint32_t p) {
  const auto x4 = [](uint32_t v) { return v * 17u; };
  const auto x5 = [](uint32_t v) { return (v << 3) | (v >> 2); };
  const auto x6 = [](uint32_t v) { return (v << 2) | (v >> 4); };
  uint32_t r = 0, g = 0, b = 0, a = 255;
  switch (f) {
    case ColorFormat::RGB565: r = x5(p >> 11 & 31), g = x6(p >> 5 & 63), b = x5(p & 31); break;
    case ColorFormat::RGBA4444: r = x4(p >> 12 & 15), g = x4(p >> 8 & 15), b = x4(p >> 4 & 15), a = x4(p & 15); break;
    case ColorFormat::RGBA5551: r = x5(p >> 11 & 31), g = x5(p >> 6 & 31), b = x5(p >> 1 & 31), a = (p & 1) * 255; break;
    case ColorFormat::RGBA8888: return p;
  }
  return r | (g << 8) | (b << 16) | (a << 24);
}

bool same_target(const RenderTarget& a, const RenderTarget& b) {
  if (a.width != b.width || a.height != b.height || a.has_color != b.has_color || a.has_depth != b.has_depth)
    return false;
  if (a.has_color && (a.color.addr != b.color.addr || a.color.stride != b.color.stride ||
                      a.color.format != b.color.format))
    return false;
  return !a.has_depth ||
         (a.depth.addr == b.depth.addr && a.depth.stride == b.depth.stride && a.depth.format == b.depth.format);
}

}  // namespace

RenderTarget Surface::back_target() const {
  RenderTarget t;
  t.width = config.width;
  t.height = config.height;
  t.has_color = true;
  t.color = {color[back], color_stride, config.color_format};
  t.has_depth = config.depth;
  if (config.depth) t.depth = {depth, depth_stride, config.depth_format};
  return t;
}

ColorBuffer Surface::front() const {
  return {color[config.buffers > 1 ? back ^ 1u : back], color_stride, config.color_format};
}

#define DDI_TRY(expr)                      \
  do {                                     \
    const Status s_ = (expr);              \
    if (s_ != Status::ok) return s_;       \
  } while (0)

Status Device::fail(Status s, const char* fmt, ...) {
  error_ = ErrorContext{};
  error_.status = s;
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(error_.message, sizeof error_.message, fmt, ap);
  va_end(ap);
  return s;
}

Status Device::reg_read(uint32_t offset, uint32_t* value) {
  const Status s = link_->read32(bm::kEmdavidBase + offset, value);
  if (s != Status::ok)
    return fail(s, "read of emDavid register 0x%03X failed: %s", offset, link_->last_error());
  return Status::ok;
}

Status Device::reg_write(uint32_t offset, uint32_t value) {
  const Status s = link_->write32(bm::kEmdavidBase + offset, value);
  if (s != Status::ok)
    return fail(s, "write of 0x%08X to emDavid register 0x%03X failed: %s", value, offset,
                link_->last_error());
  return Status::ok;
}

Status Device::init(Link* link, const DeviceParams& params) {
  if (!link) return fail(Status::invalid_argument, "init: no link");
  if (params.vb_count < 2 || params.vb_count > kMaxVbs)
    return fail(Status::invalid_argument, "init: vb_count = %u, outside 2..%u", params.vb_count, kMaxVbs);
  if (params.timeout_us == 0) return fail(Status::invalid_argument, "init: timeout_us = 0");
  // Three blocks hold the default surface; the rest are texture and render-target records.
  if (params.texture_blocks < 1 || params.texture_blocks > TextureHeap::kMaxBlocks - 3)
    return fail(Status::invalid_argument, "init: texture_blocks = %u, outside 1..%u",
                params.texture_blocks, TextureHeap::kMaxBlocks - 3);
  if (params.pipes < 1 || params.pipes > 4)
    return fail(Status::invalid_argument, "init: pipes = %u, outside 1..4", params.pipes);
  link_ = link;
  params_ = params;
  default_ = Surface{};
  target_ = RenderTarget{};
  target_bound_ = false;
  target_dirty_ = false;
  device_busy_ = false;

  uint32_t board_id = 0, gmem = 0, id = 0, version = 0;
  Status s = link_->read32(bm::kBoardBase + hw::board::BOARD_ID::kOffset, &board_id);
  if (s == Status::ok) s = link_->read32(bm::kBoardBase + hw::board::GMEM_SIZE::kOffset, &gmem);
  if (s != Status::ok) return fail(s, "init: reading the board-control window failed: %s", link_->last_error());
  if (hw::board::BOARD_ID::CODE.get(board_id) != hw::board::kDeviceId)
    return fail(Status::unsupported, "init: BOARD_ID reads 0x%08X, code 0x%04X is not an emDavid board (0x%04X)",
                board_id, hw::board::BOARD_ID::CODE.get(board_id), hw::board::kDeviceId);
  DDI_TRY(reg_read(ID::kOffset, &id));
  DDI_TRY(reg_read(VERSION::kOffset, &version));
  if (ID::DEVICE.get(id) != kDeviceId)
    return fail(Status::unsupported, "init: emDavid ID at 0x%08X reads 0x%08X: device code 0x%04X, expected 0x%04X",
                bm::kEmdavidBase + ID::kOffset, id, ID::DEVICE.get(id), kDeviceId);
  const uint32_t known_major = VERSION::MAJOR.get(VERSION::kReset);
  if (VERSION::MAJOR.get(version) != known_major)
    return fail(Status::unsupported,
                "init: emDavid VERSION reads 0x%08X: register-map major %u, this driver knows major %u",
                version, VERSION::MAJOR.get(version), known_major);

  const uint32_t vb_bytes = params.vb_count * kVbBytes;
  // The smallest surface (1x1, depth) plus one texture block must fit too.
  if (gmem % TextureHeap::kAlign || gmem < vb_bytes + 4 * TextureHeap::kAlign)
    return fail(Status::unsupported, "init: GMEM_SIZE reads %u bytes, too small for %u VB slots of %u bytes",
                gmem, params.vb_count, kVbBytes);

  DDI_TRY(reg_write(CONTROL::kOffset, CONTROL::SOFT_RESET.put(1)));
  DDI_TRY(reg_write(CONTROL::kOffset, CONTROL::ENABLE.put(1) | CONTROL::PIPES.put(params.pipes)));
  DDI_TRY(reg_write(INT_STATUS::kOffset, kAllInts));
  DDI_TRY(reg_write(INT_ENABLE::kOffset, kAllInts));

  layout_ = MemoryLayout{};
  layout_.gmem_bytes = gmem;
  layout_.vb_count = params.vb_count;
  layout_.vb_area = gmem - vb_bytes;
  if (!heap_.init(0, layout_.vb_area, params.texture_blocks + 3))
    return fail(Status::unsupported, "init: heap [0, 0x%08X) with %u blocks cannot be laid out", layout_.vb_area,
                params.texture_blocks + 3);

  // After SOFT_RESET the device holds the reset values of the description.
  for (bool& v : shadow_valid_) v = false;
  for (uint32_t i = 0; i < detail::kStateWords; ++i) {
    const uint32_t w = detail::state_offset(i) / 4;
    shadow_[w] = detail::state_reset(i);
    shadow_valid_[w] = true;
    state_words_[i] = detail::state_reset(i);
  }
  const detail::RecordLayout rl = detail::choose_layout(RasterState{});
  record_attrs_ = rl.attrs;
  std::memcpy(repeat_, rl.repeat, sizeof repeat_);
  // The state words start at the reset values, not at RasterState{}: the
  // first set_state() sends exactly the words where GL's defaults differ.
  vb_slot_ = 0;
  open_vb();
  // The FB_*/ZB_* registers hold their reset values, not a target: the
  // first bind writes every one of them.
  target_bound_ = false;
  for (bool& v : target_regs_valid_) v = false;
  return configure_surface(SurfaceConfig{});
}

void Device::open_vb() {
  vb_[0] = vb::vb_header();
  vb_words_ = 1;
  open_attrs_ = -1;
  open_count_ = 0;
}

Status Device::surface_create(const SurfaceConfig& sc, Surface* out) {
  if (!link_) return fail(Status::invalid_argument, "surface_create before init");
  if (!out || out->allocated) return fail(Status::invalid_argument, "surface_create: %s", out ? "surface already holds buffers" : "nullptr surface");
  if (sc.width < 1 || sc.width > kMaxSurface || sc.height < 1 || sc.height > kMaxSurface)
    return fail(Status::invalid_argument, "surface_create: %ux%u, each side must be 1..%u", sc.width, sc.height,
                kMaxSurface);
  if (static_cast<uint32_t>(sc.color_format) >= kColorFormatCount ||
      static_cast<uint32_t>(sc.depth_format) >= kDepthFormatCount)
    return fail(Status::invalid_argument, "surface_create: colour format %u / depth format %u unknown",
                static_cast<uint32_t>(sc.color_format), static_cast<uint32_t>(sc.depth_format));
  if (sc.buffers < 1 || sc.buffers > 2)
    return fail(Status::invalid_argument, "surface_create: %u colour buffers, must be 1 or 2", sc.buffers);

  const uint32_t stride = align16(sc.width * color_bytes(sc.color_format));
  const uint32_t zstride = align16(sc.width * 4u);
  const uint32_t color_bytes_each = stride * sc.height, depth_bytes = sc.depth ? zstride * sc.height : 0;
  uint32_t addr[3] = {0, 0, 0};
  bool held[3] = {false, false, false};  // address 0 is a valid block: track ownership apart
  const uint32_t want[3] = {color_bytes_each, sc.buffers > 1 ? color_bytes_each : 0, depth_bytes};
  for (int i = 0; i < 3; ++i) {
    if (want[i] == 0) continue;
    held[i] = heap_.alloc(want[i], &addr[i]) == TextureHeap::Result::ok;
    if (!held[i]) {
      for (int k = 0; k < i; ++k)
        if (held[k]) heap_.free(addr[k]);
      return fail(Status::out_of_memory,
                  "surface_create %ux%u: needs %u x %u colour + %u depth bytes, graphics-memory heap has %u "
                  "free (largest block %u, %u of %u block records used)",
                  sc.width, sc.height, sc.buffers, color_bytes_each, depth_bytes, heap_.free_bytes(),
                  heap_.largest_free(), heap_.block_count(), heap_.max_blocks());
    }
  }
  Surface s;
  s.config = sc;
  s.color[0] = addr[0];
  s.color[1] = sc.buffers > 1 ? addr[1] : addr[0];
  s.color_stride = stride;
  s.depth = addr[2];
  s.depth_stride = sc.depth ? zstride : 0;
  s.allocated = true;
  *out = s;
  return Status::ok;
}

Status Device::surface_destroy(Surface* s) {
  if (!link_) return fail(Status::invalid_argument, "surface_destroy before init");
  if (!s || !s->allocated) return Status::ok;
  const RenderTarget t = s->back_target();
  const bool bound = target_bound_ && ((target_.has_color && (target_.color.addr == s->color[0] ||
                                                              target_.color.addr == s->color[1])) ||
                                       (t.has_depth && target_.has_depth && target_.depth.addr == s->depth));
  if (bound) {
    // Queued triangles would render into memory about to be reused.
    DDI_TRY(finish());
    target_bound_ = false;
    target_dirty_ = false;
  }
  heap_.free(s->color[0]);
  if (s->config.buffers > 1) heap_.free(s->color[1]);
  if (s->config.depth) heap_.free(s->depth);
  *s = Surface{};
  return Status::ok;
}

Status Device::configure_surface(const SurfaceConfig& sc) {
  if (!link_) return fail(Status::invalid_argument, "configure_surface before init");
  DDI_TRY(surface_destroy(&default_));
  DDI_TRY(surface_create(sc, &default_));
  return bind_target(default_.back_target());
}

bool Device::overlaps_target(uint32_t addr, uint32_t bytes) const {
  if (!target_bound_) return false;
  const auto overlaps = [&](uint32_t base, uint32_t stride, uint32_t row_bytes) {
    const uint64_t end = uint64_t{base} + uint64_t{stride} * (target_.height - 1u) + row_bytes;
    return addr < end && uint64_t{addr} + bytes > base;
  };
  return (target_.has_color &&
          overlaps(target_.color.addr, target_.color.stride, target_.width * color_bytes(target_.color.format))) ||
         (target_.has_depth && overlaps(target_.depth.addr, target_.depth.stride, target_.width * 4u));
}

Status Device::flush_pixels(const char* what) {
  DDI_TRY(finish());
  if (!target_dirty_) return Status::ok;
  DDI_TRY(command(COMMAND::FLUSH.put(1), INT_STATUS::CMD_DONE.mask(), what));
  target_dirty_ = false;
  return Status::ok;
}

// One buffer of a target: address and stride multiples of the pixel size,
// stride from a row's bytes to the register's range, all rows inside one
// allocated block (so a target cannot reach another object's memory).
Status Device::check_target_buffer(const char* which, uint32_t addr, uint32_t stride, uint32_t bpp,
                                   uint32_t max_stride, const RenderTarget& t) {
  if (addr % bpp || stride % bpp || stride < t.width * bpp || stride > max_stride)
    return fail(Status::invalid_argument,
                "bind_target: %s buffer at 0x%08X stride %u for %u pixels of %u bytes (address and stride must be "
                "multiples of the pixel size, stride %u..%u)",
                which, addr, stride, t.width, bpp, t.width * bpp, max_stride);
  const uint32_t bytes = stride * (t.height - 1u) + t.width * bpp;
  if (!heap_.contains(addr, bytes))
    return fail(Status::invalid_argument, "bind_target: %s buffer of %u bytes at 0x%08X is not inside one allocated block",
                which, bytes, addr);
  return Status::ok;
}

Status Device::bind_target(const RenderTarget& t) {
  if (!link_) return fail(Status::invalid_argument, "bind_target before init");
  if (t.width < 1 || t.width > kMaxSurface || t.height < 1 || t.height > kMaxSurface)
    return fail(Status::invalid_argument, "bind_target: %ux%u, each side must be 1..%u", t.width, t.height,
                kMaxSurface);
  if (!t.has_color && !t.has_depth) return fail(Status::invalid_argument, "bind_target: neither colour nor depth buffer");
  if (t.has_color && static_cast<uint32_t>(t.color.format) >= kColorFormatCount)
    return fail(Status::invalid_argument, "bind_target: colour format %u unknown",
                static_cast<uint32_t>(t.color.format));
  if (t.has_depth && static_cast<uint32_t>(t.depth.format) >= kDepthFormatCount)
    return fail(Status::invalid_argument, "bind_target: depth format %u unknown",
                static_cast<uint32_t>(t.depth.format));
  if (t.has_color) DDI_TRY(check_target_buffer("colour", t.color.addr, t.color.stride, color_bytes(t.color.format),
                                               FB_STRIDE::BYTES.low_mask(), t));
  if (t.has_depth) DDI_TRY(check_target_buffer("depth", t.depth.addr, t.depth.stride, 4, ZB_STRIDE::BYTES.low_mask(), t));
  if (target_bound_ && same_target(t, target_)) return Status::ok;
  // The old target's pixels must be in memory before anyone (a texture
  // sampling them, read_pixels) looks; its triangles must not see the new one.
  DDI_TRY(flush_pixels("pixel-cache flush before a target switch"));

  // Compared with what the device holds (target_regs_), so a buffer that is
  // detached and attached again costs no write. A detached buffer's address
  // and stride keep their values: the device does not read them.
  const auto write_if = [&](uint32_t slot, uint32_t offset, uint32_t value) {
    if (target_regs_valid_[slot] && target_regs_[slot] == value) return Status::ok;
    target_regs_[slot] = value;
    target_regs_valid_[slot] = true;
    return reg_write(offset, value);
  };
  if (t.has_color) {
    DDI_TRY(write_if(0, FB_BASE::kOffset, FB_BASE::ADDR.put(t.color.addr)));
    DDI_TRY(write_if(1, FB_STRIDE::kOffset, FB_STRIDE::BYTES.put(t.color.stride)));
  }
  DDI_TRY(write_if(2, FB_FORMAT::kOffset,
                   FB_FORMAT::FORMAT.put(t.has_color ? t.color.format : ColorFormat::RGBA8888) |
                       FB_FORMAT::ENABLE.put(t.has_color ? 1 : 0)));
  DDI_TRY(write_if(3, FB_SIZE::kOffset, FB_SIZE::WIDTH.put(t.width) | FB_SIZE::HEIGHT.put(t.height)));
  if (t.has_depth) {
    DDI_TRY(write_if(4, ZB_BASE::kOffset, ZB_BASE::ADDR.put(t.depth.addr)));
    DDI_TRY(write_if(5, ZB_STRIDE::kOffset, ZB_STRIDE::BYTES.put(t.depth.stride)));
  }
  DDI_TRY(write_if(6, ZB_FORMAT::kOffset,
                   ZB_FORMAT::FORMAT.put(t.has_depth ? t.depth.format : DepthFormat::Z24S8) |
                       ZB_FORMAT::ENABLE.put(t.has_depth ? 1 : 0)));
  target_ = t;
  target_bound_ = true;
  return Status::ok;
}

Status Device::reserve(uint32_t words) {
  if (vb_words_ + words <= kVbWords) return Status::ok;
  return submit_vb();
}

Status Device::emit_state(bool all) {
  uint32_t changed = 0;
  for (uint32_t i = 0; i < detail::kStateWords; ++i) {
    const uint32_t w = detail::state_offset(i) / 4;
    if (all || !shadow_valid_[w] || shadow_[w] != state_words_[i]) ++changed;
  }
  stats_.state_writes_saved += detail::kStateWords - changed;
  if (changed == 0) return Status::ok;
  DDI_TRY(reserve(1 + 2 * changed));
  vb_[vb_words_++] = vb::packet(Opcode::STATE, 0, changed);
  for (uint32_t i = 0; i < detail::kStateWords; ++i) {
    const uint32_t w = detail::state_offset(i) / 4;
    if (!all && shadow_valid_[w] && shadow_[w] == state_words_[i]) continue;
    vb_[vb_words_++] = detail::state_offset(i);
    vb_[vb_words_++] = state_words_[i];
    shadow_[w] = state_words_[i];
    shadow_valid_[w] = true;
  }
  stats_.state_writes += changed;
  // Triangles after this packet must see the new state: close the open one.
  open_attrs_ = -1;
  return Status::ok;
}

Status Device::set_state(const RasterState& state) {
  if (!link_) return fail(Status::invalid_argument, "set_state before init");
  uint32_t words[detail::kStateWords];
  char why[160];
  if (!detail::pack_state(state, words, why, sizeof why))
    return fail(Status::invalid_argument, "set_state: %s", why);
  std::memcpy(state_words_, words, sizeof words);
  const detail::RecordLayout rl = detail::choose_layout(state);
  record_attrs_ = rl.attrs;
  std::memcpy(repeat_, rl.repeat, sizeof repeat_);
  return emit_state(false);
}

Status Device::draw_triangles(const Vertex* vertices, uint32_t count) {
  if (!target_bound_) return fail(Status::invalid_argument, "draw_triangles without a bound target");
  if (count % 3) return fail(Status::invalid_argument, "draw_triangles: count %u is not a multiple of 3", count);
  if (count && !vertices) return fail(Status::invalid_argument, "draw_triangles: %u vertices at nullptr", count);
  detail::RecordLayout rl;
  rl.attrs = record_attrs_;
  std::memcpy(rl.repeat, repeat_, sizeof repeat_);
  uint32_t record[3 * vb::record_words(vb::kAttrAll)];
  for (uint32_t t = 0; t < count; t += 3) {
    uint32_t saturated = 0, attrs = 0;
    if (detail::pack_triangle(vertices + t, rl, record, &attrs, &saturated) != detail::PackResult::ok) {
      ++dropped_;
      continue;
    }
    stats_.tex_coords_saturated += saturated;
    const uint32_t tri_words = 3 * vb::record_words(attrs);
    const bool open = open_attrs_ == static_cast<int32_t>(attrs);
    if (!open || vb_words_ + tri_words > kVbWords) {
      // A TRIANGLES packet never spans two VBs: open a new one here.
      DDI_TRY(reserve(1 + tri_words));
      open_packet_ = vb_words_++;
      open_attrs_ = static_cast<int32_t>(attrs);
      open_count_ = 0;
    }
    std::memcpy(vb_ + vb_words_, record, tri_words * 4);
    vb_words_ += tri_words;
    open_count_ += 3;
    vb_[open_packet_] = vb::packet(Opcode::TRIANGLES, attrs, open_count_);
    ++stats_.triangles;
    target_dirty_ = true;
  }
  return Status::ok;
}

void Device::describe_in_flight(char* buf, uint32_t bytes) const {
  std::snprintf(buf, bytes, "VB %llu (slot %u, %u bytes at 0x%08X)",
                static_cast<unsigned long long>(in_flight_.seq), in_flight_.slot, in_flight_.bytes,
                in_flight_.addr);
}

Status Device::wait_vb() {
  if (!device_busy_) return Status::ok;
  char what[96];
  describe_in_flight(what, sizeof what);
  DDI_TRY(wait_idle(what, INT_STATUS::VB_DONE.mask()));
  device_busy_ = false;
  return Status::ok;
}

Status Device::submit_vb() {
  if (vb_words_ <= 1) return Status::ok;
  const uint32_t bytes = vb_words_ * 4;
  const uint32_t addr = layout_.vb_area + vb_slot_ * kVbBytes;
  // One link call: upload into a slot the device is not reading, wait for
  // the VB in flight (the copy overlaps with its rendering), ring.
  const DeviceWait wait{INT_STATUS::VB_DONE.mask(), kDoneBits, params_.timeout_us};
  if (device_busy_) ++stats_.waits;
  DeviceState st;
  const Status s = link_->submit_vb(addr, vb_, bytes, device_busy_ ? &wait : nullptr, &st);
  if (s != Status::ok)
    return fail(s, "upload of VB %llu (%u bytes) to slot %u at 0x%08X failed: %s",
                static_cast<unsigned long long>(vb_seq_), bytes, vb_slot_, addr, link_->last_error());
  if (st.outcome != DeviceState::Outcome::idle) {
    // The VB in flight failed or hangs; this one was uploaded, not rung.
    char what[96];
    describe_in_flight(what, sizeof what);
    return judge_wait(what, st);
  }
  in_flight_ = InFlight{vb_seq_++, vb_slot_, bytes, addr};
  device_busy_ = true;
  ++stats_.vbs_submitted;
  stats_.vb_bytes += bytes;
  vb_slot_ = (vb_slot_ + 1) % params_.vb_count;
  open_vb();
  return Status::ok;
}

Status Device::device_failed(const char* what, const DeviceState& snap) {
  const ErrorCode code = STATUS::ERROR_CODE.get(snap.status);
  const char* name = to_string(code);
  switch (code) {
    case ErrorCode::VB_ADDRESS_RANGE:
    case ErrorCode::FB_ADDRESS_RANGE:
    case ErrorCode::TEX_ADDRESS_RANGE:
      fail(Status::device_error, "%s: device error %s at address 0x%08X (STATUS=0x%08X INT_STATUS=0x%X ERROR_INFO=0x%X)",
           what, name, snap.error_info, snap.status, snap.int_status, snap.error_info);
      break;
    case ErrorCode::BAD_FB_CONFIG:
    case ErrorCode::BAD_TEX_CONFIG:
    case ErrorCode::DOORBELL_WHILE_BUSY:
    case ErrorCode::NONE:
      fail(Status::device_error, "%s: device error %s (STATUS=0x%08X INT_STATUS=0x%X ERROR_INFO=0x%X)", what,
           name, snap.status, snap.int_status, snap.error_info);
      break;
    default:
      fail(Status::device_error, "%s: device error %s at VB byte %u (STATUS=0x%08X INT_STATUS=0x%X ERROR_INFO=0x%X)",
           what, name, snap.error_info, snap.status, snap.int_status, snap.error_info);
      break;
  }
  error_.status_reg = snap.status;
  error_.int_status = snap.int_status;
  error_.error_info = snap.error_info;
  // Recover so the caller can go on: clearing INT_STATUS.ERROR clears the
  // sticky STATUS.ERROR. The failed VB and the one being filled are lost, and
  // the device may hold only part of their state: resend all of it first.
  device_busy_ = false;
  const Status ack = link_->write32(bm::kEmdavidBase + INT_STATUS::kOffset, kAllInts);
  open_vb();
  for (bool& v : shadow_valid_) v = false;
  const Status resend = ack == Status::ok ? emit_state(true) : ack;
  if (resend != Status::ok) {
    // The device error stays the status; the message says recovery failed too.
    const size_t n = std::strlen(error_.message);
    std::snprintf(error_.message + n, sizeof error_.message - n, "; recovery failed: %s (%s)", to_string(resend),
                  link_->last_error());
  }
  return Status::device_error;
}

Status Device::wait_idle(const char* what, uint32_t want_int_bits) {
  ++stats_.waits;
  DeviceState st;
  const Status s = link_->wait_idle(DeviceWait{want_int_bits, kDoneBits, params_.timeout_us}, &st);
  if (s != Status::ok) return fail(s, "%s: waiting for the device failed: %s", what, link_->last_error());
  return judge_wait(what, st);
}

// Idle means everything rung so far is done (the link consumed all done
// bits); an error or a timeout is reported with the registers it found.
Status Device::judge_wait(const char* what, const DeviceState& st) {
  switch (st.outcome) {
    case DeviceState::Outcome::idle: return Status::ok;
    case DeviceState::Outcome::device_error: return device_failed(what, st);
    case DeviceState::Outcome::timeout: break;
  }
  char flags[48];
  status_flags(st.status, flags, sizeof flags);
  fail(Status::timeout, "%s not done after %u us: STATUS=0x%08X (%s) INT_STATUS=0x%X ERROR_INFO=0x%X", what,
       params_.timeout_us, st.status, flags, st.int_status, st.error_info);
  error_.status_reg = st.status;
  error_.int_status = st.int_status;
  error_.error_info = st.error_info;
  return Status::timeout;
}

Status Device::finish() {
  if (!link_) return fail(Status::invalid_argument, "finish before init");
  DDI_TRY(submit_vb());
  return wait_vb();
}

Status Device::command(uint32_t bits, uint32_t want_int_bits, const char* what) {
  DDI_TRY(reg_write(COMMAND::kOffset, bits));
  return wait_idle(what, want_int_bits);
}

Status Device::clear(uint32_t bits, uint32_t rgba, float depth, uint8_t stencil) {
  if (!target_bound_) return fail(Status::invalid_argument, "clear without a bound target");
  if (bits & ~(kClearColor | kClearDepth | kClearStencil))
    return fail(Status::invalid_argument, "clear: unknown bits 0x%X", bits);
  if ((bits & kClearDepth) && !(depth >= 0.0f && depth <= 1.0f))
    return fail(Status::invalid_argument, "clear: depth %g outside [0, 1]", static_cast<double>(depth));
  DDI_TRY(finish());
  uint32_t cmd = 0;
  // Like GL, clearing a buffer the target does not have does nothing.
  if ((bits & kClearColor) && target_.has_color) {
    DDI_TRY(reg_write(CLEAR_COLOR::kOffset, CLEAR_COLOR::RGBA.put(rgba)));
    cmd |= COMMAND::CLEAR_COLOR.put(1);
  }
  if ((bits & kClearDepth) && target_.has_depth) {
    DDI_TRY(reg_write(CLEAR_DEPTH::kOffset, CLEAR_DEPTH::Z.put(detail::unorm32(depth))));
    cmd |= COMMAND::CLEAR_DEPTH.put(1);
  }
  if ((bits & kClearStencil) && target_.has_depth && target_.depth.format == DepthFormat::Z24S8) {
    DDI_TRY(reg_write(CLEAR_STENCIL::kOffset, CLEAR_STENCIL::S.put(stencil)));
    cmd |= COMMAND::CLEAR_STENCIL.put(1);
  }
  if (!cmd) return Status::ok;
  target_dirty_ = true;
  return command(cmd, INT_STATUS::CMD_DONE.mask(), "clear");
}

Status Device::swap(Surface* surface) {
  if (!link_) return fail(Status::invalid_argument, "swap before init");
  if (!surface || !surface->allocated) return fail(Status::invalid_argument, "swap of a surface without buffers");
  DDI_TRY(finish());
  char what[48];
  std::snprintf(what, sizeof what, "frame end %llu", static_cast<unsigned long long>(stats_.frames));
  DDI_TRY(command(COMMAND::FRAME_END.put(1), INT_STATUS::FRAME_DONE.mask(), what));
  target_dirty_ = false;  // FRAME_END flushes the pixel caches
  ++stats_.frames;
  if (surface->config.buffers < 2) return Status::ok;
  const bool bound = target_bound_ && same_target(target_, surface->back_target());
  surface->back ^= 1u;
  return bound ? bind_target(surface->back_target()) : Status::ok;
}

Status Device::end_frame() { return swap(&default_); }

Status Device::read_pixels(uint32_t x, uint32_t y, uint32_t w, uint32_t h, uint32_t* rgba, bool back) {
  if (back) {
    if (!target_bound_ || !target_.has_color)
      return fail(Status::invalid_argument, "read_pixels: the bound target has no colour buffer");
    // The colour cache may still hold lines of the target; a read that
    // read_buffer refuses costs no flush.
    const bool inside = x <= target_.width && w <= target_.width - x && y <= target_.height && h <= target_.height - y;
    if (inside && w && h && rgba) DDI_TRY(flush_pixels("pixel-cache flush"));
    return read_buffer(target_.color, target_.width, target_.height, x, y, w, h, rgba);
  }
  if (!default_.allocated) return fail(Status::invalid_argument, "read_pixels: no default surface");
  return read_buffer(default_.front(), default_.config.width, default_.config.height, x, y, w, h, rgba);
}

Status Device::read_buffer(const ColorBuffer& buf, uint32_t width, uint32_t height, uint32_t x, uint32_t y,
                           uint32_t w, uint32_t h, uint32_t* rgba) {
  if (!link_) return fail(Status::invalid_argument, "read_pixels before init");
  if (x > width || w > width - x || y > height || h > height - y)
    return fail(Status::invalid_argument, "read_pixels: %ux%u at (%u, %u) exceeds the %ux%u buffer", w, h, x, y,
                width, height);
  if (w == 0 || h == 0) return Status::ok;
  if (!rgba) return fail(Status::invalid_argument, "read_pixels: nullptr destination");
  if (static_cast<uint32_t>(buf.format) >= kColorFormatCount)
    return fail(Status::invalid_argument, "read_pixels: colour format %u unknown", static_cast<uint32_t>(buf.format));
  const uint32_t bpp = color_bytes(buf.format);
  const uint32_t row_bytes = w * bpp;
  // Rows go several to a burst, the stride's gap read along, unless the gap
  // is most of what would be read (a narrow column of a wide buffer).
  const uint32_t fit = static_cast<uint32_t>(sizeof stage_) / buf.stride;
  const uint32_t rows_per_burst = buf.stride - row_bytes <= row_bytes && fit > 1 ? fit : 1;
  for (uint32_t r = 0; r < h;) {
    const uint32_t rows = h - r < rows_per_burst ? h - r : rows_per_burst;
    const uint32_t addr = buf.addr + (y + r) * buf.stride + x * bpp;
    const uint32_t bytes = (rows - 1) * buf.stride + row_bytes;
    const Status s = link_->burst_read(addr, stage_, bytes);
    if (s != Status::ok)
      return fail(s, "read_pixels: burst read of rows %u..%u (%u bytes at 0x%08X) failed: %s", y + r,
                  y + r + rows - 1, bytes, addr, link_->last_error());
    for (uint32_t i = 0; i < rows; ++i) {
      const auto* px = reinterpret_cast<const uint8_t*>(stage_) + i * buf.stride;
      uint32_t* out = rgba + static_cast<size_t>(r + i) * w;
      if (bpp == 2) {
        for (uint32_t c = 0; c < w; ++c)
          out[c] = pixel16_to_rgba8888(buf.format, static_cast<uint32_t>(px[2 * c] | (px[2 * c + 1] << 8)));
      } else {
        // Graphics memory is little-endian with R in the low byte, as is rgba.
        std::memcpy(out, px, row_bytes);
      }
    }
    r += rows;
  }
  return Status::ok;
}

Status Device::texture_alloc(uint32_t bytes, uint32_t* addr) {
  if (!link_) return fail(Status::invalid_argument, "texture_alloc before init");
  if (!addr) return fail(Status::invalid_argument, "texture_alloc: nullptr result");
  switch (heap_.alloc(bytes, addr)) {
    case TextureHeap::Result::ok: return Status::ok;
    case TextureHeap::Result::no_record:
      return fail(Status::out_of_memory, "texture_alloc %u bytes: all %u heap block records in use",
                  bytes, heap_.max_blocks());
    case TextureHeap::Result::no_space: break;
  }
  if (bytes == 0) return fail(Status::invalid_argument, "texture_alloc: 0 bytes");
  return fail(Status::out_of_memory,
              "texture_alloc %u bytes: graphics-memory heap has %u bytes free, largest block %u, heap %u bytes",
              bytes, heap_.free_bytes(), heap_.largest_free(), heap_.end() - heap_.base());
}

bool Device::is_surface_buffer(uint32_t addr) const {
  return default_.allocated && (addr == default_.color[0] || addr == default_.color[1] ||
                                (default_.config.depth && addr == default_.depth));
}

void Device::texture_free(uint32_t addr) {
  if (is_surface_buffer(addr) || !heap_.free(addr))
    fail(Status::invalid_argument, "texture_free: 0x%08X is not the address of an allocated texture", addr);
}

Status Device::texture_upload(uint32_t addr, const void* data, uint32_t bytes) {
  if (!link_) return fail(Status::invalid_argument, "texture_upload before init");
  if (bytes == 0) return Status::ok;
  if (!data || !heap_.contains(addr, bytes))
    return fail(Status::invalid_argument, "texture_upload: %u bytes at 0x%08X are not inside one allocated block",
                bytes, addr);
  // Triangles already queued may sample the old texels: render them first,
  // then invalidate the texture cache so the new texels are fetched.
  DDI_TRY(finish());
  // Dirty lines of the bound target would overwrite the new texels when
  // written back: flush them first if the upload lands in its buffers.
  if (overlaps_target(addr, bytes)) DDI_TRY(flush_pixels("pixel-cache flush before a texture upload"));
  const Status s = link_->burst_write(addr, data, bytes);
  if (s != Status::ok)
    return fail(s, "texture_upload: burst write of %u bytes at 0x%08X failed: %s", bytes, addr,
                link_->last_error());
  DDI_TRY(command(COMMAND::FLUSH.put(1), INT_STATUS::CMD_DONE.mask(), "texture-cache flush"));
  target_dirty_ = false;  // FLUSH wrote the colour and depth caches back too
  return Status::ok;
}

Status Device::texture_download(uint32_t addr, void* dst, uint32_t bytes) {
  if (!link_) return fail(Status::invalid_argument, "texture_download before init");
  if (bytes == 0) return Status::ok;
  if (!dst || !heap_.contains(addr, bytes))
    return fail(Status::invalid_argument, "texture_download: %u bytes at 0x%08X are not inside one allocated block",
                bytes, addr);
  DDI_TRY(flush_pixels("pixel-cache flush before a texture download"));
  const Status s = link_->burst_read(addr, dst, bytes);
  if (s != Status::ok)
    return fail(s, "texture_download: burst read of %u bytes at 0x%08X failed: %s", bytes, addr,
                link_->last_error());
  return Status::ok;
}

Status Device::read_counters(DeviceCounters* out) {
  if (!link_) return fail(Status::invalid_argument, "read_counters before init");
  // Low word, then high word, of each: one read_multi.
  uint32_t addrs[2 * kCounterCount], words[2 * kCounterCount];
  for (uint32_t c = 0; c < kCounterCount; ++c) {
    addrs[2 * c] = bm::kEmdavidBase + counter_offset_lo(static_cast<Counter>(c));
    addrs[2 * c + 1] = addrs[2 * c] + 4;
  }
  if (const Status s = link_->read_multi(addrs, 2 * kCounterCount, words); s != Status::ok)
    return fail(s, "reading the %u performance counters failed: %s", kCounterCount, link_->last_error());
  for (uint32_t c = 0; c < kCounterCount; ++c)
    out->value[c] = (static_cast<uint64_t>(words[2 * c + 1]) << 32) | words[2 * c];
  return Status::ok;
}

Status Device::reset_counters() {
  if (!link_) return fail(Status::invalid_argument, "reset_counters before init");
  return reg_write(PERF_CTRL::kOffset, PERF_CTRL::CLEAR.put(1));
}

}  // namespace ddi
