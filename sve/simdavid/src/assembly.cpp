// Primitive assembly (GL 2.6.1, table 2.2 for the provoking vertex), then
// per primitive: trivial accept/reject by outcodes, clipping, the window
// transform (2.11.1), face determination from the clipped polygon's window
// area (3.5.1), culling, two-sided colour choice, flat shading, polygon
// offset (3.5.5) and the hand-off to the rasteriser and the geometry trace.
#include <algorithm>
#include <cmath>

#include "context.h"
#include "fetch.h"
#include "front.h"

namespace simdavid {

namespace {

class Assembler final : private DeferredAttributes {
 public:
  // dv.v[0, vertex_count): the draw's vertices, positions transformed.
  Assembler(Context& c, const RasterState& rs, const DrawVertices& dv, size_t vertex_count)
      : c_(c), rs_(rs), dv_(dv), v_(dv.v), planes_(prepare_clip(c)) {
    // A vertex is shared by several primitives (about six triangles in a
    // mesh): its outcode, window position and the rest of its T&L are
    // computed once per draw, at first use.
    c.outcode_cache.assign(vertex_count, 0);
    state_ = c.outcode_cache.data();
    const ViewportState& vp = c.viewport;
    half_w_ = vp.width * 0.5;
    half_h_ = vp.height * 0.5;
    cx_ = vp.x + half_w_;
    cy_ = vp.y + half_h_;
    half_d_ = (vp.far - vp.near) * 0.5;
    cz_ = (vp.far + vp.near) * 0.5;
    two_side_ = c.lighting.enabled && c.lighting.two_side;
    flat_ = c.lighting.shade_model == GL_FLAT;
    const SurfaceDesc* s = c.raster.surface();
    const int depth_bits = s && s->depth ? s->depth : 24;
    // The minimum resolvable difference r of 3.5.5 for a fixed-point depth buffer.
    depth_resolution_ = 1.0 / (std::ldexp(1.0, depth_bits) - 1);
  }

  void triangle(uint32_t i0, uint32_t i1, uint32_t i2, uint32_t provoking);
  // Face, culling and rasterisation of a clipped polygon: poly[k] with its
  // window position set, every one drawable. `slots`: the draw's vertices
  // poly is made of, still to be shaded when the polygon is not culled
  // (nullptr: poly is shaded).
  void polygon(const FrontVertex* const* poly, int n, uint32_t provoking, const uint32_t* slots);
  // The fan pieces of a window-space polygon that is not culled: zero-area
  // ones culled, the others rasterised (deferred: see polygon()).
  void fan(const Vertex* const* w, int n, DeferredAttributes* deferred);
  void line(uint32_t i0, uint32_t i1, uint32_t provoking);
  void point(uint32_t i);

 private:
  // state_[i]: kCodeKnown | outcode, kWindowKnown once v_[i].window's
  // position is set (kDrawable: a finite one), kShaded once v_[i] has the
  // rest of T&L.
  static constexpr uint32_t kCodeKnown = 1u << 31, kWindowKnown = 1u << 30, kShaded = 1u << 29,
                            kDrawable = 1u << 28, kCodeBits = kDrawable - 1;
  uint32_t code(uint32_t i) {
    uint32_t& st = state_[i];
    if (!(st & kCodeKnown)) st = kCodeKnown | outcode(planes_, v_[i]);
    return st & kCodeBits;
  }
  // Slot i's window vertex: its position at least, its attributes once shaded.
  const Vertex& window(uint32_t i) {
    uint32_t& st = state_[i];
    if (!(st & kWindowKnown)) {
      window_position(v_[i]);
      st |= kWindowKnown | (drawable(v_[i].window) ? kDrawable : 0);
    }
    return v_[i].window;
  }
  // The triangle being rasterised has a fragment: its vertices' T&L.
  void complete() override {
    for (int k = 0; k < 3; ++k) shade(deferred_[k]);
  }
  // The rest of slot i's T&L, once.
  void shade(uint32_t i) {
    uint32_t& st = state_[i];
    if (st & kShaded) return;
    VertexInput in;
    dv_.fetch->read_attributes(c_, dv_.element(i), in);
    shade_vertex(c_, *dv_.setup, in, v_[i]);
    st |= kShaded;
  }
  void window_position(FrontVertex& f) const {
    const double iw = 1 / f.clip[3];
    f.window.x = f.clip[0] * iw * half_w_ + cx_;
    f.window.y = f.clip[1] * iw * half_h_ + cy_;
    f.window.z = f.clip[2] * iw * half_d_ + cz_;
    f.window.inv_w = iw;
  }
  // Accept / reject / clip by outcodes; false when nothing is left.
  bool classify(const uint32_t* codes, int n) {
    uint32_t all = ~0u, any = 0;
    for (int i = 0; i < n; ++i) {
      all &= codes[i];
      any |= codes[i];
    }
    ++c_.counts.primitives;
    if (all) {
      ++c_.counts.primitives_rejected;
      return false;
    }
    if (any) ++c_.counts.primitives_clipped;
    return true;
  }
  static bool drawable(const Vertex& w) {
    return std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z) && w.inv_w > 0 && std::isfinite(w.inv_w);
  }
  void polygon_offset(Vertex* w, int n) const;

  Context& c_;
  const RasterState& rs_;
  const DrawVertices& dv_;
  FrontVertex* v_;
  uint32_t* state_;
  const uint32_t* deferred_ = nullptr;  // the slots of the triangle rasterised with complete() pending
  ClipPlanes planes_;
  double half_w_, half_h_, cx_, cy_, half_d_, cz_;
  double depth_resolution_;
  bool two_side_, flat_;
};

void Assembler::polygon_offset(Vertex* w, int n) const {
  // The polygon is planar in window space: z = a x + b y + c from any three
  // vertices spanning a non-zero area.
  double dzdx = 0, dzdy = 0;
  for (int k = 1; k + 1 < n; ++k) {
    const double x1 = w[k].x - w[0].x, y1 = w[k].y - w[0].y, z1 = w[k].z - w[0].z;
    const double x2 = w[k + 1].x - w[0].x, y2 = w[k + 1].y - w[0].y, z2 = w[k + 1].z - w[0].z;
    const double det = x1 * y2 - x2 * y1;
    if (det == 0) continue;
    dzdx = (z1 * y2 - z2 * y1) / det;
    dzdy = (x1 * z2 - x2 * z1) / det;
    break;
  }
  const PolygonState& p = c_.polygon;
  const double o = p.offset_factor * std::max(std::fabs(dzdx), std::fabs(dzdy)) + p.offset_units * depth_resolution_;
  for (int k = 0; k < n; ++k) w[k].z = std::clamp(w[k].z + o, 0.0, 1.0);
}

void Assembler::triangle(uint32_t i0, uint32_t i1, uint32_t i2, uint32_t provoking) {
  const FrontVertex* src[3] = {&v_[i0], &v_[i1], &v_[i2]};
  const uint32_t codes[3] = {code(i0), code(i1), code(i2)};
  if (!classify(codes, 3)) return;
  const uint32_t slots[3] = {i0, i1, i2};
  if (!(codes[0] | codes[1] | codes[2])) {
    // Inside every plane (the common case): the vertices' own window vertices.
    for (const uint32_t i : slots) window(i);
    if (state_[i0] & state_[i1] & state_[i2] & kDrawable) polygon(src, 3, provoking, slots);
    return;
  }
  // Clipping interpolates every attribute.
  for (const uint32_t i : slots) shade(i);
  FrontVertex poly[kMaxClipVertices];
  for (int k = 0; k < 3; ++k) poly[k] = *src[k];
  const int n = clip_polygon(planes_, poly, 3, &c_.counts.clip_vertices);
  if (n == 0) {
    ++c_.counts.primitives_rejected;
    return;
  }
  const FrontVertex* clipped[kMaxClipVertices];
  for (int k = 0; k < n; ++k) {
    clipped[k] = &poly[k];
    window_position(poly[k]);
    if (!drawable(poly[k].window)) return;
  }
  polygon(clipped, n, provoking, nullptr);
}

void Assembler::polygon(const FrontVertex* const* poly, int n, uint32_t provoking, const uint32_t* slots) {
  const Vertex* w[kMaxClipVertices];
  for (int k = 0; k < n; ++k) w[k] = &poly[k]->window;
  // 3.5.1: a = 1/2 sum x_i y_(i+1) - x_(i+1) y_i over the clipped polygon.
  double area = 0;
  for (int k = 0; k < n; ++k) {
    const Vertex& a = *w[k];
    const Vertex& b = *w[k + 1 == n ? 0 : k + 1];
    area += a.x * b.y - b.x * a.y;
  }
  const bool front = (area > 0) == (c_.polygon.front_face == GL_CCW);
  const bool culled = c_.polygon.cull && (c_.polygon.cull_face == GL_FRONT_AND_BACK ||
                                          (c_.polygon.cull_face == GL_FRONT) == front);
  // A culled polygon needs only its positions: its vertices stay unshaded
  // unless another primitive draws with them. Its fan pieces (fan()) are
  // counted as received and culled.
  if (culled) {
    c_.counts.triangles_in += n - 2;
    c_.counts.triangles_culled += n - 2;
    return;
  }
  const int face = two_side_ && !front ? 1 : 0;
  const bool copies = face == 1 || flat_ || c_.polygon.offset_fill;
  // An unclipped triangle whose window vertices go to the rasteriser as
  // they are is shaded only if it has a fragment (complete()); the
  // geometry trace records every triangle's attributes.
  if (slots && n == 3 && !copies && !c_.geometry_trace.on()) {
    deferred_ = slots;
    fan(w, n, this);
    return;
  }
  if (slots)
    for (int k = 0; k < n; ++k) shade(slots[k]);
  if (copies) {
    // The back colour, the provoking vertex's colour and the polygon offset
    // change the vertices: a copy (the cached window vertices stay as T&L left them).
    Vertex changed[kMaxClipVertices];
    const Vertex* out[kMaxClipVertices];
    for (int k = 0; k < n; ++k) {
      changed[k] = *w[k];
      out[k] = &changed[k];
    }
    if (face == 1)
      for (int k = 0; k < n; ++k) changed[k].color = poly[k]->back_color;
    if (flat_) {
      const Vec4& flat = face == 1 ? v_[provoking].back_color : v_[provoking].window.color;
      for (int k = 0; k < n; ++k) changed[k].color = flat;
    }
    if (c_.polygon.offset_fill) polygon_offset(changed, n);
    fan(out, n, nullptr);
    return;
  }
  fan(w, n, nullptr);
}

void Assembler::fan(const Vertex* const* w, int n, DeferredAttributes* deferred) {
  // The fan pieces are the triangles emDavid receives from gles_api; each is
  // counted, and a piece of zero window area is culled as emDavid does.
  const Vertex& w0 = *w[0];
  for (int k = 1; k + 1 < n; ++k) {
    ++c_.counts.triangles_in;
    const Vertex& wk = *w[k];
    const Vertex& wl = *w[k + 1];
    const double piece = (wk.x - w0.x) * (wl.y - w0.y) - (wl.x - w0.x) * (wk.y - w0.y);
    if (piece == 0) {
      ++c_.counts.triangles_culled;
      // An exactly collinear piece may snap to a non-zero area (the
      // rasterizer judges every other piece it receives, snap.h).
      ++c_.counts.triangles_snap_sensitive;
      continue;
    }
    ++c_.counts.triangles_drawn;
    if (c_.geometry_trace.on()) c_.geometry_trace.triangle(w0, wk, wl);
    c_.raster.triangle(rs_, w0, wk, wl, deferred);
  }
}

void Assembler::line(uint32_t i0, uint32_t i1, uint32_t provoking) {
  const uint32_t codes[2] = {code(i0), code(i1)};
  if (!classify(codes, 2)) return;
  shade(i0);
  shade(i1);
  FrontVertex a = v_[i0], b = v_[i1];
  if ((codes[0] | codes[1]) && !clip_line(planes_, a, b, &c_.counts.clip_vertices)) {
    ++c_.counts.primitives_rejected;
    return;
  }
  window_position(a);
  window_position(b);
  Vertex& wa = a.window;
  Vertex& wb = b.window;
  if (!drawable(wa) || !drawable(wb)) return;
  if (flat_) wa.color = wb.color = v_[provoking].window.color;
  ++c_.counts.lines_drawn;
  if (c_.geometry_trace.on()) c_.geometry_trace.line(wa, wb);
  c_.raster.line(rs_, wa, wb);
}

void Assembler::point(uint32_t i) {
  const uint32_t c = code(i);
  if (!classify(&c, 1)) return;
  shade(i);
  const Vertex& w = window(i);
  if (!drawable(w)) return;
  ++c_.counts.points_drawn;
  if (c_.geometry_trace.on()) c_.geometry_trace.point(w);
  c_.raster.point(rs_, w);
}

}  // namespace

void draw_primitives(Context& c, const RasterState& rs, GLenum mode, const DrawVertices& v, const uint32_t* order,
                     size_t count) {
  uint32_t vertex_count = 0;
  for (size_t i = 0; i < count; ++i) vertex_count = std::max(vertex_count, order[i] + 1);
  Assembler a(c, rs, v, vertex_count);
  const uint32_t* o = order;
  switch (mode) {
    case GL_POINTS:
      for (size_t i = 0; i < count; ++i) a.point(o[i]);
      break;
    case GL_LINES:
      for (size_t i = 0; i + 1 < count; i += 2) a.line(o[i], o[i + 1], o[i + 1]);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (size_t i = 0; i + 1 < count; ++i) a.line(o[i], o[i + 1], o[i + 1]);
      // Table 2.2: the closing segment's provoking vertex is the first.
      if (mode == GL_LINE_LOOP && count >= 2) a.line(o[count - 1], o[0], o[0]);
      break;
    case GL_TRIANGLES:
      for (size_t i = 0; i + 2 < count; i += 3) a.triangle(o[i], o[i + 1], o[i + 2], o[i + 2]);
      break;
    case GL_TRIANGLE_STRIP:
      // Odd triangles swap their first two vertices to keep the winding.
      for (size_t i = 0; i + 2 < count; ++i)
        if (i % 2 == 0)
          a.triangle(o[i], o[i + 1], o[i + 2], o[i + 2]);
        else
          a.triangle(o[i + 1], o[i], o[i + 2], o[i + 2]);
      break;
    case GL_TRIANGLE_FAN:
      for (size_t i = 1; i + 1 < count; ++i) a.triangle(o[0], o[i], o[i + 1], o[i + 1]);
      break;
    default: break;
  }
}

}  // namespace simdavid
