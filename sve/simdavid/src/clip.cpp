// Clipping in homogeneous coordinates (GL 2.13): the six frustum planes
// -w <= x, y, z <= w on clip coordinates and the enabled user planes
// p . (x_e, y_e, z_e, w_e) >= 0 on eye coordinates, Sutherland-Hodgman for
// polygons, parametric for segments. Every attribute is interpolated
// linearly in clip space, which is what makes the rasteriser's perspective-
// correct interpolation exact. A new vertex is always computed from the
// inside end of the edge toward the outside end, so the two triangles that
// share an edge create bit-identical vertices on it (no cracks).
#include <cmath>

#include "context.h"
#include "front.h"

namespace simdavid {

namespace {

constexpr int kFrustumPlanes = 6;

double distance(const ClipPlanes& planes, const FrontVertex& v, int p) {
  const Vec4& c = v.clip;
  switch (p) {
    case 0: return c[3] + c[0];
    case 1: return c[3] - c[0];
    case 2: return c[3] + c[1];
    case 3: return c[3] - c[1];
    case 4: return c[3] + c[2];
    case 5: return c[3] - c[2];
    default: {
      const Vec4& u = planes.user[p - kFrustumPlanes];
      const Vec4& e = v.eye;
      return u[0] * e[0] + u[1] * e[1] + u[2] * e[2] + u[3] * e[3];
    }
  }
}

template <size_t N>
void lerp4(std::array<double, N>& out, const std::array<double, N>& a, const std::array<double, N>& b, double t) {
  for (size_t k = 0; k < N; ++k) out[k] = a[k] + t * (b[k] - a[k]);
}

// The point at parameter t from `in` (inside) toward `out`.
FrontVertex interpolate(const FrontVertex& in, const FrontVertex& out, double t) {
  FrontVertex r;
  lerp4(r.clip, in.clip, out.clip, t);
  lerp4(r.eye, in.eye, out.eye, t);
  lerp4(r.window.color, in.window.color, out.window.color, t);
  lerp4(r.back_color, in.back_color, out.back_color, t);
  for (int u = 0; u < kTexUnits; ++u) lerp4(r.window.tex[u], in.window.tex[u], out.window.tex[u], t);
  r.window.fog = in.window.fog + t * (out.window.fog - in.window.fog);
  r.window.point_size = in.window.point_size;
  return r;
}

int plane_count(const ClipPlanes& planes) { return kFrustumPlanes + planes.user_count; }

}  // namespace

ClipPlanes prepare_clip(const Context& c) {
  ClipPlanes p;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (c.transform.clip_enabled[i]) p.user[p.user_count++] = c.transform.clip_plane[i];
  return p;
}

uint32_t outcode(const ClipPlanes& planes, const FrontVertex& v) {
  // NaN compares false, so a non-finite vertex counts as outside.
  const Vec4& c = v.clip;
  uint32_t code = (!(c[3] + c[0] >= 0) ? 1u : 0u) | (!(c[3] - c[0] >= 0) ? 2u : 0u) |
                  (!(c[3] + c[1] >= 0) ? 4u : 0u) | (!(c[3] - c[1] >= 0) ? 8u : 0u) |
                  (!(c[3] + c[2] >= 0) ? 16u : 0u) | (!(c[3] - c[2] >= 0) ? 32u : 0u);
  for (int p = kFrustumPlanes; p < plane_count(planes); ++p)
    if (!(distance(planes, v, p) >= 0)) code |= 1u << p;
  return code;
}

bool point_inside(const ClipPlanes& planes, const FrontVertex& v) { return outcode(planes, v) == 0; }

int clip_polygon(const ClipPlanes& planes, FrontVertex* poly, int n, uint64_t* created) {
  FrontVertex scratch[kMaxClipVertices];
  FrontVertex* src = poly;
  FrontVertex* dst = scratch;
  double d[kMaxClipVertices];
  for (int p = 0; p < plane_count(planes) && n > 0; ++p) {
    bool any_out = false;
    for (int i = 0; i < n; ++i) {
      d[i] = distance(planes, src[i], p);
      if (!(d[i] >= 0)) any_out = true;
    }
    if (!any_out) continue;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const bool in_i = d[i] >= 0, in_j = d[j] >= 0;
      if (in_i) dst[m++] = src[i];
      if (in_i != in_j && std::isfinite(d[i]) && std::isfinite(d[j])) {
        const int a = in_i ? i : j, b = in_i ? j : i;
        dst[m++] = interpolate(src[a], src[b], d[a] / (d[a] - d[b]));
        ++*created;
      }
    }
    n = m;
    std::swap(src, dst);
  }
  if (src != poly)
    for (int i = 0; i < n; ++i) poly[i] = src[i];
  return n < 3 ? 0 : n;
}

bool clip_line(const ClipPlanes& planes, FrontVertex& a, FrontVertex& b, uint64_t* created) {
  double t0 = 0, t1 = 1;  // the visible part is [t0, t1] from a to b
  for (int p = 0; p < plane_count(planes); ++p) {
    const double da = distance(planes, a, p), db = distance(planes, b, p);
    if (!(da >= 0) && !(db >= 0)) return false;
    if (!std::isfinite(da) || !std::isfinite(db)) return false;
    if (da < 0) t0 = std::max(t0, da / (da - db));
    if (db < 0) t1 = std::min(t1, da / (da - db));
    if (t0 > t1) return false;
  }
  const FrontVertex a0 = a, b0 = b;
  if (t0 > 0) {
    // From the inside end (b) toward a, for the same crack-free rule as polygons.
    a = interpolate(b0, a0, 1 - t0);
    ++*created;
  }
  if (t1 < 1) {
    b = interpolate(a0, b0, t1);
    ++*created;
  }
  return true;
}

}  // namespace simdavid
