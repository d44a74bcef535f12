// The matrix stacks and the entry points that load, multiply, push and pop
// them. Each stack has GL's minimum depth or more (modelview 16, projection
// and texture 4 per unit); overflow and underflow are GL_STACK_OVERFLOW /
// GL_STACK_UNDERFLOW with the stack unchanged. A change marks only the group
// of the stack it touched, so a texture-matrix edit does not recompute MVP.
#include <GLES/gl.h>

#include <cmath>

#include "context.h"
#include "gles_api/mat4.h"
#include "setters.h"

namespace gles {

namespace {

uint32_t stack_group(const Context& ctx) {
  switch (ctx.transform.matrix_mode) {
    case GL_MODELVIEW: return kNewModelview;
    case GL_PROJECTION: return kNewProjection;
    default: return kNewTextureMatrix;
  }
}

MatrixStack& current_stack(Context& ctx) {
  switch (ctx.transform.matrix_mode) {
    case GL_MODELVIEW: return ctx.transform.modelview;
    case GL_PROJECTION: return ctx.transform.projection;
    default: return ctx.transform.texture[ctx.texture.active];
  }
}

void load(Context& ctx, const Mat4& m) {
  Mat4& top = current_stack(ctx).top();
  if (top == m) return;
  top = m;
  ctx.new_state |= stack_group(ctx);
}

void multiply(const Mat4& m) {
  GLES_CONTEXT_OR_RETURN();
  load(*ctx, current_stack(*ctx).top() * m);
}

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glMatrixMode(GLenum mode) {
  GLES_CONTEXT_OR_RETURN();
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  ctx->transform.matrix_mode = mode;
}

GL_API void GL_APIENTRY glLoadIdentity(void) {
  GLES_CONTEXT_OR_RETURN();
  gles::load(*ctx, gles::Mat4::identity());
}

GL_API void GL_APIENTRY glLoadMatrixf(const GLfloat* m) {
  GLES_CONTEXT_OR_RETURN();
  gles::Mat4 mat;
  for (int i = 0; i < 16; ++i) mat.m[i] = m[i];
  gles::load(*ctx, mat);
}

GL_API void GL_APIENTRY glMultMatrixf(const GLfloat* m) {
  gles::Mat4 mat;
  for (int i = 0; i < 16; ++i) mat.m[i] = m[i];
  gles::multiply(mat);
}

GL_API void GL_APIENTRY glPushMatrix(void) {
  GLES_CONTEXT_OR_RETURN();
  gles::MatrixStack& s = gles::current_stack(*ctx);
  if (s.depth == s.max_depth) return gles::set_error(*ctx, GL_STACK_OVERFLOW);
  s.stack[s.depth] = s.stack[s.depth - 1];
  ++s.depth;  // the top is unchanged: nothing is dirty
}

GL_API void GL_APIENTRY glPopMatrix(void) {
  GLES_CONTEXT_OR_RETURN();
  gles::MatrixStack& s = gles::current_stack(*ctx);
  if (s.depth == 1) return gles::set_error(*ctx, GL_STACK_UNDERFLOW);
  const bool same = s.stack[s.depth - 2] == s.stack[s.depth - 1];
  --s.depth;
  if (!same) ctx->new_state |= gles::stack_group(*ctx);
}

GL_API void GL_APIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { gles::multiply(gles::translate_matrix(x, y, z)); }
GL_API void GL_APIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { gles::multiply(gles::scale_matrix(x, y, z)); }
GL_API void GL_APIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  gles::multiply(gles::rotate_matrix(angle, x, y, z));
}

GL_API void GL_APIENTRY glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  GLES_CONTEXT_OR_RETURN();
  if (n <= 0.0f || f <= 0.0f || l == r || b == t || n == f) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::multiply(gles::frustum_matrix(l, r, b, t, n, f));
}

GL_API void GL_APIENTRY glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  GLES_CONTEXT_OR_RETURN();
  if (l == r || b == t || n == f) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::multiply(gles::ortho_matrix(l, r, b, t, n, f));
}

GL_API void GL_APIENTRY glTranslatex(GLfixed x, GLfixed y, GLfixed z) {
  glTranslatef(x / 65536.0f, y / 65536.0f, z / 65536.0f);
}
GL_API void GL_APIENTRY glScalex(GLfixed x, GLfixed y, GLfixed z) { glScalef(x / 65536.0f, y / 65536.0f, z / 65536.0f); }
GL_API void GL_APIENTRY glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z) {
  glRotatef(angle / 65536.0f, x / 65536.0f, y / 65536.0f, z / 65536.0f);
}

}  // extern "C"
