// Clipping in isolation: triangles and segments against each frustum plane
// and a user plane, w near and below 0, attribute interpolation in clip
// space and bit-identical vertices on a shared edge.
#include <cmath>

#include "context.h"
#include "front.h"
#include "front_fixture.h"

namespace simdavid::testing {
namespace {

FrontVertex clip_vertex(double x, double y, double z, double w, double red = 0) {
  FrontVertex v;
  v.clip = {x, y, z, w};
  v.eye = {x, y, z, w};  // user planes see these as eye coordinates
  v.window.color = v.back_color = {red, 0, 0, 1};
  return v;
}

// Distance of v to frustum plane p (0: x >= -w, 1: x <= w, 2/3: y, 4/5: z).
double plane_distance(const FrontVertex& v, int p) {
  const double s = p % 2 == 0 ? 1 : -1;
  return v.clip[3] + s * v.clip[p / 2];
}

class Clip : public ::testing::TestWithParam<int> {};

TEST_P(Clip, TriangleCrossingOnePlaneGainsOneVertexOnThePlane) {
  const int p = GetParam();
  const int axis = p / 2;
  const double out = p % 2 == 0 ? -3 : 3;  // coordinate past the plane at w = 1
  ClipPlanes planes;
  FrontVertex poly[kMaxClipVertices];
  // A triangle inside except vertex 0, which is past plane p along `axis`.
  std::array<double, 3> a{0, 0, 0}, b{0.5, 0.2, 0.1}, c{0.2, 0.5, -0.1};
  a[axis] = out;
  poly[0] = clip_vertex(a[0], a[1], a[2], 1, 1);
  poly[1] = clip_vertex(b[0], b[1], b[2], 1, 0);
  poly[2] = clip_vertex(c[0], c[1], c[2], 1, 0);
  uint64_t created = 0;
  const int n = clip_polygon(planes, poly, 3, &created);
  ASSERT_EQ(n, 4);
  EXPECT_EQ(created, 2u);
  int on_plane = 0;
  for (int k = 0; k < n; ++k) {
    for (int q = 0; q < 6; ++q) EXPECT_GE(plane_distance(poly[k], q), -1e-12) << "vertex " << k << " plane " << q;
    if (std::fabs(plane_distance(poly[k], p)) < 1e-12) {
      ++on_plane;
      // Colour is linear along the edge: red = 1 at the outside vertex, 0 inside,
      // so at the crossing red = (distance of the inside end) / (distance difference).
      const double t = poly[k].window.color[0];
      EXPECT_GT(t, 0);
      EXPECT_LT(t, 1);
      EXPECT_NEAR(poly[k].clip[axis], (p % 2 == 0 ? -1 : 1), 1e-12);
    }
  }
  EXPECT_EQ(on_plane, 2);
}

TEST_P(Clip, SegmentCrossingOnePlaneEndsOnIt) {
  const int p = GetParam();
  const int axis = p / 2;
  ClipPlanes planes;
  std::array<double, 3> a{0.1, 0.1, 0.1};
  a[axis] = p % 2 == 0 ? -5 : 5;
  FrontVertex s = clip_vertex(a[0], a[1], a[2], 1, 1), e = clip_vertex(0, 0, 0, 1, 0);
  uint64_t created = 0;
  ASSERT_TRUE(clip_line(planes, s, e, &created));
  EXPECT_EQ(created, 1u);
  EXPECT_NEAR(plane_distance(s, p), 0, 1e-12);
  // 5 -> 1 of 5 -> 0: the new end is at t = 4/5 from the outside end.
  EXPECT_NEAR(s.window.color[0], 0.2, 1e-12);
  EXPECT_EQ(e.clip, (Vec4{0, 0, 0, 1}));
}

INSTANTIATE_TEST_SUITE_P(EveryFrustumPlane, Clip, ::testing::Range(0, 6));

TEST(ClipPlanes, TriangleEntirelyOutsideOnePlaneIsRejected) {
  ClipPlanes planes;
  FrontVertex poly[kMaxClipVertices] = {clip_vertex(2, 0, 0, 1), clip_vertex(3, 1, 0, 1), clip_vertex(2.5, -1, 0, 1)};
  uint64_t created = 0;
  EXPECT_EQ(clip_polygon(planes, poly, 3, &created), 0);
  EXPECT_NE(outcode(planes, poly[0]) & outcode(planes, poly[1]) & outcode(planes, poly[2]), 0u);
}

TEST(ClipPlanes, UserPlaneCutsInEyeSpace) {
  ClipPlanes planes;
  planes.user[0] = {1, 0, 0, -0.25};  // x_eye >= 0.25
  planes.user_count = 1;
  FrontVertex poly[kMaxClipVertices] = {clip_vertex(0, 0, 0, 1), clip_vertex(0.5, 0, 0, 1), clip_vertex(0.5, 0.5, 0, 1)};
  uint64_t created = 0;
  const int n = clip_polygon(planes, poly, 3, &created);
  ASSERT_EQ(n, 4);  // one vertex cut off: a quad
  for (int k = 0; k < n; ++k) EXPECT_GE(poly[k].eye[0], 0.25 - 1e-12);
  EXPECT_EQ(outcode(planes, clip_vertex(0.1, 0, 0, 1)), 1u << 6);
  EXPECT_TRUE(point_inside(planes, clip_vertex(0.3, 0, 0, 1)));
}

// A triangle with one vertex behind the eye (w < 0) and one at w = 0 (a
// point in the eye plane, which a projection maps outside the near plane):
// what survives has w > 0.
TEST(ClipPlanes, VerticesAtAndBehindTheEyeLeavePositiveW) {
  ClipPlanes planes;
  FrontVertex poly[kMaxClipVertices] = {clip_vertex(0.2, 0.1, 0.5, 1), clip_vertex(0.5, -0.3, 1e-9, -2),
                                        clip_vertex(0.1, 0, -0.5, 0)};
  uint64_t created = 0;
  const int n = clip_polygon(planes, poly, 3, &created);
  ASSERT_GE(n, 3);
  for (int k = 0; k < n; ++k) {
    EXPECT_GT(poly[k].clip[3], 0) << "vertex " << k;
    for (int q = 0; q < 6; ++q) EXPECT_GE(plane_distance(poly[k], q), -1e-12);
  }
  FrontVertex a = clip_vertex(0.2, 0.1, 0.5, 1), b = clip_vertex(0.1, 0, 0, -1e-300);
  ASSERT_TRUE(clip_line(planes, a, b, &created));
  EXPECT_GT(b.clip[3], 0);
}

TEST(ClipPlanes, SharedEdgeIsClippedToTheSameVertices) {
  ClipPlanes planes;
  const FrontVertex p = clip_vertex(-2.7, 0.3, 0.1, 1), q = clip_vertex(0.4, -0.35, 0.2, 1.1);
  FrontVertex t1[kMaxClipVertices] = {p, q, clip_vertex(0.3, 0.6, 0, 1)};
  FrontVertex t2[kMaxClipVertices] = {q, p, clip_vertex(-0.9, -0.8, 0.3, 1.3)};
  uint64_t created = 0;
  const int n1 = clip_polygon(planes, t1, 3, &created), n2 = clip_polygon(planes, t2, 3, &created);
  // The vertex on x = -w created on edge p-q must be the same bits in both.
  auto on_edge = [](const FrontVertex* t, int n) {
    for (int k = 0; k < n; ++k)
      if (std::fabs(t[k].clip[0] + t[k].clip[3]) < 1e-12 && t[k].clip[1] < 0.2 && t[k].clip[1] > -0.35) return t[k].clip;
    return Vec4{};
  };
  const Vec4 a = on_edge(t1, n1), b = on_edge(t2, n2);
  EXPECT_NE(a, Vec4{});
  EXPECT_EQ(a, b);
}

TEST(ClipPlanes, NonFiniteVertexIsOutside) {
  ClipPlanes planes;
  EXPECT_NE(outcode(planes, clip_vertex(NAN, 0, 0, 1)), 0u);
  FrontVertex a = clip_vertex(0, 0, 0, 1), b = clip_vertex(INFINITY, 0, 0, 1);
  uint64_t created = 0;
  EXPECT_FALSE(clip_line(planes, a, b, &created));
}

}  // namespace
}  // namespace simdavid::testing
