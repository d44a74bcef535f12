// A reference evaluation of the triangles T&L hands the driver: which pixel
// centres they cover and the alpha interpolated there. Points and lines are
// sent as triangles with corners on the pixel-corner lattice, so no subpixel
// grid moves them; a centre on an edge is decided by the device's fill rule
// (docs/rasterizer.md: left and bottom edges inclusive, GL's y-up window),
// which a diagonal line's pieces rely on.
#pragma once

#include <cstdint>
#include <set>
#include <utility>

#include "ddi/device.h"

namespace raster_ref {

using Pixel = std::pair<int, int>;  // (x, y), GL window coordinates, row 0 at the bottom

inline double edge(const ddi::Vertex& a, const ddi::Vertex& b, double x, double y) {
  return (static_cast<double>(b.x) - a.x) * (y - a.y) - (static_cast<double>(b.y) - a.y) * (x - a.x);
}

// Barycentric weights of (x, y) in triangle t[0..2]; false when outside or
// degenerate.
inline bool weights(const ddi::Vertex* t, double x, double y, double w[3]) {
  const double area = edge(t[0], t[1], t[2].x, t[2].y);
  if (area == 0) return false;
  w[0] = edge(t[1], t[2], x, y) / area;
  w[1] = edge(t[2], t[0], x, y) / area;
  w[2] = edge(t[0], t[1], x, y) / area;
  return w[0] >= 0 && w[1] >= 0 && w[2] >= 0;
}

// The centre (x, y) against edge a-b of a counter-clockwise triangle: inside,
// or on the edge when it is a left edge (running down) or a bottom one
// (horizontal, running right).
inline bool inside_edge(const ddi::Vertex& a, const ddi::Vertex& b, double x, double y) {
  const double e = edge(a, b, x, y);
  return e > 0 || (e == 0 && (b.y < a.y || (b.y == a.y && b.x > a.x)));
}

inline std::set<Pixel> covered(const ddi::Vertex* v, uint32_t n, int size) {
  std::set<Pixel> out;
  for (uint32_t t = 0; t + 2 < n; t += 3) {
    const double area = edge(v[t], v[t + 1], v[t + 2].x, v[t + 2].y);
    if (area == 0) continue;
    const ddi::Vertex& a = v[t];
    const ddi::Vertex& b = area > 0 ? v[t + 1] : v[t + 2];
    const ddi::Vertex& c = area > 0 ? v[t + 2] : v[t + 1];
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        if (inside_edge(a, b, x + 0.5, y + 0.5) && inside_edge(b, c, x + 0.5, y + 0.5) &&
            inside_edge(c, a, x + 0.5, y + 0.5))
          out.insert({x, y});
  }
  return out;
}

// Alpha at pixel centre (x, y) from the first triangle containing it (the
// triangles of one primitive agree on shared edges), 0 when none does.
inline double alpha_at(const ddi::Vertex* v, uint32_t n, double x, double y) {
  for (uint32_t t = 0; t + 2 < n; t += 3) {
    double w[3];
    if (weights(v + t, x, y, w)) return w[0] * v[t].color[3] + w[1] * v[t + 1].color[3] + w[2] * v[t + 2].color[3];
  }
  return 0;
}

}  // namespace raster_ref
