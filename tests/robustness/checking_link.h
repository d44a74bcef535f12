// A ddi::Link that sits between the driver and the in-process board and checks
// everything the driver sends: every register write against the bits its
// register defines, and at each doorbell the whole VB (read back from
// graphics memory, walked with the device's own decoder emdavid::decode_vb)
// record by record: X/Y inside the window the test allows (the viewport after
// clipping, never more than the s15.16 range), Z inside the depth range, Q in
// (0, 1], the fog word's unused half zero, every STATE value inside its
// register's defined bits. A stiff scene can then prove "no NaN or wild value
// in any register write", not just "no crash".
//
// Host test code: violations are collected as text for the test to print.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "ddi/link.h"
#include "emdavid_model/vb_decoder.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/emdavid_regs_table.h"

namespace robust {

namespace em = hw::emdavid;

// What a vertex record may hold, in GL window coordinates.
struct RecordLimits {
  double x0 = -32768, y0 = -32768, x1 = 32768, y1 = 32768;
  double z0 = 0, z1 = 1;
};

struct CheckCounts {
  uint64_t vbs = 0, vertices = 0, state_writes = 0, register_writes = 0;
};

class CheckingLink final : public ddi::Link {
 public:
  explicit CheckingLink(ddi::Link& inner) : inner_(inner) {}

  // X/Y/Z bounds for the records that follow (a test sets them from its
  // viewport and depth range, plus its tolerance).
  void set_limits(const RecordLimits& l) { limits_ = l; }
  const std::vector<std::string>& violations() const { return violations_; }
  const CheckCounts& counts() const { return counts_; }

  ddi::Status read32(uint32_t addr, uint32_t* value) override { return inner_.read32(addr, value); }
  ddi::Status write32(uint32_t addr, uint32_t value) override {
    if (addr >= kBase && addr < kBase + em::kWindowBytes) on_register_write(addr - kBase, value);
    return inner_.write32(addr, value);
  }
  ddi::Status burst_write(uint32_t addr, const void* src, uint32_t bytes) override {
    return inner_.burst_write(addr, src, bytes);
  }
  ddi::Status burst_read(uint32_t addr, void* dst, uint32_t bytes) override {
    return inner_.burst_read(addr, dst, bytes);
  }
  ddi::Status wait_irq(uint32_t timeout_us, bool* asserted) override { return inner_.wait_irq(timeout_us, asserted); }
  const char* last_error() const override { return inner_.last_error(); }
  const char* name() const override { return "checking"; }

 private:
  static constexpr uint32_t kBase = hw::board::map::kEmdavidBase;

  void fail(const std::string& what) {
    if (violations_.size() < 32) violations_.push_back(what);  // the first ones tell the story
  }
  static std::string hex(uint32_t v) {
    char buf[12];
    std::snprintf(buf, sizeof buf, "0x%08x", v);
    return buf;
  }

  static const hw::RegInfo* reg(uint32_t offset) {
    for (const hw::RegInfo& r : em::kRegisters)
      if (r.offset == offset) return &r;
    return nullptr;
  }

  void check_value(uint32_t offset, uint32_t value, const char* how) {
    const hw::RegInfo* r = reg(offset);
    if (!r) return fail(std::string(how) + " write to unknown register offset " + hex(offset));
    if (r->access == hw::Access::RO) return fail(std::string(how) + " write to read-only " + r->name);
    if (value & ~r->defined_bits)
      fail(std::string(how) + " " + r->name + " = " + hex(value) + " sets undefined bits " +
           hex(value & ~r->defined_bits));
  }

  void on_register_write(uint32_t offset, uint32_t value) {
    ++counts_.register_writes;
    check_value(offset, value, "register");
    if (offset == em::VB_ADDR::kOffset) vb_addr_ = value;
    if (offset == em::VB_LEN::kOffset) vb_len_ = value;
    if (offset == em::DOORBELL::kOffset && em::DOORBELL::KICK.get(value)) check_vb();
  }

  void check_vb() {
    ++counts_.vbs;
    if (vb_len_ == 0 || vb_len_ % 4 || vb_len_ > em::vb::kMaxBytes)
      return fail("doorbell with VB_LEN " + hex(vb_len_));
    uint32_t words[em::vb::kMaxWords];
    if (inner_.burst_read(vb_addr_, words, vb_len_) != ddi::Status::ok)
      return fail("VB at " + hex(vb_addr_) + " cannot be read back");
    const emdavid::VbResult r = emdavid::decode_vb(words, vb_len_ / 4, *this);
    if (!r.ok()) fail("VB does not decode: error " + std::to_string(static_cast<uint32_t>(r.code)) + " at byte " +
                      std::to_string(r.info));
  }

 public:  // the decode_vb visitor
  emdavid::VbResult state(uint32_t, uint32_t reg_offset, uint32_t value) {
    ++counts_.state_writes;
    check_value(reg_offset, value, "STATE");
    return {};
  }
  emdavid::VbResult triangles(uint32_t at, uint32_t attrs, const uint32_t* rec, uint32_t vertices) {
    const uint32_t n = em::vb::record_words(attrs);
    for (uint32_t v = 0; v < vertices; ++v, rec += n) {
      ++counts_.vertices;
      const double x = static_cast<int32_t>(rec[0]) / 65536.0, y = static_cast<int32_t>(rec[1]) / 65536.0;
      const double z = rec[2] / 4294967295.0;
      if (x < limits_.x0 || x > limits_.x1 || y < limits_.y0 || y > limits_.y1)
        fail("vertex (" + std::to_string(x) + ", " + std::to_string(y) + ") outside the window (packet at " +
             std::to_string(at) + ")");
      if (z < limits_.z0 || z > limits_.z1) fail("vertex Z " + std::to_string(z) + " outside the depth range");
      uint32_t w = 3;
      if (attrs & em::vb::kAttrQ) {
        const uint32_t q = rec[w++];
        if (q == 0 || q > em::vb::kQOne) fail("Q " + hex(q) + " outside (0, 1]");
      }
      if (attrs & em::vb::kAttrColor) ++w;
      if (attrs & em::vb::kAttrFog) {
        const uint32_t f = rec[w++];
        if (f > em::vb::kFogOne) fail("FOG word " + hex(f) + " has bits above unorm16");
      }
    }
    return {};
  }
  void nop(uint32_t) {}
  void end(uint32_t) {}

 private:
  ddi::Link& inner_;
  RecordLimits limits_{};
  uint32_t vb_addr_ = 0, vb_len_ = 0;
  CheckCounts counts_{};
  std::vector<std::string> violations_;
};

}  // namespace robust
