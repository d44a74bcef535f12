// Texture objects (a fixed pool; the name is the pool index, 0 the default
// texture), glTexImage2D upload into the mip-chain layout of
// hw_regs/texture_layout.h, and the sampler and texture-environment state.
//
// The chain's geometry (format, level-0 size) comes from the first level the
// application specifies; graphics memory for the whole chain is allocated
// then, so later levels upload in place. A level that does not fit that
// geometry restarts the chain with the new one, which is how GL treats it
// too: the other levels no longer make a complete texture.
#include <GLES/gl.h>

#include "context.h"
#include "hw_regs/texture_layout.h"
#include "setters.h"

namespace gles {

namespace em = hw::emdavid;

namespace {

bool log2_exact(GLsizei v, uint8_t* out) {
  if (v <= 0 || (v & (v - 1)) != 0) return false;
  uint8_t l = 0;
  while ((1 << l) < v) ++l;
  *out = l;
  return true;
}

// The hardware format for a GL format/type pair; false: INVALID_OPERATION.
bool hw_format(GLenum format, GLenum type, em::TexFormat* out) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      switch (format) {
        case GL_RGBA: *out = em::TexFormat::RGBA8888; return true;
        case GL_RGB: *out = em::TexFormat::RGB888; return true;
        case GL_LUMINANCE: *out = em::TexFormat::L8; return true;
        case GL_ALPHA: *out = em::TexFormat::A8; return true;
        case GL_LUMINANCE_ALPHA: *out = em::TexFormat::LA88; return true;
        default: return false;
      }
    case GL_UNSIGNED_SHORT_5_6_5: *out = em::TexFormat::RGB565; return format == GL_RGB;
    case GL_UNSIGNED_SHORT_4_4_4_4: *out = em::TexFormat::RGBA4444; return format == GL_RGBA;
    case GL_UNSIGNED_SHORT_5_5_5_1: *out = em::TexFormat::RGBA5551; return format == GL_RGBA;
    default: return false;
  }
}

bool is_format(GLenum f) {
  return f == GL_RGBA || f == GL_RGB || f == GL_LUMINANCE || f == GL_ALPHA || f == GL_LUMINANCE_ALPHA;
}

bool is_type(GLenum t) {
  return t == GL_UNSIGNED_BYTE || t == GL_UNSIGNED_SHORT_5_6_5 || t == GL_UNSIGNED_SHORT_4_4_4_4 ||
         t == GL_UNSIGNED_SHORT_5_5_5_1;
}

TextureObject& bound_object(Context& ctx) { return ctx.texture.object[ctx.texture.unit[ctx.texture.active].bound]; }

// Before graphics memory that queued triangles may sample is rewritten or
// freed, they are rendered.
void drain(Context& ctx) {
  if (!ctx.device || !ctx.draws_since_finish) return;
  flush_vertices(ctx);
  note_device_status(ctx, ctx.device->finish());
  ctx.draws_since_finish = false;
}

void release_storage(Context& ctx, TextureObject& t) {
  if (t.bytes && ctx.device) {
    drain(ctx);
    ctx.device->texture_free(t.addr);
  }
  t.addr = t.bytes = 0;
  t.levels_defined = 0;
}

// Makes t's chain match (format, lw0, lh0); false if graphics memory is full.
bool ensure_chain(Context& ctx, TextureObject& t, em::TexFormat format, uint8_t lw0, uint8_t lh0) {
  if (t.bytes && t.format == format && t.log2_w == lw0 && t.log2_h == lh0) return true;
  release_storage(ctx, t);
  const uint32_t levels = (lw0 > lh0 ? lw0 : lh0) + 1u;
  const uint32_t bytes = em::texture_bytes(format, lw0, lh0, levels);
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
  return true;
}

void tex_image(Context& ctx, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border,
               GLenum format, GLenum type, const void* pixels) {
  if (!is_format(format) || !is_type(type)) return set_error(ctx, GL_INVALID_ENUM);
  uint8_t lw = 0, lh = 0;
  if (level < 0 || level >= static_cast<GLint>(em::kMaxTexLevels) || border != 0 || !log2_exact(width, &lw) ||
      !log2_exact(height, &lh) || width > static_cast<GLsizei>(kMaxTexSize) ||
      height > static_cast<GLsizei>(kMaxTexSize))
    return set_error(ctx, GL_INVALID_VALUE);
  em::TexFormat hw;
  if (static_cast<GLenum>(internalformat) != format || !hw_format(format, type, &hw))
    return set_error(ctx, GL_INVALID_OPERATION);
  // Level-0 size of the chain this level belongs to: a 1-texel dimension of
  // a level > 0 can come from any larger level 0, so take the other side's.
  const uint32_t l = static_cast<uint32_t>(level);
  TextureObject& t = bound_object(ctx);
  uint8_t lw0 = static_cast<uint8_t>(lw + l), lh0 = static_cast<uint8_t>(lh + l);
  if (t.bytes && t.format == hw && em::level_log2(t.log2_w, l) == lw && em::level_log2(t.log2_h, l) == lh) {
    lw0 = t.log2_w;
    lh0 = t.log2_h;
  }
  if (lw0 > em::kMaxTexLog2 || lh0 > em::kMaxTexLog2) return set_error(ctx, GL_INVALID_VALUE);
  if (!ctx.device) return set_error(ctx, GL_INVALID_OPERATION);
  if (!ensure_chain(ctx, t, hw, lw0, lh0)) return set_error(ctx, GL_OUT_OF_MEMORY);
  if (pixels) {
    drain(ctx);
    const uint32_t row = em::texel_bytes(hw) * static_cast<uint32_t>(width);
    const uint32_t align = static_cast<uint32_t>(ctx.pixel_store.unpack_alignment);
    const uint32_t stride = (row + align - 1) / align * align;
    const uint32_t dst = t.addr + em::level_offset(hw, t.log2_w, t.log2_h, l);
    const auto* src = static_cast<const uint8_t*>(pixels);
    if (stride == row) {
      note_device_status(ctx, ctx.device->texture_upload(dst, src, row * static_cast<uint32_t>(height)));
    } else {
      for (GLsizei y = 0; y < height; ++y)
        note_device_status(ctx, ctx.device->texture_upload(dst + static_cast<uint32_t>(y) * row,
                                                           src + static_cast<size_t>(y) * stride, row));
    }
  }
  t.levels_defined = static_cast<uint16_t>(t.levels_defined | (1u << l));
  ctx.new_state |= kNewTexture;
}

bool is_wrap(GLenum w) { return w == GL_REPEAT || w == GL_CLAMP_TO_EDGE; }
bool is_min_filter(GLenum f) {
  return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST ||
         f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR;
}

void tex_parameter(Context& ctx, GLenum target, GLenum pname, GLenum v) {
  if (target != GL_TEXTURE_2D) return set_error(ctx, GL_INVALID_ENUM);
  TextureObject& t = bound_object(ctx);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!is_min_filter(v)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, t.min_filter, v, kNewTexture);
    case GL_TEXTURE_MAG_FILTER:
      if (v != GL_NEAREST && v != GL_LINEAR) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, t.mag_filter, v, kNewTexture);
    case GL_TEXTURE_WRAP_S:
      if (!is_wrap(v)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, t.wrap_s, v, kNewTexture);
    case GL_TEXTURE_WRAP_T:
      if (!is_wrap(v)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, t.wrap_t, v, kNewTexture);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

bool is_env_mode(GLenum m) {
  return m == GL_MODULATE || m == GL_REPLACE || m == GL_DECAL || m == GL_BLEND || m == GL_ADD || m == GL_COMBINE;
}
bool is_combine(GLenum f, bool alpha) {
  switch (f) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT: return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: return !alpha;
    default: return false;
  }
}
bool is_source(GLenum s) { return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS; }
bool is_operand(GLenum op, bool alpha) {
  if (op == GL_SRC_ALPHA || op == GL_ONE_MINUS_SRC_ALPHA) return true;
  return !alpha && (op == GL_SRC_COLOR || op == GL_ONE_MINUS_SRC_COLOR);
}

void tex_env(Context& ctx, GLenum target, GLenum pname, const GLfloat* p, bool vector) {
  if (target != GL_TEXTURE_ENV) return set_error(ctx, GL_INVALID_ENUM);
  TexEnv& env = ctx.texture.unit[ctx.texture.active].env;
  if (pname == GL_TEXTURE_ENV_COLOR) {
    if (!vector) return set_error(ctx, GL_INVALID_ENUM);
    float c[4];
    for (int i = 0; i < 4; ++i) c[i] = p[i] < 0.0f ? 0.0f : (p[i] > 1.0f ? 1.0f : p[i]);
    return update_array(ctx, env.color, c, kNewTexture);
  }
  const GLenum e = enum_param(p[0]);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (!is_env_mode(e)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.mode, e, kNewTexture);
    case GL_COMBINE_RGB:
      if (!is_combine(e, false)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.combine_rgb, e, kNewTexture);
    case GL_COMBINE_ALPHA:
      if (!is_combine(e, true)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.combine_alpha, e, kNewTexture);
    case GL_SRC0_RGB:
    case GL_SRC1_RGB:
    case GL_SRC2_RGB:
      if (!is_source(e)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.src_rgb[pname - GL_SRC0_RGB], e, kNewTexture);
    case GL_SRC0_ALPHA:
    case GL_SRC1_ALPHA:
    case GL_SRC2_ALPHA:
      if (!is_source(e)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.src_alpha[pname - GL_SRC0_ALPHA], e, kNewTexture);
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
      if (!is_operand(e, false)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.op_rgb[pname - GL_OPERAND0_RGB], e, kNewTexture);
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA:
      if (!is_operand(e, true)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.op_alpha[pname - GL_OPERAND0_ALPHA], e, kNewTexture);
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (p[0] != 1.0f && p[0] != 2.0f && p[0] != 4.0f) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, pname == GL_RGB_SCALE ? env.rgb_scale : env.alpha_scale, p[0], kNewTexture);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glActiveTexture(GLenum texture) {
  GLES_CONTEXT_OR_RETURN();
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + gles::kTexUnits) return gles::set_error(*ctx, GL_INVALID_ENUM);
  ctx->texture.active = texture - GL_TEXTURE0;
}

GL_API void GL_APIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::TextureObject* obj = ctx->texture.object;
  uint32_t free_count = 0;
  for (uint32_t i = 1; i < gles::kMaxTextures; ++i) free_count += obj[i].allocated ? 0 : 1;
  if (static_cast<uint32_t>(n) > free_count) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  uint32_t next = 1;
  for (GLsizei k = 0; k < n; ++k) {
    while (obj[next].allocated) ++next;
    obj[next] = gles::TextureObject{};
    obj[next].allocated = true;
    textures[k] = next;
  }
}

GL_API void GL_APIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    const GLuint name = textures[k];
    if (name == 0 || name >= gles::kMaxTextures || !ctx->texture.object[name].allocated) continue;  // GL ignores these
    for (gles::TextureUnit& u : ctx->texture.unit)
      if (u.bound == name) {
        u.bound = 0;
        ctx->new_state |= gles::kNewTexture;
      }
    gles::release_storage(*ctx, ctx->texture.object[name]);
    ctx->texture.object[name] = gles::TextureObject{};
  }
}

GL_API void GL_APIENTRY glBindTexture(GLenum target, GLuint texture) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_TEXTURE_2D) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (texture >= gles::kMaxTextures) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  gles::TextureObject& t = ctx->texture.object[texture];
  if (texture != 0 && !t.allocated) {  // binding an unused name creates the object
    t = gles::TextureObject{};
    t.allocated = true;
  }
  gles::update(*ctx, ctx->texture.unit[ctx->texture.active].bound, texture, gles::kNewTexture);
}

GL_API void GL_APIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                                     GLint border, GLenum format, GLenum type, const void* pixels) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_TEXTURE_2D) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::tex_image(*ctx, level, internalformat, width, height, border, format, type, pixels);
}

GL_API void GL_APIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, static_cast<GLenum>(param));
}

GL_API void GL_APIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_parameter(*ctx, target, pname, gles::enum_param(param));
}

GL_API void GL_APIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, &param, false);
}

GL_API void GL_APIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  GLES_CONTEXT_OR_RETURN();
  const auto f = static_cast<GLfloat>(param);
  gles::tex_env(*ctx, target, pname, &f, false);
}

GL_API void GL_APIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, params, true);
}

}  // extern "C"
