// Parses a VB the driver wrote, using only hw_regs/vb_packet.h and the
// generated fields (an independent reading of the format, not the driver's
// encoder), so tests can compare what the device would see with what the
// driver was given.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hw_regs/vb_packet.h"

namespace fake {

struct StateWrite {
  uint32_t offset, value;
};
struct TrianglePacket {
  uint32_t attrs;
  uint32_t vertices;
  std::vector<uint32_t> words;  // vertices * record_words(attrs)
};
struct ParsedVb {
  std::string error;  // empty when the VB is well formed
  size_t words = 0;   // VB_LEN / 4
  std::vector<StateWrite> state;
  std::vector<TrianglePacket> triangles;
  std::vector<int> order;  // 0 = state packet, 1 = triangles packet
};

inline ParsedVb parse_vb(const std::vector<uint32_t>& w) {
  namespace em = hw::emdavid;
  namespace vb = em::vb;
  ParsedVb p;
  p.words = w.size();
  if (w.empty() || w[0] != vb::vb_header()) {
    p.error = "bad VB header";
    return p;
  }
  size_t i = 1;
  while (i < w.size()) {
    const uint32_t h = w[i++];
    const em::Opcode op = em::PKT_HEADER::OPCODE.get(h);
    const uint32_t count = em::PKT_HEADER::COUNT.get(h);
    if (op == em::Opcode::STATE) {
      if (i + 2 * count > w.size()) return p.error = "STATE packet runs past VB_LEN", p;
      for (uint32_t k = 0; k < count; ++k, i += 2) p.state.push_back({w[i], w[i + 1]});
      p.order.push_back(0);
    } else if (op == em::Opcode::TRIANGLES) {
      const uint32_t attrs = em::PKT_HEADER::ATTRS.get(h);
      const size_t n = size_t{count} * vb::record_words(attrs);
      if (count % 3) return p.error = "TRIANGLES count not a multiple of 3", p;
      if (i + n > w.size()) return p.error = "TRIANGLES packet runs past VB_LEN", p;
      p.triangles.push_back({attrs, count, std::vector<uint32_t>(w.begin() + i, w.begin() + i + n)});
      p.order.push_back(1);
      i += n;
    } else if (op == em::Opcode::END) {
      break;
    } else if (op != em::Opcode::NOP) {
      return p.error = "unknown opcode", p;
    }
  }
  return p;
}

}  // namespace fake
