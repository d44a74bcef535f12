// The per-fragment, rasterization and vertex-array state setters (Mesa
// depth.c, stencil.c, blend.c, ...; the enables are in enable.cpp):
// each validates its enums and values, records the GL error and leaves the
// state untouched when they are invalid, and otherwise stores through
// update() so an unchanged value marks nothing dirty.
#include <GLES/gl.h>

#include "context.h"
#include "geometry.h"
#include "setters.h"

namespace gles {

namespace {

// OES_stencil_wrap adds the wrapping increment and decrement.
bool is_stencil_op(GLenum op) {
  return op == GL_KEEP || op == GL_ZERO || op == GL_REPLACE || op == GL_INCR || op == GL_DECR ||
         op == GL_INVERT || op == GL_INCR_WRAP_OES || op == GL_DECR_WRAP_OES;
}

// ES 1.1 follows GL 1.5: every factor is valid on both sides except
// SRC_ALPHA_SATURATE, which is a source factor only.
bool is_blend_factor(GLenum f, bool dst) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: return true;
    case GL_SRC_ALPHA_SATURATE: return !dst;
    default: return false;
  }
}

// OES_blend_subtract; MIN/MAX (EXT_blend_minmax) are not in the hardware.
bool is_blend_equation(GLenum e) {
  return e == GL_FUNC_ADD_OES || e == GL_FUNC_SUBTRACT_OES || e == GL_FUNC_REVERSE_SUBTRACT_OES;
}

void blend_func(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  GLES_CONTEXT_OR_RETURN();
  if (!is_blend_factor(src_rgb, false) || !is_blend_factor(dst_rgb, true) || !is_blend_factor(src_alpha, false) ||
      !is_blend_factor(dst_alpha, true))
    return set_error(*ctx, GL_INVALID_ENUM);
  ColorBufferState& c = ctx->color;
  update(*ctx, c.blend_src_rgb, src_rgb, kNewColor);
  update(*ctx, c.blend_dst_rgb, dst_rgb, kNewColor);
  update(*ctx, c.blend_src_alpha, src_alpha, kNewColor);
  update(*ctx, c.blend_dst_alpha, dst_alpha, kNewColor);
}

void blend_equation(GLenum rgb, GLenum alpha) {
  GLES_CONTEXT_OR_RETURN();
  if (!is_blend_equation(rgb) || !is_blend_equation(alpha)) return set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->color.blend_eq_rgb, rgb, kNewColor);
  update(*ctx, ctx->color.blend_eq_alpha, alpha, kNewColor);
}

GLenum* hint_target(Context& ctx, GLenum target) {
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return &ctx.hint.perspective_correction;
    case GL_POINT_SMOOTH_HINT: return &ctx.hint.point_smooth;
    case GL_LINE_SMOOTH_HINT: return &ctx.hint.line_smooth;
    case GL_FOG_HINT: return &ctx.hint.fog;
    case GL_GENERATE_MIPMAP_HINT: return &ctx.hint.generate_mipmap;
    default: return nullptr;
  }
}

}  // namespace

}  // namespace gles

using gles::update;

extern "C" {

GL_API void GL_APIENTRY glShadeModel(GLenum mode) {
  GLES_CONTEXT_OR_RETURN();
  if (mode != GL_FLAT && mode != GL_SMOOTH) return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->polygon.shade_model, mode, gles::kNewPolygon);
}

GL_API void GL_APIENTRY glCullFace(GLenum mode) {
  GLES_CONTEXT_OR_RETURN();
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->polygon.cull_face, mode, gles::kNewPolygon);
}

GL_API void GL_APIENTRY glFrontFace(GLenum mode) {
  GLES_CONTEXT_OR_RETURN();
  if (mode != GL_CW && mode != GL_CCW) return gles::set_error(*ctx, GL_INVALID_ENUM);
  // Two-sided lighting picks colours by facing in T&L, so it follows too.
  update(*ctx, ctx->polygon.front_face, mode, gles::kNewPolygon);
}

GL_API void GL_APIENTRY glDepthFunc(GLenum func) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::is_compare_func(func)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->depth.func, func, gles::kNewDepth);
}

GL_API void GL_APIENTRY glDepthMask(GLboolean flag) {
  GLES_CONTEXT_OR_RETURN();
  update(*ctx, ctx->depth.mask, flag != GL_FALSE, gles::kNewDepth);
}

GL_API void GL_APIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::is_compare_func(func)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->stencil.func, func, gles::kNewStencil);
  update(*ctx, ctx->stencil.ref, ref, gles::kNewStencil);
  update(*ctx, ctx->stencil.value_mask, mask, gles::kNewStencil);
}

GL_API void GL_APIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::is_stencil_op(fail) || !gles::is_stencil_op(zfail) || !gles::is_stencil_op(zpass))
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->stencil.sfail, fail, gles::kNewStencil);
  update(*ctx, ctx->stencil.zfail, zfail, gles::kNewStencil);
  update(*ctx, ctx->stencil.zpass, zpass, gles::kNewStencil);
}

GL_API void GL_APIENTRY glStencilMask(GLuint mask) {
  GLES_CONTEXT_OR_RETURN();
  update(*ctx, ctx->stencil.write_mask, mask, gles::kNewStencil);
}

GL_API void GL_APIENTRY glAlphaFunc(GLenum func, GLfloat ref) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::is_compare_func(func)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  // GL clamps the reference to [0, 1] by definition; this is not input repair.
  update(*ctx, ctx->color.alpha_func, func, gles::kNewColor);
  update(*ctx, ctx->color.alpha_ref, gles::clamp_unit(ref), gles::kNewColor);
}

GL_API void GL_APIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  gles::blend_func(sfactor, dfactor, sfactor, dfactor);
}

GL_API void GL_APIENTRY glBlendFuncSeparateOES(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  gles::blend_func(src_rgb, dst_rgb, src_alpha, dst_alpha);
}

GL_API void GL_APIENTRY glBlendEquationOES(GLenum mode) { gles::blend_equation(mode, mode); }

GL_API void GL_APIENTRY glBlendEquationSeparateOES(GLenum mode_rgb, GLenum mode_alpha) {
  gles::blend_equation(mode_rgb, mode_alpha);
}

GL_API void GL_APIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  GLES_CONTEXT_OR_RETURN();
  update(*ctx, ctx->polygon.offset_factor, factor, gles::kNewPolygon);
  update(*ctx, ctx->polygon.offset_units, units, gles::kNewPolygon);
}

GL_API void GL_APIENTRY glSampleCoverage(GLfloat value, GLboolean invert) {
  GLES_CONTEXT_OR_RETURN();
  ctx->multisample.coverage_value = gles::clamp_unit(value);  // GL clamps the value to [0, 1]
  ctx->multisample.coverage_invert = invert != GL_FALSE;
}

GL_API void GL_APIENTRY glHint(GLenum target, GLenum mode) {
  GLES_CONTEXT_OR_RETURN();
  GLenum* hint = gles::hint_target(*ctx, target);
  if (!hint || (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE))
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  *hint = mode;
}

GL_API void GL_APIENTRY glLogicOp(GLenum opcode) {
  GLES_CONTEXT_OR_RETURN();
  if (opcode < GL_CLEAR || opcode > GL_SET) return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->color.logic_op_mode, opcode, gles::kNewColor);
}

GL_API void GL_APIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  GLES_CONTEXT_OR_RETURN();
  const bool m[4] = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
  gles::update_array(*ctx, ctx->color.mask, m, gles::kNewColor);
}

GL_API void GL_APIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  GLES_CONTEXT_OR_RETURN();
  if (width < 0 || height < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  update(*ctx, ctx->scissor.x, x, gles::kNewScissor);
  update(*ctx, ctx->scissor.y, y, gles::kNewScissor);
  update(*ctx, ctx->scissor.width, width, gles::kNewScissor);
  update(*ctx, ctx->scissor.height, height, gles::kNewScissor);
}

GL_API void GL_APIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  GLES_CONTEXT_OR_RETURN();
  if (width < 0 || height < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  // GL_MAX_VIEWPORT_DIMS bounds the size; that bound is GL's, not a repair.
  constexpr GLsizei kMax = static_cast<GLsizei>(hw::emdavid::kMaxTargetSide);  // GL_MAX_VIEWPORT_DIMS
  const GLsizei w = width > kMax ? kMax : width, h = height > kMax ? kMax : height;
  update(*ctx, ctx->viewport.x, x, gles::kNewViewport);
  update(*ctx, ctx->viewport.y, y, gles::kNewViewport);
  update(*ctx, ctx->viewport.width, w, gles::kNewViewport);
  update(*ctx, ctx->viewport.height, h, gles::kNewViewport);
}

GL_API void GL_APIENTRY glDepthRangef(GLfloat n, GLfloat f) {
  GLES_CONTEXT_OR_RETURN();
  // GL clamps both to [0, 1] (clamp_unit takes NaN to 0); near > far is
  // allowed (a reversed range).
  update(*ctx, ctx->viewport.near_z, gles::clamp_unit(n), gles::kNewViewport);
  update(*ctx, ctx->viewport.far_z, gles::clamp_unit(f), gles::kNewViewport);
}

GL_API void GL_APIENTRY glFogf(GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum mode = gles::enum_param(param);
      if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) return gles::set_error(*ctx, GL_INVALID_ENUM);
      return update(*ctx, ctx->fog.mode, mode, gles::kNewFog);
    }
    case GL_FOG_DENSITY:
      if (param < 0.0f) return gles::set_error(*ctx, GL_INVALID_VALUE);
      return update(*ctx, ctx->fog.density, param, gles::kNewFog);
    case GL_FOG_START: return update(*ctx, ctx->fog.start, param, gles::kNewFog);
    case GL_FOG_END: return update(*ctx, ctx->fog.end, param, gles::kNewFog);
    default: return gles::set_error(*ctx, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  if (pname != GL_FOG_COLOR) return glFogf(pname, params[0]);
  float c[4];
  for (int i = 0; i < 4; ++i) c[i] = gles::clamp_unit(params[i]);  // GL clamps the fog colour
  gles::update_array(*ctx, ctx->fog.color, c, gles::kNewFog);
}

GL_API void GL_APIENTRY glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  GLES_CONTEXT_OR_RETURN();
  const float c[4] = {r, g, b, a};
  for (int i = 0; i < 4; ++i) ctx->color.clear[i] = gles::clamp_unit(c[i]);  // GL clamps clear values
}

GL_API void GL_APIENTRY glClearDepthf(GLfloat depth) {
  GLES_CONTEXT_OR_RETURN();
  ctx->depth.clear = gles::clamp_unit(depth);
}

GL_API void GL_APIENTRY glClearStencil(GLint s) {
  GLES_CONTEXT_OR_RETURN();
  ctx->stencil.clear = s;
}

GL_API void GL_APIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size < 2 || size > 4 || stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_BYTE && type != GL_SHORT && type != GL_FIXED && type != GL_FLOAT)
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.vertex, size, type, stride, pointer);
}

GL_API void GL_APIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_BYTE && type != GL_SHORT && type != GL_FIXED && type != GL_FLOAT)
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.normal, 3, type, stride, pointer);
}

GL_API void GL_APIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size != 4 || stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_UNSIGNED_BYTE && type != GL_FIXED && type != GL_FLOAT) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.color, size, type, stride, pointer);
}

GL_API void GL_APIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size < 2 || size > 4 || stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_BYTE && type != GL_SHORT && type != GL_FIXED && type != GL_FLOAT)
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.texcoord[ctx->array.client_active], size, type, stride, pointer);
}

GL_API void GL_APIENTRY glClientActiveTexture(GLenum texture) {
  GLES_CONTEXT_OR_RETURN();
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + gles::kTexUnits) return gles::set_error(*ctx, GL_INVALID_ENUM);
  ctx->array.client_active = texture - GL_TEXTURE0;
}

GL_API void GL_APIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  GLES_CONTEXT_OR_RETURN();
  ctx->current.color[0] = r;
  ctx->current.color[1] = g;
  ctx->current.color[2] = b;
  ctx->current.color[3] = a;
  if (ctx->lighting.color_material) gles::track_color_material(*ctx);
}

GL_API void GL_APIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  glColor4f(r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f);
}

GL_API void GL_APIENTRY glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz) {
  GLES_CONTEXT_OR_RETURN();
  ctx->current.normal[0] = nx;
  ctx->current.normal[1] = ny;
  ctx->current.normal[2] = nz;
}

GL_API void GL_APIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  GLES_CONTEXT_OR_RETURN();
  if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + gles::kTexUnits) return gles::set_error(*ctx, GL_INVALID_ENUM);
  float* c = ctx->current.texcoord[target - GL_TEXTURE0];
  c[0] = s;
  c[1] = t;
  c[2] = r;
  c[3] = q;
}

GL_API void GL_APIENTRY glPixelStorei(GLenum pname, GLint param) {
  GLES_CONTEXT_OR_RETURN();
  if (pname != GL_PACK_ALIGNMENT && pname != GL_UNPACK_ALIGNMENT) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (param != 1 && param != 2 && param != 4 && param != 8) return gles::set_error(*ctx, GL_INVALID_VALUE);
  (pname == GL_PACK_ALIGNMENT ? ctx->pixel_store.pack_alignment : ctx->pixel_store.unpack_alignment) = param;
}

}  // extern "C"
