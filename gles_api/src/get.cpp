// glGetIntegerv / glGetFloatv for the limits and the transform state that
// applications and the tracer ask for. One table of integer queries serves
// both entry points; the matrices are float-only. An unknown name is
// GL_INVALID_ENUM and writes nothing.
#include <GLES/gl.h>

#include "context.h"
#include "setters.h"

namespace gles {

namespace {

// Writes the integer values of pname to out (room for 4); returns how many,
// or 0 when pname is not an integer query.
uint32_t integer_query(const Context& ctx, GLenum pname, GLint* out) {
  switch (pname) {
    case GL_VIEWPORT:
      out[0] = ctx.viewport.x;
      out[1] = ctx.viewport.y;
      out[2] = ctx.viewport.width;
      out[3] = ctx.viewport.height;
      return 4;
    case GL_SCISSOR_BOX:
      out[0] = ctx.scissor.x;
      out[1] = ctx.scissor.y;
      out[2] = ctx.scissor.width;
      out[3] = ctx.scissor.height;
      return 4;
    case GL_MAX_VIEWPORT_DIMS:  // the render target's limit, not the texture's (both 2048 today)
      out[0] = out[1] = static_cast<GLint>(hw::emdavid::kMaxTargetSide);
      return 2;
    case GL_MAX_TEXTURE_SIZE: out[0] = static_cast<GLint>(kMaxTexSize); return 1;
    case GL_MAX_LIGHTS: out[0] = static_cast<GLint>(kMaxLights); return 1;
    case GL_MAX_TEXTURE_UNITS: out[0] = static_cast<GLint>(kTexUnits); return 1;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out[0] = static_cast<GLint>(kModelviewDepth); return 1;
    case GL_MAX_PROJECTION_STACK_DEPTH: out[0] = static_cast<GLint>(kProjectionDepth); return 1;
    case GL_MAX_TEXTURE_STACK_DEPTH: out[0] = static_cast<GLint>(kTextureDepth); return 1;
    case GL_MODELVIEW_STACK_DEPTH: out[0] = static_cast<GLint>(ctx.transform.modelview.depth); return 1;
    case GL_PROJECTION_STACK_DEPTH: out[0] = static_cast<GLint>(ctx.transform.projection.depth); return 1;
    case GL_TEXTURE_STACK_DEPTH:
      out[0] = static_cast<GLint>(ctx.transform.texture[ctx.texture.active].depth);
      return 1;
    case GL_MATRIX_MODE: out[0] = static_cast<GLint>(ctx.transform.matrix_mode); return 1;
    case GL_ACTIVE_TEXTURE: out[0] = static_cast<GLint>(GL_TEXTURE0 + ctx.texture.active); return 1;
    case GL_CLIENT_ACTIVE_TEXTURE: out[0] = static_cast<GLint>(GL_TEXTURE0 + ctx.array.client_active); return 1;
    case GL_TEXTURE_BINDING_2D: out[0] = static_cast<GLint>(ctx.texture.unit[ctx.texture.active].bound); return 1;
    case GL_UNPACK_ALIGNMENT: out[0] = ctx.pixel_store.unpack_alignment; return 1;
    case GL_PACK_ALIGNMENT: out[0] = ctx.pixel_store.pack_alignment; return 1;
    case GL_DEPTH_FUNC: out[0] = static_cast<GLint>(ctx.depth.func); return 1;
    case GL_SHADE_MODEL: out[0] = static_cast<GLint>(ctx.polygon.shade_model); return 1;
    case GL_CULL_FACE_MODE: out[0] = static_cast<GLint>(ctx.polygon.cull_face); return 1;
    case GL_FRONT_FACE: out[0] = static_cast<GLint>(ctx.polygon.front_face); return 1;
    case GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES: out[0] = GL_RGBA; return 1;
    case GL_IMPLEMENTATION_COLOR_READ_TYPE_OES: out[0] = GL_UNSIGNED_BYTE; return 1;
    default: return 0;
  }
}

const Mat4* matrix_query(const Context& ctx, GLenum pname) {
  switch (pname) {
    case GL_MODELVIEW_MATRIX: return &ctx.transform.modelview.top();
    case GL_PROJECTION_MATRIX: return &ctx.transform.projection.top();
    case GL_TEXTURE_MATRIX: return &ctx.transform.texture[ctx.texture.active].top();
    default: return nullptr;
  }
}

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  GLint v[4];
  const uint32_t n = gles::integer_query(*ctx, pname, v);
  if (n == 0) return gles::set_error(*ctx, GL_INVALID_ENUM);
  for (uint32_t i = 0; i < n; ++i) params[i] = v[i];
}

GL_API void GL_APIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  if (const gles::Mat4* m = gles::matrix_query(*ctx, pname)) {
    for (int i = 0; i < 16; ++i) params[i] = m->m[i];
    return;
  }
  GLint v[4];
  const uint32_t n = gles::integer_query(*ctx, pname, v);
  if (n == 0) return gles::set_error(*ctx, GL_INVALID_ENUM);
  for (uint32_t i = 0; i < n; ++i) params[i] = static_cast<GLfloat>(v[i]);
}

}  // extern "C"
