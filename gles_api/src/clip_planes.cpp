// User clip planes: glClipPlanef/x, glGetClipPlanef/x, and the planes in
// clip space that T&L tests (gles_api/clip.h).
//
// GL transforms a plane by the inverse of the modelview in force when it is
// specified and keeps it in eye space; a vertex is inside when its eye
// coordinates give a dot product >= 0. Since eye = P^-1 clip, the same test
// in clip space is the eye plane times P^-1 (Mesa's _ClipUserPlane), which
// validate() derives when a plane, an enable or the projection changes. A
// singular projection has no inverse: its planes then clip nothing (a
// projection that collapses space leaves no eye position to test anyway).
#include <GLES/gl.h>

#include <cmath>

#include "context.h"
#include "geometry.h"
#include "setters.h"

namespace gles {

namespace {

// General 4x4 inverse by cofactors (in double: the planes of a projection
// with a far plane at 1e6 keep their precision); false when singular.
bool invert(const Mat4& m, Mat4* out) {
  double a[16], inv[16];
  for (int i = 0; i < 16; ++i) a[i] = m.m[i];
  inv[0] = a[5] * a[10] * a[15] - a[5] * a[11] * a[14] - a[9] * a[6] * a[15] + a[9] * a[7] * a[14] +
           a[13] * a[6] * a[11] - a[13] * a[7] * a[10];
  inv[4] = -a[4] * a[10] * a[15] + a[4] * a[11] * a[14] + a[8] * a[6] * a[15] - a[8] * a[7] * a[14] -
           a[12] * a[6] * a[11] + a[12] * a[7] * a[10];
  inv[8] = a[4] * a[9] * a[15] - a[4] * a[11] * a[13] - a[8] * a[5] * a[15] + a[8] * a[7] * a[13] +
           a[12] * a[5] * a[11] - a[12] * a[7] * a[9];
  inv[12] = -a[4] * a[9] * a[14] + a[4] * a[10] * a[13] + a[8] * a[5] * a[14] - a[8] * a[6] * a[13] -
            a[12] * a[5] * a[10] + a[12] * a[6] * a[9];
  inv[1] = -a[1] * a[10] * a[15] + a[1] * a[11] * a[14] + a[9] * a[2] * a[15] - a[9] * a[3] * a[14] -
           a[13] * a[2] * a[11] + a[13] * a[3] * a[10];
  inv[5] = a[0] * a[10] * a[15] - a[0] * a[11] * a[14] - a[8] * a[2] * a[15] + a[8] * a[3] * a[14] +
           a[12] * a[2] * a[11] - a[12] * a[3] * a[10];
  inv[9] = -a[0] * a[9] * a[15] + a[0] * a[11] * a[13] + a[8] * a[1] * a[15] - a[8] * a[3] * a[13] -
           a[12] * a[1] * a[11] + a[12] * a[3] * a[9];
  inv[13] = a[0] * a[9] * a[14] - a[0] * a[10] * a[13] - a[8] * a[1] * a[14] + a[8] * a[2] * a[13] +
            a[12] * a[1] * a[10] - a[12] * a[2] * a[9];
  inv[2] = a[1] * a[6] * a[15] - a[1] * a[7] * a[14] - a[5] * a[2] * a[15] + a[5] * a[3] * a[14] +
           a[13] * a[2] * a[7] - a[13] * a[3] * a[6];
  inv[6] = -a[0] * a[6] * a[15] + a[0] * a[7] * a[14] + a[4] * a[2] * a[15] - a[4] * a[3] * a[14] -
           a[12] * a[2] * a[7] + a[12] * a[3] * a[6];
  inv[10] = a[0] * a[5] * a[15] - a[0] * a[7] * a[13] - a[4] * a[1] * a[15] + a[4] * a[3] * a[13] +
            a[12] * a[1] * a[7] - a[12] * a[3] * a[5];
  inv[14] = -a[0] * a[5] * a[14] + a[0] * a[6] * a[13] + a[4] * a[1] * a[14] - a[4] * a[2] * a[13] -
            a[12] * a[1] * a[6] + a[12] * a[2] * a[5];
  inv[3] = -a[1] * a[6] * a[11] + a[1] * a[7] * a[10] + a[5] * a[2] * a[11] - a[5] * a[3] * a[10] -
           a[9] * a[2] * a[7] + a[9] * a[3] * a[6];
  inv[7] = a[0] * a[6] * a[11] - a[0] * a[7] * a[10] - a[4] * a[2] * a[11] + a[4] * a[3] * a[10] +
           a[8] * a[2] * a[7] - a[8] * a[3] * a[6];
  inv[11] = -a[0] * a[5] * a[11] + a[0] * a[7] * a[9] + a[4] * a[1] * a[11] - a[4] * a[3] * a[9] -
            a[8] * a[1] * a[7] + a[8] * a[3] * a[5];
  inv[15] = a[0] * a[5] * a[10] - a[0] * a[6] * a[9] - a[4] * a[1] * a[10] + a[4] * a[2] * a[9] +
            a[8] * a[1] * a[6] - a[8] * a[2] * a[5];
  const double det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12];
  if (det == 0.0 || !std::isfinite(det)) return false;
  for (int i = 0; i < 16; ++i) out->m[i] = static_cast<float>(inv[i] / det);
  return true;
}

// plane (a row vector) times m.
void plane_times(const float p[4], const Mat4& m, float out[4]) {
  for (int c = 0; c < 4; ++c)
    out[c] = p[0] * m.at(0, c) + p[1] * m.at(1, c) + p[2] * m.at(2, c) + p[3] * m.at(3, c);
}

// Index of a GL_CLIP_PLANEi, or kMaxClipPlanes with GL_INVALID_ENUM raised.
uint32_t plane_index(Context& ctx, GLenum plane) {
  if (plane >= GL_CLIP_PLANE0 && plane < GL_CLIP_PLANE0 + kMaxClipPlanes) return plane - GL_CLIP_PLANE0;
  set_error(ctx, GL_INVALID_ENUM);
  return kMaxClipPlanes;
}

void set_plane(Context& ctx, GLenum plane, const float eq[4]) {
  const uint32_t i = plane_index(ctx, plane);
  if (i == kMaxClipPlanes) return;
  Mat4 inv;
  float eye[4] = {0, 0, 0, 0};
  // A singular modelview maps onto a subspace: no plane of object space is
  // defined there; the plane is then 0 = 0, which clips nothing.
  if (invert(ctx.transform.modelview.top(), &inv)) plane_times(eq, inv, eye);
  update_array(ctx, ctx.clip_plane.eye[i], eye, kNewClipPlane);
}

}  // namespace

void derive_clip_planes(Context& ctx) {
  Derived& d = ctx.derived;
  Mat4 inv;
  const bool invertible = invert(ctx.transform.projection.top(), &inv);
  d.clip_plane_count = 0;
  for (uint32_t p = 0; p < kMaxClipPlanes; ++p) {
    if (!ctx.clip_plane.enabled[p] || !invertible) continue;
    plane_times(ctx.clip_plane.eye[p], inv, d.clip_plane[d.clip_plane_count++]);
  }
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glClipPlanef(GLenum plane, const GLfloat* equation) {
  GLES_CONTEXT_OR_RETURN();
  gles::set_plane(*ctx, plane, equation);
}

GL_API void GL_APIENTRY glClipPlanex(GLenum plane, const GLfixed* equation) {
  GLES_CONTEXT_OR_RETURN();
  float eq[4];
  gles::fixed_to_float(equation, eq, 4);
  gles::set_plane(*ctx, plane, eq);
}

GL_API void GL_APIENTRY glGetClipPlanef(GLenum plane, GLfloat* equation) {
  GLES_CONTEXT_OR_RETURN();
  const uint32_t i = gles::plane_index(*ctx, plane);
  if (i == gles::kMaxClipPlanes) return;
  for (int c = 0; c < 4; ++c) equation[c] = ctx->clip_plane.eye[i][c];
}

GL_API void GL_APIENTRY glGetClipPlanex(GLenum plane, GLfixed* equation) {
  GLES_CONTEXT_OR_RETURN();
  const uint32_t i = gles::plane_index(*ctx, plane);
  if (i == gles::kMaxClipPlanes) return;
  for (int c = 0; c < 4; ++c) equation[c] = gles::float_to_fixed(ctx->clip_plane.eye[i][c]);
}

}  // extern "C"
