// Extension entry points beyond the core: OES_texture_cube_map's texture
// coordinate generation, OES_query_matrix, and the ones simDavid does not
// model — OES_framebuffer_object keeps its names and bindings but reports
// every framebuffer object unsupported; OES_matrix_palette is not offered
// (GL_INVALID_OPERATION), as GL_EXTENSIONS says.
#include <cmath>

#include "api.h"

namespace simdavid::api {

namespace {

void not_offered() {
  if (Context* c = ctx()) c->error(GL_INVALID_OPERATION);
}

void delete_names(std::map<GLuint, bool>& names, GLsizei n, const GLuint* in, GLuint* binding) {
  Context* c = ctx();
  if (!c) return;
  if (n < 0) return c->error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    if (in[k] == 0) continue;
    names.erase(in[k]);
    if (binding && *binding == in[k]) *binding = 0;
  }
}

}  // namespace

// ----- OES_texture_cube_map: TEXTURE_GEN_STR_OES

void GL_APIENTRY glTexGenfvOES(GLenum coord, GLenum pname, const GLfloat* p) {
  Context* c = ctx();
  if (!c) return;
  const auto mode = static_cast<GLenum>(p[0]);
  if (coord != GL_TEXTURE_GEN_STR_OES || pname != GL_TEXTURE_GEN_MODE_OES ||
      (mode != GL_NORMAL_MAP_OES && mode != GL_REFLECTION_MAP_OES))
    return c->error(GL_INVALID_ENUM);
  c->textures.texgen_mode[c->textures.active] = mode;
}
void GL_APIENTRY glTexGenfOES(GLenum coord, GLenum pname, GLfloat v) { glTexGenfvOES(coord, pname, &v); }
void GL_APIENTRY glTexGeniOES(GLenum coord, GLenum pname, GLint v) {
  glTexGenfOES(coord, pname, static_cast<GLfloat>(v));
}
void GL_APIENTRY glTexGenivOES(GLenum coord, GLenum pname, const GLint* p) { glTexGeniOES(coord, pname, p[0]); }
void GL_APIENTRY glTexGenxOES(GLenum coord, GLenum pname, GLfixed v) { glTexGeniOES(coord, pname, v); }
void GL_APIENTRY glTexGenxvOES(GLenum coord, GLenum pname, const GLfixed* p) { glTexGeniOES(coord, pname, p[0]); }
void GL_APIENTRY glGetTexGenivOES(GLenum coord, GLenum pname, GLint* out) {
  Context* c = ctx();
  if (!c) return;
  if (coord != GL_TEXTURE_GEN_STR_OES || pname != GL_TEXTURE_GEN_MODE_OES) return c->error(GL_INVALID_ENUM);
  out[0] = static_cast<GLint>(c->textures.texgen_mode[c->textures.active]);
}
void GL_APIENTRY glGetTexGenfvOES(GLenum coord, GLenum pname, GLfloat* out) {
  GLint v = 0;
  glGetTexGenivOES(coord, pname, &v);
  out[0] = static_cast<GLfloat>(v);
}
void GL_APIENTRY glGetTexGenxvOES(GLenum coord, GLenum pname, GLfixed* out) { glGetTexGenivOES(coord, pname, out); }

// ----- OES_query_matrix: each element as a 16.16 mantissa and a power of two

GLbitfield GL_APIENTRY glQueryMatrixxOES(GLfixed* mantissa, GLint* exponent) {
  Context* c = ctx();
  if (!c) return 0xffff;
  const Mat4& m = c->current_stack().top();
  GLbitfield invalid = 0;
  for (int k = 0; k < 16; ++k) {
    int e = 0;
    const double f = std::frexp(m.m[k], &e);
    if (!std::isfinite(m.m[k])) {
      invalid |= 1u << k;
      mantissa[k] = 0;
      exponent[k] = 0;
      continue;
    }
    mantissa[k] = to_fixed(f);
    exponent[k] = e;
  }
  return invalid;
}

// ----- OES_framebuffer_object (names only)

void GL_APIENTRY glGenFramebuffersOES(GLsizei n, GLuint* out) {
  if (Context* c = ctx()) generate_names(c->fbo.framebuffers, n, out);
}
void GL_APIENTRY glGenRenderbuffersOES(GLsizei n, GLuint* out) {
  if (Context* c = ctx()) generate_names(c->fbo.renderbuffers, n, out);
}
void GL_APIENTRY glDeleteFramebuffersOES(GLsizei n, const GLuint* in) {
  if (Context* c = ctx()) delete_names(c->fbo.framebuffers, n, in, &c->misc.framebuffer);
}
void GL_APIENTRY glDeleteRenderbuffersOES(GLsizei n, const GLuint* in) {
  if (Context* c = ctx()) delete_names(c->fbo.renderbuffers, n, in, nullptr);
}
void GL_APIENTRY glBindFramebufferOES(GLenum target, GLuint fb) {
  Context* c = ctx();
  if (!c) return;
  if (target != GL_FRAMEBUFFER_OES) return c->error(GL_INVALID_ENUM);
  if (fb) c->fbo.framebuffers[fb] = true;
  c->misc.framebuffer = fb;
}
void GL_APIENTRY glBindRenderbufferOES(GLenum target, GLuint rb) {
  Context* c = ctx();
  if (!c) return;
  if (target != GL_RENDERBUFFER_OES) return c->error(GL_INVALID_ENUM);
  if (rb) c->fbo.renderbuffers[rb] = true;
}
GLboolean GL_APIENTRY glIsFramebufferOES(GLuint fb) {
  Context* c = ctx();
  if (!c) return GL_FALSE;
  auto it = c->fbo.framebuffers.find(fb);
  return it != c->fbo.framebuffers.end() && it->second ? GL_TRUE : GL_FALSE;
}
GLboolean GL_APIENTRY glIsRenderbufferOES(GLuint rb) {
  Context* c = ctx();
  if (!c) return GL_FALSE;
  auto it = c->fbo.renderbuffers.find(rb);
  return it != c->fbo.renderbuffers.end() && it->second ? GL_TRUE : GL_FALSE;
}
GLenum GL_APIENTRY glCheckFramebufferStatusOES(GLenum target) {
  Context* c = ctx();
  if (!c) return 0;
  if (target != GL_FRAMEBUFFER_OES) {
    c->error(GL_INVALID_ENUM);
    return 0;
  }
  return c->misc.framebuffer ? GL_FRAMEBUFFER_UNSUPPORTED_OES : GL_FRAMEBUFFER_COMPLETE_OES;
}
void GL_APIENTRY glRenderbufferStorageOES(GLenum, GLenum, GLsizei, GLsizei) {}
void GL_APIENTRY glFramebufferRenderbufferOES(GLenum, GLenum, GLenum, GLuint) {}
void GL_APIENTRY glFramebufferTexture2DOES(GLenum, GLenum, GLenum, GLuint, GLint) {}
void GL_APIENTRY glGetFramebufferAttachmentParameterivOES(GLenum, GLenum, GLenum, GLint* out) { out[0] = 0; }
void GL_APIENTRY glGetRenderbufferParameterivOES(GLenum, GLenum, GLint* out) { out[0] = 0; }

// ----- OES_matrix_palette (not offered)

void GL_APIENTRY glCurrentPaletteMatrixOES(GLuint) { not_offered(); }
void GL_APIENTRY glLoadPaletteFromModelViewMatrixOES() { not_offered(); }
void GL_APIENTRY glMatrixIndexPointerOES(GLint, GLenum, GLsizei, const void*) { not_offered(); }
void GL_APIENTRY glWeightPointerOES(GLint, GLenum, GLsizei, const void*) { not_offered(); }

}  // namespace simdavid::api
