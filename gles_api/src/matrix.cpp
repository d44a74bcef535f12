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
    case GL_MATRIX_PALETTE_OES: return kNewPalette;
    default: return kNewTextureMatrix;
  }
}

MatrixStack& current_stack(Context& ctx) {
  switch (ctx.transform.matrix_mode) {
    case GL_MODELVIEW: return ctx.transform.modelview;
    case GL_PROJECTION: return ctx.transform.projection;
    case GL_MATRIX_PALETTE_OES: return ctx.palette.matrix[ctx.palette.current];
    default: return ctx.transform.texture[ctx.texture.active];
  }
}

void load(Context& ctx, const Mat4& m) {
  Mat4& top = current_stack(ctx).top();
  if (top == m) return;
  top = m;
  ctx.new_state |= stack_group(ctx);
}

void multiply(Context& ctx, const Mat4& m) { load(ctx, current_stack(ctx).top() * m); }

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glMatrixMode(GLenum mode) {
  GLES_CONTEXT_OR_RETURN();
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE && mode != GL_MATRIX_PALETTE_OES)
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
  GLES_CONTEXT_OR_RETURN();
  gles::Mat4 mat;
  for (int i = 0; i < 16; ++i) mat.m[i] = m[i];
  gles::multiply(*ctx, mat);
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

GL_API void GL_APIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  GLES_CONTEXT_OR_RETURN();
  gles::multiply(*ctx, gles::translate_matrix(x, y, z));
}
GL_API void GL_APIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  GLES_CONTEXT_OR_RETURN();
  gles::multiply(*ctx, gles::scale_matrix(x, y, z));
}
GL_API void GL_APIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  GLES_CONTEXT_OR_RETURN();
  gles::multiply(*ctx, gles::rotate_matrix(angle, x, y, z));
}

GL_API void GL_APIENTRY glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  GLES_CONTEXT_OR_RETURN();
  if (n <= 0.0f || f <= 0.0f || l == r || b == t || n == f) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::multiply(*ctx, gles::frustum_matrix(l, r, b, t, n, f));
}

GL_API void GL_APIENTRY glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  GLES_CONTEXT_OR_RETURN();
  if (l == r || b == t || n == f) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::multiply(*ctx, gles::ortho_matrix(l, r, b, t, n, f));
}

// OES_query_matrix: the current matrix as mantissa * 2^exponent with a
// 16.16 mantissa of magnitude in [0.5, 1) (frexp), truncated as Mesa's is;
// bit i of the result flags element i as NaN or infinite (its pair is then
// 0, 0: the extension leaves it undefined).
GL_API GLbitfield GL_APIENTRY glQueryMatrixxOES(GLfixed* mantissa, GLint* exponent) {
  GLES_CONTEXT_OR_RETURN(~0u);
  const gles::Mat4& m = gles::current_stack(*ctx).top();
  GLbitfield status = 0;
  for (int i = 0; i < 16; ++i) {
    if (!std::isfinite(m.m[i])) {
      status |= 1u << i;
      mantissa[i] = 0;
      exponent[i] = 0;
      continue;
    }
    int e = 0;
    const float f = std::frexp(m.m[i], &e);
    mantissa[i] = static_cast<GLfixed>(f * 65536.0f);
    exponent[i] = f == 0.0f ? 0 : e;
  }
  return status;
}

}  // extern "C"
