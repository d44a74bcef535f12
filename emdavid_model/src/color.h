// The 8-bit-per-channel colour every stage of the pixel path hands on
// (texels after expansion, combiner inputs and outputs, fragments, blend).
// Registers and RGBA8888 buffers hold it as one little-endian word with R in
// the low byte; these two functions are the only place that knows that order.
#pragma once

#include <cstdint>

namespace emdavid {

struct Rgba8 {
  uint8_t r, g, b, a;
  friend constexpr bool operator==(const Rgba8&, const Rgba8&) = default;
};

constexpr Rgba8 unpack_rgba8888(uint32_t word) {
  return {static_cast<uint8_t>(word), static_cast<uint8_t>(word >> 8), static_cast<uint8_t>(word >> 16),
          static_cast<uint8_t>(word >> 24)};
}

constexpr uint32_t pack_rgba8888(Rgba8 c) {
  return uint32_t{c.r} | uint32_t{c.g} << 8 | uint32_t{c.b} << 16 | uint32_t{c.a} << 24;
}

}  // namespace emdavid
