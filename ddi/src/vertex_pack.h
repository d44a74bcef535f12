// Post-T&L float vertices -> vertex records in the hardware's fixed-point
// layout (VERTEX_ATTR in emdavid.toml, encodings in hw_regs/vb_packet.h).
// One triangle at a time, because Q is normalised per triangle, repeated
// texture coordinates are shifted per triangle, and whether a unit needs its
// own projective divisor depends on the triangle's q values.
#pragma once

#include <cstdint>

#include "ddi/device.h"

namespace ddi::detail {

// Which words a record carries and how texture coordinates may be reduced;
// chosen once per state change.
struct RecordLayout {
  uint32_t attrs = 0;  // carried by every record; pack_triangle may add a unit's Q word
  bool repeat[kTexUnits][2] = {};  // wrap mode REPEAT per unit and axis (s, t)
};

RecordLayout choose_layout(const RasterState& s);

enum class PackResult : uint8_t { ok, dropped };

// Writes 3 * record_words(*attrs) words to out, *attrs = layout.attrs plus
// the Q word of each 2D unit whose q differs between the vertices (a q equal
// at all three is divided out here, exactly; q = 0 at all three is taken as
// 1, as no projection). A triangle with a non-finite value in any attribute
// the layout carries, 1/w <= 0, x/y beyond s15.16, or z, colour or fog
// outside [0, 1] by more than float error is dropped (nothing is written that
// the caller may use). Texture coordinates that still exceed s15.16 after the
// REPEAT reduction saturate; *saturated counts them.
PackResult pack_triangle(const Vertex v[3], const RecordLayout& layout, uint32_t* out, uint32_t* attrs,
                         uint32_t* saturated);

// Encodings shared with clear(): 1.0 = all ones.
uint32_t unorm32(double v);

}  // namespace ddi::detail
