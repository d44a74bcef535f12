// The rule of the edge_fragments count: a fragment is an edge fragment when
// its centre lies within one pixel of an edge of its triangle.
#pragma once

#include <cmath>

namespace simdavid {

// Whether a point with edge function value e (the edge vector (dx, dy)
// crossed with the point's offset from the edge) is within one pixel of the
// edge: |e| * (1 / sqrt(dx^2 + dy^2)) < 1 as computed in double. Where e^2
// is further than a 2^-40 relative margin from the squared length, the
// squares decide (the rounding errors of either form are below 2^-50, and
// the range guard keeps both squares normal); the square root and the
// division are left to points at about a pixel's distance.
inline bool within_a_pixel(double e, double dx, double dy) {
  const double l2 = dx * dx + dy * dy, e2 = e * e;
  if (l2 >= 0x1p-900 && l2 <= 0x1p900) {
    if (e2 < l2 * (1 - 0x1p-40)) return true;
    if (e2 > l2 * (1 + 0x1p-40)) return false;
  }
  return std::fabs(e) * (1 / std::sqrt(l2)) < 1;
}

}  // namespace simdavid
