// glLight*, glLightModel*, glMaterial* (float and fixed), glGetLight*,
// glGetMaterial*, and colour-material tracking. Setters validate against
// the ranges GL gives (spot exponent and shininess 0..128, cutoff 0..90 or
// 180, attenuation >= 0; a scalar form only for a one-valued parameter) and
// store. Positions and spot directions are taken to eye space with the
// modelview current at the call, as GL specifies, so lighting never needs
// the modelview that was current at a draw, and glGetLight returns them in
// eye space.
#include <GLES/gl.h>

#include <type_traits>

#include "context.h"
#include "gles_api/lighting.h"
#include "gles_api/mat4.h"
#include "setters.h"

namespace gles {

namespace {

// How many values a parameter takes: the vector forms read that many, the
// scalar forms accept only one-valued parameters; 0: not a parameter.
uint32_t light_values(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

uint32_t material_values(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SHININESS: return 1;
    default: return 0;
  }
}

uint32_t light_model_values(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_LIGHT_MODEL_TWO_SIDE: return 1;
    default: return 0;
  }
}

// A parameter as the four forms of an entry point pass it: one value or a
// vector, float or GLfixed.
struct Params {
  const void* values;
  bool fixed, vector;
};

// The n values of in as floats; false (GL_INVALID_ENUM) when n is 0 (not a
// parameter) or a scalar form names a parameter of several values.
bool read_params(Params in, uint32_t n, float out[4]) {
  if (n == 0 || (!in.vector && n != 1)) return false;
  for (uint32_t i = 0; i < n; ++i)
    out[i] = in.fixed ? fixed_to_float(static_cast<const GLfixed*>(in.values)[i])
                      : static_cast<const GLfloat*>(in.values)[i];
  return true;
}

void light_param(Context& ctx, GLenum light, GLenum pname, Params in) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return set_error(ctx, GL_INVALID_ENUM);
  float p[4] = {};
  if (!read_params(in, light_values(pname), p)) return set_error(ctx, GL_INVALID_ENUM);
  Light& l = ctx.lighting.light[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT: return update_array(ctx, l.ambient, p, kNewLighting);
    case GL_DIFFUSE: return update_array(ctx, l.diffuse, p, kNewLighting);
    case GL_SPECULAR: return update_array(ctx, l.specular, p, kNewLighting);
    case GL_POSITION: {
      float eye[4];
      transform4(ctx.transform.modelview.top(), p, eye);
      return update_array(ctx, l.position, eye, kNewLighting);
    }
    case GL_SPOT_DIRECTION: {
      float eye[3];
      transform_dir(ctx.transform.modelview.top(), p, eye);
      return update_array(ctx, l.spot_direction, eye, kNewLighting);
    }
    case GL_SPOT_EXPONENT:
      if (!(p[0] >= 0.0f && p[0] <= kMaxShininess)) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, l.spot_exponent, p[0], kNewLighting);
    case GL_SPOT_CUTOFF:
      if (!((p[0] >= 0.0f && p[0] <= 90.0f) || p[0] == 180.0f)) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, l.spot_cutoff, p[0], kNewLighting);
    default:  // the three attenuation factors
      if (!(p[0] >= 0.0f)) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, l.attenuation[pname - GL_CONSTANT_ATTENUATION], p[0], kNewLighting);
  }
}

void light_model(Context& ctx, GLenum pname, Params in) {
  float p[4] = {};
  if (!read_params(in, light_model_values(pname), p)) return set_error(ctx, GL_INVALID_ENUM);
  if (pname == GL_LIGHT_MODEL_AMBIENT) return update_array(ctx, ctx.lighting.model.ambient, p, kNewLighting);
  update(ctx, ctx.lighting.model.two_side, p[0] != 0.0f, kNewLighting);
}

void material(Context& ctx, GLenum face, GLenum pname, Params in) {
  // ES 1.1 has one material for both faces and accepts only FRONT_AND_BACK.
  if (face != GL_FRONT_AND_BACK) return set_error(ctx, GL_INVALID_ENUM);
  float p[4] = {};
  if (!read_params(in, material_values(pname), p)) return set_error(ctx, GL_INVALID_ENUM);
  Material& m = ctx.lighting.material;
  // With COLOR_MATERIAL on, the current colour is the ambient and diffuse:
  // setting them is no error and changes nothing (Mesa drops them too).
  const bool tracked = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_AMBIENT_AND_DIFFUSE;
  if (tracked && ctx.lighting.color_material) return;
  switch (pname) {
    case GL_AMBIENT: return update_array(ctx, m.ambient, p, kNewLighting);
    case GL_DIFFUSE: return update_array(ctx, m.diffuse, p, kNewLighting);
    case GL_SPECULAR: return update_array(ctx, m.specular, p, kNewLighting);
    case GL_EMISSION: return update_array(ctx, m.emission, p, kNewLighting);
    case GL_AMBIENT_AND_DIFFUSE:
      update_array(ctx, m.ambient, p, kNewLighting);
      return update_array(ctx, m.diffuse, p, kNewLighting);
    default:  // GL_SHININESS
      if (!(p[0] >= 0.0f && p[0] <= kMaxShininess)) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, m.shininess, p[0], kNewLighting);
  }
}

// Copies a light's parameter to out; false: invalid light or pname.
bool get_light(const Context& ctx, GLenum light, GLenum pname, float* out, uint32_t* n) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return false;
  *n = light_values(pname);
  const Light& l = ctx.lighting.light[light - GL_LIGHT0];
  const float* src = nullptr;
  switch (pname) {
    case GL_AMBIENT: src = l.ambient; break;
    case GL_DIFFUSE: src = l.diffuse; break;
    case GL_SPECULAR: src = l.specular; break;
    case GL_POSITION: src = l.position; break;
    case GL_SPOT_DIRECTION: src = l.spot_direction; break;
    case GL_SPOT_EXPONENT: src = &l.spot_exponent; break;
    case GL_SPOT_CUTOFF: src = &l.spot_cutoff; break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: src = &l.attenuation[pname - GL_CONSTANT_ATTENUATION]; break;
    default: return false;
  }
  for (uint32_t i = 0; i < *n; ++i) out[i] = src[i];
  return true;
}

// The material of either face (there is one); a query names FRONT or BACK.
bool get_material(const Context& ctx, GLenum face, GLenum pname, float* out, uint32_t* n) {
  if (face != GL_FRONT && face != GL_BACK) return false;
  const Material& m = ctx.lighting.material;
  const float* src = nullptr;
  switch (pname) {
    case GL_AMBIENT: src = m.ambient; break;
    case GL_DIFFUSE: src = m.diffuse; break;
    case GL_SPECULAR: src = m.specular; break;
    case GL_EMISSION: src = m.emission; break;
    case GL_SHININESS: src = &m.shininess; break;
    default: return false;  // AMBIENT_AND_DIFFUSE is set-only
  }
  *n = material_values(pname);
  for (uint32_t i = 0; i < *n; ++i) out[i] = src[i];
  return true;
}

using ParamGetter = bool (*)(const Context&, GLenum, GLenum, float*, uint32_t*);

// glGetLight / glGetMaterial in float or fixed point; GL_INVALID_ENUM and
// nothing written for a bad light, face or pname.
template <typename T>
void get_params(ParamGetter get, GLenum which, GLenum pname, T* params) {
  GLES_CONTEXT_OR_RETURN();
  float v[4];
  uint32_t n = 0;
  if (!get(*ctx, which, pname, v, &n)) return set_error(*ctx, GL_INVALID_ENUM);
  for (uint32_t i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, GLfixed>) params[i] = float_to_fixed(v[i]);
    else params[i] = v[i];
  }
}

}  // namespace

void track_color_material(Context& ctx) {
  // While COLOR_MATERIAL is on, T&L takes ambient and diffuse from the vertex
  // colour and the setup does not read them: storing marks nothing. They keep
  // the last current colour when it goes off, as GL specifies.
  Material& m = ctx.lighting.material;
  update_array(ctx, m.ambient, ctx.current.color, 0);
  update_array(ctx, m.diffuse, ctx.current.color, 0);
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_param(*ctx, light, pname, {&param, false, false});
}

GL_API void GL_APIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_param(*ctx, light, pname, {params, false, true});
}

GL_API void GL_APIENTRY glLightx(GLenum light, GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_param(*ctx, light, pname, {&param, true, false});
}

GL_API void GL_APIENTRY glLightxv(GLenum light, GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_param(*ctx, light, pname, {params, true, true});
}

GL_API void GL_APIENTRY glLightModelf(GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_model(*ctx, pname, {&param, false, false});
}

GL_API void GL_APIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_model(*ctx, pname, {params, false, true});
}

GL_API void GL_APIENTRY glLightModelx(GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_model(*ctx, pname, {&param, true, false});
}

GL_API void GL_APIENTRY glLightModelxv(GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_model(*ctx, pname, {params, true, true});
}

GL_API void GL_APIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::material(*ctx, face, pname, {&param, false, false});
}

GL_API void GL_APIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::material(*ctx, face, pname, {params, false, true});
}

GL_API void GL_APIENTRY glMaterialx(GLenum face, GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::material(*ctx, face, pname, {&param, true, false});
}

GL_API void GL_APIENTRY glMaterialxv(GLenum face, GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::material(*ctx, face, pname, {params, true, true});
}

GL_API void GL_APIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  gles::get_params(gles::get_light, light, pname, params);
}

GL_API void GL_APIENTRY glGetLightxv(GLenum light, GLenum pname, GLfixed* params) {
  gles::get_params(gles::get_light, light, pname, params);
}

GL_API void GL_APIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  gles::get_params(gles::get_material, face, pname, params);
}

GL_API void GL_APIENTRY glGetMaterialxv(GLenum face, GLenum pname, GLfixed* params) {
  gles::get_params(gles::get_material, face, pname, params);
}

}  // extern "C"
