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

// 4-, 5- and 6-bit channels to 8 bits by bit replication (0 -> 0, max -> 255),
// for texels and 16-bit colour buffers alike.
constexpr uint8_t expand4(uint32_t v) { return static_cast<uint8_t>(v * 17); }
constexpr uint8_t expand5(uint32_t v) { return static_cast<uint8_t>(v << 3 | v >> 2); }
constexpr uint8_t expand6(uint32_t v) { return static_cast<uint8_t>(v << 2 | v >> 4); }

// The 16-bit words of GL's UNSIGNED_SHORT_5_6_5 / 4_4_4_4 / 5_5_5_1 (first
// component in the most significant bits), shared by TexFormat and ColorFormat.
constexpr Rgba8 unpack_565(uint32_t w) { return {expand5(w >> 11 & 31), expand6(w >> 5 & 63), expand5(w & 31), 255}; }
constexpr Rgba8 unpack_4444(uint32_t w) {
  return {expand4(w >> 12 & 15), expand4(w >> 8 & 15), expand4(w >> 4 & 15), expand4(w & 15)};
}
constexpr Rgba8 unpack_5551(uint32_t w) {
  return {expand5(w >> 11 & 31), expand5(w >> 6 & 31), expand5(w >> 1 & 31), static_cast<uint8_t>((w & 1) * 255)};
}

}  // namespace emdavid
