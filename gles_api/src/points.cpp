// Points: glPointSize, glPointParameter*, glPointSizePointerOES, and the
// triangles a point becomes on the triangle-only device.
//
// The pixels a point covers follow llvmpipe (Mesa 22.3), the peer we are
// compared with, measured in this tree and documented in docs/gles_api.md:
// - Aliased, no sprite (GL's legacy rule): the width is the size rounded to
//   an integer (halves down), at least 1; an odd width is centred on the
//   pixel holding the vertex, an even one on the pixel corner nearest to it.
// - Point sprite (OES_point_sprite): a square of the exact size centred on
//   the vertex, positions in 1/256 pixel; a pixel is covered when its centre
//   is inside, the left and lower edges inclusive.
// Either way the covered pixels form a rectangle, so the point is sent as a
// quad whose edges lie on pixel boundaries (no centre on an edge: the
// device's fill rule and subpixel grid cannot change the answer).
// - Smooth (GL_POINT_SMOOTH, no sprite): a disc of diameter `size` whose
//   alpha is multiplied by coverage, made of a fan at full alpha inside
//   radius r - 1/2 and a ring out to r + 1/2 whose outer vertices have alpha
//   0: the device's interpolation gives alpha = the coverage of a pixel by
//   the disc's edge, a linear ramp across the pixel (measured error against
//   exact area coverage in tests/gles_api/test_points.cpp).
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "context.h"
#include "geometry.h"
#include "primitives.h"
#include "setters.h"

namespace gles {

namespace {


// The half-open range [lo, hi) of pixel columns (or rows) a point covers on
// one axis, from its window coordinate c and size.
struct Span {
  int32_t lo, hi;
};

Span legacy_span(float c, int32_t width) {
  const int32_t s = peer_snap(c);
  const int32_t lo = (width & 1) ? peer_floor(s) - (width - 1) / 2 : peer_floor(s + kPeerSubpixel / 2) - width / 2;
  return {lo, lo + width};
}

// Sprite rule on one axis: centres (in 1/256, pixel centres at multiples of
// 256) with lo_edge <= centre < hi_edge. llvmpipe's square in its y-down
// frame gives, flipped back to GL's y-up window, the lower half size
// rounded up on y and down on x.
Span sprite_span(float c, int32_t fixed_width, bool y_axis) {
  const int32_t s = peer_snap(c - 0.5f);
  const int32_t below = y_axis ? fixed_width - fixed_width / 2 : fixed_width / 2;
  const int32_t lo = s - below, hi = lo + fixed_width;
  return {peer_ceil(lo), peer_ceil(hi)};
}

ddi::Vertex corner(const ddi::Vertex& v, float x, float y) {
  ddi::Vertex c = v;
  c.x = x;
  c.y = y;
  return c;
}

// s = 1/2 + (x - x_c) / size, t = 1/2 - (y - y_c) / size: the point's own
// texture coordinates, t running downwards as in OES_point_sprite (and in
// Mesa). Written on the units whose GL_COORD_REPLACE_OES is on.
void replace_coords(const Context& ctx, const ddi::Vertex& centre, float size, ddi::Vertex* c) {
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    if (!ctx.point.coord_replace[u]) continue;
    c->tex[u][0] = 0.5f + (c->x - centre.x) / size;
    c->tex[u][1] = 0.5f - (c->y - centre.y) / size;
    c->tex[u][2] = 0.0f;
    c->tex[u][3] = 1.0f;
  }
}

void emit_rect(Context& ctx, const ddi::Vertex& v, Span x, Span y, bool sprite, float size) {
  if (x.hi <= x.lo || y.hi <= y.lo) return;
  const auto x0 = static_cast<float>(x.lo), x1 = static_cast<float>(x.hi);
  const auto y0 = static_cast<float>(y.lo), y1 = static_cast<float>(y.hi);
  ddi::Vertex c[4] = {corner(v, x0, y0), corner(v, x1, y0), corner(v, x1, y1), corner(v, x0, y1)};
  if (sprite)
    for (ddi::Vertex& k : c) replace_coords(ctx, v, size, &k);
  emit_quad(ctx, c[0], c[1], c[2], c[3]);
}

// The unit circle in kCircleSteps steps; a disc uses every 2^k-th entry.
constexpr uint32_t kCircleSteps = 64;
struct Circle {
  float cos[kCircleSteps], sin[kCircleSteps];
  Circle() {
    for (uint32_t i = 0; i < kCircleSteps; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / kCircleSteps;
      cos[i] = static_cast<float>(std::cos(a));
      sin[i] = static_cast<float>(std::sin(a));
    }
  }
};

void emit_smooth(Context& ctx, const ddi::Vertex& v, float size) {
  static const Circle circle;
  const float r = 0.5f * size;
  const float inner = std::fmax(r - 0.5f, 0.0f), outer = r + 0.5f;
  // Enough steps that the polygon stays within 1/20 pixel of the circle.
  uint32_t stride = kCircleSteps / 8;
  while (stride > 1 && outer * (1.0f - circle.cos[stride]) > 0.05f) stride /= 2;
  // A disc of diameter 1 covers pi/4 of the pixel under its centre: the cone
  // that remains when the inner radius is 0 peaks at that, not at 1.
  ddi::Vertex centre = v, clear = v;
  centre.color[3] *= std::fmin(1.0f, 3.14159265f * r * r);
  clear.color[3] = 0.0f;
  auto at = [&](const ddi::Vertex& base, float radius, uint32_t i) {
    return corner(base, v.x + radius * circle.cos[i % kCircleSteps], v.y + radius * circle.sin[i % kCircleSteps]);
  };
  for (uint32_t i = 0; i < kCircleSteps; i += stride) {
    const ddi::Vertex o0 = at(clear, outer, i), o1 = at(clear, outer, i + stride);
    if (inner == 0.0f) {
      emit_triangle(ctx, centre, o0, o1);
      continue;
    }
    const ddi::Vertex i0 = at(centre, inner, i), i1 = at(centre, inner, i + stride);
    emit_triangle(ctx, centre, i0, i1);
    emit_quad(ctx, i0, o0, o1, i1);
  }
}

void set_size(Context& ctx, float size) {
  if (!(size > 0.0f)) return set_error(ctx, GL_INVALID_VALUE);
  update(ctx, ctx.point.size, size, kNewPoint);
}

void set_parameter(Context& ctx, GLenum pname, const float* v) {
  switch (pname) {
    case GL_POINT_SIZE_MIN:
      if (v[0] < 0.0f) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, ctx.point.min, v[0], kNewPoint);
    case GL_POINT_SIZE_MAX:
      if (v[0] < 0.0f) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, ctx.point.max, v[0], kNewPoint);
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (v[0] < 0.0f) return set_error(ctx, GL_INVALID_VALUE);
      return update(ctx, ctx.point.fade_threshold, v[0], kNewPoint);
    case GL_POINT_DISTANCE_ATTENUATION: return update_array(ctx, ctx.point.attenuation, v, kNewPoint);
    default: return set_error(ctx, GL_INVALID_ENUM);
  }
}

// The scalar forms take the scalar names only (GL ES 1.1 section 3.3).
void set_parameter_scalar(Context& ctx, GLenum pname, float v) {
  if (pname == GL_POINT_DISTANCE_ATTENUATION) return set_error(ctx, GL_INVALID_ENUM);
  const float p[3] = {v, 0, 0};
  set_parameter(ctx, pname, p);
}

}  // namespace

void emit_point(Context& ctx, const ddi::Vertex& v, float derived_size) {
  if (!std::isfinite(derived_size) || !drawable_position(v)) return;
  // The implementation's range, [1, 255] for aliased and smooth points.
  const float size = std::fmin(std::fmax(derived_size, kMinPointSize), kMaxPointSize);
  if (ctx.point.sprite) {
    const int32_t fixed_width = std::max(kPeerSubpixel, peer_snap(size));
    return emit_rect(ctx, v, sprite_span(v.x, fixed_width, false), sprite_span(v.y, fixed_width, true), true, size);
  }
  if (ctx.point.smooth) return emit_smooth(ctx, v, size);
  const int32_t width = std::max(1, peer_floor(peer_snap(size) + kPeerSubpixel / 2 - 1));
  emit_rect(ctx, v, legacy_span(v.x, width), legacy_span(v.y, width), false, size);
}

}  // namespace gles

using gles::Context;

extern "C" {

GL_API void GL_APIENTRY glPointSize(GLfloat size) {
  GLES_CONTEXT_OR_RETURN();
  gles::set_size(*ctx, size);
}

GL_API void GL_APIENTRY glPointSizex(GLfixed size) { glPointSize(gles::fixed_to_float(size)); }

GL_API void GL_APIENTRY glPointParameterf(GLenum pname, GLfloat param) {
  GLES_CONTEXT_OR_RETURN();
  gles::set_parameter_scalar(*ctx, pname, param);
}

GL_API void GL_APIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  GLES_CONTEXT_OR_RETURN();
  gles::set_parameter(*ctx, pname, params);
}

GL_API void GL_APIENTRY glPointParameterx(GLenum pname, GLfixed param) {
  GLES_CONTEXT_OR_RETURN();
  gles::set_parameter_scalar(*ctx, pname, gles::fixed_to_float(param));
}

GL_API void GL_APIENTRY glPointParameterxv(GLenum pname, const GLfixed* params) {
  GLES_CONTEXT_OR_RETURN();
  const uint32_t n = pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
  float v[3] = {0, 0, 0};
  for (uint32_t i = 0; i < n; ++i) v[i] = gles::fixed_to_float(params[i]);
  gles::set_parameter(*ctx, pname, v);
}

GL_API void GL_APIENTRY glPointSizePointerOES(GLenum type, GLsizei stride, const void* pointer) {
  GLES_CONTEXT_OR_RETURN();
  if (stride < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_FIXED && type != GL_FLOAT) return gles::set_error(*ctx, GL_INVALID_ENUM);
  gles::set_array_pointer(*ctx, ctx->array.point_size, 1, type, stride, pointer);
}

}  // extern "C"
