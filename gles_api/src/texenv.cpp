// glTexEnv* / glGetTexEnv*: the texture environment of the active unit
// (every mode, COMBINE with its functions, sources incl.
// OES_texture_env_crossbar's GL_TEXTUREn, operands and scales) and
// OES_point_sprite's GL_COORD_REPLACE_OES. Values arrive as GLint, GLfloat
// or GLfixed: enums in the fixed forms are passed unscaled (GL_ADD as
// 0x0104), numbers (colour, scales) in 16.16, as Mesa reads them. The
// environment is turned into register terms in validate.cpp.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include "context.h"
#include "setters.h"

namespace gles {

namespace {

enum class Kind : uint8_t { kInt, kFloat, kFixed };

// One or four values of any kind as floats, enums kept exact.
struct EnvParam {
  float v[4];
  GLenum as_enum() const { return enum_param(v[0]); }
};

EnvParam read_param(Kind kind, const void* p, int n) {
  EnvParam out{{0, 0, 0, 0}};
  for (int i = 0; i < n; ++i) switch (kind) {
      case Kind::kFloat: out.v[i] = static_cast<const GLfloat*>(p)[i]; break;
      case Kind::kInt: out.v[i] = static_cast<float>(static_cast<const GLint*>(p)[i]); break;
      case Kind::kFixed: out.v[i] = static_cast<float>(static_cast<const GLfixed*>(p)[i]); break;
    }
  return out;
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
bool is_source(GLenum s) {
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS ||
         (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kTexUnits);  // OES_texture_env_crossbar
}
bool is_operand(GLenum op, bool alpha) {
  if (op == GL_SRC_ALPHA || op == GL_ONE_MINUS_SRC_ALPHA) return true;
  return !alpha && (op == GL_SRC_COLOR || op == GL_ONE_MINUS_SRC_COLOR);
}
// Whether pname takes a number (scaled in the fixed forms) rather than an enum.
bool is_numeric(GLenum pname) {
  return pname == GL_TEXTURE_ENV_COLOR || pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE;
}

void tex_env(Context& ctx, GLenum target, GLenum pname, Kind kind, const void* p, bool vector) {
  if (target == GL_POINT_SPRITE_OES) {
    if (pname != GL_COORD_REPLACE_OES) return set_error(ctx, GL_INVALID_ENUM);
    const GLenum b = read_param(kind, p, 1).as_enum();
    if (b != GL_TRUE && b != GL_FALSE) return set_error(ctx, GL_INVALID_VALUE);
    return update(ctx, ctx.point.coord_replace[ctx.texture.active], b == GL_TRUE, kNewPoint);
  }
  if (target != GL_TEXTURE_ENV) return set_error(ctx, GL_INVALID_ENUM);
  TexEnv& env = ctx.texture.unit[ctx.texture.active].env;
  EnvParam v = read_param(kind, p, pname == GL_TEXTURE_ENV_COLOR && vector ? 4 : 1);
  if (kind == Kind::kFixed && is_numeric(pname))
    for (float& f : v.v) f /= 65536.0f;
  if (pname == GL_TEXTURE_ENV_COLOR) {
    if (!vector) return set_error(ctx, GL_INVALID_ENUM);  // the v forms only
    float c[4];
    for (int i = 0; i < 4; ++i) c[i] = v.v[i] < 0.0f ? 0.0f : (v.v[i] > 1.0f ? 1.0f : v.v[i]);  // GL clamps on entry
    return update_array(ctx, env.color, c, kNewTexture);
  }
  const GLenum e = v.as_enum();
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (!is_env_mode(e)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, env.mode, e, kNewTexture);
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA:
      if (!is_combine(e, pname == GL_COMBINE_ALPHA)) return set_error(ctx, GL_INVALID_ENUM);
      return update(ctx, pname == GL_COMBINE_RGB ? env.combine_rgb : env.combine_alpha, e, kNewTexture);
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
      if (v.v[0] != 1.0f && v.v[0] != 2.0f && v.v[0] != 4.0f) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, pname == GL_RGB_SCALE ? env.rgb_scale : env.alpha_scale, v.v[0], kNewTexture);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

// The value(s) of pname as floats (enums exact); 0: unknown pname.
int tex_env_values(const Context& ctx, GLenum target, GLenum pname, float* out) {
  if (target == GL_POINT_SPRITE_OES) {
    if (pname != GL_COORD_REPLACE_OES) return 0;
    out[0] = ctx.point.coord_replace[ctx.texture.active] ? 1.0f : 0.0f;
    return 1;
  }
  if (target != GL_TEXTURE_ENV) return 0;
  const TexEnv& env = ctx.texture.unit[ctx.texture.active].env;
  auto e = [&](GLenum v) {
    out[0] = static_cast<float>(v);
    return 1;
  };
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: return e(env.mode);
    case GL_TEXTURE_ENV_COLOR:
      for (int i = 0; i < 4; ++i) out[i] = env.color[i];
      return 4;
    case GL_COMBINE_RGB: return e(env.combine_rgb);
    case GL_COMBINE_ALPHA: return e(env.combine_alpha);
    case GL_SRC0_RGB:
    case GL_SRC1_RGB:
    case GL_SRC2_RGB: return e(env.src_rgb[pname - GL_SRC0_RGB]);
    case GL_SRC0_ALPHA:
    case GL_SRC1_ALPHA:
    case GL_SRC2_ALPHA: return e(env.src_alpha[pname - GL_SRC0_ALPHA]);
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB: return e(env.op_rgb[pname - GL_OPERAND0_RGB]);
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA: return e(env.op_alpha[pname - GL_OPERAND0_ALPHA]);
    case GL_RGB_SCALE: out[0] = env.rgb_scale; return 1;
    case GL_ALPHA_SCALE: out[0] = env.alpha_scale; return 1;
    default: return 0;
  }
}

template <typename T, typename Convert>
void get_tex_env(GLenum target, GLenum pname, T* params, Convert convert) {
  GLES_CONTEXT_OR_RETURN();
  float v[4];
  const int n = tex_env_values(*ctx, target, pname, v);
  if (n == 0) return set_error(*ctx, GL_INVALID_ENUM);
  for (int i = 0; i < n; ++i) params[i] = convert(v[i], pname);
}

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, gles::Kind::kFloat, &param, false);
}

GL_API void GL_APIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, gles::Kind::kInt, &param, false);
}

GL_API void GL_APIENTRY glTexEnvx(GLenum target, GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, gles::Kind::kFixed, &param, false);
}

GL_API void GL_APIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, gles::Kind::kFloat, params, true);
}

GL_API void GL_APIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, gles::Kind::kInt, params, true);
}

GL_API void GL_APIENTRY glTexEnvxv(GLenum target, GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::tex_env(*ctx, target, pname, gles::Kind::kFixed, params, true);
}

GL_API void GL_APIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  gles::get_tex_env(target, pname, params, [](float v, GLenum) { return v; });
}

GL_API void GL_APIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  // The colour maps [0, 1] to [0, 2^31 - 1] as Mesa's FLOAT_TO_INT; the
  // scales and enums are whole numbers.
  gles::get_tex_env(target, pname, params, [](float v, GLenum name) -> GLint {
    if (name == GL_TEXTURE_ENV_COLOR) return static_cast<GLint>((static_cast<double>(v) * 4294967295.0 - 1.0) / 2.0);
    return static_cast<GLint>(v);
  });
}

GL_API void GL_APIENTRY glGetTexEnvxv(GLenum target, GLenum pname, GLfixed* params) {
  gles::get_tex_env(target, pname, params, [](float v, GLenum name) -> GLfixed {
    return gles::is_numeric(name) ? static_cast<GLfixed>(v * 65536.0f) : static_cast<GLfixed>(v);
  });
}

}  // extern "C"
