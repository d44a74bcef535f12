// OES_framebuffer_object with OES_packed_depth_stencil, OES_depth24 and
// OES_stencil8: framebuffer and renderbuffer objects from fixed pools,
// attachments of renderbuffers and of level 0 of 2D textures and cube
// faces, completeness, and the device render target (ddi::RenderTarget)
// they describe. Renderbuffer storage comes from the driver's graphics-
// memory heap; a colour attachment that is a texture level is rendered in
// place (hw_regs/texture_layout.h: FB pixel words are texel words).
//
// The device's target is rebound in validate() (kNewFramebuffer), so every
// draw, clear and read goes to what is bound then; Device::bind_target
// renders what is queued for the old target and flushes its pixels, which
// is what makes a texture rendered to readable by the sampler afterwards.
#include "fbo.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <initializer_list>

#include "context.h"
#include "object_names.h"
#include "setters.h"
#include "texture.h"

namespace gles {

namespace em = hw::emdavid;

namespace {

// The pools' name lookups (object_names.h).
uint32_t rb_slot(const Context& ctx, GLuint name) { return find_slot(ctx.framebuffer.rb, kMaxRenderbuffers, name); }
uint32_t fb_slot(const Context& ctx, GLuint name) { return find_slot(ctx.framebuffer.fb, kMaxFramebuffers, name); }

// R, G, B, A bits of each em::ColorFormat, in its order.
constexpr GLint kColorBits[4][4] = {{8, 8, 8, 8}, {5, 6, 5, 0}, {4, 4, 4, 4}, {5, 5, 5, 1}};

bool is_depth_format(GLenum f) { return f == GL_DEPTH_COMPONENT16_OES || f == GL_DEPTH_COMPONENT24_OES; }
bool is_stencil_format(GLenum f) { return f == GL_STENCIL_INDEX8_OES; }
bool is_packed_format(GLenum f) { return f == GL_DEPTH24_STENCIL8_OES; }

// Colour format of a renderbuffer storage format; false: not a colour one.
bool color_format(GLenum f, em::ColorFormat* out) {
  switch (f) {
    case GL_RGBA4_OES: *out = em::ColorFormat::RGBA4444; return true;
    case GL_RGB5_A1_OES: *out = em::ColorFormat::RGBA5551; return true;
    case GL_RGB565_OES: *out = em::ColorFormat::RGB565; return true;
    case GL_RGBA8_OES: *out = em::ColorFormat::RGBA8888; return true;
    default: return false;
  }
}

// Colour format a texture level renders as; false: the texture format is
// not one the device renders to.
bool color_format(em::TexFormat f, em::ColorFormat* out) {
  switch (f) {
    case em::TexFormat::RGBA8888: *out = em::ColorFormat::RGBA8888; return true;
    case em::TexFormat::RGB565: *out = em::ColorFormat::RGB565; return true;
    case em::TexFormat::RGBA4444: *out = em::ColorFormat::RGBA4444; return true;
    case em::TexFormat::RGBA5551: *out = em::ColorFormat::RGBA5551; return true;
    default: return false;
  }
}

Framebuffer* bound_framebuffer(Context& ctx) {
  return ctx.framebuffer.bound ? &ctx.framebuffer.fb[ctx.framebuffer.bound] : nullptr;
}

Attachment* attachment_point(Framebuffer& fb, GLenum attachment) {
  switch (attachment) {
    case GL_COLOR_ATTACHMENT0_OES: return &fb.color;
    case GL_DEPTH_ATTACHMENT_OES: return &fb.depth;
    case GL_STENCIL_ATTACHMENT_OES: return &fb.stencil;
    default: return nullptr;
  }
}

// One attachment's contribution to completeness and to the target.
struct Resolved {
  bool present = false;
  uint32_t width = 0, height = 0;
  uint32_t addr = 0;
  bool color = false, depth = false, stencil = false;  // what the image holds
  em::ColorFormat color_format = em::ColorFormat::RGBA8888;
  bool renderable = true;  // false: GL would render it, this device cannot (UNSUPPORTED)
};

// GL_FRAMEBUFFER_COMPLETE_OES or GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES.
GLenum resolve(const Context& ctx, const Attachment& a, Resolved* r) {
  if (a.type == GL_NONE_OES) return GL_FRAMEBUFFER_COMPLETE_OES;
  r->present = true;
  if (a.type == GL_RENDERBUFFER_OES) {
    const Renderbuffer& rb = ctx.framebuffer.rb[a.slot];
    if (!rb.bytes) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES;
    r->width = static_cast<uint32_t>(rb.width);
    r->height = static_cast<uint32_t>(rb.height);
    r->addr = rb.addr;
    r->color = color_format(rb.internal_format, &r->color_format);
    r->depth = is_depth_format(rb.internal_format) || is_packed_format(rb.internal_format);
    r->stencil = is_stencil_format(rb.internal_format) || is_packed_format(rb.internal_format);
    return GL_FRAMEBUFFER_COMPLETE_OES;
  }
  const TextureObject& t = ctx.texture.object[a.slot];
  uint32_t w = 0, h = 0;
  if (!level_size(t, a.face, static_cast<uint32_t>(a.level), &w, &h)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES;
  r->width = w;
  r->height = h;
  r->addr = level_addr(t, a.face, static_cast<uint32_t>(a.level));
  const GLenum base = base_format(t.format);
  // ES: only RGB and RGBA textures are colour-renderable; of those, the
  // device renders the 16- and 32-bit formats, not RGB888.
  r->color = base == GL_RGB || base == GL_RGBA;
  r->renderable = !r->color || color_format(t.format, &r->color_format);
  return GL_FRAMEBUFFER_COMPLETE_OES;
}

// The completeness of fb per OES_framebuffer_object 4.4.4, and the target.
GLenum check_framebuffer(const Context& ctx, const Framebuffer& fb, ddi::RenderTarget* target) {
  Resolved c, d, s;
  if (resolve(ctx, fb.color, &c) != GL_FRAMEBUFFER_COMPLETE_OES || resolve(ctx, fb.depth, &d) != GL_FRAMEBUFFER_COMPLETE_OES ||
      resolve(ctx, fb.stencil, &s) != GL_FRAMEBUFFER_COMPLETE_OES)
    return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES;
  // Each attachment point takes images of its kind only.
  if ((c.present && !c.color) || (d.present && !d.depth) || (s.present && !s.stencil))
    return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES;
  if (!c.present && !d.present && !s.present) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_OES;
  const Resolved* first = c.present ? &c : (d.present ? &d : &s);
  for (const Resolved* r : {&c, &d, &s})
    if (r->present && (r->width != first->width || r->height != first->height))
      return GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_OES;
  // The device has one depth/stencil word per pixel: depth and stencil must
  // come from the same image when both are attached (a packed one).
  if (d.present && s.present && d.addr != s.addr) return GL_FRAMEBUFFER_UNSUPPORTED_OES;
  if (!c.renderable) return GL_FRAMEBUFFER_UNSUPPORTED_OES;
  ddi::RenderTarget& t = *target;
  t = ddi::RenderTarget{};
  t.width = static_cast<uint16_t>(first->width);
  t.height = static_cast<uint16_t>(first->height);
  t.has_color = c.present;
  if (c.present) t.color = {c.addr, c.width * ddi::color_bytes(c.color_format), c.color_format};
  const Resolved* z = d.present ? &d : (s.present ? &s : nullptr);
  t.has_depth = z != nullptr;
  if (z) t.depth = {z->addr, z->width * 4u, em::DepthFormat::Z24S8};
  return GL_FRAMEBUFFER_COMPLETE_OES;
}

void detach_where(Context& ctx, GLenum type, uint32_t slot) {
  for (Framebuffer& fb : ctx.framebuffer.fb)
    for (Attachment* a : {&fb.color, &fb.depth, &fb.stencil})
      if (a->type == type && a->slot == slot) {
        *a = Attachment{};
        ctx.new_state |= kNewFramebuffer;
      }
}

void free_storage(Context& ctx, Renderbuffer& rb) {
  if (rb.bytes && ctx.device) {
    drain(ctx);
    ctx.device->texture_free(rb.addr);
  }
  rb.addr = rb.bytes = 0;
}

// Bits per component of a renderbuffer's storage, as the device keeps it.
GLint component_bits(GLenum format, GLenum pname) {
  em::ColorFormat cf;
  if (color_format(format, &cf)) {
    const GLint* b = kColorBits[static_cast<uint32_t>(cf)];
    switch (pname) {
      case GL_RENDERBUFFER_RED_SIZE_OES: return b[0];
      case GL_RENDERBUFFER_GREEN_SIZE_OES: return b[1];
      case GL_RENDERBUFFER_BLUE_SIZE_OES: return b[2];
      case GL_RENDERBUFFER_ALPHA_SIZE_OES: return b[3];
      default: return 0;
    }
  }
  // Depth and stencil formats share the device's Z24S8 word.
  if (pname == GL_RENDERBUFFER_DEPTH_SIZE_OES) return is_depth_format(format) || is_packed_format(format) ? 24 : 0;
  if (pname == GL_RENDERBUFFER_STENCIL_SIZE_OES) return is_stencil_format(format) || is_packed_format(format) ? 8 : 0;
  return 0;
}

}  // namespace

void derive_framebuffer(Context& ctx) {
  FramebufferState& fs = ctx.framebuffer;
  if (!ctx.device) return;
  ddi::RenderTarget target;
  if (fs.bound == 0) {
    fs.status = GL_FRAMEBUFFER_COMPLETE_OES;
    target = ctx.window;  // the current EGL surface's back buffer
    if (!target.has_color && !target.has_depth) return;  // surfaceless: nothing to draw to
  } else {
    fs.status = check_framebuffer(ctx, fs.fb[fs.bound], &target);
    if (fs.status != GL_FRAMEBUFFER_COMPLETE_OES) return;  // nothing is drawn until it is complete
  }
  flush_vertices(ctx);
  note_device_status(ctx, ctx.device->bind_target(target));
}

bool framebuffer_ready(Context& ctx) {
  validate(ctx);
  return ctx.framebuffer.status == GL_FRAMEBUFFER_COMPLETE_OES;
}

FramebufferBits framebuffer_bits(const Context& ctx) {
  FramebufferBits bits{0, 0, 0, 0, 0, 0};
  const FramebufferState& fs = ctx.framebuffer;
  bool has_color = false;
  em::ColorFormat color = em::ColorFormat::RGBA8888;
  if (fs.bound == 0) {
    const ddi::RenderTarget& w = ctx.window;  // the EGL surface's buffers (none when surfaceless)
    has_color = w.has_color;
    color = w.color.format;
    if (w.has_depth) {
      const bool z24s8 = w.depth.format == em::DepthFormat::Z24S8;
      bits.depth = z24s8 ? 24 : 32;
      bits.stencil = z24s8 ? 8 : 0;
    }
  } else {
    const Framebuffer& fb = fs.fb[fs.bound];
    Resolved c, d, st;
    has_color = resolve(ctx, fb.color, &c) == GL_FRAMEBUFFER_COMPLETE_OES && c.present && c.color && c.renderable;
    color = c.color_format;
    if (resolve(ctx, fb.depth, &d) == GL_FRAMEBUFFER_COMPLETE_OES && d.depth) bits.depth = 24;
    if (resolve(ctx, fb.stencil, &st) == GL_FRAMEBUFFER_COMPLETE_OES && st.stencil) bits.stencil = 8;
  }
  if (has_color) {
    const GLint* b = kColorBits[static_cast<uint32_t>(color)];
    bits.r = b[0];
    bits.g = b[1];
    bits.b = b[2];
    bits.a = b[3];
  }
  return bits;
}

void texture_deleted(Context& ctx, uint32_t slot) { detach_where(ctx, GL_TEXTURE, slot); }

void release_renderbuffers(Context& ctx) {
  for (Renderbuffer& rb : ctx.framebuffer.rb)
    if (rb.bytes && ctx.device) ctx.device->texture_free(rb.addr);
}

}  // namespace gles

extern "C" {

GL_API GLboolean GL_APIENTRY glIsRenderbufferOES(GLuint renderbuffer) {
  GLES_CONTEXT_OR_RETURN(GL_FALSE);
  const uint32_t slot = renderbuffer ? gles::rb_slot(*ctx, renderbuffer) : 0;
  return slot && ctx->framebuffer.rb[slot].bound_once ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glBindRenderbufferOES(GLenum target, GLuint renderbuffer) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_RENDERBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  const uint32_t slot = gles::bind_slot(ctx->framebuffer.rb, gles::kMaxRenderbuffers, renderbuffer);
  if (slot == UINT32_MAX) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  ctx->framebuffer.rb[slot].bound_once = slot != 0;
  ctx->framebuffer.bound_renderbuffer = slot;
}

GL_API void GL_APIENTRY glDeleteRenderbuffersOES(GLsizei n, const GLuint* renderbuffers) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::FramebufferState& fs = ctx->framebuffer;
  for (GLsizei k = 0; k < n; ++k) {
    const uint32_t slot = renderbuffers[k] ? gles::rb_slot(*ctx, renderbuffers[k]) : 0;
    if (!slot) continue;
    if (fs.bound_renderbuffer == slot) fs.bound_renderbuffer = 0;
    gles::detach_where(*ctx, GL_RENDERBUFFER_OES, slot);
    gles::free_storage(*ctx, fs.rb[slot]);
    fs.rb[slot] = gles::Renderbuffer{};
  }
}

GL_API void GL_APIENTRY glGenRenderbuffersOES(GLsizei n, GLuint* renderbuffers) {
  GLES_CONTEXT_OR_RETURN();
  gles::gen_names(*ctx, ctx->framebuffer.rb, gles::kMaxRenderbuffers, n, renderbuffers);
}

GL_API void GL_APIENTRY glRenderbufferStorageOES(GLenum target, GLenum internalformat, GLsizei width,
                                                 GLsizei height) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_RENDERBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  hw::emdavid::ColorFormat cf;
  const bool color = gles::color_format(internalformat, &cf);
  if (!color && !gles::is_depth_format(internalformat) && !gles::is_stencil_format(internalformat) &&
      !gles::is_packed_format(internalformat))
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  const auto max = static_cast<GLsizei>(hw::emdavid::kMaxTargetSide);
  if (width < 0 || height < 0 || width > max || height > max) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::FramebufferState& fs = ctx->framebuffer;
  if (fs.bound_renderbuffer == 0) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  if (!ctx->device) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  gles::Renderbuffer& rb = fs.rb[fs.bound_renderbuffer];
  gles::free_storage(*ctx, rb);
  rb.internal_format = internalformat;
  rb.width = rb.height = 0;
  ctx->new_state |= gles::kNewFramebuffer;
  if (width == 0 || height == 0) return;
  const uint32_t bpp = color ? ddi::color_bytes(cf) : 4u;
  const uint32_t bytes = static_cast<uint32_t>(width) * static_cast<uint32_t>(height) * bpp;
  const ddi::Status s = ctx->device->texture_alloc(bytes, &rb.addr);
  if (s != ddi::Status::ok) {
    rb.addr = 0;
    return gles::note_device_status(*ctx, s);  // GL_OUT_OF_MEMORY
  }
  rb.bytes = bytes;
  rb.width = width;
  rb.height = height;
}

GL_API void GL_APIENTRY glGetRenderbufferParameterivOES(GLenum target, GLenum pname, GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_RENDERBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  const gles::FramebufferState& fs = ctx->framebuffer;
  const gles::Renderbuffer& rb = fs.rb[fs.bound_renderbuffer];
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH_OES:
    case GL_RENDERBUFFER_HEIGHT_OES:
    case GL_RENDERBUFFER_INTERNAL_FORMAT_OES:
    case GL_RENDERBUFFER_RED_SIZE_OES:
    case GL_RENDERBUFFER_GREEN_SIZE_OES:
    case GL_RENDERBUFFER_BLUE_SIZE_OES:
    case GL_RENDERBUFFER_ALPHA_SIZE_OES:
    case GL_RENDERBUFFER_DEPTH_SIZE_OES:
    case GL_RENDERBUFFER_STENCIL_SIZE_OES: break;
    default: return gles::set_error(*ctx, GL_INVALID_ENUM);
  }
  if (fs.bound_renderbuffer == 0) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH_OES: *params = rb.width; return;
    case GL_RENDERBUFFER_HEIGHT_OES: *params = rb.height; return;
    case GL_RENDERBUFFER_INTERNAL_FORMAT_OES: *params = static_cast<GLint>(rb.internal_format); return;
    default: *params = rb.bytes ? gles::component_bits(rb.internal_format, pname) : 0; return;
  }
}

GL_API GLboolean GL_APIENTRY glIsFramebufferOES(GLuint framebuffer) {
  GLES_CONTEXT_OR_RETURN(GL_FALSE);
  const uint32_t slot = framebuffer ? gles::fb_slot(*ctx, framebuffer) : 0;
  return slot && ctx->framebuffer.fb[slot].bound_once ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glBindFramebufferOES(GLenum target, GLuint framebuffer) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_FRAMEBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  const uint32_t slot = gles::bind_slot(ctx->framebuffer.fb, gles::kMaxFramebuffers, framebuffer);
  if (slot == UINT32_MAX) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  ctx->framebuffer.fb[slot].bound_once = slot != 0;
  gles::update(*ctx, ctx->framebuffer.bound, slot, gles::kNewFramebuffer);
}

GL_API void GL_APIENTRY glDeleteFramebuffersOES(GLsizei n, const GLuint* framebuffers) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::FramebufferState& fs = ctx->framebuffer;
  for (GLsizei k = 0; k < n; ++k) {
    const uint32_t slot = framebuffers[k] ? gles::fb_slot(*ctx, framebuffers[k]) : 0;
    if (!slot) continue;
    if (fs.bound == slot) gles::update(*ctx, fs.bound, 0u, gles::kNewFramebuffer);  // back to the window
    fs.fb[slot] = gles::Framebuffer{};
  }
}

GL_API void GL_APIENTRY glGenFramebuffersOES(GLsizei n, GLuint* framebuffers) {
  GLES_CONTEXT_OR_RETURN();
  gles::gen_names(*ctx, ctx->framebuffer.fb, gles::kMaxFramebuffers, n, framebuffers);
}

GL_API GLenum GL_APIENTRY glCheckFramebufferStatusOES(GLenum target) {
  GLES_CONTEXT_OR_RETURN(0);
  if (target != GL_FRAMEBUFFER_OES) {
    gles::set_error(*ctx, GL_INVALID_ENUM);
    return 0;
  }
  gles::Framebuffer* fb = gles::bound_framebuffer(*ctx);
  if (!fb) return GL_FRAMEBUFFER_COMPLETE_OES;
  ddi::RenderTarget unused;
  return gles::check_framebuffer(*ctx, *fb, &unused);
}

GL_API void GL_APIENTRY glFramebufferRenderbufferOES(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                                                     GLuint renderbuffer) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_FRAMEBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::Framebuffer* fb = gles::bound_framebuffer(*ctx);
  gles::Framebuffer none;
  if (!gles::attachment_point(fb ? *fb : none, attachment)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (renderbuffertarget != GL_RENDERBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (!fb) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  gles::Attachment a;
  if (renderbuffer != 0) {
    a.slot = gles::rb_slot(*ctx, renderbuffer);
    if (!a.slot) return gles::set_error(*ctx, GL_INVALID_OPERATION);
    a.type = GL_RENDERBUFFER_OES;
  }
  *gles::attachment_point(*fb, attachment) = a;
  ctx->new_state |= gles::kNewFramebuffer;
}

GL_API void GL_APIENTRY glFramebufferTexture2DOES(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                  GLint level) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_FRAMEBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::Framebuffer* fb = gles::bound_framebuffer(*ctx);
  gles::Framebuffer none;
  if (!gles::attachment_point(fb ? *fb : none, attachment)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (!fb) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  gles::Attachment a;
  if (texture != 0) {
    if (textarget != GL_TEXTURE_2D && !gles::is_cube_face(textarget)) return gles::set_error(*ctx, GL_INVALID_ENUM);
    const uint32_t slot = gles::find_slot(ctx->texture.object, gles::kMaxTextures, texture);
    if (!slot) return gles::set_error(*ctx, GL_INVALID_OPERATION);
    const GLenum want = textarget == GL_TEXTURE_2D ? GL_TEXTURE_2D : GL_TEXTURE_CUBE_MAP_OES;
    if (ctx->texture.object[slot].target != want) return gles::set_error(*ctx, GL_INVALID_OPERATION);
    if (level != 0) return gles::set_error(*ctx, GL_INVALID_VALUE);  // no OES_fbo_render_mipmap
    a.type = GL_TEXTURE;
    a.slot = slot;
    a.face = gles::is_cube_face(textarget) ? textarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES : 0;
  }
  *gles::attachment_point(*fb, attachment) = a;
  ctx->new_state |= gles::kNewFramebuffer;
}

GL_API void GL_APIENTRY glGetFramebufferAttachmentParameterivOES(GLenum target, GLenum attachment, GLenum pname,
                                                                 GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  if (target != GL_FRAMEBUFFER_OES) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::Framebuffer* fb = gles::bound_framebuffer(*ctx);
  gles::Framebuffer none;
  const gles::Attachment* a = gles::attachment_point(fb ? *fb : none, attachment);
  if (!a) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (!fb) return gles::set_error(*ctx, GL_INVALID_OPERATION);
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES: *params = static_cast<GLint>(a->type); return;
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_OES:
      if (a->type == GL_NONE_OES) break;
      *params = static_cast<GLint>(a->type == GL_TEXTURE ? ctx->texture.object[a->slot].name
                                                         : ctx->framebuffer.rb[a->slot].name);
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_OES:
      if (a->type != GL_TEXTURE) break;
      *params = a->level;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_OES:
      if (a->type != GL_TEXTURE) break;
      *params = ctx->texture.object[a->slot].target == GL_TEXTURE_CUBE_MAP_OES
                    ? static_cast<GLint>(GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES + a->face)
                    : 0;
      return;
    default: break;
  }
  gles::set_error(*ctx, GL_INVALID_ENUM);
}

}  // extern "C"
