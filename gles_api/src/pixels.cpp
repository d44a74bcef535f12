// Pixel conversions (pixels.h) and the entry points that read the colour
// buffer: glReadPixels (GL_RGBA/UNSIGNED_BYTE, the OES_read_format pair
// of the read buffer and EXT_read_format_bgra's BGRA_EXT pairs),
// glCopyTexImage2D and glCopyTexSubImage2D. The read buffer is the bound framebuffer object's colour attachment or the
// surface's back buffer (fbo.cpp binds it); rectangles partly outside it
// read only the overlap: GL leaves the rest undefined, so ReadPixels leaves
// those bytes untouched and a copy writes zeros there.
#include "pixels.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>

#include "context.h"
#include "fbo.h"
#include "setters.h"
#include "texture.h"

namespace gles {

namespace em = hw::emdavid;

namespace {

uint32_t expand(uint32_t v, uint32_t bits) {  // n-bit field -> 8 bits by bit replication
  switch (bits) {
    case 1: return v ? 255u : 0u;
    case 4: return v * 17u;
    case 5: return (v << 3) | (v >> 2);
    case 6: return (v << 2) | (v >> 4);
    default: return v;
  }
}
uint32_t narrow(uint32_t c, uint32_t bits) { return (c * ((1u << bits) - 1u) + 127u) / 255u; }

uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a) { return r | (g << 8) | (b << 16) | (a << 24); }
uint32_t red(uint32_t p) { return p & 255u; }
uint32_t green(uint32_t p) { return (p >> 8) & 255u; }
uint32_t blue(uint32_t p) { return (p >> 16) & 255u; }
uint32_t alpha(uint32_t p) { return p >> 24; }

uint16_t load16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }  // native order (LE target)
void store16(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}

// The read buffer's formats as the OES_read_format pair, Mesa's answers:
// RGB565 -> RGB / UNSIGNED_SHORT_5_6_5, RGBA8888 -> BGRA_EXT / UNSIGNED_BYTE.
PixelLayout read_format(em::ColorFormat f) {
  switch (f) {
    case em::ColorFormat::RGB565: return {GL_RGB, GL_UNSIGNED_SHORT_5_6_5};
    case em::ColorFormat::RGBA4444: return {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4};
    case em::ColorFormat::RGBA5551: return {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1};
    default: return {GL_BGRA_EXT, GL_UNSIGNED_BYTE};
  }
}

bool is_read_format(GLenum f) {
  return f == GL_ALPHA || f == GL_RGB || f == GL_RGBA || f == GL_LUMINANCE || f == GL_LUMINANCE_ALPHA ||
         f == GL_BGRA_EXT;
}
bool is_read_type(GLenum t) {
  return t == GL_UNSIGNED_BYTE || t == GL_UNSIGNED_SHORT_5_6_5 || t == GL_UNSIGNED_SHORT_4_4_4_4 ||
         t == GL_UNSIGNED_SHORT_5_5_5_1 || t == GL_UNSIGNED_SHORT_4_4_4_4_REV_EXT ||
         t == GL_UNSIGNED_SHORT_1_5_5_5_REV_EXT;
}

bool has_alpha(em::ColorFormat f) { return f != em::ColorFormat::RGB565; }

// The overlap of a w x h rectangle at (x, y) with a buffer of bw x bh.
struct Overlap {
  int64_t x0, y0, x1, y1;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};
Overlap overlap(GLint x, GLint y, GLsizei w, GLsizei h, uint32_t bw, uint32_t bh) {
  const int64_t x1 = static_cast<int64_t>(x) + w, y1 = static_cast<int64_t>(y) + h;
  return {x < 0 ? 0 : x, y < 0 ? 0 : y, x1 > bw ? bw : x1, y1 > bh ? bh : y1};
}

// Copies the read buffer's w x h rectangle at (x, y) into a level at
// (dx, dy), through row[3]; what lies outside the buffer becomes zero.
void copy_to_level(Context& ctx, TextureObject& t, uint32_t face, uint32_t level, uint32_t dx, uint32_t dy, GLint x,
                   GLint y, GLsizei w, GLsizei h) {
  const ddi::RenderTarget& rt = ctx.device->target();
  const Overlap o = overlap(x, y, w, h, rt.width, rt.height);
  uint32_t* buf = ctx.texture.row[3];
  const auto uw = static_cast<uint32_t>(w);
  const uint32_t rows_per_chunk = kMaxTexSize / uw;
  const PixelLayout rgba8{GL_RGBA, GL_UNSIGNED_BYTE};
  for (uint32_t r = 0; r < static_cast<uint32_t>(h);) {
    const uint32_t n = static_cast<uint32_t>(h) - r < rows_per_chunk ? static_cast<uint32_t>(h) - r : rows_per_chunk;
    std::memset(buf, 0, n * uw * 4u);
    for (uint32_t k = 0; k < n; ++k) {
      const int64_t sy = static_cast<int64_t>(y) + r + k;
      if (sy < o.y0 || sy >= o.y1 || o.empty()) continue;
      const ddi::Status s =
          ctx.device->read_pixels(static_cast<uint32_t>(o.x0), static_cast<uint32_t>(sy),
                                  static_cast<uint32_t>(o.x1 - o.x0), 1, buf + k * uw + (o.x0 - x), true);
      if (s != ddi::Status::ok) return note_device_status(ctx, s);
    }
    write_rows(ctx, t, face, level, dx, dy + r, uw, n, rgba8, reinterpret_cast<const uint8_t*>(buf), uw * 4u);
    r += n;
  }
  ctx.draws_since_finish = false;  // read_pixels of the bound target finished the device
}

// The colour buffer a copy or read may use: GL_INVALID_FRAMEBUFFER_OPERATION_OES
// when the bound framebuffer is incomplete; false also without a device.
bool read_buffer_ready(Context& ctx) {
  if (!framebuffer_ready(ctx)) {
    set_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION_OES);
    return false;
  }
  return ctx.device != nullptr && ctx.device->target().has_color;
}

// internalformat of a copy: GL_INVALID_ENUM when it is not a base format,
// GL_INVALID_OPERATION when it needs alpha the read buffer lacks.
GLenum check_copy_format(Context& ctx, GLenum internalformat) {
  if (internalformat != GL_ALPHA && internalformat != GL_LUMINANCE && internalformat != GL_LUMINANCE_ALPHA &&
      internalformat != GL_RGB && internalformat != GL_RGBA)
    return GL_INVALID_ENUM;
  const bool wants_alpha = internalformat == GL_ALPHA || internalformat == GL_LUMINANCE_ALPHA ||
                           internalformat == GL_RGBA;
  if (wants_alpha && ctx.device && !has_alpha(ctx.device->target().color.format)) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

// The stored format of a copied texture: the base format at the read
// buffer's precision (RGB565 stays 565, 4444 and 5551 stay themselves).
em::TexFormat copy_tex_format(GLenum internalformat, em::ColorFormat buffer) {
  switch (internalformat) {
    case GL_ALPHA: return em::TexFormat::A8;
    case GL_LUMINANCE: return em::TexFormat::L8;
    case GL_LUMINANCE_ALPHA: return em::TexFormat::LA88;
    case GL_RGB: return buffer == em::ColorFormat::RGB565 ? em::TexFormat::RGB565 : em::TexFormat::RGB888;
    default:
      switch (buffer) {
        case em::ColorFormat::RGBA4444: return em::TexFormat::RGBA4444;
        case em::ColorFormat::RGBA5551: return em::TexFormat::RGBA5551;
        default: return em::TexFormat::RGBA8888;
      }
  }
}

}  // namespace

uint32_t pixel_bytes(PixelLayout p) {
  switch (p.type) {
    case GL_UNSIGNED_BYTE:
      switch (p.format) {
        case GL_RGBA:
        case GL_BGRA_EXT: return 4;
        case GL_RGB: return 3;
        case GL_LUMINANCE_ALPHA: return 2;
        case GL_LUMINANCE:
        case GL_ALPHA: return 1;
        default: return 0;
      }
    case GL_UNSIGNED_SHORT_5_6_5: return p.format == GL_RGB ? 2 : 0;
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_5_5_5_1: return p.format == GL_RGBA ? 2 : 0;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV_EXT:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV_EXT: return p.format == GL_BGRA_EXT ? 2 : 0;
    default: return 0;
  }
}

PixelLayout layout_of(em::TexFormat f) {
  switch (f) {
    case em::TexFormat::RGBA8888: return {GL_RGBA, GL_UNSIGNED_BYTE};
    case em::TexFormat::RGB888: return {GL_RGB, GL_UNSIGNED_BYTE};
    case em::TexFormat::RGB565: return {GL_RGB, GL_UNSIGNED_SHORT_5_6_5};
    case em::TexFormat::RGBA4444: return {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4};
    case em::TexFormat::RGBA5551: return {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1};
    case em::TexFormat::L8: return {GL_LUMINANCE, GL_UNSIGNED_BYTE};
    case em::TexFormat::A8: return {GL_ALPHA, GL_UNSIGNED_BYTE};
    case em::TexFormat::LA88: return {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE};
  }
  return {};
}

bool tex_format_of(PixelLayout p, em::TexFormat* out) {
  static constexpr em::TexFormat kAll[] = {em::TexFormat::RGBA8888, em::TexFormat::RGB888,   em::TexFormat::RGB565,
                                           em::TexFormat::RGBA4444, em::TexFormat::RGBA5551, em::TexFormat::L8,
                                           em::TexFormat::A8,       em::TexFormat::LA88};
  for (em::TexFormat f : kAll)
    if (layout_of(f) == p) {
      *out = f;
      return true;
    }
  return false;
}

GLenum base_format(em::TexFormat f) { return layout_of(f).format; }

void unpack_rgba8(PixelLayout p, const uint8_t* src, uint32_t count, uint32_t* out) {
  const uint32_t bpp = pixel_bytes(p);
  for (uint32_t i = 0; i < count; ++i, src += bpp) {
    const uint32_t w = bpp == 2 ? load16(src) : 0u;
    switch (p.type) {
      case GL_UNSIGNED_SHORT_5_6_5: out[i] = rgba(expand(w >> 11, 5), expand(w >> 5 & 63, 6), expand(w & 31, 5), 255); continue;
      case GL_UNSIGNED_SHORT_4_4_4_4:
        out[i] = rgba(expand(w >> 12, 4), expand(w >> 8 & 15, 4), expand(w >> 4 & 15, 4), expand(w & 15, 4));
        continue;
      case GL_UNSIGNED_SHORT_5_5_5_1:
        out[i] = rgba(expand(w >> 11, 5), expand(w >> 6 & 31, 5), expand(w >> 1 & 31, 5), expand(w & 1, 1));
        continue;
      case GL_UNSIGNED_SHORT_4_4_4_4_REV_EXT:
        out[i] = rgba(expand(w >> 8 & 15, 4), expand(w >> 4 & 15, 4), expand(w & 15, 4), expand(w >> 12, 4));
        continue;
      case GL_UNSIGNED_SHORT_1_5_5_5_REV_EXT:
        out[i] = rgba(expand(w >> 10 & 31, 5), expand(w >> 5 & 31, 5), expand(w & 31, 5), expand(w >> 15, 1));
        continue;
      default: break;
    }
    switch (p.format) {
      case GL_RGBA: out[i] = rgba(src[0], src[1], src[2], src[3]); break;
      case GL_BGRA_EXT: out[i] = rgba(src[2], src[1], src[0], src[3]); break;
      case GL_RGB: out[i] = rgba(src[0], src[1], src[2], 255); break;
      case GL_LUMINANCE: out[i] = rgba(src[0], src[0], src[0], 255); break;
      case GL_ALPHA: out[i] = rgba(0, 0, 0, src[0]); break;
      default: out[i] = rgba(src[0], src[0], src[0], src[1]); break;  // LUMINANCE_ALPHA
    }
  }
}

void pack_rgba8(PixelLayout p, const uint32_t* in, uint32_t count, uint8_t* dst) {
  const uint32_t bpp = pixel_bytes(p);
  for (uint32_t i = 0; i < count; ++i, dst += bpp) {
    const uint32_t c = in[i];
    switch (p.type) {
      case GL_UNSIGNED_SHORT_5_6_5:
        store16(dst, narrow(red(c), 5) << 11 | narrow(green(c), 6) << 5 | narrow(blue(c), 5));
        continue;
      case GL_UNSIGNED_SHORT_4_4_4_4:
        store16(dst, narrow(red(c), 4) << 12 | narrow(green(c), 4) << 8 | narrow(blue(c), 4) << 4 | narrow(alpha(c), 4));
        continue;
      case GL_UNSIGNED_SHORT_5_5_5_1:
        store16(dst, narrow(red(c), 5) << 11 | narrow(green(c), 5) << 6 | narrow(blue(c), 5) << 1 | narrow(alpha(c), 1));
        continue;
      case GL_UNSIGNED_SHORT_4_4_4_4_REV_EXT:
        store16(dst, narrow(alpha(c), 4) << 12 | narrow(red(c), 4) << 8 | narrow(green(c), 4) << 4 | narrow(blue(c), 4));
        continue;
      case GL_UNSIGNED_SHORT_1_5_5_5_REV_EXT:
        store16(dst, narrow(alpha(c), 1) << 15 | narrow(red(c), 5) << 10 | narrow(green(c), 5) << 5 | narrow(blue(c), 5));
        continue;
      default: break;
    }
    switch (p.format) {
      case GL_RGBA: std::memcpy(dst, &c, 4); break;  // R in the low byte = bytes R, G, B, A (LE target)
      case GL_BGRA_EXT:
        dst[0] = static_cast<uint8_t>(blue(c));
        dst[1] = static_cast<uint8_t>(green(c));
        dst[2] = static_cast<uint8_t>(red(c));
        dst[3] = static_cast<uint8_t>(alpha(c));
        break;
      case GL_RGB:
        dst[0] = static_cast<uint8_t>(red(c));
        dst[1] = static_cast<uint8_t>(green(c));
        dst[2] = static_cast<uint8_t>(blue(c));
        break;
      case GL_LUMINANCE: dst[0] = static_cast<uint8_t>(red(c)); break;  // a texture's luminance is R
      case GL_ALPHA: dst[0] = static_cast<uint8_t>(alpha(c)); break;
      default:  // LUMINANCE_ALPHA
        dst[0] = static_cast<uint8_t>(red(c));
        dst[1] = static_cast<uint8_t>(alpha(c));
        break;
    }
  }
}

PixelLayout implementation_read_format(const Context& ctx) {
  return read_format(ctx.device ? ctx.device->target().color.format : em::ColorFormat::RGBA8888);
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                     void* pixels) {
  GLES_CONTEXT_OR_RETURN();
  if (width < 0 || height < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (!gles::is_read_format(format) || !gles::is_read_type(type)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (!gles::read_buffer_ready(*ctx)) return;
  // ES 1.1: GL_RGBA/UNSIGNED_BYTE and the read buffer's OES_read_format
  // pair; EXT_read_format_bgra: BGRA_EXT in its three types.
  const gles::PixelLayout want{format, type};
  const bool bgra = format == GL_BGRA_EXT && gles::pixel_bytes(want) != 0;
  if (!(want == gles::PixelLayout{GL_RGBA, GL_UNSIGNED_BYTE}) && !(want == gles::implementation_read_format(*ctx)) &&
      !bgra)
    return gles::set_error(*ctx, GL_INVALID_OPERATION);
  const ddi::RenderTarget& rt = ctx->device->target();
  const gles::Overlap o = gles::overlap(x, y, width, height, rt.width, rt.height);
  if (o.empty() || !pixels) return;  // ES 1.1 has no pack buffer: NULL has nowhere to go
  gles::flush_vertices(*ctx);
  ctx->draws_since_finish = false;  // read_pixels of the bound target finishes first
  const uint32_t bpp = gles::pixel_bytes(want);
  const size_t pitch = gles::aligned_row(static_cast<uint32_t>(width), bpp,
                                         static_cast<uint32_t>(ctx->pixel_store.pack_alignment));
  const auto span = static_cast<uint32_t>(o.x1 - o.x0);
  // The common case (RGBA bytes, tight rows, a word-aligned buffer, the
  // rectangle inside the buffer) is one driver read: each read_pixels of the
  // bound target flushes the pixel caches, which shows in the frame's counters.
  if (bpp == 4 && format == GL_RGBA && pitch == span * 4u && o.x0 == x && o.y0 == y && o.x1 - o.x0 == width &&
      o.y1 - o.y0 == height && reinterpret_cast<uintptr_t>(pixels) % 4 == 0) {
    return gles::note_device_status(
        *ctx, ctx->device->read_pixels(static_cast<uint32_t>(x), static_cast<uint32_t>(y), span,
                                       static_cast<uint32_t>(height), static_cast<uint32_t*>(pixels), true));
  }
  uint32_t* row = ctx->texture.row[0];
  auto* dst = static_cast<uint8_t*>(pixels);
  for (int64_t yy = o.y0; yy < o.y1; ++yy) {
    const ddi::Status s =
        ctx->device->read_pixels(static_cast<uint32_t>(o.x0), static_cast<uint32_t>(yy), span, 1, row, true);
    if (s != ddi::Status::ok) return gles::note_device_status(*ctx, s);
    gles::pack_rgba8(want, row, span, dst + static_cast<size_t>(yy - y) * pitch + static_cast<size_t>(o.x0 - x) * bpp);
  }
}

GL_API void GL_APIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                         GLsizei width, GLsizei height, GLint border) {
  GLES_CONTEXT_OR_RETURN();
  gles::TextureObject* t = nullptr;
  uint32_t face = 0;
  if (!gles::image_target(*ctx, target, &t, &face)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level > static_cast<GLint>(hw::emdavid::kMaxTexLog2) || border != 0 || width < 0 || height < 0)
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (const GLenum e = gles::check_copy_format(*ctx, internalformat)) return gles::set_error(*ctx, e);
  uint8_t lw = 0, lh = 0;
  if (const GLenum e = gles::check_image_size(target, level, width, height, border, &lw, &lh))
    return gles::set_error(*ctx, e);
  if (!gles::read_buffer_ready(*ctx)) return;
  const auto l = static_cast<uint32_t>(level);
  const hw::emdavid::TexFormat hw = gles::copy_tex_format(internalformat, ctx->device->target().color.format);
  if (const GLenum e = gles::specify_level(*ctx, *t, face, l, hw, lw, lh)) return gles::set_error(*ctx, e);
  t->compressed = false;
  gles::flush_vertices(*ctx);
  gles::copy_to_level(*ctx, *t, face, l, 0, 0, x, y, width, height);
  gles::level_changed(*ctx, *t, face, l);
}

GL_API void GL_APIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                            GLsizei width, GLsizei height) {
  GLES_CONTEXT_OR_RETURN();
  gles::TextureObject* t = nullptr;
  uint32_t face = 0;
  if (!gles::image_target(*ctx, target, &t, &face)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level > static_cast<GLint>(hw::emdavid::kMaxTexLog2) || width < 0 || height < 0)
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  const auto l = static_cast<uint32_t>(level);
  uint32_t lw = 0, lh = 0;
  if (!gles::level_size(*t, face, l, &lw, &lh) || t->compressed) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  if (xoffset < 0 || yoffset < 0 || static_cast<int64_t>(xoffset) + width > lw ||
      static_cast<int64_t>(yoffset) + height > lh)
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (const GLenum e = gles::check_copy_format(*ctx, gles::base_format(t->format))) return gles::set_error(*ctx, e);
  if (!gles::read_buffer_ready(*ctx) || width == 0 || height == 0) return;
  gles::flush_vertices(*ctx);
  gles::copy_to_level(*ctx, *t, face, l, static_cast<uint32_t>(xoffset), static_cast<uint32_t>(yoffset), x, y, width,
                      height);
  gles::level_changed(*ctx, *t, face, l);
}

}  // extern "C"
