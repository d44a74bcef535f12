// The one vertex-buffer decoder: the command processor, the driver's
// round-trip test, the fuzz target and trace printers all walk a VB through
// decode_vb, so they cannot disagree on what a VB means. It checks everything
// that the VB alone decides (header, opcodes, packet lengths, register
// writability, vertex counts) and hands each packet to a visitor; what the
// packets do is the visitor's business. Header-only so that users outside the
// model (ddi tests) need no link dependency.
#pragma once

#include <cstdint>

#include "hw_regs/emdavid_regs.h"
#include "hw_regs/emdavid_regs_table.h"
#include "hw_regs/vb_packet.h"

namespace emdavid {

using hw::emdavid::ErrorCode;

struct VbResult {
  ErrorCode code = ErrorCode::NONE;
  uint32_t info = 0;  // byte offset in the VB of the offending word, or an address
  constexpr bool ok() const { return code == ErrorCode::NONE; }
};

// True when a STATE packet may write the register at `offset`.
constexpr bool vb_writable(uint32_t offset) {
  for (const auto& r : hw::emdavid::kRegisters)
    if (r.offset == offset) return r.vb_writable;
  return false;
}

// Visitor requirements (every callback gets the byte offset of its packet
// header; a returned error stops decoding and is passed up unchanged):
//   VbResult state(uint32_t byte_offset, uint32_t reg_offset, uint32_t value);
//   VbResult triangles(uint32_t byte_offset, uint32_t attrs, const uint32_t* records,
//                      uint32_t vertices);   // records: vertices * record_words(attrs)
//   void nop(uint32_t byte_offset);
//   void end(uint32_t byte_offset);
// `nwords` includes the VB header word. Decoding stops at an END packet or
// after the last word.
template <typename Visitor>
VbResult decode_vb(const uint32_t* words, uint32_t nwords, Visitor& visitor) {
  namespace hw_e = hw::emdavid;
  if (nwords == 0 || nwords > hw_e::vb::kMaxWords) return {ErrorCode::BAD_LENGTH, nwords * 4u};
  if (hw_e::VB_HEADER::MAGIC.get(words[0]) != hw_e::vb::kMagic ||
      hw_e::VB_HEADER::VERSION.get(words[0]) != hw_e::vb::kVersion ||
      hw_e::VB_HEADER::FLAGS.get(words[0]) != 0)
    return {ErrorCode::BAD_MAGIC, 0};
  constexpr uint32_t kDefinedPkt =
      hw_e::PKT_HEADER::OPCODE.mask() | hw_e::PKT_HEADER::ATTRS.mask() | hw_e::PKT_HEADER::COUNT.mask();
  uint32_t i = 1;
  while (i < nwords) {
    const uint32_t hdr = words[i];
    const uint32_t at = i * 4u;
    const uint32_t op = static_cast<uint32_t>(hw_e::PKT_HEADER::OPCODE.get(hdr));
    const uint32_t attrs = hw_e::PKT_HEADER::ATTRS.get(hdr);
    const uint32_t count = hw_e::PKT_HEADER::COUNT.get(hdr);
    // Undefined header bits or attribute bits are a malformed packet, not
    // something to guess around.
    if (op >= hw_e::kOpcodeCount || (hdr & ~kDefinedPkt) != 0 || !hw_e::vb::attrs_consistent(attrs))
      return {ErrorCode::BAD_OPCODE, at};
    const uint32_t left = nwords - i - 1;
    switch (static_cast<hw_e::Opcode>(op)) {
      case hw_e::Opcode::NOP:
        visitor.nop(at);
        i += 1;
        break;
      case hw_e::Opcode::END:
        visitor.end(at);
        return {};
      case hw_e::Opcode::STATE: {
        if (2u * count > left) return {ErrorCode::TRUNCATED_PACKET, at};
        for (uint32_t k = 0; k < count; ++k) {
          const uint32_t reg = words[i + 1 + 2 * k];
          if (!vb_writable(reg)) return {ErrorCode::BAD_REGISTER, (i + 1 + 2 * k) * 4u};
          const VbResult r = visitor.state(at, reg, words[i + 2 + 2 * k]);
          if (!r.ok()) return r;
        }
        i += 1 + 2 * count;
        break;
      }
      case hw_e::Opcode::TRIANGLES: {
        if (count % 3 != 0) return {ErrorCode::BAD_VERTEX_COUNT, at};
        const uint32_t n = count * hw_e::vb::record_words(attrs);
        if (n > left) return {ErrorCode::TRUNCATED_PACKET, at};
        const VbResult r = visitor.triangles(at, attrs, words + i + 1, count);
        if (!r.ok()) return r;
        i += 1 + n;
        break;
      }
    }
  }
  return {};
}

}  // namespace emdavid
