// OES_matrix_palette: the palette's entry points. The matrices are edited
// by the ordinary matrix entry points in GL_MATRIX_PALETTE_OES mode
// (matrix.cpp addresses palette[current]); the skinning itself is the
// T&L stage stage_palette (tnl.cpp) that replaces the position stage while
// GL_MATRIX_PALETTE_OES is enabled.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include "context.h"
#include "geometry.h"
#include "setters.h"

extern "C" {

GL_API void GL_APIENTRY glCurrentPaletteMatrixOES(GLuint matrixpaletteindex) {
  GLES_CONTEXT_OR_RETURN();
  if (matrixpaletteindex >= gles::kMaxPaletteMatrices) return gles::set_error(*ctx, GL_INVALID_VALUE);
  ctx->palette.current = matrixpaletteindex;  // selects; changes no derived state
}

GL_API void GL_APIENTRY glLoadPaletteFromModelViewMatrixOES(void) {
  GLES_CONTEXT_OR_RETURN();
  gles::update(*ctx, ctx->palette.matrix[ctx->palette.current].top(), ctx->transform.modelview.top(),
               gles::kNewPalette);
}

GL_API void GL_APIENTRY glMatrixIndexPointerOES(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size < 1 || size > static_cast<GLint>(gles::kMaxVertexUnits) || stride < 0)
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_UNSIGNED_BYTE) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.matrix_index, size, type, stride, pointer);
}

GL_API void GL_APIENTRY glWeightPointerOES(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size < 1 || size > static_cast<GLint>(gles::kMaxVertexUnits) || stride < 0)
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_FIXED && type != GL_FLOAT) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.weight, size, type, stride, pointer);
}

}  // extern "C"
