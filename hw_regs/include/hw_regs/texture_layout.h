// Where each mipmap level of a texture lies in graphics memory. The driver
// uploads levels with it and the rasterizer fetches with it, so both read the
// layout from this one place: levels follow level 0 in order, each starting on
// a 16-byte boundary, each dimension halving down to 1. A cube map is six such
// chains of a square face, one after the other in the order of CubeFace
// (GL's +X, -X, +Y, -Y, +Z, -Z), each starting on a 16-byte boundary too.
// Rows are tightly packed (width * texel_bytes), which is also the FB_STRIDE
// that renders into a level of a 16- or 32-bit format.
#pragma once

#include <cstdint>

#include "hw_regs/emdavid_regs.h"

namespace hw::emdavid {

inline constexpr uint32_t kMaxTexLog2 = 11;  // 2048 texels
inline constexpr uint32_t kMaxTexLevels = kMaxTexLog2 + 1;
inline constexpr uint32_t kTexLevelAlign = 16;

constexpr uint32_t texel_bytes(TexFormat f) {
  switch (f) {
    case TexFormat::RGBA8888: return 4;
    case TexFormat::RGB888: return 3;
    case TexFormat::RGB565:
    case TexFormat::RGBA4444:
    case TexFormat::RGBA5551:
    case TexFormat::LA88: return 2;
    case TexFormat::L8:
    case TexFormat::A8: return 1;
  }
  return 0;
}

constexpr uint32_t level_log2(uint32_t log2_size, uint32_t level) {
  return log2_size > level ? log2_size - level : 0;
}

constexpr uint32_t level_bytes(TexFormat f, uint32_t log2_w, uint32_t log2_h, uint32_t level) {
  return texel_bytes(f) << (level_log2(log2_w, level) + level_log2(log2_h, level));
}

// Byte offset of `level` from the level-0 base.
constexpr uint32_t level_offset(TexFormat f, uint32_t log2_w, uint32_t log2_h, uint32_t level) {
  uint32_t off = 0;
  for (uint32_t l = 0; l < level; ++l)
    off += (level_bytes(f, log2_w, log2_h, l) + kTexLevelAlign - 1) & ~(kTexLevelAlign - 1);
  return off;
}

// Bytes a texture with `levels` levels occupies.
constexpr uint32_t texture_bytes(TexFormat f, uint32_t log2_w, uint32_t log2_h, uint32_t levels) {
  return level_offset(f, log2_w, log2_h, levels);
}

enum class CubeFace : uint32_t { POSITIVE_X, NEGATIVE_X, POSITIVE_Y, NEGATIVE_Y, POSITIVE_Z, NEGATIVE_Z };
inline constexpr uint32_t kCubeFaces = 6;

// Byte offset of `face` (0..5) from the cube map's base.
constexpr uint32_t face_offset(TexFormat f, uint32_t log2_size, uint32_t levels, uint32_t face) {
  return face * texture_bytes(f, log2_size, log2_size, levels);
}

constexpr uint32_t cube_texture_bytes(TexFormat f, uint32_t log2_size, uint32_t levels) {
  return face_offset(f, log2_size, levels, kCubeFaces);
}

}  // namespace hw::emdavid
