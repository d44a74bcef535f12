// The pixel centres i + 1/2 inside an interval of window coordinates: the
// one definition coverage (raster.cpp) and the snap-sensitivity bound
// (snap.h) share.
#pragma once

#include <algorithm>

namespace simdavid {

// The pixel indices i in [clip0, clip1) whose centre i + 1/2 lies in
// [lo, hi]: ceil(lo - 1/2) .. floor(hi - 1/2) limited to the clip range;
// empty (first > last) when there is none, also for NaN. clip0 <= clip1.
struct CentreSpan {
  int first, last;
  bool empty() const { return first > last; }
};

inline CentreSpan centre_span(double lo, double hi, int clip0, int clip1) {
  if (!(lo <= hi) || clip0 >= clip1) return {clip1, clip0 - 1};
  // The bounds are limited to [clip0 - 1, clip1] before rounding, which
  // changes neither a non-empty answer nor an empty one into non-empty,
  // and lets an int conversion (truncation) round them exactly: std::ceil
  // and std::floor are library calls on baseline x86-64, and this runs
  // several times per triangle.
  const double t = std::min(std::max(lo - 0.5, static_cast<double>(clip0)), static_cast<double>(clip1));
  const double h = std::min(std::max(hi - 0.5, static_cast<double>(clip0) - 1), static_cast<double>(clip1) - 1);
  const int ti = static_cast<int>(t), hi_i = static_cast<int>(h);
  return {ti + (ti < t ? 1 : 0), hi_i - (hi_i > h ? 1 : 0)};
}

}  // namespace simdavid
