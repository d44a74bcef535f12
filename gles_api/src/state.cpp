// Enables and the per-fragment state setters (Mesa enable.c, depth.c, ...):
// each validates its enums and values, records the GL error and leaves the
// state untouched when they are invalid, and otherwise stores through
// update() so an unchanged value marks nothing dirty.
#include <GLES/gl.h>

#include "context.h"
#include "setters.h"

namespace gles {

namespace {

// The flag an enable cap addresses and the group it belongs to, or nullptr.
bool* enable_flag(Context& ctx, GLenum cap, uint32_t* group) {
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
    *group = kNewLighting;
    return &ctx.lighting.light_enabled[cap - GL_LIGHT0];
  }
  switch (cap) {
    case GL_LIGHTING: *group = kNewLighting; return &ctx.lighting.enabled;
    case GL_COLOR_MATERIAL: *group = kNewLighting; return &ctx.lighting.color_material;
    case GL_NORMALIZE: *group = kNewLighting; return &ctx.transform.normalize;
    case GL_RESCALE_NORMAL: *group = kNewLighting; return &ctx.transform.rescale_normal;
    case GL_CULL_FACE: *group = kNewPolygon; return &ctx.polygon.cull;
    case GL_DEPTH_TEST: *group = kNewDepth; return &ctx.depth.test;
    case GL_STENCIL_TEST: *group = kNewStencil; return &ctx.stencil.test;
    case GL_ALPHA_TEST: *group = kNewColor; return &ctx.color.alpha_test;
    case GL_BLEND: *group = kNewColor; return &ctx.color.blend;
    case GL_COLOR_LOGIC_OP: *group = kNewColor; return &ctx.color.logic_op;
    case GL_DITHER: *group = kNewColor; return &ctx.color.dither;
    case GL_FOG: *group = kNewFog; return &ctx.fog.enabled;
    case GL_SCISSOR_TEST: *group = kNewScissor; return &ctx.scissor.enabled;
    case GL_TEXTURE_2D: *group = kNewTexture; return &ctx.texture.unit[ctx.texture.active].enabled;
    default: return nullptr;
  }
}

void set_enable(GLenum cap, bool on) {
  GLES_CONTEXT_OR_RETURN();
  uint32_t group = 0;
  bool* flag = enable_flag(*ctx, cap, &group);
  if (!flag) {
    set_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  update(*ctx, *flag, on, group);
}

ClientArray* client_array(Context& ctx, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY: return &ctx.array.vertex;
    case GL_NORMAL_ARRAY: return &ctx.array.normal;
    case GL_COLOR_ARRAY: return &ctx.array.color;
    case GL_TEXTURE_COORD_ARRAY: return &ctx.array.texcoord[ctx.array.client_active];
    default: return nullptr;
  }
}

void set_client_state(GLenum array, bool on) {
  GLES_CONTEXT_OR_RETURN();
  ClientArray* a = client_array(*ctx, array);
  if (!a) {
    set_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  update(*ctx, a->enabled, on, kNewArray);
}

bool is_stencil_op(GLenum op) {
  return op == GL_KEEP || op == GL_ZERO || op == GL_REPLACE || op == GL_INCR || op == GL_DECR ||
         op == GL_INVERT;
}

bool is_blend_factor(GLenum f, bool dst) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: return true;
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR: return dst;
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA_SATURATE: return !dst;
    default: return false;
  }
}

void set_pointer(ClientArray* a, GLint size, GLenum type, GLsizei stride, const void* ptr, Context& ctx) {
  const ClientArray next{a->enabled, size, type, stride, ptr};
  if (a->size == next.size && a->type == next.type && a->stride == next.stride && a->pointer == next.pointer)
    return;
  *a = next;
  ctx.new_state |= kNewArray;
}

}  // namespace

}  // namespace gles

using gles::update;

extern "C" {

GL_API void GL_APIENTRY glEnable(GLenum cap) { gles::set_enable(cap, true); }
GL_API void GL_APIENTRY glDisable(GLenum cap) { gles::set_enable(cap, false); }

GL_API GLboolean GL_APIENTRY glIsEnabled(GLenum cap) {
  GLES_CONTEXT_OR_RETURN(GL_FALSE);
  uint32_t group = 0;
  if (bool* flag = gles::enable_flag(*ctx, cap, &group)) return *flag ? GL_TRUE : GL_FALSE;
  gles::ClientArray* a = gles::client_array(*ctx, cap);
  if (a) return a->enabled ? GL_TRUE : GL_FALSE;
  gles::set_error(*ctx, GL_INVALID_ENUM);
  return GL_FALSE;
}

GL_API void GL_APIENTRY glEnableClientState(GLenum array) { gles::set_client_state(array, true); }
GL_API void GL_APIENTRY glDisableClientState(GLenum array) { gles::set_client_state(array, false); }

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
  const float r = ref < 0.0f ? 0.0f : (ref > 1.0f ? 1.0f : ref);
  update(*ctx, ctx->color.alpha_func, func, gles::kNewColor);
  update(*ctx, ctx->color.alpha_ref, r, gles::kNewColor);
}

GL_API void GL_APIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::is_blend_factor(sfactor, false) || !gles::is_blend_factor(dfactor, true))
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, ctx->color.blend_src, sfactor, gles::kNewColor);
  update(*ctx, ctx->color.blend_dst, dfactor, gles::kNewColor);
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
  auto c = [](float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); };  // GL clamps to [0, 1]
  update(*ctx, ctx->viewport.near_z, c(n), gles::kNewViewport);
  update(*ctx, ctx->viewport.far_z, c(f), gles::kNewViewport);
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
  for (int i = 0; i < 4; ++i) c[i] = params[i] < 0.0f ? 0.0f : (params[i] > 1.0f ? 1.0f : params[i]);
  gles::update_array(*ctx, ctx->fog.color, c, gles::kNewFog);
}

GL_API void GL_APIENTRY glFogx(GLenum pname, GLfixed param) {
  // GL_FOG_MODE takes an enum, every other parameter a fixed-point value.
  glFogf(pname, pname == GL_FOG_MODE ? static_cast<GLfloat>(param) : static_cast<GLfloat>(param) / 65536.0f);
}

GL_API void GL_APIENTRY glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  GLES_CONTEXT_OR_RETURN();
  const float c[4] = {r, g, b, a};
  for (int i = 0; i < 4; ++i) ctx->color.clear[i] = c[i] < 0.0f ? 0.0f : (c[i] > 1.0f ? 1.0f : c[i]);
}

GL_API void GL_APIENTRY glClearDepthf(GLfloat depth) {
  GLES_CONTEXT_OR_RETURN();
  ctx->depth.clear = depth < 0.0f ? 0.0f : (depth > 1.0f ? 1.0f : depth);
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
  gles::set_pointer(&ctx->array.vertex, size, type, stride, pointer, *ctx);
}

GL_API void GL_APIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_BYTE && type != GL_SHORT && type != GL_FIXED && type != GL_FLOAT)
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_pointer(&ctx->array.normal, 3, type, stride, pointer, *ctx);
}

GL_API void GL_APIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size != 4 || stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_UNSIGNED_BYTE && type != GL_FIXED && type != GL_FLOAT) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_pointer(&ctx->array.color, size, type, stride, pointer, *ctx);
}

GL_API void GL_APIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (size < 2 || size > 4 || stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_BYTE && type != GL_SHORT && type != GL_FIXED && type != GL_FLOAT)
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_pointer(&ctx->array.texcoord[ctx->array.client_active], size, type, stride, pointer, *ctx);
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
}

GL_API void GL_APIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  glColor4f(r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f);
}

GL_API void GL_APIENTRY glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a) {
  glColor4f(r / 65536.0f, g / 65536.0f, b / 65536.0f, a / 65536.0f);
}

GL_API void GL_APIENTRY glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz) {
  GLES_CONTEXT_OR_RETURN();
  ctx->current.normal[0] = nx;
  ctx->current.normal[1] = ny;
  ctx->current.normal[2] = nz;
}

GL_API void GL_APIENTRY glNormal3x(GLfixed nx, GLfixed ny, GLfixed nz) {
  glNormal3f(nx / 65536.0f, ny / 65536.0f, nz / 65536.0f);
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
