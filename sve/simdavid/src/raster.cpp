// Rasterization (raster.h): coverage of triangles, lines and points, the
// planes of their attributes, clears and read-back; surfaces and textures
// live in graphics memory (graphics_memory.h, texture.h), fragments go through
// FragmentPipeline (fragment.h).
//
// Coverage is decided at pixel centres (i + 1/2, j + 1/2) in double. A
// triangle's edge functions are computed from the edge's endpoints in one
// canonical order (whichever triangle asks), so two triangles sharing an
// edge get exactly opposite values at every centre and the tie rule
// (bottom-left, llvmpipe's) gives each centre on the edge to exactly one.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "centres.h"
#include "edge_distance.h"
#include "fragment.h"
#include "graphics_memory.h"
#include "simdavid/counts.h"
#include "snap.h"
#include "texture.h"

namespace simdavid {

namespace {

// The pixel rectangle [x0, x1) x [y0, y1) fragments may be written to.
struct Bounds {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

Bounds draw_bounds(const RasterState& state, const SurfaceDesc& d) {
  Bounds b{0, 0, static_cast<int>(d.width), static_cast<int>(d.height)};
  if (state.scissor_test) {
    const int64_t sx1 = int64_t{state.scissor_x} + std::max(state.scissor_width, 0);
    const int64_t sy1 = int64_t{state.scissor_y} + std::max(state.scissor_height, 0);
    b.x0 = static_cast<int>(std::clamp<int64_t>(state.scissor_x, b.x0, b.x1));
    b.y0 = static_cast<int>(std::clamp<int64_t>(state.scissor_y, b.y0, b.y1));
    b.x1 = static_cast<int>(std::clamp<int64_t>(sx1, b.x0, b.x1));
    b.y1 = static_cast<int>(std::clamp<int64_t>(sy1, b.y0, b.y1));
  }
  return b;
}

// A triangle edge a->b of a counter-clockwise triangle. value() > 0 inside.
struct Edge {
  double ox, oy, dx, dy;  // canonical origin and direction
  double sign;            // +1 if a->b is the canonical order
  bool owns_ties;         // left (runs down) or bottom (horizontal, runs right) edge

  Edge(double ax, double ay, double bx, double by) {
    const bool a_first = ax < bx || (ax == bx && ay < by);
    ox = a_first ? ax : bx;
    oy = a_first ? ay : by;
    dx = (a_first ? bx : ax) - ox;
    dy = (a_first ? by : ay) - oy;
    sign = a_first ? 1 : -1;
    const double ddy = by - ay, ddx = bx - ax;
    owns_ties = ddy < 0 || (ddy == 0 && ddx > 0);
  }
  double value(double px, double py) const { return sign * (dx * (py - oy) - dy * (px - ox)); }
  // Without short-circuits: the three tests of a centre are combined with
  // `&` into one branch (they are unpredictable along a fine mesh's edges).
  bool inside(double e) const { return (e > 0) | ((e == 0) & owns_ties); }
  // Limits the centre range [lo, hi] of row py to where the edge can be
  // inside, widened by a pixel (the exact test per pixel decides).
  void limit_row(double py, double& lo, double& hi) const {
    const double k = -sign * dy;  // d value / d px
    if (k == 0) return;
    const double x = ox + dx * (py - oy) / dy;
    if (k > 0)
      lo = std::max(lo, x - 1);
    else
      hi = std::min(hi, x + 1);
  }
};

// Area of the disc of radius r at the origin inside [x0, x1] x [y0, y1]:
// the integral over x of the chord clipped to [y0, y1], in closed form
// between the x where the circle crosses y0 and y1.
double disc_rect_area(double r, double x0, double x1, double y0, double y1) {
  x0 = std::max(x0, -r);
  x1 = std::min(x1, r);
  if (x0 >= x1 || y0 >= y1) return 0;
  // Antiderivative of sqrt(r^2 - x^2).
  const auto H = [r](double x) {
    const double xc = std::clamp(x, -r, r);
    return 0.5 * (xc * std::sqrt(std::max(0.0, r * r - xc * xc)) + r * r * std::asin(xc / r));
  };
  double cuts[6] = {x0, x1};
  int n = 2;
  for (double y : {y0, y1})
    if (std::fabs(y) < r) {
      const double c = std::sqrt(r * r - y * y);
      for (double x : {-c, c})
        if (x > x0 && x < x1) cuts[n++] = x;
    }
  for (int i = 1; i < n; ++i)  // insertion sort of <= 6 values
    for (int k = i; k > 0 && cuts[k - 1] > cuts[k]; --k) std::swap(cuts[k - 1], cuts[k]);
  double area = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b <= a) continue;
    const double m = 0.5 * (a + b);
    const double h = std::sqrt(std::max(0.0, r * r - m * m));
    // On [a, b] each of top = min(y1, h) and bottom = max(y0, -h) is either
    // the constant or the circle throughout.
    const bool top_circle = h < y1, bottom_circle = -h > y0;
    const double top = top_circle ? h : y1, bottom = bottom_circle ? -h : y0;
    if (top <= bottom) continue;
    const double circle = H(b) - H(a);
    area += (top_circle ? circle : y1 * (b - a)) - (bottom_circle ? -circle : y0 * (b - a));
  }
  return area;
}

// Area of the unit pixel square [x, x+1] x [y, y+1] inside the convex
// polygon given by its four half planes n.p <= c (Sutherland-Hodgman).
double square_in_rect_area(double x, double y, const std::array<std::array<double, 3>, 4>& halfplanes) {
  std::array<std::array<double, 2>, 12> poly{{{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}}, next;
  int n = 4;
  for (const auto& h : halfplanes) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % n];
      const double dp = h[0] * p[0] + h[1] * p[1] - h[2], dq = h[0] * q[0] + h[1] * q[1] - h[2];
      if (dp <= 0) next[m++] = p;
      if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
        const double t = dp / (dp - dq);
        next[m++] = {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
      }
    }
    poly = next;
    n = m;
    if (n == 0) return 0;
  }
  double area = 0;
  for (int i = 0; i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    area += p[0] * q[1] - q[0] * p[1];
  }
  return std::fabs(area) * 0.5;
}

// GL 3.4.1's diamond-exit rule for the fragment centred at (fx, fy): the
// segment a -> b meets its diamond |x - fx| + |y - fy| < 1/2 and does not
// end inside it. The segment is clipped in its parameter t in [0, 1] by the
// diamond's four half planes.
bool exits_diamond(double ax, double ay, double bx, double by, double fx, double fy) {
  if (std::fabs(bx - fx) + std::fabs(by - fy) < 0.5) return false;
  const double dx = bx - ax, dy = by - ay;
  double lo = 0, hi = 1;
  for (const double sx : {1.0, -1.0})
    for (const double sy : {1.0, -1.0}) {
      const double g0 = sx * (ax - fx) + sy * (ay - fy), g1 = sx * dx + sy * dy;
      if (g1 == 0) {
        if (g0 >= 0.5) return false;
      } else if (g1 > 0) {
        hi = std::min(hi, (0.5 - g0) / g1);
      } else {
        lo = std::max(lo, (0.5 - g0) / g1);
      }
    }
  return lo < hi;
}

// Planes of a segment's attributes: each is a function of the parameter t
// along v0 -> v1, and t(x, y) = ((x, y) - v0) . (v1 - v0) / |v1 - v0|^2 is
// itself a plane, so value = v0 + (v1 - v0) t is one too.
Planes line_planes(const Vertex& v0, const Vertex& v1, bool flat) {
  Planes p;
  p.ox = v0.x;
  p.oy = v0.y;
  const double ex = v1.x - v0.x, ey = v1.y - v0.y, l2 = ex * ex + ey * ey;
  const double tx = l2 > 0 ? ex / l2 : 0, ty = l2 > 0 ? ey / l2 : 0;
  const auto along = [&](double a0, double a1) { return Plane{a0, (a1 - a0) * tx, (a1 - a0) * ty}; };
  p.w = along(v0.inv_w, v1.inv_w);
  p.z = along(v0.z, v1.z);
  p.fog = along(v0.fog * v0.inv_w, v1.fog * v1.inv_w);
  for (int c = 0; c < 4; ++c) p.color[c] = along(v0.color[c] * v0.inv_w, v1.color[c] * v1.inv_w);
  for (int u = 0; u < kTexUnits; ++u)
    for (int c = 0; c < 4; ++c) p.tex[u][c] = along(v0.tex[u][c] * v0.inv_w, v1.tex[u][c] * v1.inv_w);
  p.flat = flat;
  p.flat_color = v1.color;
  return p;
}

}  // namespace

struct Rasterizer::Impl {
  OpCounts& counts;
  Memory memory;
  TextureStore textures;
  std::vector<std::unique_ptr<Surface>> surfaces;  // id - 1; null once destroyed
  Surface* bound = nullptr;
  bool float_colour;  // every surface gets a float colour buffer
  // The planes and fragment pipeline of the triangle being drawn, set up
  // at its first covered centre. Members rather than std::optional locals:
  // GCC zero-fills an empty optional's storage (600 bytes) on every call,
  // and most triangles of a fine mesh have no fragment.
  Planes triangle_planes;
  std::optional<FragmentPipeline> triangle_pipe;

  Impl(uint64_t bytes, const std::string& din, OpCounts* c, bool with_float)
      : counts(*c), memory(bytes, din, c), textures(memory), float_colour(with_float) {}

  Surface& surface(BackSurfaceId id) {
    if (id == 0 || id > surfaces.size() || !surfaces[id - 1])
      throw std::invalid_argument("simDavid: unknown surface " + std::to_string(id));
    return *surfaces[id - 1];
  }

  // Projects (px, py) onto the segment for the attribute planes (t clamped
  // to [0, 1]), so fragments past an end take the end's values.
  static void on_segment(const Vertex& v0, const Vertex& v1, double px, double py, double& qx, double& qy) {
    const double ex = v1.x - v0.x, ey = v1.y - v0.y, l2 = ex * ex + ey * ey;
    const double t = l2 > 0 ? std::clamp(((px - v0.x) * ex + (py - v0.y) * ey) / l2, 0.0, 1.0) : 0;
    qx = v0.x + t * ex;
    qy = v0.y + t * ey;
  }

  void line(const RasterState& state, const Vertex& v0, const Vertex& v1);
  void point(const RasterState& state, const Vertex& v);
};

Rasterizer::Rasterizer(uint64_t memory_bytes, const std::string& din_path, OpCounts* counts, bool float_colour)
    : impl_(std::make_unique<Impl>(memory_bytes, din_path, counts, float_colour)) {}

Rasterizer::~Rasterizer() = default;

BackSurfaceId Rasterizer::create_surface(const SurfaceDesc& desc) { return create_surface(desc, SurfaceBuffers{}); }

BackSurfaceId Rasterizer::create_surface(const SurfaceDesc& desc, const SurfaceBuffers& buffers) {
  auto s = std::make_unique<Surface>(make_surface(desc, impl_->float_colour));
  const uint32_t pixels = desc.width * desc.height;
  Memory& m = impl_->memory;
  const auto fits = [&](uint32_t addr, uint32_t bytes) {
    if (uint64_t{addr} + uint64_t{pixels} * bytes > m.size())
      throw std::invalid_argument("simDavid: external buffer at " + std::to_string(addr) + " outside graphics memory");
    return addr;
  };
  s->owns_color = s->color_bytes && !buffers.color_external;
  s->owns_depth = s->depth_bytes && !buffers.depth_external;
  if (s->color_bytes)
    s->color_addr = s->owns_color ? m.allocate(pixels * s->color_bytes, 4096) : fits(buffers.color_addr, s->color_bytes);
  try {
    if (s->depth_bytes)
      s->depth_addr = s->owns_depth ? m.allocate(pixels * s->depth_bytes, 4096) : fits(buffers.depth_addr, s->depth_bytes);
  } catch (...) {
    if (s->owns_color) m.release(s->color_addr);
    throw;
  }
  if (s->color_bytes && !s->owns_color) s->seed_float(m);
  impl_->surfaces.push_back(std::move(s));
  return static_cast<BackSurfaceId>(impl_->surfaces.size());
}

void Rasterizer::destroy_surface(BackSurfaceId id) {
  Surface& s = impl_->surface(id);
  if (impl_->bound == &s) impl_->bound = nullptr;
  if (s.owns_color) impl_->memory.release(s.color_addr);
  if (s.owns_depth) impl_->memory.release(s.depth_addr);
  impl_->surfaces[id - 1].reset();
}

void Rasterizer::bind_surface(BackSurfaceId id) { impl_->bound = id ? &impl_->surface(id) : nullptr; }

const SurfaceDesc* Rasterizer::surface() const { return impl_->bound ? &impl_->bound->desc : nullptr; }

void Rasterizer::triangle(const RasterState& state, const Vertex& v0, const Vertex& v1, const Vertex& v2,
                          DeferredAttributes* deferred) {
  Surface* surf = impl_->bound;
  if (!surf) return;
  const double area2 = (v1.x - v0.x) * (v2.y - v0.y) - (v2.x - v0.x) * (v1.y - v0.y);
  if (!(area2 != 0) || !std::isfinite(area2)) {
    ++impl_->counts.triangles_zero_area;
    return;
  }
  const Bounds clip = draw_bounds(state, surf->desc);
  if (snap_sensitive(v0, v1, v2, clip.x0, clip.x1, clip.y0, clip.y1)) ++impl_->counts.triangles_snap_sensitive;
  const double min_x = std::min({v0.x, v1.x, v2.x}), max_x = std::max({v0.x, v1.x, v2.x});
  const double min_y = std::min({v0.y, v1.y, v2.y}), max_y = std::max({v0.y, v1.y, v2.y});
  const auto [j0, j1] = centre_span(min_y, max_y, clip.y0, clip.y1);
  const CentreSpan box_x = centre_span(min_x, max_x, clip.x0, clip.x1);
  // Most triangles of a fine mesh hold no pixel centre in their bounding
  // box: they have no fragment and need no setup.
  if (j0 > j1 || box_x.empty()) {
    ++impl_->counts.triangles_no_centre;
    return;
  }
  // Counter-clockwise order for the edges; the planes do not depend on it.
  const Vertex& a = v0;
  const Vertex& b = area2 > 0 ? v1 : v2;
  const Vertex& c = area2 > 0 ? v2 : v1;
  const Edge edges[3] = {Edge(a.x, a.y, b.x, b.y), Edge(b.x, b.y, c.x, c.y), Edge(c.x, c.y, a.x, a.y)};

  // The planes and the fragment pipeline, set up at the first covered
  // centre (many triangles have none).
  Planes& planes = impl_->triangle_planes;
  std::optional<FragmentPipeline>& pipe = impl_->triangle_pipe;
  bool set_up = false;
  const auto setup = [&] {
    set_up = true;
    if (deferred) deferred->complete();
    // Every plane the pipeline reads is set below (colour unless flat,
    // texture planes of its active units): no reset of the others.
    Planes& p = planes;
    p.ox = v0.x;
    p.oy = v0.y;
    const double x1 = v1.x - v0.x, y1 = v1.y - v0.y, x2 = v2.x - v0.x, y2 = v2.y - v0.y;
    const double inv_area = 1 / area2;
    const auto plane = [&](double f0, double f1, double f2) {
      const double d1 = f1 - f0, d2 = f2 - f0;
      return Plane{f0, (d1 * y2 - d2 * y1) * inv_area, (d2 * x1 - d1 * x2) * inv_area};
    };
    const auto persp = [&](double f0, double f1, double f2) {
      return plane(f0 * v0.inv_w, f1 * v1.inv_w, f2 * v2.inv_w);
    };
    p.w = plane(v0.inv_w, v1.inv_w, v2.inv_w);
    p.z = plane(v0.z, v1.z, v2.z);
    p.fog = persp(v0.fog, v1.fog, v2.fog);
    p.flat = state.flat_shading;
    p.flat_color = v2.color;
    if (!p.flat)
      for (int ch = 0; ch < 4; ++ch) p.color[ch] = persp(v0.color[ch], v1.color[ch], v2.color[ch]);
    pipe.emplace(state, *surf, impl_->memory, impl_->textures, impl_->counts);
    for (int u = 0; u < kTexUnits; ++u)
      if (pipe->active_unit(u))
        for (int ch = 0; ch < 4; ++ch) p.tex[u][ch] = persp(v0.tex[u][ch], v1.tex[u][ch], v2.tex[u][ch]);
  };

  // A wide box's rows are first limited to where the edges allow (a
  // division per edge and row); a narrow one's centres are all tested. The
  // limits are a pixel wider than the edges, so the exact test below
  // decides every fragment either way.
  const bool narrow = box_x.last - box_x.first < 4;
  for (int j = j0; j <= j1; ++j) {
    const double py = j + 0.5;
    CentreSpan row = box_x;
    if (!narrow) {
      double lo = min_x, hi = max_x;
      for (const Edge& e : edges) e.limit_row(py, lo, hi);
      row = centre_span(lo, hi, clip.x0, clip.x1);
    }
    for (int i = row.first; i <= row.last; ++i) {
      const double px = i + 0.5;
      const double e0 = edges[0].value(px, py), e1 = edges[1].value(px, py), e2 = edges[2].value(px, py);
      if (!(edges[0].inside(e0) & edges[1].inside(e1) & edges[2].inside(e2))) continue;
      if (!set_up) setup();
      ++impl_->counts.fragments;
      if (within_a_pixel(e0, edges[0].dx, edges[0].dy) || within_a_pixel(e1, edges[1].dx, edges[1].dy) ||
          within_a_pixel(e2, edges[2].dx, edges[2].dy))
        ++impl_->counts.edge_fragments;
      pipe->fragment(planes, i, j, px, py, 1);
    }
  }
  if (set_up) pipe.reset();  // it refers to `state`, which the caller owns
}

void Rasterizer::line(const RasterState& state, const Vertex& v0, const Vertex& v1) { impl_->line(state, v0, v1); }

// GL 3.4. Aliased lines: the fragments whose diamonds the segment exits
// (GL 3.4.1), wide ones as GL 3.4.2 builds them (below). Smooth lines: the
// rectangle of the segment's length and the line width, each pixel
// weighted by the exact area it covers.
void Rasterizer::Impl::line(const RasterState& state, const Vertex& v0, const Vertex& v1) {
  if (!bound) return;
  const Bounds clip = draw_bounds(state, bound->desc);
  FragmentPipeline pipe(state, *bound, memory, textures, counts);
  const Planes p = line_planes(v0, v1, state.flat_shading);
  const double ex = v1.x - v0.x, ey = v1.y - v0.y;
  const double width = std::max(state.line_width, 0.0);
  const auto emit = [&](int i, int j, double coverage) {
    if (i < clip.x0 || i >= clip.x1 || j < clip.y0 || j >= clip.y1 || coverage <= 0) return;
    ++counts.fragments;
    double qx, qy;
    on_segment(v0, v1, i + 0.5, j + 0.5, qx, qy);
    pipe.fragment(p, i, j, qx, qy, coverage);
  };
  if (state.line_smooth) {
    const double len = std::hypot(ex, ey);
    if (!(len > 0) || !std::isfinite(len)) return;
    const double ux = ex / len, uy = ey / len, hw = width / 2;
    // Half planes n.p <= c of the rectangle: along the segment and across it.
    const std::array<std::array<double, 3>, 4> rect{{{-ux, -uy, -(ux * v0.x + uy * v0.y)},
                                                     {ux, uy, ux * v1.x + uy * v1.y},
                                                     {-uy, ux, -uy * v0.x + ux * v0.y + hw},
                                                     {uy, -ux, uy * v0.x - ux * v0.y + hw}}};
    const double rx = hw * std::fabs(uy), ry = hw * std::fabs(ux);
    const int i0 = static_cast<int>(std::floor(std::max<double>(std::min(v0.x, v1.x) - rx, clip.x0)));
    const int i1 = static_cast<int>(std::ceil(std::min<double>(std::max(v0.x, v1.x) + rx, clip.x1)));
    const int j0 = static_cast<int>(std::floor(std::max<double>(std::min(v0.y, v1.y) - ry, clip.y0)));
    const int j1 = static_cast<int>(std::ceil(std::min<double>(std::max(v0.y, v1.y) + ry, clip.y1)));
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) emit(i, j, square_in_rect_area(i, j, rect));
    return;
  }
  // The endpoints perturbed by a tiny amount (GL 3.4.1 allows it so that no
  // endpoint lies on a diamond's boundary): down and left, which puts a
  // line along a pixel boundary into the row below / the column to the
  // left, as llvmpipe's inclusive bottom and left edges do.
  constexpr double kPerturb = 0x1p-16;
  const bool x_major = std::fabs(ex) >= std::fabs(ey);
  const int run = std::max(1, static_cast<int>(std::lround(width)));
  // GL 3.4.2: a wide line is the width-1 line moved (w - 1)/2 down (x-major)
  // or left (y-major), each of its fragments the lowest of a run of w.
  const double shift = (run - 1) / 2.0;
  const double ax = v0.x - kPerturb - (x_major ? 0 : shift), ay = v0.y - kPerturb - (x_major ? shift : 0);
  const double bx = v1.x - kPerturb - (x_major ? 0 : shift), by = v1.y - kPerturb - (x_major ? shift : 0);
  const double major_a = x_major ? ax : ay, major_b = x_major ? bx : by;
  const double minor_a = x_major ? ay : ax, dminor = x_major ? ey : ex, dmajor = x_major ? ex : ey;
  if (!(dmajor != 0) || !std::isfinite(dmajor) || !std::isfinite(dminor)) return;
  const int lim0 = x_major ? clip.x0 : clip.y0, lim1 = x_major ? clip.x1 : clip.y1;
  const int k0 = static_cast<int>(std::max<double>(std::floor(std::min(major_a, major_b)) - 1, lim0));
  const int k1 = static_cast<int>(std::min<double>(std::floor(std::max(major_a, major_b)) + 1, lim1 - 1));
  for (int k = k0; k <= k1; ++k) {
    // An x-major segment meets at most one diamond per column: the one
    // around its crossing of the column's centre line, or a neighbour of it
    // at the ends.
    const int m = static_cast<int>(
        std::clamp(std::floor(minor_a + (k + 0.5 - major_a) * dminor / dmajor), -1e9, 1e9));
    for (int cand = m - 1; cand <= m + 1; ++cand) {
      const double fx = x_major ? k + 0.5 : cand + 0.5, fy = x_major ? cand + 0.5 : k + 0.5;
      if (!exits_diamond(ax, ay, bx, by, fx, fy)) continue;
      for (int r = 0; r < run; ++r) x_major ? emit(k, cand + r, 1) : emit(cand + r, k, 1);
      break;
    }
  }
}

void Rasterizer::point(const RasterState& state, const Vertex& v) { impl_->point(state, v); }

// GL 3.3. Aliased points: the size rounded to an integer (at least 1), a
// square of that many pixels centred on the pixel containing the point (odd
// size) or on the nearest pixel corner (even size). Smooth points: the disc
// of the unrounded diameter, each pixel weighted by the exact area it
// covers. Point sprites (OES_point_sprite) replace (s, t) of units with
// COORD_REPLACE by the fragment's position in the point.
void Rasterizer::Impl::point(const RasterState& state, const Vertex& v) {
  if (!bound) return;
  const Bounds clip = draw_bounds(state, bound->desc);
  FragmentPipeline pipe(state, *bound, memory, textures, counts);
  const bool smooth = state.point_smooth && !state.point_sprite;
  const double size = smooth ? std::max(v.point_size, 0.0) : std::max(1.0, std::round(v.point_size));
  if (!std::isfinite(size) || !std::isfinite(v.x) || !std::isfinite(v.y)) return;
  double cx = v.x, cy = v.y;
  if (!smooth) {
    const bool odd = static_cast<int64_t>(size) % 2 == 1;
    cx = odd ? std::floor(v.x) + 0.5 : std::floor(v.x + 0.5);
    cy = odd ? std::floor(v.y) + 0.5 : std::floor(v.y + 0.5);
  }
  Planes p;
  p.ox = cx;
  p.oy = cy;
  p.w = Plane{1, 0, 0};
  p.z = Plane{v.z, 0, 0};
  p.fog = Plane{v.fog, 0, 0};
  p.flat = true;
  p.flat_color = v.color;
  for (int u = 0; u < kTexUnits; ++u) {
    const double q = v.tex[u][3];
    for (int c = 0; c < 4; ++c) p.tex[u][c] = Plane{v.tex[u][c], 0, 0};
    if (state.point_sprite && state.units[u].coord_replace) {
      // s = 1/2 + (x_f + 1/2 - x_w) / size, t = 1/2 - (y_f + 1/2 - y_w) / size,
      // scaled by q so the per-fragment divide leaves them as they are.
      p.tex[u][0] = Plane{0.5 * q, q / size, 0};
      p.tex[u][1] = Plane{0.5 * q, 0, -q / size};
    }
  }
  const double half = size / 2;
  const int i0 = std::max<int>(clip.x0, static_cast<int>(std::max(std::floor(cx - half), -1e9)));
  const int i1 = std::min<int>(clip.x1, static_cast<int>(std::min(std::ceil(cx + half), 1e9)));
  const int j0 = std::max<int>(clip.y0, static_cast<int>(std::max(std::floor(cy - half), -1e9)));
  const int j1 = std::min<int>(clip.y1, static_cast<int>(std::min(std::ceil(cy + half), 1e9)));
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const double px = i + 0.5, py = j + 0.5;
      double coverage = 1;
      if (smooth) {
        coverage = disc_rect_area(half, i - cx, i + 1 - cx, j - cy, j + 1 - cy);
        if (coverage <= 0) continue;
      } else if (!(std::fabs(px - cx) < half && std::fabs(py - cy) < half)) {
        continue;
      }
      ++counts.fragments;
      pipe.fragment(p, i, j, px, py, std::min(coverage, 1.0));
    }
}

// OES_draw_texture: the rectangle's pixels by the triangle fill rule
// (centres in [x, x + w) x [y, y + h)), coordinates linear across it.
void Rasterizer::draw_tex(const RasterState& state, const DrawTexRect& r) {
  Surface* surf = impl_->bound;
  if (!surf || !(r.width > 0) || !(r.height > 0)) return;
  const Bounds clip = draw_bounds(state, surf->desc);
  FragmentPipeline pipe(state, *surf, impl_->memory, impl_->textures, impl_->counts);
  Planes p;
  p.ox = r.x;
  p.oy = r.y;
  p.w = Plane{1, 0, 0};
  p.z = Plane{r.z, 0, 0};
  p.fog = Plane{r.fog, 0, 0};
  p.flat = true;
  p.flat_color = r.color;
  for (int u = 0; u < kTexUnits; ++u) {
    const auto& st = r.st[u];
    p.tex[u] = {Plane{st[0], (st[2] - st[0]) / r.width, 0}, Plane{st[1], 0, (st[3] - st[1]) / r.height},
                Plane{0, 0, 0}, Plane{1, 0, 0}};
  }
  auto [i0, i1] = centre_span(r.x, r.x + r.width, clip.x0, clip.x1);
  auto [j0, j1] = centre_span(r.y, r.y + r.height, clip.y0, clip.y1);
  if (i1 >= i0 && i1 + 0.5 == r.x + r.width) --i1;
  if (j1 >= j0 && j1 + 0.5 == r.y + r.height) --j1;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      ++impl_->counts.fragments;
      pipe.fragment(p, i, j, i + 0.5, j + 0.5, 1);
    }
}

namespace {

// Pixels [first, first + n) of a buffer of `bytes`-byte words at `addr`
// take the bytes of the word already stored at `first`: a uniform clear
// writes one word exactly and copies it (doubling the copied run each step).
void replicate_word(Memory& m, uint32_t addr, uint32_t bytes, uint32_t first, uint32_t n) {
  uint8_t* row = m.at(addr + first * bytes);
  const size_t total = size_t{n} * bytes;
  for (size_t done = bytes; done < total;) {
    const size_t chunk = std::min(done, total - done);
    std::memcpy(row + done, row, chunk);
    done += chunk;
  }
}

// Every bit of a `bytes`-byte word.
uint32_t word_bits(uint32_t bytes) { return bytes >= 4 ? ~0u : (1u << (8 * bytes)) - 1; }

}  // namespace

void Rasterizer::clear(const RasterState& state, const ClearRequest& req) {
  Surface* surf = impl_->bound;
  if (!surf) return;
  Surface& s = *surf;
  const Bounds b = draw_bounds(state, s.desc);
  if (b.empty()) return;
  uint32_t cmask = 0;
  for (int c = 0; c < 4; ++c)
    if (state.color_write[c] && s.bits[c]) cmask |= ((1u << s.bits[c]) - 1) << s.shift[c];
  const bool color = req.color && s.color_bytes && cmask;
  const uint32_t cword = s.pack(req.color_value);
  uint32_t zmask = 0, zword = 0;
  if (req.depth && s.desc.depth && state.depth_write) {
    zmask |= s.depth_max << s.depth_shift;
    zword |= static_cast<uint32_t>(std::lround(std::clamp(req.depth_value, 0.0, 1.0) * s.depth_max)) << s.depth_shift;
  }
  if (req.stencil && s.desc.stencil) {
    zmask |= state.stencil.write_mask & s.stencil_max;
    zword |= static_cast<uint32_t>(req.stencil_value) & state.stencil.write_mask & s.stencil_max;
  }
  std::array<float, 4> fvalue{};
  for (int c = 0; c < 4; ++c) fvalue[c] = static_cast<float>(std::clamp(req.color_value[c], 0.0, 1.0));
  // A mask that covers the whole word makes every pixel's new word the same
  // (nothing of the old one survives): the row is that word, replicated.
  const bool color_uniform = (word_bits(s.color_bytes) & ~cmask) == 0;
  const bool depth_uniform = (word_bits(s.depth_bytes) & ~zmask) == 0;
  bool all_float_channels = true;
  for (int c = 0; c < 4; ++c) all_float_channels = all_float_channels && state.color_write[c] && s.bits[c];
  const uint32_t n = static_cast<uint32_t>(b.x1 - b.x0);
  Memory& m = impl_->memory;
  for (int j = b.y0; j < b.y1; ++j) {
    const uint32_t first = static_cast<uint32_t>(j) * s.desc.width + static_cast<uint32_t>(b.x0);
    // A clear writes whole words (its bytes count); masked channels keep
    // their value as a read-modify-write inside the memory controller.
    if (color) {
      if (color_uniform) {
        s.store_color(m, first, cword & cmask);
        replicate_word(m, s.color_addr, s.color_bytes, first, n);
      } else {
        for (uint32_t pixel = first; pixel < first + n; ++pixel)
          s.store_color(m, pixel, (cword & cmask) | (s.load_color(m, pixel) & ~cmask));
      }
      m.write_run(Stream::color, s.color_addr + first * s.color_bytes, s.color_bytes, n);
      if (s.has_float()) {
        float* f = &s.color_float[size_t{first} * 4];
        if (all_float_channels) {
          for (uint32_t k = 0; k < n; ++k) std::memcpy(f + size_t{k} * 4, fvalue.data(), sizeof fvalue);
        } else {
          for (uint32_t k = 0; k < n; ++k)
            for (int c = 0; c < 4; ++c)
              if (state.color_write[c] && s.bits[c]) f[size_t{k} * 4 + c] = fvalue[c];
        }
      }
    }
    if (zmask) {
      if (depth_uniform) {
        s.store_depth(m, first, zword & zmask);
        replicate_word(m, s.depth_addr, s.depth_bytes, first, n);
      } else {
        for (uint32_t pixel = first; pixel < first + n; ++pixel)
          s.store_depth(m, pixel, (zword & zmask) | (s.load_depth(m, pixel) & ~zmask));
      }
      m.write_run(Stream::depth, s.depth_addr + first * s.depth_bytes, s.depth_bytes, n);
    }
  }
}

namespace {

// Calls put(first pixel index in the surface, index of that pixel in out,
// pixel count) for each row's run of the rectangle inside the surface
// (glReadPixels leaves the rest of out untouched).
template <typename Put>
void for_each_read_run(const Surface& s, int32_t x, int32_t y, int32_t width, int32_t height, Put put) {
  const int64_t i0 = std::max<int64_t>(0, -int64_t{x});
  const int64_t i1 = std::min<int64_t>(width, int64_t{s.desc.width} - x);
  if (i0 >= i1) return;
  for (int32_t j = 0; j < height; ++j) {
    const int64_t py = int64_t{y} + j;
    if (py < 0 || py >= s.desc.height) continue;
    put(static_cast<uint32_t>(py * s.desc.width + x + i0), static_cast<size_t>(j) * width + static_cast<size_t>(i0),
        static_cast<uint32_t>(i1 - i0));
  }
}

}  // namespace

void Rasterizer::read_pixels(int32_t x, int32_t y, int32_t width, int32_t height, uint8_t* out) const {
  const Surface* s = impl_->bound;
  if (!s) return;
  // The byte of every value a channel can store, from Surface::unpack (the
  // one definition of a word's colour): one table look-up per channel and
  // pixel. A channel without bits has one entry, unpack's constant.
  std::array<std::array<uint8_t, 256>, 4> to_byte{};
  std::array<uint32_t, 4> max{};
  for (int k = 0; k < 4; ++k) {
    max[k] = s->color_bytes && s->bits[k] ? (1u << s->bits[k]) - 1 : 0;
    for (uint32_t v = 0; v <= max[k]; ++v) {
      const double c = s->color_bytes ? s->unpack(v << s->shift[k])[k] : (k == 3 ? 1.0 : 0.0);
      to_byte[k][v] = static_cast<uint8_t>(c * 255 + 0.5);  // c in [0, 1]
    }
  }
  // RGBA8888 words whose table is the identity are the bytes glReadPixels
  // returns, in address order: a run is one copy.
  bool identity = s->color_bytes == 4;
  for (int k = 0; k < 4 && identity; ++k) {
    identity = max[k] == 255 && s->shift[k] == 8 * k;
    for (uint32_t v = 0; v <= max[k] && identity; ++v) identity = to_byte[k][v] == v;
  }
  for_each_read_run(*s, x, y, width, height, [&](uint32_t first, size_t at, uint32_t n) {
    uint8_t* o = out + at * 4;
    if (identity) {
      std::memcpy(o, impl_->memory.at(s->color_addr + first * 4), size_t{n} * 4);
      return;
    }
    for (uint32_t pixel = first; pixel < first + n; ++pixel, o += 4) {
      const uint32_t word = s->color_bytes ? s->load_color(impl_->memory, pixel) : 0;
      for (int k = 0; k < 4; ++k) o[k] = to_byte[k][(word >> s->shift[k]) & max[k]];
    }
  });
}

bool Rasterizer::has_float_colour() const { return impl_->bound && impl_->bound->has_float(); }

void Rasterizer::read_pixels_float(int32_t x, int32_t y, int32_t width, int32_t height, float* out) const {
  const Surface* s = impl_->bound;
  if (!s) return;
  // An error, not zeros: a caller that reads float frames must ask for them.
  if (!s->has_float())
    throw std::logic_error("simDavid: read_pixels_float on a surface without a float colour buffer "
                           "(the Rasterizer was made with float_colour = false, Options::float_colour)");
  const bool all_channels = s->bits[0] && s->bits[1] && s->bits[2] && s->bits[3];
  for_each_read_run(*s, x, y, width, height, [&](uint32_t first, size_t at, uint32_t n) {
    const float* f = &s->color_float[size_t{first} * 4];
    if (all_channels) {
      std::memcpy(out + at * 4, f, size_t{n} * 4 * sizeof(float));
      return;
    }
    for (size_t k = 0; k < size_t{n} * 4; ++k) out[at * 4 + k] = s->bits[k % 4] ? f[k] : (k % 4 == 3 ? 1.0f : 0.0f);
  });
}

TextureId Rasterizer::texture_create() { return impl_->textures.create(); }
void Rasterizer::texture_destroy(TextureId id) { impl_->textures.destroy(id); }
void Rasterizer::texture_image(TextureId id, int face, int level, int width, int height, BaseFormat format,
                               const uint8_t* rgba) {
  impl_->textures.image(id, face, level, width, height, format, rgba);
}
void Rasterizer::texture_sub_image(TextureId id, int face, int level, int x, int y, int width, int height,
                                   const uint8_t* rgba) {
  impl_->textures.sub_image(id, face, level, x, y, width, height, rgba);
}
void Rasterizer::texture_generate_mipmap(TextureId id) { impl_->textures.generate_mipmap(id); }
bool Rasterizer::texture_complete(TextureId id, Filter min_filter) const {
  return impl_->textures.complete(id, min_filter);
}
bool Rasterizer::texture_is_cube(TextureId id) const {
  const Texture* t = impl_->textures.find(id);
  return t && t->cube;
}
uint32_t Rasterizer::texture_level_address(TextureId id, int face, int level) const {
  const Texture* t = impl_->textures.find(id);
  if (!t || face < 0 || face >= 6 || level < 0 || level >= kMaxTextureLevels) return 0;
  return t->faces[face][level].addr;
}
uint32_t Rasterizer::color_address(BackSurfaceId id) const { return impl_->surface(id).color_addr; }
uint32_t Rasterizer::depth_address(BackSurfaceId id) const { return impl_->surface(id).depth_addr; }
void Rasterizer::flush_traces() { impl_->memory.flush_traces(); }

}  // namespace simdavid
