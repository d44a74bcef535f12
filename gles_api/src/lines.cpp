// Lines: glLineWidth and the triangles a segment becomes.
//
// Aliased lines cover exactly the pixels llvmpipe (Mesa 22.3, our peer)
// covers: its parallelogram with the diamond-exit rule at the ends, the
// width rounded to an integer and spread along the minor axis, positions in
// 1/256 pixel, a pixel covered when its centre is inside, left and lower
// edges inclusive (in GL's y-up window; llvmpipe works y-down with its
// bottom-edge rule). The coverage is computed here, exactly, in llvmpipe's
// integer arithmetic: across each major step the run of covered pixels, from
// the edge inequalities. The runs are sent as pieces: parallelograms whose
// corners lie on the pixel-corner lattice, so no subpixel grid can move
// them, whose sides are pixel boundaries across the major axis, and whose
// long edges are chosen so that the device's fill rule (the same as
// llvmpipe's) covers exactly the runs; a straight stretch of a line is one
// piece however it staircases (a 45-degree line is one quad). Only where no
// lattice edge reproduces the runs (a slope no small fraction matches, the
// diamond-exit ends) does a line need more. Attributes follow llvmpipe's
// "preferred wide-line" interpolation: linear along the major axis from end
// to end, constant across.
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

#include "lines.h"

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

// Integer division rounded down (b > 0).
inline int64_t floor_div(int64_t a, int64_t b) { return a / b - ((a % b != 0) && (a < 0)); }

// The covered run across major step m (llvmpipe's frame: column m of an
// x-major line, row m of a y-major one): minor indices n in [*lo, *hi],
// from the four edge inequalities solved for n (one division each); false
// when nothing is covered.
bool covered_run(const Edges& e, bool x_major, int32_t m, int32_t* lo, int32_t* hi) {
  int64_t n0 = INT32_MIN, n1 = INT32_MAX;
  const int64_t M = int64_t{m} * kPeerSubpixel;
  for (int i = 0; i < 4; ++i) {
    // c - a X + b Y > 0 as k * n + r > 0, n the minor index.
    const int64_t k = (x_major ? e.b[i] : -e.a[i]) * kPeerSubpixel;
    const int64_t r = e.c[i] + (x_major ? -e.a[i] * M : e.b[i] * M);
    if (k > 0)
      n0 = std::max(n0, floor_div(-r, k) + 1);
    else if (k < 0)
      n1 = std::min(n1, -floor_div(-r, -k) - 1);
    else if (r <= 0)
      return false;
  }
  if (n0 > n1) return false;
  *lo = static_cast<int32_t>(n0);
  *hi = static_cast<int32_t>(n1);
  return true;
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

// The covered pixels of an aliased line in GL window coordinates at major
// step g (GL column of an x-major line, GL row of a y-major one): `count`
// pixels across from minor index lo, count 0 when none.
void gl_run(const Edges& e, bool x_major, int32_t g, int32_t* lo, int32_t* count) {
  // llvmpipe's row Y (centre Y + 1/2 below y = 0) is GL row -Y - 1.
  int32_t n0, n1;
  if (!covered_run(e, x_major, x_major ? g : -g - 1, &n0, &n1)) {
    *count = 0;
    return;
  }
  *lo = x_major ? -n1 - 1 : n0;
  *count = n1 - n0 + 1;
}

// Steps whose runs are found at once and split into pieces: pieces end at
// a block's end (a line longer than this has an extra piece per block),
// and the stack holds two int32 per step.
constexpr int32_t kRunBlock = 256;

// A piece: a parallelogram with corners on the pixel-corner lattice, so no
// subpixel grid moves them: major sides at g0 and g0 + q, the minor-low
// edge from (g0, b0) to (g0 + q, b0 + p), the opposite edge `count`
// further. In major step k its low edge is at L = b0 + p/q * (k + 1/2),
// and the device's fill rule (docs/rasterizer.md, left and bottom edges
// inclusive) covers `count` pixels from lo when L is in (lo - 1/2, lo + 1/2]
// ("upper-closed": y-major pieces, and x-major ones with p <= 0, whose low
// edge is inclusive) or in [lo - 1/2, lo + 1/2) ("lower-closed": x-major
// with p > 0, low edge exclusive).
struct Piece {
  int32_t b0 = 0, p = 0, q = 0;
};

// The slopes s = p/q a piece through (g0, b0) may take so far, for one
// tie rule: an interval of fractions whose bounds grow as steps are added.
struct SlopeRange {
  bool upper_closed;
  int64_t lnum = -1, lden = 0, unum = 1, uden = 0;  // 1/0: unbounded
  // Step k must start its run at d = lo - b0: s * (2k + 1) within
  // (2d - 1, 2d + 1], or [2d - 1, 2d + 1) for the lower-closed rule.
  void add(int64_t k, int64_t d) {
    const int64_t den = 2 * k + 1, lo = 2 * d - 1, hi = 2 * d + 1;
    if (lden == 0 || lo * lden > lnum * den) lnum = lo, lden = den;
    if (uden == 0 || hi * uden < unum * den) unum = hi, uden = den;
  }
  bool empty() const { return lnum * uden >= unum * lden; }
  // An integer p with p/q in the range and within [pmin, pmax].
  bool slope_for(int64_t q, int64_t pmin, int64_t pmax, int32_t* p) const {
    int64_t c;
    if (upper_closed) {
      c = std::min(pmax, floor_div(unum * q, uden));  // largest p/q <= u
      if (c < pmin || c * lden <= lnum * q) return false;
    } else {
      c = std::max(pmin, -floor_div(-lnum * q, lden));  // smallest p/q >= l
      if (c > pmax || c * uden >= unum * q) return false;
    }
    *p = static_cast<int32_t>(c);
    return true;
  }
};

// The longest piece from the first of `n` steps (runs lo[], count[], the
// first one covered) whose pixels are the line's: for each start b0 near the
// first run and each tie rule, steps are added while some slope can still
// fit them.
Piece longest_piece(const int32_t* lo, const int32_t* count, int32_t n, bool x_major) {
  Piece best;
  for (int32_t b0 = lo[0] - 1; b0 <= lo[0] + 1; ++b0) {
    for (const bool upper : {true, false}) {
      if (!upper && !x_major) continue;  // y-major pieces have one rule
      // x-major: the rule is the low edge's, so it fixes the sign of p.
      const int64_t pmin = !x_major || upper ? INT32_MIN / 2 : 1;
      const int64_t pmax = x_major && upper ? 0 : INT32_MAX / 2;
      SlopeRange range{upper};
      for (int32_t k = 0; k < n && count[k] == count[0]; ++k) {
        range.add(k, lo[k] - b0);
        if (range.empty()) break;
        int32_t p;
        if (k + 1 > best.q && range.slope_for(k + 1, pmin, pmax, &p)) best = {b0, p, k + 1};
      }
    }
  }
  return best;
}

void emit_piece(Context& ctx, const ddi::Vertex& a, const ddi::Vertex& b, bool x_major, int32_t g0,
                const Piece& pc, int32_t count) {
  const auto m0 = static_cast<float>(g0), m1 = static_cast<float>(g0 + pc.q);
  const auto lo0 = static_cast<float>(pc.b0), lo1 = static_cast<float>(pc.b0 + pc.p);
  const auto w = static_cast<float>(count);
  if (x_major)
    emit_quad(ctx, line_vertex(a, b, true, m0, lo0), line_vertex(a, b, true, m1, lo1),
              line_vertex(a, b, true, m1, lo1 + w), line_vertex(a, b, true, m0, lo0 + w));
  else
    emit_quad(ctx, line_vertex(a, b, false, lo0, m0), line_vertex(a, b, false, lo0 + w, m0),
              line_vertex(a, b, false, lo1 + w, m1), line_vertex(a, b, false, lo1, m1));
}

// The pixels of the llvmpipe parallelogram as lattice pieces: a straight run
// of steps is one piece however it staircases (a diagonal is one quad, not
// one per pixel); the ends' steps, which the diamond-exit rule decides, are
// whatever pieces reproduce them.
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
  // Major steps that can be covered, within the viewport widened by the
  // line's half width: the ends lie in the viewport, so this bounds the
  // loop only when float error put an end elsewhere.
  const float* s = ctx.derived.vp_scale;
  const float* o = ctx.derived.vp_offset;
  const float margin = 0.5f * width + 2.0f;
  const bool x_major = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
  const int axis = x_major ? 0 : 1;
  const auto vp_lo = static_cast<int32_t>(std::floor(o[axis] - std::fabs(s[axis]) - margin));
  const auto vp_hi = static_cast<int32_t>(std::ceil(o[axis] + std::fabs(s[axis]) + margin));
  int32_t g0, g1;  // major steps that can be covered
  if (x_major) {
    g0 = std::max(peer_ceil(xmin), vp_lo);
    g1 = std::min(peer_floor(xmax), vp_hi);
  } else {  // llvmpipe rows Y in [ceil(ymin), floor(ymax)] are GL rows -Y - 1
    g0 = std::max(-peer_floor(ymax) - 1, vp_lo);
    g1 = std::min(-peer_ceil(ymin) - 1, vp_hi);
  }
  int32_t lo[kRunBlock], count[kRunBlock];
  for (int32_t block = g0; block <= g1; block += kRunBlock) {
    const int32_t n = std::min(kRunBlock, g1 - block + 1);
    for (int32_t i = 0; i < n; ++i) gl_run(e, x_major, block + i, &lo[i], &count[i]);
    for (int32_t i = 0; i < n;) {
      if (count[i] == 0) {
        ++i;
        continue;
      }
      const Piece pc = longest_piece(lo + i, count + i, n - i, x_major);
      emit_piece(ctx, a, b, x_major, block + i, pc, count[i]);
      i += pc.q;
    }
  }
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

bool llvmpipe_line_covers(float ax, float ay, float bx, float by, float width, int32_t x, int32_t y) {
  const Edges e = edges_of(llvmpipe_line(ax, ay, bx, by, width));
  return e.covers(int64_t{x} * kPeerSubpixel, int64_t{-y - 1} * kPeerSubpixel);  // GL row y is llvmpipe's -y - 1
}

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
