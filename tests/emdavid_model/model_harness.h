// A Model on a graphics-memory buffer with guard bytes on both sides, plus
// the small VB encoder the model tests build their vertex buffers with (from
// the hw_regs helpers only; the driver's encoder is tested separately).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "emdavid_model/model.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/vb_packet.h"

namespace emdavid::test {

namespace e = hw::emdavid;

// A vertex in float form; the encoder turns it into the record words.
struct V {
  double x = 0, y = 0;   // GL window coordinates, pixels
  double z = 0;          // 0..1
  uint32_t color = 0xFFFFFFFFu;
  double q = 1.0;        // 1/w, 0..1
  double fog = 1.0;      // 0..1
  double s0 = 0, t0 = 0, s1 = 0, t1 = 0;  // texture coordinates (not yet times q)
  double r0 = 0, q0 = 1;                  // unit 0's R0 and Q0 words (not yet times q)
};

inline uint32_t fix16(double v) { return static_cast<uint32_t>(static_cast<int32_t>(std::llround(v * 65536.0))); }

inline void encode_vertex(std::vector<uint32_t>& w, uint32_t attrs, const V& v) {
  w.push_back(fix16(v.x));
  w.push_back(fix16(v.y));
  w.push_back(static_cast<uint32_t>(std::clamp(std::round(v.z * 4294967295.0), 0.0, 4294967295.0)));
  if (attrs & e::vb::kAttrQ) w.push_back(static_cast<uint32_t>(std::llround(v.q * 2147483648.0)));
  if (attrs & e::vb::kAttrColor) w.push_back(v.color);
  if (attrs & e::vb::kAttrFog) w.push_back(static_cast<uint32_t>(std::llround(v.fog * 65535.0)));
  if (attrs & e::vb::kAttrTex0) {
    w.push_back(fix16(v.s0 * v.q));
    w.push_back(fix16(v.t0 * v.q));
    if (attrs & e::vb::kAttrR0) w.push_back(fix16(v.r0 * v.q));
    if (attrs & e::vb::kAttrQ0) w.push_back(fix16(v.q0 * v.q));
  }
  if (attrs & e::vb::kAttrTex1) {
    w.push_back(fix16(v.s1 * v.q));
    w.push_back(fix16(v.t1 * v.q));
  }
}

inline constexpr uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return r | g << 8 | b << 16 | a << 24;
}

class Harness {
 public:
  static constexpr uint32_t kGuard = 4096;
  static constexpr uint8_t kGuardByte = 0xA5;

  explicit Harness(uint32_t gmem_bytes = 2u << 20, const Params& params = {})
      : bytes_(gmem_bytes), mem_(gmem_bytes + 2 * kGuard, kGuardByte) {
    std::memset(gmem(), 0, bytes_);
    model_ = std::make_unique<Model>(gmem(), bytes_, params);
  }

  Model& model() { return *model_; }
  uint8_t* gmem() { return mem_.data() + kGuard; }
  uint32_t gmem_bytes() const { return bytes_; }
  bool guards_intact() const {
    for (uint32_t i = 0; i < kGuard; ++i)
      if (mem_[i] != kGuardByte || mem_[kGuard + bytes_ + i] != kGuardByte) return false;
    return true;
  }

  void w(uint32_t off, uint32_t v) { model_->write32(off, v); }
  uint32_t r(uint32_t off) { return model_->read32(off); }
  uint64_t counter(e::Counter c) {
    const uint32_t lo = r(e::counter_offset_lo(c));
    return uint64_t{r(e::counter_offset_lo(c) + 4)} << 32 | lo;
  }
  e::ErrorCode error_code() { return e::STATUS::ERROR_CODE.get(r(e::STATUS::kOffset)); }

  // Colour buffer at 0, depth buffer after it, VBs in the last 4 KiB.
  void target(uint32_t width, uint32_t height, e::ColorFormat fmt = e::ColorFormat::RGBA8888, bool depth = false,
              e::DepthFormat zf = e::DepthFormat::Z32, bool color = true) {
    width_ = width;
    height_ = height;
    bpp_ = fmt == e::ColorFormat::RGBA8888 ? 4 : 2;
    w(e::FB_BASE::kOffset, 0);
    w(e::FB_STRIDE::kOffset, width * bpp_);
    w(e::FB_FORMAT::kOffset, e::FB_FORMAT::FORMAT.put(fmt) | e::FB_FORMAT::ENABLE.put(color ? 1 : 0));
    w(e::FB_SIZE::kOffset, e::FB_SIZE::WIDTH.put(width) | e::FB_SIZE::HEIGHT.put(height));
    zb_ = (width * bpp_ * height + 15) & ~15u;
    w(e::ZB_BASE::kOffset, zb_);
    w(e::ZB_STRIDE::kOffset, width * 4);
    w(e::ZB_FORMAT::kOffset, e::ZB_FORMAT::FORMAT.put(zf) | e::ZB_FORMAT::ENABLE.put(depth ? 1 : 0));
  }
  uint32_t depth_base() const { return zb_; }
  // First free byte after the depth buffer (for textures).
  uint32_t free_base() const { return (zb_ + width_ * 4 * height_ + 15) & ~15u; }

  uint32_t pixel(uint32_t x, uint32_t y) {
    uint32_t v = 0;
    std::memcpy(&v, gmem() + (y * width_ + x) * bpp_, bpp_);
    return v;
  }
  void set_pixel(uint32_t x, uint32_t y, uint32_t v) { std::memcpy(gmem() + (y * width_ + x) * bpp_, &v, bpp_); }
  uint32_t zword(uint32_t x, uint32_t y) {
    uint32_t v;
    std::memcpy(&v, gmem() + zb_ + (y * width_ + x) * 4, 4);
    return v;
  }
  void set_zword(uint32_t x, uint32_t y, uint32_t v) { std::memcpy(gmem() + zb_ + (y * width_ + x) * 4, &v, 4); }

  // Puts raw VB words at the VB area and rings the doorbell.
  void kick(const std::vector<uint32_t>& words, uint32_t len_bytes = 0) {
    const uint32_t at = bytes_ - e::vb::kMaxBytes;
    std::memcpy(gmem() + at, words.data(), std::min<size_t>(words.size() * 4, e::vb::kMaxBytes));
    w(e::VB_ADDR::kOffset, at);
    w(e::VB_LEN::kOffset, len_bytes ? len_bytes : static_cast<uint32_t>(words.size() * 4));
    w(e::DOORBELL::kOffset, 1);
  }

  // Register writes as one STATE packet.
  void state(const std::vector<std::pair<uint32_t, uint32_t>>& regs) {
    std::vector<uint32_t> vb{e::vb::vb_header(), e::vb::packet(e::Opcode::STATE, 0, static_cast<uint32_t>(regs.size()))};
    for (auto [o, v] : regs) vb.push_back(o), vb.push_back(v);
    kick(vb);
  }

  // Triangles (3 vertices each), split over as many VBs as they need.
  void draw(uint32_t attrs, const std::vector<V>& verts) {
    const uint32_t rec = e::vb::record_words(attrs);
    const uint32_t per_vb = ((e::vb::kMaxWords - 2) / (3 * rec)) * 3;
    for (size_t first = 0; first < verts.size(); first += per_vb) {
      const size_t n = std::min<size_t>(per_vb, verts.size() - first);
      std::vector<uint32_t> vb{e::vb::vb_header(), e::vb::packet(e::Opcode::TRIANGLES, attrs, static_cast<uint32_t>(n))};
      for (size_t i = 0; i < n; ++i) encode_vertex(vb, attrs, verts[first + i]);
      kick(vb);
    }
  }

  void command(uint32_t bits) { w(e::COMMAND::kOffset, bits); }

 private:
  uint32_t bytes_;
  std::vector<uint8_t> mem_;
  std::unique_ptr<Model> model_;
  uint32_t width_ = 0, height_ = 0, bpp_ = 4, zb_ = 0;
};

}  // namespace emdavid::test
