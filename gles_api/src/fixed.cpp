// The fixed-point (x) forms of the state, matrix and vertex-attribute entry
// points: each converts its GLfixed arguments with fixed_to_float
// (setters.h) and calls the float form, so both share one validation and
// one store and cannot disagree. Those that read an array look for a
// context first: without one, GL does nothing and reads nothing. Enums passed through a GLfixed (GL_FOG_MODE)
// arrive unscaled, as the spec and Mesa read them. The lighting forms are in
// lighting_api.cpp, next to the tables of their parameter counts.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include "context.h"
#include "setters.h"

using gles::fixed_to_float;

extern "C" {

GL_API void GL_APIENTRY glAlphaFuncx(GLenum func, GLclampx ref) { glAlphaFunc(func, fixed_to_float(ref)); }

GL_API void GL_APIENTRY glClearColorx(GLclampx r, GLclampx g, GLclampx b, GLclampx a) {
  glClearColor(fixed_to_float(r), fixed_to_float(g), fixed_to_float(b), fixed_to_float(a));
}

GL_API void GL_APIENTRY glClearDepthx(GLclampx depth) { glClearDepthf(fixed_to_float(depth)); }

GL_API void GL_APIENTRY glDepthRangex(GLclampx n, GLclampx f) { glDepthRangef(fixed_to_float(n), fixed_to_float(f)); }

GL_API void GL_APIENTRY glPolygonOffsetx(GLfixed factor, GLfixed units) {
  glPolygonOffset(fixed_to_float(factor), fixed_to_float(units));
}

GL_API void GL_APIENTRY glSampleCoveragex(GLclampx value, GLboolean invert) {
  glSampleCoverage(fixed_to_float(value), invert);
}

GL_API void GL_APIENTRY glFogx(GLenum pname, GLfixed param) {
  glFogf(pname, pname == GL_FOG_MODE ? static_cast<GLfloat>(param) : fixed_to_float(param));
}

GL_API void GL_APIENTRY glFogxv(GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  if (pname != GL_FOG_COLOR) return glFogx(pname, params[0]);
  GLfloat c[4];
  fixed_to_float(params, c, 4);
  glFogfv(pname, c);
}

GL_API void GL_APIENTRY glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a) {
  glColor4f(fixed_to_float(r), fixed_to_float(g), fixed_to_float(b), fixed_to_float(a));
}

GL_API void GL_APIENTRY glNormal3x(GLfixed nx, GLfixed ny, GLfixed nz) {
  glNormal3f(fixed_to_float(nx), fixed_to_float(ny), fixed_to_float(nz));
}

GL_API void GL_APIENTRY glMultiTexCoord4x(GLenum target, GLfixed s, GLfixed t, GLfixed r, GLfixed q) {
  glMultiTexCoord4f(target, fixed_to_float(s), fixed_to_float(t), fixed_to_float(r), fixed_to_float(q));
}

GL_API void GL_APIENTRY glLoadMatrixx(const GLfixed* m) {
  GLES_CONTEXT_OR_RETURN();
  GLfloat f[16];
  fixed_to_float(m, f, 16);
  glLoadMatrixf(f);
}

GL_API void GL_APIENTRY glMultMatrixx(const GLfixed* m) {
  GLES_CONTEXT_OR_RETURN();
  GLfloat f[16];
  fixed_to_float(m, f, 16);
  glMultMatrixf(f);
}

GL_API void GL_APIENTRY glTranslatex(GLfixed x, GLfixed y, GLfixed z) {
  glTranslatef(fixed_to_float(x), fixed_to_float(y), fixed_to_float(z));
}

GL_API void GL_APIENTRY glScalex(GLfixed x, GLfixed y, GLfixed z) {
  glScalef(fixed_to_float(x), fixed_to_float(y), fixed_to_float(z));
}

GL_API void GL_APIENTRY glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z) {
  glRotatef(fixed_to_float(angle), fixed_to_float(x), fixed_to_float(y), fixed_to_float(z));
}

GL_API void GL_APIENTRY glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
  glFrustumf(fixed_to_float(l), fixed_to_float(r), fixed_to_float(b), fixed_to_float(t), fixed_to_float(n),
             fixed_to_float(f));
}

GL_API void GL_APIENTRY glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
  glOrthof(fixed_to_float(l), fixed_to_float(r), fixed_to_float(b), fixed_to_float(t), fixed_to_float(n),
           fixed_to_float(f));
}

}  // extern "C"
