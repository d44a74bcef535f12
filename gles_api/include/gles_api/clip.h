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

// Signed distance of a clip-space point to plane p; >= 0 is inside.
inline float clip_distance(const float c[4], uint32_t plane, const UserClipPlanes& user) {
  if (plane >= kClipPlanes) {
    const float* u = user.plane[plane - kClipPlanes];
    return u[0] * c[0] + u[1] * c[1] + u[2] * c[2] + u[3] * c[3];
  }
  switch (plane) {
    case 0: return c[3] + c[0];
    case 1: return c[3] - c[0];
    case 2: return c[3] + c[1];
    case 3: return c[3] - c[1];
    case 4: return c[3] + c[2];
    case 5: return c[3] - c[2];
    default: return c[3] - kMinClipW;
  }
}

// Puts an intersection exactly on the frustum plane it was cut by. Its
// interpolated coordinate carries an error of |edge| * 2^-24, which for an
// edge between vertices at 1e30 is far larger than the view volume; the
// other coordinates keep a small relative error, so after this a polygon of
// huge vertices still clips to the right shape.
inline void snap_to_plane(float c[4], uint32_t plane) {
  switch (plane) {
    case 0: c[0] = -c[3]; break;
    case 1: c[0] = c[3]; break;
    case 2: c[1] = -c[3]; break;
    case 3: c[1] = c[3]; break;
    case 4: c[2] = -c[3]; break;
    case 5: c[2] = c[3]; break;
    case 6: c[3] = std::fmax(c[3], kMinClipW); break;
    default: break;  // user planes: any point of the plane is as good
  }
}

inline uint32_t clip_code(const float c[4], const UserClipPlanes& user) {
  if (!(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) && std::isfinite(c[3])))
    return kClipNonFinite;
  uint32_t code = 0;
  for (uint32_t p = 0; p < kClipPlanes + user.count; ++p)
    if (clip_distance(c, p, user) < 0.0f) code |= 1u << p;
  return code;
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
      const float da = clip_distance(a.clip, p, user), db = clip_distance(b.clip, p, user);
      if (da >= 0.0f) dst[m++] = a;
      if ((da >= 0.0f) != (db >= 0.0f)) {
        // Interpolate from the outside vertex so an edge clipped from either
        // direction gives bit-identical points (watertight shared edges).
        const bool a_out = da < 0.0f;
        const ClipVertex& o = a_out ? a : b;
        const ClipVertex& ins = a_out ? b : a;
        const float dout = a_out ? da : db, din = a_out ? db : da;
        const float t = dout / (dout - din);
        ClipVertex& v = dst[m++];
        for (int c = 0; c < 4; ++c) v.clip[c] = o.clip[c] + t * (ins.clip[c] - o.clip[c]);
        for (uint32_t c = 0; c < attrs; ++c) v.attr[c] = o.attr[c] + t * (ins.attr[c] - o.attr[c]);
        snap_to_plane(v.clip, p);
      }
    }
    src = dst;
    count = m;
    which ^= 1;
  }
  for (uint32_t i = 0; i < count; ++i) out[i] = src[i];
  return count;
}

// The visible part of a clipped segment: parameters t0 <= t1 along a-b and
// the plane that cut each end (kClipAllPlanes where the end stays).
struct SegmentCut {
  float t0 = 0.0f, t1 = 1.0f;
  uint32_t plane0 = kClipAllPlanes, plane1 = kClipAllPlanes;
};

// Clips segment a-b against the planes in `planes`; false when nothing is
// left. The parameter of each plane is measured from the end outside it, as
// clip_polygon does, so a segment shared by two strips gives the same
// points; the caller puts each cut end on its plane (snap_to_plane).
inline bool clip_segment(const float a[4], const float b[4], uint32_t planes, const UserClipPlanes& user,
                         SegmentCut* cut) {
  SegmentCut c;
  for (uint32_t p = 0; p < kClipAllPlanes; ++p) {
    if (!(planes & (1u << p))) continue;
    const float da = clip_distance(a, p, user), db = clip_distance(b, p, user);
    if (da < 0.0f && db < 0.0f) return false;
    if (da < 0.0f) {
      const float t = da / (da - db);
      if (t > c.t0) c.t0 = t, c.plane0 = p;
    } else if (db < 0.0f) {
      const float t = 1.0f - db / (db - da);
      if (t < c.t1) c.t1 = t, c.plane1 = p;
    }
  }
  *cut = c;
  return c.t0 <= c.t1;
}

}  // namespace gles
