// Lines: glLineWidth and the triangles a segment becomes.
//
// Aliased lines cover exactly the pixels llvmpipe (Mesa 22.3, our peer)
// covers: its parallelogram with the diamond-exit rule at the ends, the
// width rounded to an integer and spread along the minor axis, positions in
// 1/256 pixel, a pixel covered when its centre is inside, left and lower
// edges inclusive (in GL's y-up window; llvmpipe works y-down with its
// bottom-edge rule). The coverage is computed here, exactly, in llvmpipe's
// integer arithmetic, and each run of covered pixels along the minor axis
// (merged with its neighbours when they match) is sent as a rectangle whose
// edges lie on pixel boundaries, so neither the device's subpixel grid nor
// its fill rule can change which pixels are drawn. Attributes follow
// llvmpipe's "preferred wide-line" interpolation: linear along the major axis
// from end to end, constant across.
//
// Smooth lines (GL_LINE_SMOOTH): the rectangle of the exact width along the
// segment, with a fringe one pixel wide centred on each of its four edges
// whose alpha falls from full inside to 0 outside (the coverage of a pixel
// by a straight edge, linear across the pixel); the device's interpolation
// of alpha does the rest. Method and measured error in docs/gles_api.md.
#include <GLES/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "context.h"
#include "primitives.h"
#include "setters.h"

namespace gles {

namespace {

inline float frac(float v) { return v - std::floor(v); }
inline bool nonnegative(float v) { return v >= 0.0f; }

// The line in llvmpipe's frame (y down: Y = -y; any whole-pixel shift of
// the origin gives the same decisions) as four corners in 1/256 pixel,
// pixel centres at multiples of 256.
struct Parallelogram {
  int32_t x[4], y[4];
};

// llvmpipe's lp_setup_line.c corners: the diamond-exit rule decides
// whether each end's pixel is drawn, and an end whose plane would decide it
// the other way is moved along the line by up to half a pixel.
Parallelogram llvmpipe_line(float ax, float ay, float bx, float by, float width) {
  // llvmpipe's frame: y down.
  const float x1 = ax, y1 = -ay, x2 = bx, y2 = -by;
  const float dx = x1 - x2, dy = y1 - y2;
  float x1diff = x1 - std::floor(x1) - 0.5f, y1diff = y1 - std::floor(y1) - 0.5f;
  float x2diff = x2 - std::floor(x2) - 0.5f, y2diff = y2 - std::floor(y2) - 0.5f;
  const int32_t fixed_width = static_cast<int32_t>(std::lround(width)) * kPeerSubpixel;
  float sx1 = x1, sy1 = y1, sx2 = x2, sy2 = y2;  // start/end after the swap below
  float x_off = 0, y_off = 0, x_off_end = 0, y_off_end = 0;
  Parallelogram p{};
  if (std::fabs(dx) >= std::fabs(dy)) {
    const float dydx = dy / dx;
    if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
    bool draw_start, draw_end;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f)
      draw_start = true;
    else if (nonnegative(x1diff) == nonnegative(-dx))
      draw_start = false;
    else if (nonnegative(-y1diff) != nonnegative(dy))
      draw_start = true;
    else {
      const float v = frac(y1) + x1diff * dydx;
      draw_start = v < 1.0f && v > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f)
      draw_end = false;
    else if (nonnegative(x2diff) != nonnegative(-dx))
      draw_end = false;
    else if (nonnegative(-y2diff) == nonnegative(dy))
      draw_end = true;
    else {
      const float v = frac(y2) + x2diff * dydx;
      draw_end = v < 1.0f && v > 0.0f;
    }
    if (dx < 0.0f) {  // start left of end: the right end becomes the first corner pair
      sx1 = x2, sy1 = y2, sx2 = x1, sy2 = y1;
      if ((x1diff <= 0.0f) != draw_start) {
        x_off_end = -x1diff - 0.5f;
        y_off_end = x_off_end * dydx;
      }
      if ((x2diff > 0.0f) != draw_end) {
        x_off = -x2diff - 0.5f;
        y_off = x_off * dydx;
      }
    } else {
      if ((x1diff > 0.0f) != draw_start) {
        x_off = -x1diff + 0.5f;
        y_off = x_off * dydx;
      }
      if ((x2diff <= 0.0f) != draw_end) {
        x_off_end = -x2diff + 0.5f;
        y_off_end = x_off_end * dydx;
      }
    }
    p.x[0] = p.x[3] = peer_snap(sx1 + x_off - 0.5f);
    p.x[1] = p.x[2] = peer_snap(sx2 + x_off_end - 0.5f);
    const int32_t ys = peer_snap(sy1 + y_off - 0.5f), ye = peer_snap(sy2 + y_off_end - 0.5f);
    p.y[0] = ys - fixed_width / 2;
    p.y[1] = ye - fixed_width / 2;
    p.y[2] = ye + fixed_width / 2;
    p.y[3] = ys + fixed_width / 2;
  } else {
    const float dxdy = dx / dy;
    if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
    bool draw_start, draw_end;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f)
      draw_start = true;
    else if (nonnegative(-y1diff) == nonnegative(dy))
      draw_start = false;
    else if (nonnegative(x1diff) != nonnegative(-dx))
      draw_start = true;
    else {
      const float v = frac(x1) + y1diff * dxdy;
      draw_start = v < 1.0f && v > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f)
      draw_end = false;
    else if (nonnegative(-y2diff) != nonnegative(dy))
      draw_end = false;
    else if (nonnegative(x2diff) == nonnegative(-dx))
      draw_end = true;
    else {
      const float v = frac(x2) + y2diff * dxdy;
      draw_end = v < 1.0f && v >= 0.0f;
    }
    if (dy > 0.0f) {  // start below end (y down): the upper end becomes the first pair
      sx1 = x2, sy1 = y2, sx2 = x1, sy2 = y1;
      if ((y1diff >= 0.0f) != draw_start) {
        y_off_end = -y1diff + 0.5f;
        x_off_end = y_off_end * dxdy;
      }
      if ((y2diff < 0.0f) != draw_end) {
        y_off = -y2diff + 0.5f;
        x_off = y_off * dxdy;
      }
    } else {
      if ((y1diff < 0.0f) != draw_start) {
        y_off = -y1diff - 0.5f;
        x_off = y_off * dxdy;
      }
      if ((y2diff >= 0.0f) != draw_end) {
        y_off_end = -y2diff - 0.5f;
        x_off_end = y_off_end * dxdy;
      }
    }
    const int32_t xs = peer_snap(sx1 + x_off - 0.5f), xe = peer_snap(sx2 + x_off_end - 0.5f);
    p.x[0] = xs - fixed_width / 2;
    p.x[1] = xe - fixed_width / 2;
    p.x[2] = xe + fixed_width / 2;
    p.x[3] = xs + fixed_width / 2;
    p.y[0] = p.y[3] = peer_snap(sy1 + y_off - 0.5f);
    p.y[1] = p.y[2] = peer_snap(sy2 + y_off_end - 0.5f);
  }
  return p;
}

// Edge functions of the parallelogram with llvmpipe's fill adjustment
// (left edges and, in its y-down frame, bottom edges inclusive).
struct Edges {
  int64_t a[4], b[4], c[4];  // inside: c - a * X + b * Y > 0, X, Y in 1/256 pixel
  bool covers(int64_t X, int64_t Y) const {
    for (int i = 0; i < 4; ++i)
      if (c[i] - a[i] * X + b[i] * Y <= 0) return false;
    return true;
  }
};

Edges edges_of(const Parallelogram& p) {
  Edges e{};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    e.a[i] = p.y[i] - p.y[j];
    e.b[i] = p.x[i] - p.x[j];
    e.c[i] = e.a[i] * p.x[i] - e.b[i] * p.y[i];
    if (e.a[i] < 0 || (e.a[i] == 0 && e.b[i] < 0)) ++e.c[i];
  }
  return e;
}

// A window vertex at (x, y) with the attributes of the line there:
// parameter along the major axis between the original ends.
ddi::Vertex line_vertex(const ddi::Vertex& a, const ddi::Vertex& b, bool x_major, float x, float y) {
  const float t = x_major ? (x - a.x) / (b.x - a.x) : (y - a.y) / (b.y - a.y);
  ddi::Vertex v;
  lerp_attributes(a, b, t, &v);
  v.x = x;
  v.y = y;
  return v;
}

void emit_rect(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b, bool x_major, int32_t x0, int32_t x1,
               int32_t y0, int32_t y1) {
  const auto fx0 = static_cast<float>(x0), fx1 = static_cast<float>(x1);
  const auto fy0 = static_cast<float>(y0), fy1 = static_cast<float>(y1);
  emit_quad(ctx, line_vertex(a, b, x_major, fx0, fy0), line_vertex(a, b, x_major, fx1, fy0),
            line_vertex(a, b, x_major, fx1, fy1), line_vertex(a, b, x_major, fx0, fy1));
}

// The pixels of the llvmpipe parallelogram, as rectangles: for each pixel
// along the major axis the run of covered pixels across it, merged with the
// previous one while the run is the same.
void emit_aliased(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b) {
  const float width = std::fmin(std::fmax(ctx.line.width, kMinLineWidth), kMaxLineWidth);
  const Parallelogram p = llvmpipe_line(a.x, a.y, b.x, b.y, width);
  const Edges e = edges_of(p);
  int32_t xmin = p.x[0], xmax = p.x[0], ymin = p.y[0], ymax = p.y[0];
  for (int i = 1; i < 4; ++i) {
    xmin = std::min(xmin, p.x[i]);
    xmax = std::max(xmax, p.x[i]);
    ymin = std::min(ymin, p.y[i]);
    ymax = std::max(ymax, p.y[i]);
  }
  // Pixel centres (multiples of 256) that can be inside, in llvmpipe's
  // frame, within the viewport widened by the line's half width: the ends
  // lie in the viewport, so this bounds the loops only when float error put
  // an end elsewhere.
  const float* s = ctx.derived.vp_scale;
  const float* o = ctx.derived.vp_offset;
  const float margin = 0.5f * width + 2.0f;
  const auto x_lo = static_cast<int32_t>(std::floor(o[0] - std::fabs(s[0]) - margin));
  const auto x_hi = static_cast<int32_t>(std::ceil(o[0] + std::fabs(s[0]) + margin));
  const auto row_lo = static_cast<int32_t>(std::floor(o[1] - std::fabs(s[1]) - margin));
  const auto row_hi = static_cast<int32_t>(std::ceil(o[1] + std::fabs(s[1]) + margin));
  const int32_t px0 = std::max(peer_ceil(xmin), x_lo), px1 = std::min(peer_floor(xmax), x_hi);
  const int32_t py0 = std::max(peer_ceil(ymin), -row_hi - 1), py1 = std::min(peer_floor(ymax), -row_lo - 1);
  const bool x_major = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
  // GL window rows: llvmpipe row Y (centre at Y + 1/2 below y = 0) is GL row -Y - 1.
  auto gl_row = [](int32_t Y) { return -Y - 1; };
  const int32_t major0 = x_major ? px0 : py0, major1 = x_major ? px1 : py1;
  const int32_t minor0 = x_major ? py0 : px0, minor1 = x_major ? py1 : px1;
  int32_t run_lo = 0, run_hi = 0, run_start = 0;  // current merged run, minor range [lo, hi]
  bool open = false;
  auto flush = [&](int32_t major_end) {
    if (!open) return;
    if (x_major)
      emit_rect(ctx, a, b, true, run_start, major_end, gl_row(run_hi), gl_row(run_lo) + 1);
    else
      emit_rect(ctx, a, b, false, run_lo, run_hi + 1, gl_row(major_end - 1), gl_row(run_start) + 1);
    open = false;
  };
  for (int32_t m = major0; m <= major1; ++m) {
    int32_t lo = INT32_MAX, hi = INT32_MIN;
    for (int32_t n = minor0; n <= minor1; ++n) {
      const int64_t X = int64_t{x_major ? m : n} * kPeerSubpixel, Y = int64_t{x_major ? n : m} * kPeerSubpixel;
      if (!e.covers(X, Y)) continue;
      lo = std::min(lo, n);
      hi = std::max(hi, n);
    }
    if (lo > hi) {
      flush(m);
      continue;
    }
    if (open && lo == run_lo && hi == run_hi) continue;
    flush(m);
    run_lo = lo;
    run_hi = hi;
    run_start = m;
    open = true;
  }
  flush(major1 + 1);
}

void emit_smooth(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b) {
  const float width = std::fmin(std::fmax(ctx.line.width, kMinLineWidth), kMaxLineWidth);
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (!(len > 0.0f)) return;
  const float ux = dx / len, uy = dy / len;  // along the segment
  const float nx = -uy, ny = ux;              // across it
  const float half = 0.5f * width;
  // Offsets along (from a) and across: outer fringe edge, inner, inner, outer.
  const float along[4] = {-0.5f, std::fmin(0.5f, 0.5f * len), std::fmax(len - 0.5f, 0.5f * len), len + 0.5f};
  const float across[4] = {-(half + 0.5f), -std::fmax(half - 0.5f, 0.0f), std::fmax(half - 0.5f, 0.0f), half + 0.5f};
  ddi::Vertex grid[4][4];
  for (int i = 0; i < 4; ++i) {
    ddi::Vertex base;
    lerp_attributes(a, b, along[i] / len, &base);
    for (int j = 0; j < 4; ++j) {
      ddi::Vertex& v = grid[i][j];
      v = base;
      v.x = a.x + ux * along[i] + nx * across[j];
      v.y = a.y + uy * along[i] + ny * across[j];
      if (i == 0 || i == 3 || j == 0 || j == 3) v.color[3] = 0.0f;
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) emit_quad(ctx, grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]);
}

void set_width(Context& ctx, float width) {
  if (!(width > 0.0f)) return set_error(ctx, GL_INVALID_VALUE);
  ctx.line.width = width;
}

}  // namespace

void emit_line(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b) {
  if (!drawable_position(a) || !drawable_position(b)) return;
  if (a.x == b.x && a.y == b.y) return;  // no direction: llvmpipe draws nothing either
  if (ctx.line.smooth)
    emit_smooth(ctx, a, b);
  else
    emit_aliased(ctx, a, b);
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glLineWidth(GLfloat width) {
  GLES_CONTEXT_OR_RETURN();
  gles::set_width(*ctx, width);
}

GL_API void GL_APIENTRY glLineWidthx(GLfixed width) { glLineWidth(gles::fixed_to_float(width)); }

}  // extern "C"
