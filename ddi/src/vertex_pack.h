// Post-T&L float vertices -> vertex records in the hardware's fixed-point
// layout (VERTEX_ATTR in emdavid.toml, encodings in hw_regs/vb_packet.h).
// One triangle at a time, because Q is normalised per triangle and repeated
// texture coordinates are shifted per triangle.
#pragma once

#include <cstdint>

#include "ddi/device.h"

namespace ddi::detail {

// Which words a record carries and how texture coordinates may be reduced;
// chosen once per state change.
struct RecordLayout {
  uint32_t attrs = 0;
  uint32_t words = 3;
  bool repeat[kTexUnits][2] = {};  // wrap mode REPEAT per unit and axis (s, t)
};

RecordLayout choose_layout(const RasterState& s);

enum class PackResult : uint8_t { ok, dropped };

// Writes 3 * layout.words words to out. A triangle with a non-finite value in
// any attribute the layout carries, 1/w <= 0, x/y beyond s15.16, or z, colour
// or fog outside [0, 1] by more than float error is dropped (nothing is
// written that the caller may use). Texture coordinates that still exceed
// s15.16 after the REPEAT reduction saturate; *saturated counts them.
PackResult pack_triangle(const Vertex v[3], const RecordLayout& layout, uint32_t* out,
                         uint32_t* saturated);

// Encodings shared with clear(): 1.0 = all ones.
uint32_t unorm32(double v);

}  // namespace ddi::detail
