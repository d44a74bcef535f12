// Texture objects and their images: a fixed pool of kMaxTextures slots plus
// the default cube map, names mapped to slots by a scan (GL names are any
// GLuint; a full pool is GL_OUT_OF_MEMORY); glTexImage2D / glTexSubImage2D
// into the mip-chain layout of hw_regs/texture_layout.h; sampler parameters,
// completeness, GL_GENERATE_MIPMAP and glGenerateMipmapOES.
//
// The chain's geometry (format, level-0 size) comes from the first level the
// application specifies; graphics memory for the whole chain (six chains for
// a cube map) is allocated then, so later levels upload in place. A level
// that does not fit that geometry restarts the chain with the new one, which
// is how GL treats it too: the other levels no longer make a complete
// texture. Conversions (a sub-image of another type, mipmap filtering) go
// through RGBA8 rows in TextureState::row, so nothing is allocated.
#include "texture.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>

#include "context.h"
#include "fbo.h"
#include "hw_regs/texture_layout.h"
#include "object_names.h"
#include "setters.h"

namespace gles {

namespace em = hw::emdavid;

namespace {

constexpr uint32_t kDefaultCube = kMaxTextures;  // slot of the default cube map

// The 2D and cube-map objects' name lookup (object_names.h); the default
// cube map's slot lies past the named ones.
uint32_t texture_slot(const TextureState& ts, GLuint name) { return find_slot(ts.object, kMaxTextures, name); }

bool is_format(GLenum f) {
  return f == GL_RGBA || f == GL_RGB || f == GL_LUMINANCE || f == GL_ALPHA || f == GL_LUMINANCE_ALPHA;
}

bool is_type(GLenum t) {
  return t == GL_UNSIGNED_BYTE || t == GL_UNSIGNED_SHORT_5_6_5 || t == GL_UNSIGNED_SHORT_4_4_4_4 ||
         t == GL_UNSIGNED_SHORT_5_5_5_1;
}

// Format/type of client texels: unknown enums are GL_INVALID_ENUM, a type
// the format cannot take GL_INVALID_OPERATION (ES 1.1 table 3.4).
GLenum check_format_type(GLenum format, GLenum type, em::TexFormat* hw) {
  if (!is_format(format) || !is_type(type)) return GL_INVALID_ENUM;
  return tex_format_of({format, type}, hw) ? GL_NO_ERROR : GL_INVALID_OPERATION;
}

void release_storage(Context& ctx, TextureObject& t) {
  if (t.bytes && ctx.device) {
    drain(ctx);
    ctx.device->texture_free(t.addr);
  }
  t.addr = t.bytes = 0;
  for (uint16_t& d : t.levels_defined) d = 0;
}

uint32_t faces_of(const TextureObject& t) { return t.target == GL_TEXTURE_CUBE_MAP_OES ? em::kCubeFaces : 1u; }

// Makes t's chain match (format, lw0, lh0); false if graphics memory is full.
bool ensure_chain(Context& ctx, TextureObject& t, em::TexFormat format, uint8_t lw0, uint8_t lh0) {
  if (t.bytes && t.format == format && t.log2_w == lw0 && t.log2_h == lh0) return true;
  release_storage(ctx, t);
  const uint32_t levels = (lw0 > lh0 ? lw0 : lh0) + 1u;
  const uint32_t bytes = faces_of(t) == 1 ? em::texture_bytes(format, lw0, lh0, levels)
                                          : em::cube_texture_bytes(format, lw0, levels);
  uint32_t addr = 0;
  const ddi::Status s = ctx.device->texture_alloc(bytes, &addr);
  if (s != ddi::Status::ok) {
    note_device_status(ctx, s);
    return false;
  }
  t.addr = addr;
  t.bytes = bytes;
  t.format = format;
  t.log2_w = lw0;
  t.log2_h = lh0;
  ctx.new_state |= kNewTexture;
  return true;
}

// Collects whole rows of one level, contiguous in graphics memory, in
// TextureState::row[1..2] and uploads them in as few driver calls as the buffer
// allows (each upload finishes the device and flushes its texture cache).
class RowWriter {
 public:
  RowWriter(Context& ctx, uint32_t addr, uint32_t row_bytes)
      : ctx_(ctx), buf_(reinterpret_cast<uint8_t*>(ctx.texture.row[1])), addr_(addr), row_bytes_(row_bytes),
        capacity_(static_cast<uint32_t>(2 * sizeof ctx.texture.row[1]) / row_bytes) {}
  ~RowWriter() { flush(); }
  uint8_t* next() {
    if (count_ == capacity_) flush();
    return buf_ + count_++ * row_bytes_;
  }
  void flush() {
    if (!count_) return;
    note_device_status(ctx_, ctx_.device->texture_upload(addr_, buf_, count_ * row_bytes_));
    addr_ += count_ * row_bytes_;
    count_ = 0;
  }

 private:
  Context& ctx_;
  uint8_t* buf_;
  uint32_t addr_, row_bytes_, capacity_, count_ = 0;
};

// Reads row y of a level into rgba (RGBA8), through the conversion rows.
bool read_level_row(Context& ctx, const TextureObject& t, uint32_t face, uint32_t level, uint32_t y,
                    uint32_t* rgba, uint32_t* scratch) {
  const uint32_t w = 1u << em::level_log2(t.log2_w, level);
  const uint32_t bpp = em::texel_bytes(t.format);
  const ddi::Status s =
      ctx.device->texture_download(level_addr(t, face, level) + y * w * bpp, scratch, w * bpp);
  if (s != ddi::Status::ok) {
    note_device_status(ctx, s);
    return false;
  }
  unpack_rgba8(layout_of(t.format), reinterpret_cast<const uint8_t*>(scratch), w, rgba);
  return true;
}

uint32_t avg(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  uint32_t out = 0;
  for (uint32_t sh = 0; sh < 32; sh += 8)
    out |= ((((a >> sh) & 255) + ((b >> sh) & 255) + ((c >> sh) & 255) + ((d >> sh) & 255) + 2) / 4) << sh;
  return out;
}

bool is_wrap(GLenum w) { return w == GL_REPEAT || w == GL_CLAMP_TO_EDGE; }
bool is_min_filter(GLenum f) {
  return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST ||
         f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR;
}
bool is_mipmap_filter(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }

// A parameter as the application passed it: GLint, GLfloat or GLfixed,
// one value or a vector. Enums in the fixed-point forms are not scaled
// (GL_NEAREST is passed as 0x2600), numbers are (Mesa does the same).
enum class Kind : uint8_t { kInt, kFloat, kFixed };
struct Param {
  Kind kind;
  const void* p;
  bool vector;
  GLenum as_enum(int i) const {
    switch (kind) {
      case Kind::kFloat: return enum_param(static_cast<const GLfloat*>(p)[i]);
      case Kind::kInt: return static_cast<GLenum>(static_cast<const GLint*>(p)[i]);
      case Kind::kFixed: return static_cast<GLenum>(static_cast<const GLfixed*>(p)[i]);
    }
    return 0;
  }
  // Numbers truncate toward zero (saturating) as Mesa's (GLint) casts do.
  GLint as_int(int i) const {
    switch (kind) {
      case Kind::kInt: return static_cast<const GLint*>(p)[i];
      case Kind::kFixed: return static_cast<const GLfixed*>(p)[i] / 65536;
      case Kind::kFloat: {
        const float f = static_cast<const GLfloat*>(p)[i];
        if (!(f == f)) return 0;
        if (f >= 2147483520.0f) return 2147483647;
        if (f <= -2147483648.0f) return -2147483647 - 1;
        return static_cast<GLint>(f);
      }
    }
    return 0;
  }
  bool as_bool(int i) const {
    switch (kind) {
      case Kind::kInt: return static_cast<const GLint*>(p)[i] != 0;
      case Kind::kFixed: return static_cast<const GLfixed*>(p)[i] != 0;
      case Kind::kFloat: return static_cast<const GLfloat*>(p)[i] != 0.0f;
    }
    return false;
  }
};

// The object glTexParameter / glGetTexParameter act on.
TextureObject* parameter_object(Context& ctx, GLenum target) {
  TextureUnit& u = ctx.texture.unit[ctx.texture.active];
  if (target == GL_TEXTURE_2D) return &ctx.texture.object[u.bound];
  if (target == GL_TEXTURE_CUBE_MAP_OES) return &ctx.texture.object[u.bound_cube];
  return nullptr;
}

void tex_parameter(Context& ctx, GLenum target, GLenum pname, const Param& v) {
  TextureObject* t = parameter_object(ctx, target);
  if (!t) return set_error(ctx, GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!is_min_filter(v.as_enum(0))) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, t->min_filter, v.as_enum(0), kNewTexture);
    case GL_TEXTURE_MAG_FILTER:
      if (v.as_enum(0) != GL_NEAREST && v.as_enum(0) != GL_LINEAR) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, t->mag_filter, v.as_enum(0), kNewTexture);
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
      if (!is_wrap(v.as_enum(0))) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, pname == GL_TEXTURE_WRAP_S ? t->wrap_s : t->wrap_t, v.as_enum(0), kNewTexture);
    case GL_GENERATE_MIPMAP:
      // Turning it on does not rebuild the chain; the next level-0 change does.
      t->generate_mipmap = v.as_bool(0);
      return;
    case GL_TEXTURE_CROP_RECT_OES: {
      if (!v.vector) return set_error(ctx, GL_INVALID_ENUM);  // OES_draw_texture: the v forms only
      for (int i = 0; i < 4; ++i) t->crop_rect[i] = v.as_int(i);
      return;
    }
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

// Integer values of a parameter (4 for the crop rectangle); 0: unknown pname.
uint32_t tex_parameter_values(const TextureObject& t, GLenum pname, GLint* out) {
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out[0] = static_cast<GLint>(t.min_filter); return 1;
    case GL_TEXTURE_MAG_FILTER: out[0] = static_cast<GLint>(t.mag_filter); return 1;
    case GL_TEXTURE_WRAP_S: out[0] = static_cast<GLint>(t.wrap_s); return 1;
    case GL_TEXTURE_WRAP_T: out[0] = static_cast<GLint>(t.wrap_t); return 1;
    case GL_GENERATE_MIPMAP: out[0] = t.generate_mipmap ? GL_TRUE : GL_FALSE; return 1;
    case GL_TEXTURE_CROP_RECT_OES:
      for (int i = 0; i < 4; ++i) out[i] = t.crop_rect[i];
      return 4;
    default: return 0;
  }
}

template <typename T, typename Convert>
void get_tex_parameter(GLenum target, GLenum pname, T* params, Convert convert) {
  GLES_CONTEXT_OR_RETURN();
  const TextureObject* t = parameter_object(*ctx, target);
  if (!t) return set_error(*ctx, GL_INVALID_ENUM);
  GLint v[4];
  const uint32_t n = tex_parameter_values(*t, pname, v);
  if (n == 0) return set_error(*ctx, GL_INVALID_ENUM);
  // Only the crop rectangle is a number; the others are enums or booleans.
  for (uint32_t i = 0; i < n; ++i) params[i] = convert(v[i], pname == GL_TEXTURE_CROP_RECT_OES);
}

void tex_image(Context& ctx, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
               GLint border, GLenum format, GLenum type, const void* pixels) {
  TextureObject* t = nullptr;
  uint32_t face = 0;
  if (!image_target(ctx, target, &t, &face)) return set_error(ctx, GL_INVALID_ENUM);
  if (level < 0 || level > static_cast<GLint>(em::kMaxTexLog2) || border != 0 || width < 0 || height < 0)
    return set_error(ctx, GL_INVALID_VALUE);
  em::TexFormat hw;
  if (const GLenum e = check_format_type(format, type, &hw)) return set_error(ctx, e);
  if (!is_format(static_cast<GLenum>(internalformat))) return set_error(ctx, GL_INVALID_VALUE);
  if (static_cast<GLenum>(internalformat) != format) return set_error(ctx, GL_INVALID_OPERATION);
  const auto l = static_cast<uint32_t>(level);
  if (width == 0 || height == 0) {  // an empty image: the level becomes undefined
    t->levels_defined[face] = static_cast<uint16_t>(t->levels_defined[face] & ~(1u << l));
    ctx.new_state |= kNewTexture;
    return;
  }
  uint8_t lw = 0, lh = 0;
  if (const GLenum e = check_image_size(target, level, width, height, border, &lw, &lh)) return set_error(ctx, e);
  if (const GLenum e = specify_level(ctx, *t, face, l, hw, lw, lh)) return set_error(ctx, e);
  t->compressed = false;
  if (!pixels) return level_changed(ctx, *t, face, l);
  const PixelLayout src{format, type};
  const uint32_t pitch = aligned_row(static_cast<uint32_t>(width), pixel_bytes(src),
                                     static_cast<uint32_t>(ctx.pixel_store.unpack_alignment));
  write_rows(ctx, *t, face, l, 0, 0, static_cast<uint32_t>(width), static_cast<uint32_t>(height), src,
             static_cast<const uint8_t*>(pixels), pitch);
  level_changed(ctx, *t, face, l);
}

void tex_sub_image(Context& ctx, GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height,
                   GLenum format, GLenum type, const void* pixels) {
  TextureObject* t = nullptr;
  uint32_t face = 0;
  if (!image_target(ctx, target, &t, &face)) return set_error(ctx, GL_INVALID_ENUM);
  if (level < 0 || level > static_cast<GLint>(em::kMaxTexLog2) || width < 0 || height < 0)
    return set_error(ctx, GL_INVALID_VALUE);
  em::TexFormat hw;
  if (const GLenum e = check_format_type(format, type, &hw)) return set_error(ctx, e);
  uint32_t lw = 0, lh = 0;
  const auto l = static_cast<uint32_t>(level);
  if (!level_size(*t, face, l, &lw, &lh) || t->compressed || base_format(t->format) != format)
    return set_error(ctx, GL_INVALID_OPERATION);
  if (x < 0 || y < 0 || static_cast<int64_t>(x) + width > lw || static_cast<int64_t>(y) + height > lh)
    return set_error(ctx, GL_INVALID_VALUE);
  if (width == 0 || height == 0 || !pixels) return;
  const PixelLayout src{format, type};
  const uint32_t pitch = aligned_row(static_cast<uint32_t>(width), pixel_bytes(src),
                                     static_cast<uint32_t>(ctx.pixel_store.unpack_alignment));
  write_rows(ctx, *t, face, l, static_cast<uint32_t>(x), static_cast<uint32_t>(y), static_cast<uint32_t>(width),
             static_cast<uint32_t>(height), src, static_cast<const uint8_t*>(pixels), pitch);
  level_changed(ctx, *t, face, l);
}

}  // namespace

bool log2_exact(GLsizei v, uint8_t* out) {
  if (v <= 0 || v > static_cast<GLsizei>(kMaxTexSize) || (v & (v - 1)) != 0) return false;
  uint8_t l = 0;
  while ((1 << l) < v) ++l;
  if (out) *out = l;
  return true;
}

bool image_target(Context& ctx, GLenum target, TextureObject** obj, uint32_t* face) {
  TextureUnit& u = ctx.texture.unit[ctx.texture.active];
  if (target == GL_TEXTURE_2D) {
    *obj = &ctx.texture.object[u.bound];
    *face = 0;
    return true;
  }
  if (!is_cube_face(target)) return false;
  *obj = &ctx.texture.object[u.bound_cube];
  *face = target - GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES;
  return true;
}

GLenum check_image_size(GLenum target, GLint level, GLsizei width, GLsizei height, GLint border, uint8_t* lw,
                        uint8_t* lh) {
  if (level < 0 || level > static_cast<GLint>(em::kMaxTexLog2) || border != 0) return GL_INVALID_VALUE;
  // Level n of a chain is at most max >> n on each side; ES 1.1 has no NPOT.
  const GLsizei limit = static_cast<GLsizei>(kMaxTexSize >> level);
  if (width > limit || height > limit || !log2_exact(width, lw) || !log2_exact(height, lh)) return GL_INVALID_VALUE;
  if (is_cube_face(target) && width != height) return GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

GLenum specify_level(Context& ctx, TextureObject& t, uint32_t face, uint32_t level, em::TexFormat format,
                     uint8_t lw, uint8_t lh) {
  if (!ctx.device) return GL_INVALID_OPERATION;
  // Level-0 size of the chain this level belongs to: a 1-texel dimension of
  // a level > 0 can come from any larger level 0, so take the other side's.
  // A level past the end of the chain (level 2 of a 1x2 texture) is not in
  // it however its size compares: it implies a larger chain.
  uint8_t lw0 = static_cast<uint8_t>(lw + level), lh0 = static_cast<uint8_t>(lh + level);
  if (t.bytes && t.format == format && level < chain_levels(t) && em::level_log2(t.log2_w, level) == lw &&
      em::level_log2(t.log2_h, level) == lh) {
    lw0 = t.log2_w;
    lh0 = t.log2_h;
  }
  if (lw0 > em::kMaxTexLog2 || lh0 > em::kMaxTexLog2) return GL_INVALID_VALUE;
  if (!ensure_chain(ctx, t, format, lw0, lh0)) return GL_OUT_OF_MEMORY;
  t.levels_defined[face] = static_cast<uint16_t>(t.levels_defined[face] | (1u << level));
  ctx.new_state |= kNewTexture;
  return GL_NO_ERROR;
}

bool level_size(const TextureObject& t, uint32_t face, uint32_t level, uint32_t* w, uint32_t* h) {
  if (!t.bytes || level >= em::kMaxTexLevels || !(t.levels_defined[face] & (1u << level))) return false;
  *w = 1u << em::level_log2(t.log2_w, level);
  *h = 1u << em::level_log2(t.log2_h, level);
  return true;
}

uint32_t level_addr(const TextureObject& t, uint32_t face, uint32_t level) {
  const uint32_t face_base =
      face ? em::face_offset(t.format, t.log2_w, chain_levels(t), face) : 0u;
  return t.addr + face_base + em::level_offset(t.format, t.log2_w, t.log2_h, level);
}

void drain(Context& ctx) {
  if (!ctx.device || !ctx.draws_since_finish) return;
  flush_vertices(ctx);
  note_device_status(ctx, ctx.device->finish());
  ctx.draws_since_finish = false;
}

void write_rows(Context& ctx, TextureObject& t, uint32_t face, uint32_t level, uint32_t x, uint32_t y, uint32_t w,
                uint32_t h, PixelLayout src, const uint8_t* pixels, uint32_t pitch) {
  drain(ctx);
  const PixelLayout dst = layout_of(t.format);
  const uint32_t bpp = em::texel_bytes(t.format);
  const uint32_t level_w = 1u << em::level_log2(t.log2_w, level);
  const uint32_t base = level_addr(t, face, level);
  if (src == dst && x == 0 && w == level_w && pitch == w * bpp) {
    // The common upload: whole rows in the stored format, one driver call.
    note_device_status(ctx, ctx.device->texture_upload(base + y * w * bpp, pixels, w * h * bpp));
    return;
  }
  if (src == dst) {
    for (uint32_t r = 0; r < h; ++r)
      note_device_status(ctx, ctx.device->texture_upload(base + ((y + r) * level_w + x) * bpp,
                                                         pixels + static_cast<size_t>(r) * pitch, w * bpp));
    return;
  }
  uint32_t* rgba = ctx.texture.row[0];
  if (x == 0 && w == level_w) {  // whole rows: contiguous in the level, batched
    RowWriter out(ctx, base + y * level_w * bpp, w * bpp);
    for (uint32_t r = 0; r < h; ++r) {
      unpack_rgba8(src, pixels + static_cast<size_t>(r) * pitch, w, rgba);
      pack_rgba8(dst, rgba, w, out.next());
    }
    return;
  }
  auto* row = reinterpret_cast<uint8_t*>(ctx.texture.row[1]);
  for (uint32_t r = 0; r < h; ++r) {
    unpack_rgba8(src, pixels + static_cast<size_t>(r) * pitch, w, rgba);
    pack_rgba8(dst, rgba, w, row);
    note_device_status(ctx, ctx.device->texture_upload(base + ((y + r) * level_w + x) * bpp, row, w * bpp));
  }
}

void level_changed(Context& ctx, TextureObject& t, uint32_t face, uint32_t level) {
  if (level == 0 && t.generate_mipmap) generate_mipmap(ctx, t, face);
}

void generate_mipmap(Context& ctx, TextureObject& t, uint32_t face) {
  if (!t.bytes || !ctx.device) return;
  drain(ctx);
  const PixelLayout layout = layout_of(t.format);
  const uint32_t bpp = em::texel_bytes(t.format);
  uint32_t* a = ctx.texture.row[0];
  uint32_t* b = ctx.texture.row[1];
  // The third row holds the raw texels of a source row, then its RGBA8 half
  // width result (which fits in the first half of that row: the source rows
  // are consumed before it is written).
  uint32_t* scratch = ctx.texture.row[2];
  for (uint32_t l = 1; l < chain_levels(t); ++l) {
    const uint32_t sw = 1u << em::level_log2(t.log2_w, l - 1), sh = 1u << em::level_log2(t.log2_h, l - 1);
    const uint32_t dw = 1u << em::level_log2(t.log2_w, l), dh = 1u << em::level_log2(t.log2_h, l);
    const uint32_t dst = level_addr(t, face, l);
    for (uint32_t y = 0; y < dh; ++y) {
      const uint32_t y0 = sh > 1 ? 2 * y : 0, y1 = sh > 1 ? 2 * y + 1 : 0;
      if (!read_level_row(ctx, t, face, l - 1, y0, a, scratch) ||
          !read_level_row(ctx, t, face, l - 1, y1, b, scratch))
        return;
      for (uint32_t x = 0; x < dw; ++x) {
        const uint32_t x0 = sw > 1 ? 2 * x : 0, x1 = sw > 1 ? 2 * x + 1 : 0;
        a[x] = avg(a[x0], a[x1], b[x0], b[x1]);  // x <= x0: a[x0], a[x1] are read before a[x] is written
      }
      pack_rgba8(layout, a, dw, reinterpret_cast<uint8_t*>(scratch));
      note_device_status(ctx, ctx.device->texture_upload(dst + y * dw * bpp, scratch, dw * bpp));
    }
    t.levels_defined[face] = static_cast<uint16_t>(t.levels_defined[face] | (1u << l));
  }
  ctx.new_state |= kNewTexture;
}

uint32_t usable_levels(const TextureObject& t) {
  if (t.bytes == 0) return 0;
  const uint32_t chain = chain_levels(t);
  const uint32_t want = is_mipmap_filter(t.min_filter) ? (1u << chain) - 1u : 1u;
  for (uint32_t f = 0; f < faces_of(t); ++f)
    if ((t.levels_defined[f] & want) != want) return 0;
  if (faces_of(t) > 1 && t.log2_w != t.log2_h) return 0;
  return is_mipmap_filter(t.min_filter) ? chain : 1u;
}

bool derive_sampler(const Context& ctx, uint32_t unit_index, ddi::TextureUnitState* hw) {
  const TextureUnit& unit = ctx.texture.unit[unit_index];
  const bool cube = unit.enabled_cube;
  const TextureObject& t = ctx.texture.object[cube ? unit.bound_cube : unit.bound];
  const uint32_t levels = cube || unit.enabled ? usable_levels(t) : 0;
  hw->enable = levels > 0;
  if (!hw->enable) return false;
  hw->base = t.addr;
  hw->format = t.format;
  hw->log2_w = t.log2_w;
  hw->log2_h = t.log2_h;
  hw->cube = cube;
  // The faces of a cube map lie full chains apart (face_offset()), which
  // the device derives from LEVELS; a non-mipmap filter reads level 0 only.
  hw->levels = static_cast<uint8_t>(cube ? chain_levels(t) : levels);
  hw->wrap_s = t.wrap_s == GL_REPEAT ? em::TexWrap::REPEAT : em::TexWrap::CLAMP_TO_EDGE;
  hw->wrap_t = t.wrap_t == GL_REPEAT ? em::TexWrap::REPEAT : em::TexWrap::CLAMP_TO_EDGE;
  switch (t.min_filter) {
    case GL_NEAREST: hw->min_filter = em::TexMinFilter::NEAREST; break;
    case GL_LINEAR: hw->min_filter = em::TexMinFilter::LINEAR; break;
    case GL_NEAREST_MIPMAP_NEAREST: hw->min_filter = em::TexMinFilter::NEAREST_MIPMAP_NEAREST; break;
    case GL_LINEAR_MIPMAP_NEAREST: hw->min_filter = em::TexMinFilter::LINEAR_MIPMAP_NEAREST; break;
    case GL_NEAREST_MIPMAP_LINEAR: hw->min_filter = em::TexMinFilter::NEAREST_MIPMAP_LINEAR; break;
    default: hw->min_filter = em::TexMinFilter::LINEAR_MIPMAP_LINEAR; break;
  }
  hw->mag_filter = t.mag_filter == GL_NEAREST ? em::TexMagFilter::NEAREST : em::TexMagFilter::LINEAR;
  return true;
}

void init_textures(Context& ctx) {
  TextureObject* obj = ctx.texture.object;
  obj[0].allocated = obj[kDefaultCube].allocated = true;
  obj[0].target = GL_TEXTURE_2D;
  obj[kDefaultCube].target = GL_TEXTURE_CUBE_MAP_OES;
}

void release_textures(Context& ctx) {
  for (TextureObject& t : ctx.texture.object)
    if (t.bytes && ctx.device) ctx.device->texture_free(t.addr);
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glActiveTexture(GLenum texture) {
  GLES_CONTEXT_OR_RETURN();
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + gles::kTexUnits) return gles::set_error(*ctx, GL_INVALID_ENUM);
  ctx->texture.active = texture - GL_TEXTURE0;
}

GL_API void GL_APIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  GLES_CONTEXT_OR_RETURN();
  gles::gen_names(*ctx, ctx->texture.object, gles::kMaxTextures, n, textures);
}

GL_API void GL_APIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    const uint32_t slot = textures[k] ? gles::texture_slot(ctx->texture, textures[k]) : 0;
    if (!slot) continue;  // 0 and unused names are ignored
    for (gles::TextureUnit& u : ctx->texture.unit) {
      if (u.bound == slot) u.bound = 0;
      if (u.bound_cube == slot) u.bound_cube = gles::kDefaultCube;
    }
    gles::texture_deleted(*ctx, slot);
    gles::release_storage(*ctx, ctx->texture.object[slot]);
    ctx->texture.object[slot] = gles::TextureObject{};
    ctx->new_state |= gles::kNewTexture;
  }
}

GL_API void GL_APIENTRY glBindTexture(GLenum target, GLuint texture) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_TEXTURE_2D && target != GL_TEXTURE_CUBE_MAP_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::TextureState& ts = ctx->texture;
  uint32_t slot = target == GL_TEXTURE_2D ? 0 : gles::kDefaultCube;
  if (texture != 0) {
    slot = gles::bind_slot(ts.object, gles::kMaxTextures, texture);  // an unused name creates the object
    if (slot == UINT32_MAX) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
    gles::TextureObject& t = ts.object[slot];
    if (t.target != 0 && t.target != target) return gles::set_error(*ctx, GL_INVALID_OPERATION);
    t.target = target;
  }
  gles::TextureUnit& u = ts.unit[ts.active];
  gles::update(*ctx, target == GL_TEXTURE_2D ? u.bound : u.bound_cube, slot, gles::kNewTexture);
}

GL_API GLboolean GL_APIENTRY glIsTexture(GLuint texture) {
  GLES_CONTEXT_OR_RETURN(GL_FALSE);
  // A generated name is an object only once bound (GL and Mesa).
  const uint32_t slot = texture ? gles::texture_slot(ctx->texture, texture) : 0;
  return slot && ctx->texture.object[slot].target != 0 ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                                     GLint border, GLenum format, GLenum type, const void* pixels) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_image(*ctx, target, level, internalformat, width, height, border, format, type, pixels);
}

GL_API void GL_APIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                        GLsizei height, GLenum format, GLenum type, const void* pixels) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_sub_image(*ctx, target, level, xoffset, yoffset, width, height, format, type, pixels);
}

GL_API void GL_APIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, {gles::Kind::kInt, &param, false});
}

GL_API void GL_APIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, {gles::Kind::kFloat, &param, false});
}

GL_API void GL_APIENTRY glTexParameterx(GLenum target, GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, {gles::Kind::kFixed, &param, false});
}

GL_API void GL_APIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, {gles::Kind::kInt, params, true});
}

GL_API void GL_APIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, {gles::Kind::kFloat, params, true});
}

GL_API void GL_APIENTRY glTexParameterxv(GLenum target, GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, {gles::Kind::kFixed, params, true});
}

GL_API void GL_APIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  gles::get_tex_parameter(target, pname, params, [](GLint v, bool) { return v; });
}

GL_API void GL_APIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  gles::get_tex_parameter(target, pname, params, [](GLint v, bool) { return static_cast<GLfloat>(v); });
}

GL_API void GL_APIENTRY glGetTexParameterxv(GLenum target, GLenum pname, GLfixed* params) {
  // Enums come back unscaled, the crop rectangle in 16.16 (saturated).
  gles::get_tex_parameter(target, pname, params, [](GLint v, bool number) -> GLfixed {
    if (!number) return v;
    if (v > 32767) return 0x7FFFFFFF;
    if (v < -32768) return -0x7FFFFFFF - 1;
    return static_cast<GLfixed>(static_cast<uint32_t>(v) << 16);
  });
}

GL_API void GL_APIENTRY glGenerateMipmapOES(GLenum target) {
  GLES_CONTEXT_OR_RETURN();
  gles::TextureObject* t = gles::parameter_object(*ctx, target);
  if (!t) return gles::set_error(*ctx, GL_INVALID_ENUM);
  // A cube map needs six square level-0 faces of one format (the
  // OES_framebuffer_object rule); a 2D texture a level 0.
  const uint32_t faces = gles::faces_of(*t);
  for (uint32_t f = 0; f < faces; ++f)
    if (!t->bytes || !(t->levels_defined[f] & 1u)) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  if (t->compressed) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  for (uint32_t f = 0; f < faces; ++f) gles::generate_mipmap(*ctx, *t, f);
}

}  // extern "C"
