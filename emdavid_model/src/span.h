// The span stages: covered runs of a triangle become pixels. Each run is cut
// into chunks of up to kChunk fragments that pass through four stages in GL
// order -- interpolate, texture + fog, tests (alpha, stencil, depth), colour
// (blend or logic op, dither, mask, write). Every stage is a template on its
// group of SpanKey bits, so a stage the state does not use is
// not in the loop at all and the loops never branch on state; the routines
// are picked once per state change (SpanRoutine). The generic routine runs
// the same per-fragment functions with every check at run time, fragment by
// fragment; both give the same pixels and the same cache access sequences.
#pragma once

#include <cstdint>

#include "cache.h"
#include "draw_state.h"
#include "raster.h"
#include "timing.h"

namespace emdavid {

// Where the span stages report what they did.
struct SpanSinks {
  MemoryPort texture, color, depth;  // cache + cycle model of each client
  CycleCounter* cycles = nullptr;
  uint64_t fragments = 0;  // inside the triangle and the clip rectangle
  uint64_t passed = 0;     // written to the colour buffer
  uint64_t texels = 0;
};

inline constexpr int32_t kChunk = 64;

struct Frags {
  int32_t x = 0, y = 0, n = 0;
  uint32_t color[kChunk];
  uint32_t z[kChunk];    // z_bits wide
  uint32_t fog[kChunk];  // u0.16
  int64_t s[2][kChunk], t[2][kChunk];  // texcoord_frac_bits fraction, 1.0 = whole texture
  int32_t lod[2][kChunk];              // kLodFracBits
  uint32_t face[2][kChunk];            // CubeFace of a cube-map unit, else 0
  uint8_t live[kChunk];
};

class SpanRoutine {
 public:
  // Picks the stages for `st` (specialised) or the generic routine.
  void select(const DrawState& st, bool specialised);
  void draw(const DrawState& st, const Triangle& tri, SpanSinks& sinks) const;

  using InterpFn = void (*)(const DrawState&, const Triangle&, Frags&);
  using TestFn = void (*)(const DrawState&, Frags&, SpanSinks&);
  using ColorFn = void (*)(const DrawState&, Frags&, SpanSinks&);

 private:
  bool specialised_ = true;
  InterpFn interp_ = nullptr;
  TestFn texture_fog_ = nullptr;  // null when neither texturing nor fog is on
  TestFn tests_ = nullptr;
  ColorFn color_ = nullptr;
};

}  // namespace emdavid
