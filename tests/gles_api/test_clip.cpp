// Clipping and the T&L guards: w near 0 across the near plane, vertices at
// and behind the eye, huge coordinates, and non-finite input.
#include <cmath>
#include <limits>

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
