// glLight*, glLightModel*, glMaterial*: validate against the ranges GL gives
// (spot exponent and shininess 0..128, cutoff 0..90 or 180, attenuation >= 0)
// and store. Positions and spot directions are taken to eye space with the
// modelview current at the call, as GL specifies, so lighting never needs
// the modelview that was current at a draw.
#include <GLES/gl.h>

#include "context.h"
#include "gles_api/lighting.h"
#include "gles_api/mat4.h"
#include "setters.h"

namespace gles {

namespace {

void light_param(Context& ctx, GLenum light, GLenum pname, const GLfloat* p, bool vector) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return set_error(ctx, GL_INVALID_ENUM);
  Light& l = ctx.lighting.light[light - GL_LIGHT0];
  const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  if (!vector && (color || pname == GL_POSITION || pname == GL_SPOT_DIRECTION))
    return set_error(ctx, GL_INVALID_ENUM);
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
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (!(p[0] >= 0.0f)) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, l.attenuation[pname - GL_CONSTANT_ATTENUATION], p[0], kNewLighting);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

void light_model(Context& ctx, GLenum pname, const GLfloat* p) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: return update_array(ctx, ctx.lighting.model.ambient, p, kNewLighting);
    case GL_LIGHT_MODEL_TWO_SIDE: return update(ctx, ctx.lighting.model.two_side, p[0] != 0.0f, kNewLighting);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

void material(Context& ctx, GLenum face, GLenum pname, const GLfloat* p, bool vector) {
  // ES 1.1 has one material for both faces and accepts only FRONT_AND_BACK.
  if (face != GL_FRONT_AND_BACK) return set_error(ctx, GL_INVALID_ENUM);
  Material& m = ctx.lighting.material;
  if (!vector && pname != GL_SHININESS) return set_error(ctx, GL_INVALID_ENUM);
  switch (pname) {
    case GL_AMBIENT: return update_array(ctx, m.ambient, p, kNewLighting);
    case GL_DIFFUSE: return update_array(ctx, m.diffuse, p, kNewLighting);
    case GL_SPECULAR: return update_array(ctx, m.specular, p, kNewLighting);
    case GL_EMISSION: return update_array(ctx, m.emission, p, kNewLighting);
    case GL_AMBIENT_AND_DIFFUSE:
      update_array(ctx, m.ambient, p, kNewLighting);
      return update_array(ctx, m.diffuse, p, kNewLighting);
    case GL_SHININESS:
      if (!(p[0] >= 0.0f && p[0] <= kMaxShininess)) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, m.shininess, p[0], kNewLighting);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_param(*ctx, light, pname, &param, false);
}

GL_API void GL_APIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_param(*ctx, light, pname, params, true);
}

GL_API void GL_APIENTRY glLightModelf(GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  if (pname != GL_LIGHT_MODEL_TWO_SIDE) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::light_model(*ctx, pname, &param);
}

GL_API void GL_APIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::light_model(*ctx, pname, params);
}

GL_API void GL_APIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::material(*ctx, face, pname, &param, false);
}

GL_API void GL_APIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::material(*ctx, face, pname, params, true);
}

}  // extern "C"
