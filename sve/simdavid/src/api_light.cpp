// Lights, materials and the light model (GLES 1.1 section 2.12.2): light
// positions and spot directions are taken to eye space by the modelview
// matrix current at the call, as the spec says.
#include "api.h"

namespace simdavid::api {

int light_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default: return 0;
  }
}

int material_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SHININESS: return 1;
    default: return 0;
  }
}

namespace {

Vec4 vec4(const GLfloat* p) { return {p[0], p[1], p[2], p[3]}; }

void put4(GLfloat* out, const Vec4& v) {
  for (int k = 0; k < 4; ++k) out[k] = static_cast<GLfloat>(v[k]);
}

}  // namespace

void GL_APIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* p) {
  Context* c = ctx();
  if (!c) return;
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights || light_param_count(pname) == 0)
    return c->error(GL_INVALID_ENUM);
  Light& l = c->lighting.light[light - GL_LIGHT0];
  const Mat4& mv = c->transform.modelview.top();
  switch (pname) {
    case GL_AMBIENT: l.ambient = vec4(p); break;
    case GL_DIFFUSE: l.diffuse = vec4(p); break;
    case GL_SPECULAR: l.specular = vec4(p); break;
    case GL_POSITION: l.position = mv * vec4(p); break;
    case GL_SPOT_DIRECTION: {
      const Vec4 d = mv * Vec4{p[0], p[1], p[2], 0};
      l.spot_direction = {d[0], d[1], d[2]};
      break;
    }
    case GL_SPOT_EXPONENT:
      if (p[0] < 0 || p[0] > 128) return c->error(GL_INVALID_VALUE);
      l.spot_exponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0 || p[0] > 90) && p[0] != 180) return c->error(GL_INVALID_VALUE);
      l.spot_cutoff = p[0];
      break;
    default: {
      if (p[0] < 0) return c->error(GL_INVALID_VALUE);
      double& a = pname == GL_CONSTANT_ATTENUATION ? l.constant_attenuation
                  : pname == GL_LINEAR_ATTENUATION ? l.linear_attenuation
                                                   : l.quadratic_attenuation;
      a = p[0];
    }
  }
}

void GL_APIENTRY glLightf(GLenum light, GLenum pname, GLfloat v) {
  Context* c = ctx();
  if (!c) return;
  if (light_param_count(pname) != 1) return c->error(GL_INVALID_ENUM);
  glLightfv(light, pname, &v);
}

int get_light(Context& c, GLenum light, GLenum pname, GLfloat* out) {
  const int n = light_param_count(pname);
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights || n == 0) {
    c.error(GL_INVALID_ENUM);
    return 0;
  }
  const Light& l = c.lighting.light[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT: put4(out, l.ambient); break;
    case GL_DIFFUSE: put4(out, l.diffuse); break;
    case GL_SPECULAR: put4(out, l.specular); break;
    case GL_POSITION: put4(out, l.position); break;
    case GL_SPOT_DIRECTION:
      for (int k = 0; k < 3; ++k) out[k] = static_cast<GLfloat>(l.spot_direction[k]);
      break;
    case GL_SPOT_EXPONENT: out[0] = static_cast<GLfloat>(l.spot_exponent); break;
    case GL_SPOT_CUTOFF: out[0] = static_cast<GLfloat>(l.spot_cutoff); break;
    case GL_CONSTANT_ATTENUATION: out[0] = static_cast<GLfloat>(l.constant_attenuation); break;
    case GL_LINEAR_ATTENUATION: out[0] = static_cast<GLfloat>(l.linear_attenuation); break;
    default: out[0] = static_cast<GLfloat>(l.quadratic_attenuation);
  }
  return n;
}

void GL_APIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* out) {
  if (Context* c = ctx()) get_light(*c, light, pname, out);
}

void GL_APIENTRY glLightModelfv(GLenum pname, const GLfloat* p) {
  Context* c = ctx();
  if (!c) return;
  if (pname == GL_LIGHT_MODEL_AMBIENT)
    c->lighting.model_ambient = vec4(p);
  else if (pname == GL_LIGHT_MODEL_TWO_SIDE)
    c->lighting.two_side = p[0] != 0;
  else
    c->error(GL_INVALID_ENUM);
}

void GL_APIENTRY glLightModelf(GLenum pname, GLfloat v) {
  Context* c = ctx();
  if (!c) return;
  if (pname != GL_LIGHT_MODEL_TWO_SIDE) return c->error(GL_INVALID_ENUM);
  glLightModelfv(pname, &v);
}

void GL_APIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* p) {
  Context* c = ctx();
  if (!c) return;
  // ES 1.1 keeps one material for both faces' setters: FRONT_AND_BACK only.
  if (face != GL_FRONT_AND_BACK || material_param_count(pname) == 0) return c->error(GL_INVALID_ENUM);
  if (pname == GL_SHININESS && (p[0] < 0 || p[0] > 128)) return c->error(GL_INVALID_VALUE);
  for (Material& m : c->lighting.material) {
    switch (pname) {
      case GL_AMBIENT: m.ambient = vec4(p); break;
      case GL_DIFFUSE: m.diffuse = vec4(p); break;
      case GL_SPECULAR: m.specular = vec4(p); break;
      case GL_EMISSION: m.emission = vec4(p); break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = vec4(p); break;
      default: m.shininess = p[0];
    }
  }
}

void GL_APIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat v) {
  Context* c = ctx();
  if (!c) return;
  if (pname != GL_SHININESS) return c->error(GL_INVALID_ENUM);
  glMaterialfv(face, pname, &v);
}

int get_material(Context& c, GLenum face, GLenum pname, GLfloat* out) {
  const int n = material_param_count(pname);
  if ((face != GL_FRONT && face != GL_BACK) || n == 0 || pname == GL_AMBIENT_AND_DIFFUSE) {
    c.error(GL_INVALID_ENUM);
    return 0;
  }
  const Material& m = c.lighting.material[face == GL_FRONT ? 0 : 1];
  switch (pname) {
    case GL_AMBIENT: put4(out, m.ambient); break;
    case GL_DIFFUSE: put4(out, m.diffuse); break;
    case GL_SPECULAR: put4(out, m.specular); break;
    case GL_EMISSION: put4(out, m.emission); break;
    default: out[0] = static_cast<GLfloat>(m.shininess);
  }
  return n;
}

void GL_APIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* out) {
  if (Context* c = ctx()) get_material(*c, face, pname, out);
}

}  // namespace simdavid::api
