// Clipping and the T&L guards: w near 0 across the near plane, vertices at
// and behind the eye, huge coordinates, and non-finite input.
#include <cmath>
#include <limits>
#include <vector>

#include "gl_fixture.h"
#include "gles_api/clip.h"

namespace {

class ClipTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    glMatrixMode(GL_PROJECTION);
    glFrustumf(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glEnableClientState(GL_VERTEX_ARRAY);
  }
  void draw(const float* xyz, GLsizei n, GLenum mode = GL_TRIANGLES) {
    glVertexPointer(3, GL_FLOAT, 0, xyz);
    glDrawArrays(mode, 0, n);
  }
  // Every emitted vertex finite and inside the 64x64 viewport and depth range.
  void expect_inside() {
    ASSERT_EQ(out_count() % 3, 0u);
    for (uint32_t i = 0; i < out_count(); ++i) {
      const ddi::Vertex& v = out()[i];
      for (float f : {v.x, v.y, v.z, v.inv_w}) ASSERT_TRUE(std::isfinite(f)) << "vertex " << i;
      EXPECT_GE(v.x, -1e-3f);
      EXPECT_LE(v.x, 64 + 1e-3f);
      EXPECT_GE(v.y, -1e-3f);
      EXPECT_LE(v.y, 64 + 1e-3f);
      EXPECT_GE(v.z, -1e-6f);
      EXPECT_LE(v.z, 1 + 1e-6f);
      EXPECT_GT(v.inv_w, 0.0f);
    }
  }
};

TEST_F(ClipTest, TriangleCrossingNearPlaneWithWNearZeroGivesFiniteInsideVertices) {
  // One vertex almost in the eye plane (w = 1e-7), two well inside.
  const float tri[] = {0.3f, 0.2f, -1e-7f, -1, -1, -5, 1, -1, -5};
  draw(tri, 3);
  EXPECT_GE(out_count(), 3u);  // the part beyond the near plane survives
  expect_inside();
  EXPECT_EQ(ctx().pipeline->stats.triangles_clipped, 1u);
}

TEST_F(ClipTest, VertexAtAndBehindTheEyeIsClippedNotDivided) {
  const float at_eye[] = {0, 0, 0, -1, -1, -5, 1, -1, -5};
  draw(at_eye, 3);
  const float behind[] = {0.5f, 0.5f, 3, -1, -1, -5, 1, -1, -5};
  draw(behind, 3);
  EXPECT_GE(out_count(), 6u);
  expect_inside();
}

TEST_F(ClipTest, HugeCoordinatesStayFinite) {
  const float tri[] = {-1e30f, -1e30f, -5, 1e30f, -1e30f, -5, 0, 1e30f, -5};
  draw(tri, 3);
  expect_inside();
}

TEST_F(ClipTest, TriangleEntirelyOutsideOnePlaneIsRejectedWithoutClipping) {
  const float tri[] = {5, 0, -2, 6, 0, -2, 5, 1, -2};  // x > w for all three
  draw(tri, 3);
  EXPECT_EQ(out_count(), 0u);
  EXPECT_EQ(ctx().pipeline->stats.triangles_clipped, 0u);
  EXPECT_EQ(ctx().pipeline->stats.triangles_rejected, 1u);
}

TEST_F(ClipTest, NonFiniteVertexDropsOnlyItsTriangles) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float good[] = {-0.5f, -0.5f, -3, 0.5f, -0.5f, -3, 0, 0.5f, -3};
  draw(good, 3);
  ASSERT_EQ(out_count(), 3u);
  ddi::Vertex ref[3];
  for (int i = 0; i < 3; ++i) ref[i] = out()[i];
  ctx().pipeline->out_count = 0;

  // NaN triangle, good triangle, Inf triangle: only the middle one is drawn,
  // exactly as when it is drawn alone.
  float mixed[27];
  const float bad_nan[] = {nan, 0, -3, 0.5f, -0.5f, -3, 0, 0.5f, -3};
  const float bad_inf[] = {-0.5f, -0.5f, -3, 0.5f, inf, -3, 0, 0.5f, -3};
  for (int i = 0; i < 9; ++i) {
    mixed[i] = bad_nan[i];
    mixed[9 + i] = good[i];
    mixed[18 + i] = bad_inf[i];
  }
  draw(mixed, 9);
  ASSERT_EQ(out_count(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out()[i].x, ref[i].x);
    EXPECT_EQ(out()[i].y, ref[i].y);
    EXPECT_EQ(out()[i].z, ref[i].z);
  }
  EXPECT_EQ(ctx().pipeline->stats.triangles_rejected, 2u);
}

TEST_F(ClipTest, NonFiniteVertexInStripDropsTheTrianglesSharingIt) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Strip of 5 vertices = 3 triangles; vertex 4 is NaN, used only by the last.
  const float strip[] = {-0.5f, -0.5f, -3, 0.5f, -0.5f, -3, -0.5f, 0, -3, 0.5f, 0, -3, nan, 0.5f, -3};
  draw(strip, 5, GL_TRIANGLE_STRIP);
  EXPECT_EQ(out_count(), 6u);
  expect_inside();
}

TEST(ClipPolygon, ClippedEdgeIsIdenticalFromBothDirections) {
  // Two triangles sharing an edge that crosses x = w: the new vertex on the
  // shared edge must be bit-identical in both (no cracks).
  gles::ClipVertex a{{2, 0, 0, 1}, {}}, b{{0, 1, 0, 1}, {}}, c{{0, -1, 0, 1}, {}}, d{{-1, 3, 0, 1}, {}};
  gles::ClipVertex t1[3] = {a, b, c}, t2[3] = {b, a, d};
  gles::ClipVertex o1[gles::kClipMaxVertices], o2[gles::kClipMaxVertices];
  const uint32_t n1 = gles::clip_polygon(t1, 3, 1u << 1, {}, 0, o1);
  const uint32_t n2 = gles::clip_polygon(t2, 3, 1u << 1, {}, 0, o2);
  ASSERT_GT(n1, 0u);
  ASSERT_GT(n2, 0u);
  // The point on edge a-b where x = w.
  bool found1 = false, found2 = false;
  float p1[4] = {}, p2[4] = {};
  for (uint32_t i = 0; i < n1; ++i)
    if (o1[i].clip[1] > 0 && o1[i].clip[0] == o1[i].clip[3] && o1[i].clip[0] > 0) {
      found1 = true;
      for (int k = 0; k < 4; ++k) p1[k] = o1[i].clip[k];
    }
  for (uint32_t i = 0; i < n2; ++i)
    if (o2[i].clip[1] > 0 && o2[i].clip[1] < 1 && o2[i].clip[0] > 0.5f) {
      found2 = true;
      for (int k = 0; k < 4; ++k) p2[k] = o2[i].clip[k];
    }
  ASSERT_TRUE(found1);
  ASSERT_TRUE(found2);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(p1[k], p2[k]);
}

// Clip coordinates from seeded random streams whose matrices are nearly of
// rank one, so every vertex lies close to one line through the clip-space
// origin and the visible part of an edge is tiny beside its length. The
// expected values are exact: the same clipping in rational arithmetic
// (Python fractions) on these float inputs.
struct NdcPoint {
  double x, y;
};

void expect_ndc(const float clip[4], NdcPoint want, const char* what) {
  EXPECT_EQ(gles::clip_code(clip, {}), 0u) << what << ": inside every plane";
  EXPECT_NEAR(clip[0] / clip[3], want.x, 1e-5) << what;
  EXPECT_NEAR(clip[1] / clip[3], want.y, 1e-5) << what;
}

// EMDAVID_RANDOM_SEED=3, call 76256: cut in float, this segment's ends
// landed at NDC x = 8 (the end cut at y = w carried an error in x larger
// than its w of 1e24). Exactly, it misses the view volume.
TEST(ClipSegment, SegmentPassingTheClipOriginOutsideTheVolumeIsRejectedAsInExactArithmetic) {
  const float a[4] = {-8.82870402e+31f, 5.50658051e+32f, 6.51006457e+31f, -1.32350805e+31f};
  const float b[4] = {3.64919771e+32f, -2.27605319e+33f, -2.6908267e+32f, 5.47050007e+31f};
  const uint32_t planes = gles::clip_code(a, {}) | gles::clip_code(b, {});
  gles::SegmentCut cut;
  EXPECT_FALSE(gles::clip_segment(a, b, planes, {}, &cut));
}

// The same stream shape with a visible part: the end behind the eye is cut
// at z = -w, where float put it at window y = -5e12.
TEST(ClipSegment, CutEndNearTheClipOriginIsWhereExactArithmeticPutsIt) {
  const float a[4] = {-6.0236995e+12f, 1.09587884e+13f, -1.79174459e+13f, -1.9889205e+13f};
  const float b[4] = {1.52645678e+12f, -2.77705051e+12f, 4.54043317e+12f, 5.04009484e+12f};
  ASSERT_EQ(gles::clip_code(b, {}), 0u);
  gles::SegmentCut cut;
  ASSERT_TRUE(gles::clip_segment(a, b, gles::clip_code(a, {}), {}, &cut));
  EXPECT_EQ(cut.plane[0], 4u);
  EXPECT_EQ(cut.plane[1], gles::kClipAllPlanes) << "the inside end stays";
  float end[4];
  gles::segment_end(a, b, cut, 0, end);
  EXPECT_EQ(end[2], -end[3]) << "on the plane that cut it";
  expect_ndc(end, {-0.15202333901458515, -0.02813104675781482}, "cut end");
}

// Polygons: seeds 12 and 15 at 200,000 calls. A vertex cut at one plane
// missed the planes clipped before it (NDC x = -1.3e7 after the w plane;
// x = -w and x = w at once with w < 0): each must come out inside them all.
TEST(ClipPolygon, VerticesCutNearTheClipOriginStayInsideEveryPlaneAndAreExact) {
  struct Case {
    float v[3][4];
    std::vector<NdcPoint> want;  // the exact polygon, in order
  };
  const Case cases[] = {
      {{{-1.78478816e+38f, -253693.453f, 67929.5312f, -1.91001991e+34f},
        {1.31031526e+38f, 186263.609f, -49867.8789f, 1.40225516e+34f},
        {3.12150543e+38f, 443675.781f, -118781.109f, 3.3405292e+34f}},
       {{-1, 1.3347434104624164e-26}, {1, 1.3344580458350472e-26}, {1, 0.6387105619355896}, {-1, 0.6387105619355896}}},
      {{{1.20389491e+09f, -5.26928384e+09f, -1.42378982e+09f, 1.77982336e+09f},
        {1.6816631e+09f, -7.36041011e+09f, -1.98882368e+09f, 2.48614963e+09f},
        {-308640832.0f, 1.35087872e+09f, 365014944.0f, -456290720.0f}},
       {{-1, -1}, {-1, 0.6300162219240714}, {-0.23895908091342302, -1}}},
  };
  for (const Case& c : cases) {
    gles::ClipVertex in[3] = {};
    uint32_t planes = 0;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 4; ++k) in[i].clip[k] = c.v[i][k];
      planes |= gles::clip_code(in[i].clip, {});
    }
    gles::ClipVertex out[gles::kClipMaxVertices];
    const uint32_t n = gles::clip_polygon(in, 3, planes, {}, 0, out);
    // Clipping may leave repeated points (a vertex cut by two planes at once).
    std::vector<const float*> distinct;
    for (uint32_t i = 0; i < n; ++i) {
      const float* p = out[i].clip;
      const float* q = distinct.empty() ? out[n - 1].clip : distinct.back();
      if (std::fabs(p[0] / p[3] - q[0] / q[3]) > 1e-6f || std::fabs(p[1] / p[3] - q[1] / q[3]) > 1e-6f)
        distinct.push_back(p);
    }
    ASSERT_EQ(distinct.size(), c.want.size());
    // The same cycle, starting anywhere.
    size_t first = 0;
    while (first < distinct.size() && std::fabs(distinct[first][0] / distinct[first][3] - c.want[0].x) +
                                              std::fabs(distinct[first][1] / distinct[first][3] - c.want[0].y) >
                                          1e-5)
      ++first;
    ASSERT_LT(first, distinct.size()) << "the first exact vertex is there";
    for (size_t i = 0; i < c.want.size(); ++i)
      expect_ndc(distinct[(first + i) % distinct.size()], c.want[i], "polygon vertex");
  }
}

TEST(ClipCode, FlagsNonFiniteAndEachPlane) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float v_nan[4] = {0, nan, 0, 1};
  EXPECT_EQ(gles::clip_code(v_nan, {}), gles::kClipNonFinite);
  const float inside[4] = {0, 0, 0, 1};
  EXPECT_EQ(gles::clip_code(inside, {}), 0u);
  const float right[4] = {2, 0, 0, 1};
  EXPECT_EQ(gles::clip_code(right, {}), 1u << 1);
  const float tiny_w[4] = {0, 0, 0, 1e-9f};
  EXPECT_EQ(gles::clip_code(tiny_w, {}), 1u << 6);
}

}  // namespace

namespace {

// Face culling happens before packing: culled triangles never reach the
// driver's batch, and which side is culled follows glCullFace/glFrontFace.
class CullTest : public ClipTest {
 protected:
  // Draws one counter-clockwise and one clockwise triangle (as seen on
  // screen) and returns how many were not culled. (A state change flushes
  // the batch, so survivors are counted through the culled counter.)
  uint32_t draw_pair() {
    const float tris[] = {-0.5f, -0.5f, -2, 0.5f, -0.5f, -2, 0, 0.5f, -2,
                          -0.5f, -0.5f, -2, 0, 0.5f, -2, 0.5f, -0.5f, -2};
    const uint64_t culled = ctx().pipeline->stats.triangles_culled;
    draw(tris, 6);
    return 2u - static_cast<uint32_t>(ctx().pipeline->stats.triangles_culled - culled);
  }
};

TEST_F(CullTest, BackFacesAreCulledBeforeTheyReachTheDriver) {
  glEnable(GL_CULL_FACE);
  EXPECT_EQ(draw_pair(), 1u);
  // The survivor is the counter-clockwise one: its signed area is positive.
  const ddi::Vertex* v = out() + out_count() - 3;
  const float area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
  EXPECT_GT(area, 0.0f);
  EXPECT_EQ(ctx().pipeline->stats.triangles_culled, 1u);
}

TEST_F(CullTest, FrontFaceAndCullFaceChooseTheCulledSide) {
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CW);
  const float cw_first = static_cast<float>(draw_pair());
  const ddi::Vertex* v = out() + out_count() - 3;
  const float area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
  EXPECT_EQ(cw_first, 1.0f);
  EXPECT_LT(area, 0.0f);  // with CW front faces the clockwise one survives
  glCullFace(GL_FRONT_AND_BACK);
  EXPECT_EQ(draw_pair(), 0u);
  glDisable(GL_CULL_FACE);
  EXPECT_EQ(draw_pair(), 2u);
}

}  // namespace
