// Client pixel layouts (a GL format/type pair) and the conversions between
// them and RGBA8 (one uint32_t per pixel, R in the low byte: the word
// Device::read_pixels gives). Texture upload, sub-image updates, copies from
// the colour buffer, mipmap generation and glReadPixels all convert through
// these two functions, so every path agrees on GL's component rules:
// luminance is R, a missing alpha reads 1, n-bit fields expand by bit
// replication (the same value as GL's c * 255 / (2^n - 1) rounded) and
// narrow by rounding.
//
// Every hardware TexFormat is exactly one GL pair (RGBA8888 = RGBA /
// UNSIGNED_BYTE, RGB565 = RGB / UNSIGNED_SHORT_5_6_5, ...), in the same byte
// order in graphics memory as in client memory, so a texel row converts with
// the pair's functions too.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstdint>

#include "hw_regs/texture_layout.h"

namespace gles {

struct PixelLayout {
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  bool operator==(const PixelLayout& o) const { return format == o.format && type == o.type; }
};

// Bytes per pixel of a pair, 0 when the pair is not one GL ES 1.1 accepts
// for textures or ReadPixels (including the BGRA_EXT read pair).
uint32_t pixel_bytes(PixelLayout p);

// The GL pair a hardware texture format stores, and the reverse
// (false when no hardware format stores the pair).
PixelLayout layout_of(hw::emdavid::TexFormat f);
bool tex_format_of(PixelLayout p, hw::emdavid::TexFormat* out);

// Base internal format of a hardware format: GL_ALPHA, GL_LUMINANCE,
// GL_LUMINANCE_ALPHA, GL_RGB or GL_RGBA.
GLenum base_format(hw::emdavid::TexFormat f);

// count pixels of layout p at src -> RGBA8; and back.
void unpack_rgba8(PixelLayout p, const uint8_t* src, uint32_t count, uint32_t* rgba);
void pack_rgba8(PixelLayout p, const uint32_t* rgba, uint32_t count, uint8_t* dst);

struct Context;
// The OES_read_format pair of the current read buffer (Mesa's answers:
// RGB565 -> RGB / UNSIGNED_SHORT_5_6_5, RGBA8888 -> BGRA_EXT / UNSIGNED_BYTE).
PixelLayout implementation_read_format(const Context& ctx);

// Row pitch of width pixels of bpp bytes under GL_{UN,}PACK_ALIGNMENT.
inline uint32_t aligned_row(uint32_t width, uint32_t bpp, uint32_t alignment) {
  return (width * bpp + alignment - 1) / alignment * alignment;
}

}  // namespace gles
