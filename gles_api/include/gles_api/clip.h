// Frustum and user-plane clipping in clip space: polygons (Sutherland-
// Hodgman) and segments (parametric), with the clip codes T&L computes per
// vertex to decide which primitives need it.
//
// Planes: -w <= x, y, z <= w, plus w >= kMinClipW. The seventh plane keeps
// every surviving vertex at a w the perspective divide can take: a vertex
// with 0 < w << 1 inside the six planes would still give 1/w huge and, once
// projected, coordinates no s15.16 window word can hold. An intersection is
// only computed between a vertex inside and one outside a plane, so the
// parameter's denominator is never zero; non-finite input never reaches the
// clipper (its clip code drops the triangle).
//
// User clip planes (glClipPlane) are tested in clip space: the eye-space
// plane times the inverse projection (as Mesa's _ClipUserPlane), so a
// vertex's distance is one dot product with its clip coordinates and it
// interpolates linearly along with them. They follow the seven planes above,
// code bits 7 and up, in the order they are enabled.
//
// Cut points are computed in double and put inside the frustum planes they
// are known to be inside. In float a cut point carries an error of
// |edge| * 2^-24 in every coordinate; where the visible part of an edge is
// tiny beside its clip-space length (wild matrices nearly of rank one put
// every vertex near one line through the clip-space origin) that error is
// larger than the point's own w, and snapping the point onto its cutting
// plane alone left it far outside the others (a segment end at NDC x = 8,
// w = 1e24). A frustum distance of float coordinates is computed in double
// to a relative 2^-53 and with the sign float gives (rounding keeps the
// sign of a sum), so the cut parameters are right, a cut point misses a
// plane it is inside of by rounding only, and cut_point puts it on that
// plane. Float conversion keeps a <= b, so the float point is inside too.
// clip_code gives the same signs (frustum planes in float, user planes in
// the same double), so the clipper and the clip codes never disagree on
// which side of a plane a vertex is.
#pragma once

#include <cmath>
#include <cstdint>

namespace gles {

inline constexpr float kMinClipW = 1e-5f;
inline constexpr uint32_t kClipPlanes = 7;  // frustum and w planes
inline constexpr uint32_t kClipMaxUserPlanes = 8;
inline constexpr uint32_t kClipAllPlanes = kClipPlanes + kClipMaxUserPlanes;
// A convex triangle gains at most one vertex per plane (18); rounding can make
// a sliver slightly non-convex, so the buffers leave room and a polygon that
// would still overflow them is dropped rather than written past the end.
inline constexpr uint32_t kClipMaxVertices = 24;
inline constexpr uint32_t kClipNonFinite = 1u << 31;
inline constexpr uint32_t kClipPlaneMask = (1u << kClipAllPlanes) - 1;

// The enabled user planes in clip space, packed.
struct UserClipPlanes {
  const float (*plane)[4] = nullptr;
  uint32_t count = 0;
};

// Attributes carried through clipping: interpolated linearly in clip space.
struct ClipVertex {
  float clip[4];
  float attr[16];  // the caller's layout (colour, fog, texture coordinates)
};
inline constexpr uint32_t kClipAttrs = 16;

// Signed distance of a clip-space point to frustum plane p (0-6); >= 0 is
// inside.
template <typename T>
inline T frustum_distance(const T c[4], uint32_t plane) {
  switch (plane) {
    case 0: return c[3] + c[0];
    case 1: return c[3] - c[0];
    case 2: return c[3] + c[1];
    case 3: return c[3] - c[1];
    case 4: return c[3] + c[2];
    case 5: return c[3] - c[2];
    default: return c[3] - T{kMinClipW};
  }
}

// Signed distance to any plane, in double: what the clipper computes with
// (see the top); a user plane's products of floats are exact and their sum
// cannot overflow.
inline double cut_distance(const float c[4], uint32_t plane, const UserClipPlanes& user) {
  if (plane >= kClipPlanes) {
    const float* u = user.plane[plane - kClipPlanes];
    return double{u[0]} * c[0] + double{u[1]} * c[1] + double{u[2]} * c[2] + double{u[3]} * c[3];
  }
  const double d[4] = {c[0], c[1], c[2], c[3]};
  return frustum_distance(d, plane);
}

// Frustum planes in float: the sign cut_distance gives, at float cost for
// every vertex.
inline uint32_t clip_code(const float c[4], const UserClipPlanes& user) {
  if (!(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) && std::isfinite(c[3])))
    return kClipNonFinite;
  uint32_t code = 0;
  for (uint32_t p = 0; p < kClipPlanes; ++p)
    if (frustum_distance(c, p) < 0.0f) code |= 1u << p;
  for (uint32_t p = kClipPlanes; p < kClipPlanes + user.count; ++p)
    if (cut_distance(c, p, user) < 0.0) code |= 1u << p;
  return code;
}

// The frustum planes (bits 0-6) a point is inside of.
inline uint32_t frustum_inside(const float c[4]) {
  uint32_t mask = 0;
  for (uint32_t p = 0; p < kClipPlanes; ++p)
    if (frustum_distance(c, p) >= 0.0f) mask |= 1u << p;
  return mask;
}

// Puts a point on frustum plane `plane` (user planes: any point of the
// plane is as good, so none moves).
inline void snap_to_plane(double c[4], uint32_t plane) {
  switch (plane) {
    case 0: c[0] = -c[3]; break;
    case 1: c[0] = c[3]; break;
    case 2: c[1] = -c[3]; break;
    case 3: c[1] = c[3]; break;
    case 4: c[2] = -c[3]; break;
    case 5: c[2] = c[3]; break;
    case 6: c[3] = std::fmax(c[3], double{kMinClipW}); break;
    default: break;
  }
}

// The point at parameter t from `from` towards `to`, cut at `plane`: put on
// that plane and inside each frustum plane of `inside` (planes the exact
// point is inside of) that it misses by rounding. w goes first, as raising
// it only moves the point into the frustum planes: to kMinClipW for the w
// plane, to 0 where the point lies between two opposite planes (no x is
// between w and -w for w < 0, and near w = 0 rounding can give one).
inline void cut_point(const float from[4], const float to[4], double t, uint32_t plane, uint32_t inside,
                      float out[4]) {
  double c[4];
  for (int i = 0; i < 4; ++i) c[i] = from[i] + t * (static_cast<double>(to[i]) - from[i]);
  const uint32_t bounds = inside | (plane < kClipPlanes ? 1u << plane : 0u);
  if (bounds & (1u << 6)) {
    c[3] = std::fmax(c[3], double{kMinClipW});
  } else {
    for (uint32_t axis = 0; axis < 3; ++axis)
      if (((bounds >> (2 * axis)) & 3u) == 3u) c[3] = std::fmax(c[3], 0.0);
  }
  snap_to_plane(c, plane);
  for (uint32_t p = 0; p < 6; ++p)
    if ((inside & (1u << p)) && frustum_distance(c, p) < 0.0) snap_to_plane(c, p);
  for (int i = 0; i < 4; ++i) out[i] = static_cast<float>(c[i]);
}

// Clips polygon `in` (n vertices) against the planes in `planes`; writes the
// result to `out` (capacity kClipMaxVertices) and returns its vertex count,
// 0 when nothing is left. `attrs` attribute floats are interpolated.
inline uint32_t clip_polygon(const ClipVertex* in, uint32_t n, uint32_t planes, const UserClipPlanes& user,
                             uint32_t attrs, ClipVertex* out) {
  ClipVertex buf[2][kClipMaxVertices];
  const ClipVertex* src = in;
  uint32_t count = n;
  int which = 0;
  for (uint32_t p = 0; p < kClipAllPlanes && count > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    ClipVertex* dst = buf[which];
    uint32_t m = 0;
    for (uint32_t i = 0; i < count; ++i) {
      if (m + 2 > kClipMaxVertices) return 0;
      const ClipVertex& a = src[i];
      const ClipVertex& b = src[(i + 1) % count];
      const double da = cut_distance(a.clip, p, user), db = cut_distance(b.clip, p, user);
      if (da >= 0.0) dst[m++] = a;
      if ((da >= 0.0) != (db >= 0.0)) {
        // Interpolate from the outside vertex so an edge clipped from either
        // direction gives bit-identical points (watertight shared edges); a
        // point between two vertices inside a plane is inside it.
        const bool a_out = da < 0.0;
        const ClipVertex& o = a_out ? a : b;
        const ClipVertex& ins = a_out ? b : a;
        const double dout = a_out ? da : db, din = a_out ? db : da;
        const double t = dout / (dout - din);
        ClipVertex& v = dst[m++];
        cut_point(o.clip, ins.clip, t, p, frustum_inside(o.clip) & frustum_inside(ins.clip), v.clip);
        const auto tf = static_cast<float>(t);
        for (uint32_t c = 0; c < attrs; ++c) v.attr[c] = o.attr[c] + tf * (ins.attr[c] - o.attr[c]);
      }
    }
    src = dst;
    count = m;
    which ^= 1;
  }
  for (uint32_t i = 0; i < count; ++i) out[i] = src[i];
  return count;
}

// The visible part of a clipped segment: for each end (0: a, 1: b) the
// parameter of its cut measured from that end towards the other one, and
// the plane that cut it. Exactly the ends whose clip code has a bit in
// `planes` are cut (a nonzero distance of float coordinates is at least
// 2^-298 and at most 2^258, so t > 0); an end inside every plane keeps t 0
// and plane kClipAllPlanes.
struct SegmentCut {
  double t[2] = {0.0, 0.0};
  uint32_t plane[2] = {kClipAllPlanes, kClipAllPlanes};
};

// Clips segment a-b against the planes in `planes`; false when nothing is
// left. Each end's parameter is measured from that end, as clip_polygon
// measures from the outside vertex, so a segment shared by two strips in
// either direction gives the same points.
inline bool clip_segment(const float a[4], const float b[4], uint32_t planes, const UserClipPlanes& user,
                         SegmentCut* cut) {
  SegmentCut c;
  for (uint32_t p = 0; p < kClipAllPlanes; ++p) {
    if (!(planes & (1u << p))) continue;
    const double da = cut_distance(a, p, user), db = cut_distance(b, p, user);
    if (da < 0.0 && db < 0.0) return false;
    const int e = da < 0.0 ? 0 : db < 0.0 ? 1 : -1;
    if (e < 0) continue;
    const double dout = e == 0 ? da : db, din = e == 0 ? db : da;
    const double t = dout / (dout - din);
    if (t > c.t[e]) c.t[e] = t, c.plane[e] = p;
  }
  *cut = c;
  return c.t[0] + c.t[1] <= 1.0;
}

// End e of a cut segment from `from` (that end) towards `to`: the exact
// point is inside every plane (the last plane to cut it bounds the others),
// so it is put inside every frustum plane.
inline void segment_end(const float from[4], const float to[4], const SegmentCut& cut, int e, float out[4]) {
  cut_point(from, to, cut.t[e], cut.plane[e], (1u << kClipPlanes) - 1, out);
}

}  // namespace gles
