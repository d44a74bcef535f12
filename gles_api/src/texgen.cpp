// OES_texture_cube_map's texture-coordinate generation: glTexGen*OES /
// glGetTexGen*OES (coord GL_TEXTURE_GEN_STR_OES, the one mode for s, t and
// r) and the T&L stage that replaces a unit's texcoord stage when
// GL_TEXTURE_GEN_STR_OES is on: NORMAL_MAP gives the eye-space normal,
// REFLECTION_MAP the reflection of the eye-to-vertex direction about it
// (GL 1.3 section 2.10.4: r = u - 2 n (n . u), u the unit eye position),
// with q = 1, then the texture matrix. The normal is the lighting normal:
// the normal matrix times the current normal or the normal array, unit
// length when GL_NORMALIZE / GL_RESCALE_NORMAL ask for it, as Mesa does.
#include "texgen.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <cstring>

#include "context.h"
#include "setters.h"
#include "tnl.h"

namespace gles {

namespace {

void normalize3(float v[3]) {
  const float l2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (l2 > 0.0f) {
    const float inv = 1.0f / std::sqrt(l2);
    for (int c = 0; c < 3; ++c) v[c] *= inv;
  }
}

template <uint32_t kUnit, bool kReflection, bool kIdentity>
void stage_texgen(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const NormalMatrix& nm = ctx.derived.normal;
  const ClientArray& na = ctx.derived.array.normal;
  const Mat4& tm = ctx.transform.texture[kUnit].top();
  const bool unit_normal = ctx.transform.normalize || ctx.transform.rescale_normal;
  for (uint32_t i = 0; i < b.count; ++i) {
    float obj[4] = {ctx.current.normal[0], ctx.current.normal[1], ctx.current.normal[2], 0};
    if (na.enabled) fetch_attribute(na, b.index[i], true, obj);
    float n[3];
    for (int r = 0; r < 3; ++r) n[r] = nm.n[r][0] * obj[0] + nm.n[r][1] * obj[1] + nm.n[r][2] * obj[2];
    if (unit_normal) normalize3(n);
    float t[4] = {n[0], n[1], n[2], 1};
    if constexpr (kReflection) {
      const float* e = b.eye[i];
      const float inv_w = e[3] != 0.0f ? 1.0f / e[3] : 1.0f;
      float u[3] = {e[0] * inv_w, e[1] * inv_w, e[2] * inv_w};
      normalize3(u);
      const float d = 2.0f * (n[0] * u[0] + n[1] * u[1] + n[2] * u[2]);
      for (int c = 0; c < 3; ++c) t[c] = u[c] - d * n[c];
    }
    if constexpr (!kIdentity) {
      float o[4];
      transform4(tm, t, o);
      std::memcpy(t, o, sizeof t);
    }
    std::memcpy(pl.record[b.slot[i]].win.tex[kUnit], t, sizeof t);
  }
}

constexpr StageFn kTexgenFns[kTexUnits][2][2] = {
    {{stage_texgen<0, false, false>, stage_texgen<0, false, true>},
     {stage_texgen<0, true, false>, stage_texgen<0, true, true>}},
    {{stage_texgen<1, false, false>, stage_texgen<1, false, true>},
     {stage_texgen<1, true, false>, stage_texgen<1, true, true>}},
};

enum class Kind : uint8_t { kInt, kFloat, kFixed };

void tex_gen(Context& ctx, GLenum coord, GLenum pname, Kind kind, const void* p) {
  if (coord != GL_TEXTURE_GEN_STR_OES || pname != GL_TEXTURE_GEN_MODE_OES) return set_error(ctx, GL_INVALID_ENUM);
  // The mode is an enum in every form, unscaled in the fixed one.
  GLenum mode = 0;
  switch (kind) {
    case Kind::kInt: mode = static_cast<GLenum>(*static_cast<const GLint*>(p)); break;
    case Kind::kFixed: mode = static_cast<GLenum>(*static_cast<const GLfixed*>(p)); break;
    case Kind::kFloat: mode = enum_param(*static_cast<const GLfloat*>(p)); break;
  }
  if (mode != GL_NORMAL_MAP_OES && mode != GL_REFLECTION_MAP_OES) return set_error(ctx, GL_INVALID_ENUM);
  update(ctx, ctx.texture.unit[ctx.texture.active].gen_mode, mode, kNewTexture);
}

template <typename T>
void get_tex_gen(GLenum coord, GLenum pname, T* params) {
  GLES_CONTEXT_OR_RETURN();
  if (coord != GL_TEXTURE_GEN_STR_OES || pname != GL_TEXTURE_GEN_MODE_OES) return set_error(*ctx, GL_INVALID_ENUM);
  params[0] = static_cast<T>(ctx->texture.unit[ctx->texture.active].gen_mode);
}

}  // namespace

bool texgen_on(const Context& ctx) {
  for (uint32_t u = 0; u < kTexUnits; ++u)
    if (ctx.derived.tex_active[u] && ctx.texture.unit[u].gen_str) return true;
  return false;
}

StageFn texgen_stage(const Context& ctx, uint32_t unit) {
  const TextureUnit& u = ctx.texture.unit[unit];
  if (!u.gen_str) return nullptr;
  return kTexgenFns[unit][u.gen_mode == GL_REFLECTION_MAP_OES][ctx.derived.tex_identity[unit]];
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glTexGenfOES(GLenum coord, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_gen(*ctx, coord, pname, gles::Kind::kFloat, &param);
}

GL_API void GL_APIENTRY glTexGenfvOES(GLenum coord, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_gen(*ctx, coord, pname, gles::Kind::kFloat, params);
}

GL_API void GL_APIENTRY glTexGeniOES(GLenum coord, GLenum pname, GLint param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_gen(*ctx, coord, pname, gles::Kind::kInt, &param);
}

GL_API void GL_APIENTRY glTexGenivOES(GLenum coord, GLenum pname, const GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_gen(*ctx, coord, pname, gles::Kind::kInt, params);
}

GL_API void GL_APIENTRY glTexGenxOES(GLenum coord, GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_gen(*ctx, coord, pname, gles::Kind::kFixed, &param);
}

GL_API void GL_APIENTRY glTexGenxvOES(GLenum coord, GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_gen(*ctx, coord, pname, gles::Kind::kFixed, params);
}

GL_API void GL_APIENTRY glGetTexGenfvOES(GLenum coord, GLenum pname, GLfloat* params) {
  gles::get_tex_gen(coord, pname, params);
}

GL_API void GL_APIENTRY glGetTexGenivOES(GLenum coord, GLenum pname, GLint* params) {
  gles::get_tex_gen(coord, pname, params);
}

GL_API void GL_APIENTRY glGetTexGenxvOES(GLenum coord, GLenum pname, GLfixed* params) {
  gles::get_tex_gen(coord, pname, params);
}

}  // extern "C"
