// A synthetic memory-reference trace shaped like a rasterizer's: textured,
// depth-tested, sometimes blended spans over a 640x480 RGBA8 colour buffer
// and a 32-bit depth buffer, sampling 256x256 RGBA8 textures bilinearly
// (four texel reads per pixel at a texture scale that drifts per span). It
// has the locality a GPU's caches see: neighbouring texels and pixels,
// rows apart for the second bilinear row, jumps between triangles. Used by
// cachesim-bench and by the peer-equality test (same generator, fewer
// records).
#pragma once

#include <cstdint>
#include <vector>

#include "cachesim/trace.h"

namespace cachesim_bench {

// At least `records` references from the seeded generator (a span is never
// cut, so a few more may come out).
std::vector<cachesim::Ref> raster_workload(uint64_t records, uint64_t seed);

}  // namespace cachesim_bench
