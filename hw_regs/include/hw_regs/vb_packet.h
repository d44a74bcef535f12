// Vertex-buffer packet layout shared by the driver's encoder, the device's
// command processor and the trace printers. The words themselves (VB_HEADER,
// PKT_HEADER, VERTEX_ATTR) are described in emdavid.toml; this file adds the
// arithmetic that follows from that description and nothing else.
//
// A VB is: VB_HEADER word, then packets until VB_LEN bytes or an END packet.
//   STATE      PKT_HEADER{OPCODE=STATE, COUNT=n}, then n (register offset, value) pairs
//   TRIANGLES  PKT_HEADER{OPCODE=TRIANGLES, ATTRS=a, COUNT=n}, n % 3 == 0,
//              then n records of record_words(a) words each
//   NOP        PKT_HEADER{OPCODE=NOP} alone
//   END        PKT_HEADER{OPCODE=END}
#pragma once

#include <cstdint>

#include "hw_regs/emdavid_regs.h"

namespace hw::emdavid::vb {

inline constexpr uint32_t kMaxBytes = 4096;
inline constexpr uint32_t kMaxWords = kMaxBytes / 4;
inline constexpr uint32_t kMagic = VB_HEADER::MAGIC.get(VB_HEADER::kReset);
inline constexpr uint32_t kVersion = VB_HEADER::VERSION.get(VB_HEADER::kReset);

// Attribute bits of a TRIANGLES packet (VERTEX_ATTR field positions).
inline constexpr uint32_t kAttrQ = VERTEX_ATTR::Q.mask();
inline constexpr uint32_t kAttrColor = VERTEX_ATTR::COLOR.mask();
inline constexpr uint32_t kAttrFog = VERTEX_ATTR::FOG.mask();
inline constexpr uint32_t kAttrTex0 = VERTEX_ATTR::TEX0.mask();
inline constexpr uint32_t kAttrTex1 = VERTEX_ATTR::TEX1.mask();
inline constexpr uint32_t kAttrR0 = VERTEX_ATTR::R0.mask();
inline constexpr uint32_t kAttrQ0 = VERTEX_ATTR::Q0.mask();
inline constexpr uint32_t kAttrR1 = VERTEX_ATTR::R1.mask();
inline constexpr uint32_t kAttrQ1 = VERTEX_ATTR::Q1.mask();
inline constexpr uint32_t kAttrAll =
    kAttrQ | kAttrColor | kAttrFog | kAttrTex0 | kAttrTex1 | kAttrR0 | kAttrQ0 | kAttrR1 | kAttrQ1;

// Per-unit attribute bits, indexed by unit.
inline constexpr uint32_t kAttrTex[2] = {kAttrTex0, kAttrTex1};
inline constexpr uint32_t kAttrR[2] = {kAttrR0, kAttrR1};
inline constexpr uint32_t kAttrUnitQ[2] = {kAttrQ0, kAttrQ1};

// Words of one vertex record: X, Y, Z always; then each attribute present.
// R and Q words of a unit are carried only with its S, T words.
constexpr uint32_t record_words(uint32_t attrs) {
  uint32_t n = 3u + ((attrs & kAttrQ) ? 1u : 0u) + ((attrs & kAttrColor) ? 1u : 0u) +
               ((attrs & kAttrFog) ? 1u : 0u);
  for (uint32_t u = 0; u < 2; ++u)
    if (attrs & kAttrTex[u]) n += 2u + ((attrs & kAttrR[u]) ? 1u : 0u) + ((attrs & kAttrUnitQ[u]) ? 1u : 0u);
  return n;
}

// R or Q words of a unit whose S, T are absent: a malformed packet.
constexpr bool attrs_consistent(uint32_t attrs) {
  for (uint32_t u = 0; u < 2; ++u)
    if (!(attrs & kAttrTex[u]) && (attrs & (kAttrR[u] | kAttrUnitQ[u]))) return false;
  return (attrs & ~kAttrAll) == 0;
}

constexpr uint32_t vb_header() {
  return VB_HEADER::MAGIC.put(kMagic) | VB_HEADER::VERSION.put(kVersion);
}

constexpr uint32_t packet(Opcode op, uint32_t attrs, uint32_t count) {
  return PKT_HEADER::OPCODE.put(op) | PKT_HEADER::ATTRS.put(attrs) | PKT_HEADER::COUNT.put(count);
}

// Fixed-point encodings of the record words.
inline constexpr uint32_t kXYFracBits = 16;  // s15.16 window coordinates
inline constexpr uint32_t kTexFracBits = 16; // s15.16 texture coordinate * Q
inline constexpr uint32_t kQOne = 0x80000000u;  // u1.31
inline constexpr uint32_t kFogOne = 0xFFFFu;    // unorm16: 0xFFFF = 1.0 = no fog

}  // namespace hw::emdavid::vb
