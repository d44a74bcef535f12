// snap_sensitive: the triangles whose zero-area or pixel-centre decision
// emDavid's 1/32 px vertex snapping could change (sve-verify's bound on the
// triangle counters); centre_span, the pixel centres of an interval both it
// and the rasterizer use.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "centres.h"
#include "snap.h"

namespace simdavid {
namespace {

Vertex at(double x, double y) {
  Vertex v;
  v.x = x;
  v.y = y;
  return v;
}

constexpr int32_t kW = 64, kH = 64;

TEST(SnapSensitive, ALargeTriangleIsNot) {
  EXPECT_FALSE(snap_sensitive(at(2.2, 2.3), at(20.1, 3.4), at(9.6, 18.7), 0, kW, 0, kH));
}

TEST(SnapSensitive, ASliverSnappingCanCollapseIs) {
  // 20 px long, 0.02 px high: twice the area 0.4 <= 2/32 * 40.04 + 8/1024.
  EXPECT_TRUE(snap_sensitive(at(2.25, 5.2), at(22.25, 5.2), at(12.25, 5.22), 0, kW, 0, kH));
  EXPECT_TRUE(snap_sensitive(at(1, 1), at(2, 2), at(3, 3), 0, kW, 0, kH)) << "exactly collinear";
}

TEST(SnapSensitive, ABoxEdgeNearThePixelCentreOfATinyTriangleIs) {
  // The box [10.49, 10.9] x [3.1, 3.9] holds the centre (10.5, 3.5) by 0.01 px.
  EXPECT_TRUE(snap_sensitive(at(10.49, 3.1), at(10.9, 3.1), at(10.7, 3.9), 0, kW, 0, kH));
  // Far from every centre line it holds none either way.
  EXPECT_FALSE(snap_sensitive(at(10.6, 3.6), at(10.95, 3.6), at(10.8, 3.95), 0, kW, 0, kH));
  // Holding the centre by more than the snap step is stable.
  EXPECT_FALSE(snap_sensitive(at(10.3, 3.1), at(10.9, 3.1), at(10.7, 3.9), 0, kW, 0, kH));
}

TEST(SnapSensitive, TheClipRectangleDecidesWhichCentresCount) {
  // Near the centre (10.5, 3.5), but that column is outside a clip of x < 10.
  EXPECT_FALSE(snap_sensitive(at(10.49, 3.1), at(10.9, 3.1), at(10.7, 3.9), 0, 10, 0, kH));
}

// centre_span rounds by int conversion; the definition is ceil(lo - 1/2) ..
// floor(hi - 1/2) limited to the clip range, empty when none is inside.
TEST(CentreSpan, EqualsTheCeilFloorDefinitionOnBoundaryAndRandomIntervals) {
  const auto check = [](double lo, double hi, int c0, int c1) {
    const CentreSpan s = centre_span(lo, hi, c0, c1);
    const double first = std::max(std::ceil(lo - 0.5), static_cast<double>(c0));
    const double last = std::min(std::floor(hi - 0.5), static_cast<double>(c1) - 1);
    const bool empty = !(lo <= hi) || !(first <= last);
    ASSERT_EQ(s.empty(), empty) << lo << " " << hi << " clip " << c0 << " " << c1;
    if (!empty) {
      ASSERT_EQ(s.first, first) << lo << " " << hi << " clip " << c0 << " " << c1;
      ASSERT_EQ(s.last, last) << lo << " " << hi << " clip " << c0 << " " << c1;
    }
  };
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const double edges[] = {-inf, -1e300, -3.5, -0.5, -0.25, 0, 0.25, 0.5, 0.5 + 0x1p-40, 1.5, 2, 2.5, 9.5,
                          9.999, 10, 10.5, 11, 1e300, inf, nan, std::nextafter(0.5, 0.0), std::nextafter(9.5, 10.0)};
  for (const double lo : edges)
    for (const double hi : edges) {
      check(lo, hi, 0, 10);
      check(lo, hi, 3, 7);
      check(lo, hi, 5, 5);
    }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-20, 660);
  for (int k = 0; k < 200000; ++k) {
    const double a = coord(rng), b = a + std::abs(coord(rng)) * 0.01;
    check(a, b, 0, 640);
    check(std::round(a * 2) / 2, std::round(b * 2) / 2, 16, 600);  // on centres and pixel edges
  }
}

}  // namespace
}  // namespace simdavid
