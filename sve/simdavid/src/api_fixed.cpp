// The GLfixed (16.16) forms of the entry points (GLES 1.1 section 2.1.2,
// OES_fixed_point): each converts to float and calls the float form.
// Parameters that carry an enum or a boolean (fog mode, texture env modes
// and sources, texture filters and wraps, two-sided lighting) are passed as
// plain integers, not 16.16 values, as the spec and Mesa take them.
#include "api.h"

namespace simdavid::api {

namespace {

GLfloat fx(GLfixed x) { return static_cast<GLfloat>(from_fixed(x)); }

void fx_n(const GLfixed* in, GLfloat* out, int n) {
  for (int k = 0; k < n; ++k) out[k] = fx(in[k]);
}

void put_fixed(const GLfloat* in, GLfixed* out, int n) {
  for (int k = 0; k < n; ++k) out[k] = to_fixed(in[k]);
}

bool texenv_takes_enum(GLenum pname) { return pname != GL_TEXTURE_ENV_COLOR && pname != GL_RGB_SCALE && pname != GL_ALPHA_SCALE; }

}  // namespace

void GL_APIENTRY glAlphaFuncx(GLenum func, GLclampx ref) { glAlphaFunc(func, fx(ref)); }
void GL_APIENTRY glClearColorx(GLclampx r, GLclampx g, GLclampx b, GLclampx a) { glClearColor(fx(r), fx(g), fx(b), fx(a)); }
void GL_APIENTRY glClearDepthx(GLclampx d) { glClearDepthf(fx(d)); }
void GL_APIENTRY glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a) { glColor4f(fx(r), fx(g), fx(b), fx(a)); }
void GL_APIENTRY glDepthRangex(GLclampx n, GLclampx f) { glDepthRangef(fx(n), fx(f)); }
void GL_APIENTRY glLineWidthx(GLfixed w) { glLineWidth(fx(w)); }
void GL_APIENTRY glPointSizex(GLfixed s) { glPointSize(fx(s)); }
void GL_APIENTRY glPolygonOffsetx(GLfixed factor, GLfixed units) { glPolygonOffset(fx(factor), fx(units)); }
void GL_APIENTRY glSampleCoveragex(GLclampx value, GLboolean invert) { glSampleCoverage(fx(value), invert); }
void GL_APIENTRY glNormal3x(GLfixed x, GLfixed y, GLfixed z) { glNormal3f(fx(x), fx(y), fx(z)); }
void GL_APIENTRY glMultiTexCoord4x(GLenum target, GLfixed s, GLfixed t, GLfixed r, GLfixed q) {
  glMultiTexCoord4f(target, fx(s), fx(t), fx(r), fx(q));
}

void GL_APIENTRY glLoadMatrixx(const GLfixed* m) {
  GLfloat f[16];
  fx_n(m, f, 16);
  glLoadMatrixf(f);
}
void GL_APIENTRY glMultMatrixx(const GLfixed* m) {
  GLfloat f[16];
  fx_n(m, f, 16);
  glMultMatrixf(f);
}
void GL_APIENTRY glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z) { glRotatef(fx(angle), fx(x), fx(y), fx(z)); }
void GL_APIENTRY glScalex(GLfixed x, GLfixed y, GLfixed z) { glScalef(fx(x), fx(y), fx(z)); }
void GL_APIENTRY glTranslatex(GLfixed x, GLfixed y, GLfixed z) { glTranslatef(fx(x), fx(y), fx(z)); }
void GL_APIENTRY glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
  glFrustumf(fx(l), fx(r), fx(b), fx(t), fx(n), fx(f));
}
void GL_APIENTRY glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
  glOrthof(fx(l), fx(r), fx(b), fx(t), fx(n), fx(f));
}
void GL_APIENTRY glClipPlanex(GLenum plane, const GLfixed* eq) {
  GLfloat f[4];
  fx_n(eq, f, 4);
  glClipPlanef(plane, f);
}
void GL_APIENTRY glGetClipPlanex(GLenum plane, GLfixed* eq) {
  GLfloat f[4] = {};
  glGetClipPlanef(plane, f);
  put_fixed(f, eq, 4);
}

void GL_APIENTRY glFogx(GLenum pname, GLfixed v) { glFogf(pname, pname == GL_FOG_MODE ? static_cast<GLfloat>(v) : fx(v)); }
void GL_APIENTRY glFogxv(GLenum pname, const GLfixed* p) {
  GLfloat f[4] = {};
  if (pname == GL_FOG_MODE)
    f[0] = static_cast<GLfloat>(p[0]);
  else
    fx_n(p, f, pname == GL_FOG_COLOR ? 4 : 1);
  glFogfv(pname, f);
}

void GL_APIENTRY glLightx(GLenum light, GLenum pname, GLfixed v) { glLightf(light, pname, fx(v)); }
void GL_APIENTRY glLightxv(GLenum light, GLenum pname, const GLfixed* p) {
  GLfloat f[4] = {};
  fx_n(p, f, light_param_count(pname));
  glLightfv(light, pname, f);
}
void GL_APIENTRY glGetLightxv(GLenum light, GLenum pname, GLfixed* out) {
  Context* c = ctx();
  GLfloat f[4] = {};
  if (c) put_fixed(f, out, get_light(*c, light, pname, f));
}
void GL_APIENTRY glLightModelx(GLenum pname, GLfixed v) {
  glLightModelf(pname, pname == GL_LIGHT_MODEL_TWO_SIDE ? static_cast<GLfloat>(v) : fx(v));
}
void GL_APIENTRY glLightModelxv(GLenum pname, const GLfixed* p) {
  GLfloat f[4] = {};
  if (pname == GL_LIGHT_MODEL_TWO_SIDE)
    f[0] = static_cast<GLfloat>(p[0]);
  else
    fx_n(p, f, 4);
  glLightModelfv(pname, f);
}
void GL_APIENTRY glMaterialx(GLenum face, GLenum pname, GLfixed v) { glMaterialf(face, pname, fx(v)); }
void GL_APIENTRY glMaterialxv(GLenum face, GLenum pname, const GLfixed* p) {
  GLfloat f[4] = {};
  fx_n(p, f, material_param_count(pname));
  glMaterialfv(face, pname, f);
}
void GL_APIENTRY glGetMaterialxv(GLenum face, GLenum pname, GLfixed* out) {
  Context* c = ctx();
  GLfloat f[4] = {};
  if (c) put_fixed(f, out, get_material(*c, face, pname, f));
}

void GL_APIENTRY glPointParameterx(GLenum pname, GLfixed v) { glPointParameterf(pname, fx(v)); }
void GL_APIENTRY glPointParameterxv(GLenum pname, const GLfixed* p) {
  GLfloat f[3] = {};
  fx_n(p, f, pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1);
  glPointParameterfv(pname, f);
}

void GL_APIENTRY glTexEnvx(GLenum target, GLenum pname, GLfixed v) {
  glTexEnvf(target, pname, texenv_takes_enum(pname) ? static_cast<GLfloat>(v) : fx(v));
}
void GL_APIENTRY glTexEnvxv(GLenum target, GLenum pname, const GLfixed* p) {
  GLfloat f[4] = {};
  if (texenv_takes_enum(pname))
    f[0] = static_cast<GLfloat>(p[0]);
  else
    fx_n(p, f, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
  glTexEnvfv(target, pname, f);
}
void GL_APIENTRY glGetTexEnvxv(GLenum target, GLenum pname, GLfixed* out) {
  GLfloat f[4] = {};
  glGetTexEnvfv(target, pname, f);
  if (texenv_takes_enum(pname))
    out[0] = static_cast<GLfixed>(f[0]);
  else
    put_fixed(f, out, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
}

// Every texture parameter is an enum, a boolean or (crop rectangle) an integer.
void GL_APIENTRY glTexParameterx(GLenum target, GLenum pname, GLfixed v) {
  glTexParameterf(target, pname, static_cast<GLfloat>(v));
}
void GL_APIENTRY glTexParameterxv(GLenum target, GLenum pname, const GLfixed* p) {
  glTexParameteriv(target, pname, p);
}
void GL_APIENTRY glGetTexParameterxv(GLenum target, GLenum pname, GLfixed* out) {
  glGetTexParameteriv(target, pname, out);
}

}  // namespace simdavid::api
