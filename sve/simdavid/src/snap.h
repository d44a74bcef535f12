// Which triangles a fixed-point rasterizer's vertex snapping can treat
// differently from simDavid's exact coordinates (counted as
// triangles_snap_sensitive; sve-verify's triangle rules use the count). A
// snapped vertex moves by at most kSnapPx in x and y: emDavid's shipped 1/16
// px grid rounded to nearest (docs/VERIFICATION.md); coarser sweep formats
// move it further and the count then underestimates.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "centres.h"
#include "simdavid/raster.h"

namespace simdavid {

inline constexpr double kSnapPx = 1.0 / 32;

// True when moving each vertex by up to kSnapPx per axis can (a) make the
// window area zero or change its sign, or (b) change whether the bounding
// box holds a pixel centre of the clip rectangle [x0, x1) x [y0, y1) — the
// two decisions emDavid's setup takes on snapped vertices (culled as zero
// area; dropped without span generation). Conservative: |d area2| <=
// 2 d (|ax| + |ay| + |bx| + |by|) + 8 d^2 for edge vectors a, b.
inline bool snap_sensitive(const Vertex& v0, const Vertex& v1, const Vertex& v2, int32_t x0, int32_t x1, int32_t y0,
                           int32_t y1) {
  constexpr double d = kSnapPx;
  const double ax = v1.x - v0.x, ay = v1.y - v0.y, bx = v2.x - v0.x, by = v2.y - v0.y;
  const double area2 = ax * by - bx * ay;
  if (std::fabs(area2) <= 2 * d * (std::fabs(ax) + std::fabs(ay) + std::fabs(bx) + std::fabs(by)) + 8 * d * d)
    return true;
  const double xmin = std::min({v0.x, v1.x, v2.x}), xmax = std::max({v0.x, v1.x, v2.x});
  const double ymin = std::min({v0.y, v1.y, v2.y}), ymax = std::max({v0.y, v1.y, v2.y});
  // The box grows or shrinks by d at each side: the decision is fixed when
  // the shrunk and the grown box agree on holding a centre. The shrunk box
  // lies inside the grown one, so a grown box without a centre decides.
  const bool maybe = !centre_span(xmin - d, xmax + d, x0, x1).empty() && !centre_span(ymin - d, ymax + d, y0, y1).empty();
  if (!maybe) return false;
  const bool surely = !centre_span(xmin + d, xmax - d, x0, x1).empty() && !centre_span(ymin + d, ymax - d, y0, y1).empty();
  return !surely;
}

}  // namespace simdavid
