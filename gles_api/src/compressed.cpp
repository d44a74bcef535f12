// glCompressedTexImage2D for OES_compressed_paletted_texture (the ten
// PALETTE4/8 formats, all levels of a chain in one call with level = -(n-1))
// and OES_compressed_ETC1_RGB8_texture, decoded on upload: the device
// samples no compressed format. A paletted texel becomes its palette entry,
// which is byte for byte a texel of the matching hardware format (RGB8 ->
// RGB888, RGBA8 -> RGBA8888, R5_G6_B5 -> RGB565, RGBA4 -> RGBA4444,
// RGB5_A1 -> RGBA5551), so decoding is exact; ETC1 decodes to RGB888, also
// exact. kCompressedFormats is the one list GL_COMPRESSED_TEXTURE_FORMATS
// reports. Sub-image updates of either are GL_INVALID_OPERATION (both
// specs).
#include "compressed.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>

#include "context.h"
#include "setters.h"
#include "texture.h"

namespace gles {

namespace em = hw::emdavid;

namespace {

struct PaletteFormat {
  GLenum name;
  uint32_t index_bits;  // 4 or 8
  em::TexFormat texel;  // the palette entry's format
};

constexpr PaletteFormat kPaletteFormats[] = {
    {GL_PALETTE4_RGB8_OES, 4, em::TexFormat::RGB888},      {GL_PALETTE4_RGBA8_OES, 4, em::TexFormat::RGBA8888},
    {GL_PALETTE4_R5_G6_B5_OES, 4, em::TexFormat::RGB565},  {GL_PALETTE4_RGBA4_OES, 4, em::TexFormat::RGBA4444},
    {GL_PALETTE4_RGB5_A1_OES, 4, em::TexFormat::RGBA5551}, {GL_PALETTE8_RGB8_OES, 8, em::TexFormat::RGB888},
    {GL_PALETTE8_RGBA8_OES, 8, em::TexFormat::RGBA8888},   {GL_PALETTE8_R5_G6_B5_OES, 8, em::TexFormat::RGB565},
    {GL_PALETTE8_RGBA4_OES, 8, em::TexFormat::RGBA4444},   {GL_PALETTE8_RGB5_A1_OES, 8, em::TexFormat::RGBA5551},
};

const PaletteFormat* palette_format(GLenum f) {
  for (const PaletteFormat& p : kPaletteFormats)
    if (p.name == f) return &p;
  return nullptr;
}

// Index bytes of one w x h level: rows are not padded, a 4-bit level's
// last byte may be half used (OES_compressed_paletted_texture, table 3.17).
uint32_t index_bytes(uint32_t index_bits, uint32_t w, uint32_t h) { return (w * h * index_bits + 7) / 8; }

void paletted_image(Context& ctx, TextureObject& t, uint32_t face, GLint level, GLsizei width, GLsizei height,
                    GLsizei image_size, const PaletteFormat& pf, const uint8_t* data) {
  // level <= 0: -level is the last level in the data (levels 0..-level).
  const auto levels = static_cast<uint32_t>(-level) + 1u;
  uint8_t lw = 0, lh = 0;
  if (!log2_exact(width, &lw) || !log2_exact(height, &lh) || levels > static_cast<uint32_t>((lw > lh ? lw : lh) + 1))
    return set_error(ctx, GL_INVALID_VALUE);
  const uint32_t entry = em::texel_bytes(pf.texel);
  const uint32_t palette = (1u << pf.index_bits) * entry;
  uint32_t want = palette;
  for (uint32_t l = 0; l < levels; ++l)
    want += index_bytes(pf.index_bits, 1u << em::level_log2(lw, l), 1u << em::level_log2(lh, l));
  if (static_cast<uint32_t>(image_size) != want) return set_error(ctx, GL_INVALID_VALUE);
  for (uint32_t l = 0; l < levels; ++l) {
    if (const GLenum e = specify_level(ctx, t, face, l, pf.texel, static_cast<uint8_t>(em::level_log2(lw, l)),
                                       static_cast<uint8_t>(em::level_log2(lh, l))))
      return set_error(ctx, e);
  }
  t.compressed = true;
  if (!data) return;  // as glTexImage2D with NULL: the levels exist, their contents are undefined
  const uint8_t* indices = data + palette;
  auto* row = reinterpret_cast<uint8_t*>(ctx.texture.row[3]);
  const PixelLayout layout = layout_of(pf.texel);
  for (uint32_t l = 0; l < levels; ++l) {
    const uint32_t w = 1u << em::level_log2(lw, l), h = 1u << em::level_log2(lh, l);
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        const uint32_t i = y * w + x;
        // 4-bit indices: the first texel in the high nibble.
        const uint32_t index = pf.index_bits == 8 ? indices[i] : (indices[i / 2] >> ((i & 1) ? 0 : 4)) & 15u;
        std::memcpy(row + x * entry, data + index * entry, entry);
      }
      write_rows(ctx, t, face, l, 0, y, w, 1, layout, row, w * entry);
    }
    indices += index_bytes(pf.index_bits, w, h);
  }
  level_changed(ctx, t, face, 0);
}

void etc1_image(Context& ctx, TextureObject& t, uint32_t face, GLint level, GLsizei width, GLsizei height,
                GLsizei image_size, const uint8_t* data) {
  uint8_t lw = 0, lh = 0;
  if (const GLenum e = check_image_size(GL_TEXTURE_2D, level, width, height, 0, &lw, &lh)) return set_error(ctx, e);
  const auto w = static_cast<uint32_t>(width), h = static_cast<uint32_t>(height);
  const uint32_t bw = (w + 3) / 4, bh = (h + 3) / 4;
  if (static_cast<uint32_t>(image_size) != bw * bh * 8u) return set_error(ctx, GL_INVALID_VALUE);
  const auto l = static_cast<uint32_t>(level);
  if (const GLenum e = specify_level(ctx, t, face, l, em::TexFormat::RGB888, lw, lh)) return set_error(ctx, e);
  t.compressed = true;
  if (!data) return;
  // One texel row at a time in row[3] (a row of blocks is decoded once per
  // texel row it covers: four times, to stay within one row buffer).
  uint32_t* out = ctx.texture.row[3];
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t bx = 0; bx < bw; ++bx) {
      uint32_t block[16];
      decode_etc1_block(data + ((y / 4) * bw + bx) * 8u, block);
      for (uint32_t x = 0; x < 4 && bx * 4 + x < w; ++x) out[bx * 4 + x] = block[(y % 4) * 4 + x];
    }
    write_rows(ctx, t, face, l, 0, y, w, 1, PixelLayout{GL_RGBA, GL_UNSIGNED_BYTE},
               reinterpret_cast<const uint8_t*>(out), w * 4u);
  }
  level_changed(ctx, t, face, l);
}

int clamp255(int v) { return v < 0 ? 0 : (v > 255 ? 255 : v); }

}  // namespace

// OES_compressed_ETC1_RGB8_texture: a 64-bit big-endian block of two 2x4 or
// 4x2 sub-blocks, each a base colour (individual 4:4:4 or differential
// 5:5:5 + 3-bit delta) plus a per-texel modifier from one of 8 tables; the
// texel bits are column-major (texel (x, y) is bit x * 4 + y).
void decode_etc1_block(const uint8_t* b, uint32_t* rgba) {
  static constexpr int kTables[8][4] = {{2, 8, -2, -8},        {5, 17, -5, -17},     {9, 29, -9, -29},
                                        {13, 42, -13, -42},    {18, 60, -18, -60},   {24, 80, -24, -80},
                                        {33, 106, -33, -106},  {47, 183, -47, -183}};
  const bool diff = b[3] & 2, flip = b[3] & 1;
  int base[2][3];
  for (int c = 0; c < 3; ++c) {
    if (diff) {
      const int v = b[c] >> 3;
      int d = b[c] & 7;
      d = d >= 4 ? d - 8 : d;
      base[0][c] = (v << 3) | (v >> 2);
      // v + d is in 0..31 for a valid block; outside, the spec leaves the
      // colour undefined and this is Mesa's 8-bit arithmetic (-4 -> 255).
      const uint32_t v2 = static_cast<uint8_t>(v + d);
      base[1][c] = static_cast<uint8_t>((v2 << 3) | (v2 >> 2));
    } else {
      base[0][c] = (b[c] >> 4) * 17;
      base[1][c] = (b[c] & 15) * 17;
    }
  }
  const int table[2] = {b[3] >> 5, (b[3] >> 2) & 7};
  const uint32_t msb = static_cast<uint32_t>(b[4] << 8 | b[5]), lsb = static_cast<uint32_t>(b[6] << 8 | b[7]);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      const uint32_t bit = x * 4 + y;
      const int sub = flip ? (y >= 2) : (x >= 2);
      // Pixel index: msb:lsb -> 0: +small, 1: +large, 2: -small, 3: -large.
      const uint32_t idx = ((msb >> bit) & 1u) << 1 | ((lsb >> bit) & 1u);
      const int m = kTables[table[sub]][idx];
      const int* c = base[sub];
      rgba[y * 4 + x] = static_cast<uint32_t>(clamp255(c[0] + m)) | static_cast<uint32_t>(clamp255(c[1] + m)) << 8 |
                        static_cast<uint32_t>(clamp255(c[2] + m)) << 16 | 0xFF000000u;
    }
}

static_assert(sizeof kPaletteFormats / sizeof kPaletteFormats[0] + 1 == kCompressedFormatCount);

void compressed_formats(GLint* out) {
  uint32_t n = 0;
  for (const PaletteFormat& p : kPaletteFormats) out[n++] = static_cast<GLint>(p.name);
  out[n] = GL_ETC1_RGB8_OES;
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                               GLsizei height, GLint border, GLsizei imageSize, const void* data) {
  GLES_CONTEXT_OR_RETURN();
  gles::TextureObject* t = nullptr;
  uint32_t face = 0;
  if (!gles::image_target(*ctx, target, &t, &face)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  const gles::PaletteFormat* pf = gles::palette_format(internalformat);
  if (!pf && internalformat != GL_ETC1_RGB8_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (border != 0 || width < 0 || height < 0 || imageSize < 0 || (gles::is_cube_face(target) && width != height))
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  const auto* bytes = static_cast<const uint8_t*>(data);
  if (pf) {
    // Level 0 or negative (a whole chain); positive levels do not exist here.
    if (level > 0 || level < -static_cast<GLint>(hw::emdavid::kMaxTexLog2)) return gles::set_error(*ctx, GL_INVALID_VALUE);
    return gles::paletted_image(*ctx, *t, face, level, width, height, imageSize, *pf, bytes);
  }
  gles::etc1_image(*ctx, *t, face, level, width, height, imageSize, bytes);
}

GL_API void GL_APIENTRY glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                                  GLsizei width, GLsizei height, GLenum format, GLsizei imageSize,
                                                  const void* data) {
  GLES_CONTEXT_OR_RETURN();
  static_cast<void>(level), static_cast<void>(xoffset), static_cast<void>(yoffset), static_cast<void>(width),
      static_cast<void>(height), static_cast<void>(imageSize), static_cast<void>(data);
  gles::TextureObject* t = nullptr;
  uint32_t face = 0;
  if (!gles::image_target(*ctx, target, &t, &face)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (!gles::palette_format(format) && format != GL_ETC1_RGB8_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  // Neither compressed format may be updated in part (both extension specs).
  gles::set_error(*ctx, GL_INVALID_OPERATION);
}

}  // extern "C"
