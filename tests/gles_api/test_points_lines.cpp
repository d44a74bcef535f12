// Points and lines as the triangles T&L sends: the pixels they cover (the
// expected sets were rendered by Mesa 22.3 llvmpipe, our peer, on a 32x32
// surfaceless pbuffer with glOrthof(0, 32, 0, 32, -1, 1)), sprite
// coordinates, size attenuation and clamping, the point-size array, clipping,
// flat shading, and the error of smooth coverage against the exact area.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "gl_fixture.h"
#include "mesa_pixels.h"
#include "raster_ref.h"

namespace {

using raster_ref::Pixel;

class PrimitiveTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    mesa_pixels::use_case_window();
  }
  void draw(GLenum mode, const float* xy, GLsizei n) {
    glVertexPointer(2, GL_FLOAT, 0, xy);
    glDrawArrays(mode, 0, n);
  }
  std::set<Pixel> pixels() const { return raster_ref::covered(out(), out_count(), 32); }
};

TEST_F(PrimitiveTest, AliasedPointsAndLinesCoverTheSamePixelsAsLlvmpipe) {
  for (const mesa_pixels::CoverageCase& c : mesa_pixels::kCoverage) {
    ctx().pipeline->out_count = 0;
    glPointSize(c.size);
    glLineWidth(c.size);
    draw(c.mode, c.xy, c.vertices);
    EXPECT_EQ(pixels(), mesa_pixels::parse(c.pixels)) << mesa_pixels::describe(c);
  }
}

struct SpriteCase {
  float size, x, y;
  int x0, x1, y0, y1;  // inclusive pixel bounds Mesa covers
};
const SpriteCase kMesaSprites[] = {
    {4, 10.5000, 10.5000, 8, 11, 8, 11},
    {1.5, 10.5000, 10.5000, 10, 10, 10, 10},
    {2.5, 10.5000, 10.5000, 9, 11, 9, 11},
    {3, 10.0000, 10.0000, 8, 10, 8, 10},
    {3, 10.3000, 10.3000, 9, 11, 9, 11},
    {6.2, 20.1000, 7.7000, 17, 22, 5, 10},
};

TEST_F(PrimitiveTest, PointSpritesCoverLlvmpipesSquareAndRunSAndTAcrossIt) {
  glEnable(GL_POINT_SPRITE_OES);
  glTexEnvi(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, GL_TRUE);
  for (const SpriteCase& c : kMesaSprites) {
    ctx().pipeline->out_count = 0;
    glPointSize(c.size);
    const float xy[2] = {c.x, c.y};
    draw(GL_POINTS, xy, 1);
    std::set<Pixel> want;
    for (int y = c.y0; y <= c.y1; ++y)
      for (int x = c.x0; x <= c.x1; ++x) want.insert({x, y});
    ASSERT_EQ(pixels(), want) << "sprite size " << c.size << " at " << c.x << "," << c.y;
    // OES_point_sprite: s = 1/2 + (x_f + 1/2 - x_w) / size, t = 1/2 - (y_f + 1/2 - y_w) / size.
    for (uint32_t t = 0; t + 2 < out_count(); t += 3) {
      for (const Pixel& p : want) {
        double w[3];
        const double px = p.first + 0.5, py = p.second + 0.5;
        if (!raster_ref::weights(out() + t, px, py, w)) continue;
        double s = 0, tt = 0;
        for (int k = 0; k < 3; ++k) {
          s += w[k] * out()[t + k].tex[0][0];
          tt += w[k] * out()[t + k].tex[0][1];
        }
        EXPECT_NEAR(s, 0.5 + (px - c.x) / c.size, 1e-5);
        EXPECT_NEAR(tt, 0.5 - (py - c.y) / c.size, 1e-5);
      }
    }
  }
}

TEST_F(PrimitiveTest, CoordReplaceOffLeavesTheVertexTextureCoordinates) {
  glEnable(GL_POINT_SPRITE_OES);
  glMultiTexCoord4f(GL_TEXTURE0, 0.25f, 0.75f, 0, 1);
  glPointSize(4);
  const float xy[2] = {10.5f, 10.5f};
  draw(GL_POINTS, xy, 1);
  ASSERT_EQ(out_count(), 6u);
  // The texcoord stage only runs for an active unit; the records carry
  // whatever T&L left, so compare the corners with each other.
  for (uint32_t i = 1; i < out_count(); ++i) {
    EXPECT_EQ(out()[i].tex[0][0], out()[0].tex[0][0]);
    EXPECT_EQ(out()[i].tex[0][1], out()[0].tex[0][1]);
  }
}

TEST_F(PrimitiveTest, PointSizeAndParameterErrorsLeaveStateUnchanged) {
  glPointSize(3);
  glPointSize(0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glPointSize(-1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  GLfloat v[3] = {};
  glGetFloatv(GL_POINT_SIZE, v);
  EXPECT_EQ(v[0], 3.0f);
  glPointParameterf(GL_POINT_SIZE_MIN, -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -0.5f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2);  // a vector parameter
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glPointParameterf(GL_LINE_WIDTH, 2);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetFloatv(GL_POINT_SIZE_MIN, v);
  EXPECT_EQ(v[0], 0.0f);
  glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 0.0f);
  glLineWidth(0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glGetFloatv(GL_LINE_WIDTH, v);
  EXPECT_EQ(v[0], 1.0f);
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, v);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 255.0f);
  glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, v);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 255.0f);
}

TEST_F(PrimitiveTest, DistanceAttenuationDividesTheSizeBySqrtOfTheQuadratic) {
  // size * sqrt(1 / (a + b d + c d^2)) with d = |z_eye| = 0.5: (0, 0, 4) gives 8 / 1 = 8;
  // (1, 6, 0): 8 / 2 = 4.
  glPointSize(8);
  const float xyz[3] = {10.5f, 10.5f, 0.5f};
  glVertexPointer(3, GL_FLOAT, 0, xyz);
  glTranslatef(0, 0, -1);
  const GLfloat quadratic[3] = {0, 0, 4};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(pixels().size(), 64u);
  ctx().pipeline->out_count = 0;
  const GLfixed linear[3] = {1 << 16, 6 << 16, 0};
  glPointParameterxv(GL_POINT_DISTANCE_ATTENUATION, linear);
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(pixels().size(), 16u);
}

TEST_F(PrimitiveTest, DerivedSizeIsClampedToMinAndMaxThenToTheRange) {
  glPointSize(10);
  glPointParameterf(GL_POINT_SIZE_MAX, 3);
  const float xy[2] = {10.5f, 10.5f};
  draw(GL_POINTS, xy, 1);
  EXPECT_EQ(pixels().size(), 9u);
  ctx().pipeline->out_count = 0;
  glPointSize(0.25f);
  glPointParameterf(GL_POINT_SIZE_MAX, 100);
  glPointParameterf(GL_POINT_SIZE_MIN, 0.1f);
  draw(GL_POINTS, xy, 1);
  EXPECT_EQ(pixels().size(), 1u);  // the smallest point the implementation draws is 1 pixel
  ctx().pipeline->out_count = 0;
  glPointSize(1000);
  glPointParameterf(GL_POINT_SIZE_MAX, 1000);
  draw(GL_POINTS, xy, 1);
  ASSERT_EQ(out_count(), 6u);
  float xmin = 1e9f, xmax = -1e9f;
  for (uint32_t i = 0; i < out_count(); ++i) {
    xmin = std::fmin(xmin, out()[i].x);
    xmax = std::fmax(xmax, out()[i].x);
  }
  EXPECT_EQ(xmax - xmin, 255.0f);
}

TEST_F(PrimitiveTest, PointSizeArrayOfFloatAndFixedGivesEachPointItsSize) {
  const float xy[4] = {5.5f, 5.5f, 20.5f, 20.5f};
  const float sizes[2] = {1, 3};
  const GLfixed fixed_sizes[2] = {3 << 16, 5 << 16};
  glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
  glPointSizePointerOES(GL_FLOAT, 0, sizes);
  draw(GL_POINTS, xy, 2);
  std::set<Pixel> px = pixels();
  EXPECT_EQ(px.size(), 10u);
  EXPECT_TRUE(px.count({5, 5}));
  EXPECT_TRUE(px.count({19, 19}) && px.count({21, 21}));
  ctx().pipeline->out_count = 0;
  glPointSizePointerOES(GL_FIXED, 4, fixed_sizes);
  draw(GL_POINTS, xy, 2);
  EXPECT_EQ(pixels().size(), 34u);
  glPointSizePointerOES(GL_SHORT, 0, sizes);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glPointSizePointerOES(GL_FLOAT, -4, sizes);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  GLint type = 0;
  glGetIntegerv(GL_POINT_SIZE_ARRAY_TYPE_OES, &type);
  EXPECT_EQ(type, GL_FIXED);
  EXPECT_TRUE(glIsEnabled(GL_POINT_SIZE_ARRAY_OES));
}

TEST_F(PrimitiveTest, PointsAreClippedByTheirCentreOnly) {
  glPointSize(9);
  const float outside[2] = {-0.5f, 16.5f};  // centre left of the view volume
  draw(GL_POINTS, outside, 1);
  EXPECT_EQ(out_count(), 0u);
  const float inside[2] = {0.5f, 16.5f};  // centre inside: the whole square is sent
  draw(GL_POINTS, inside, 1);
  ASSERT_EQ(out_count(), 6u);
  float xmin = 1e9f;
  for (uint32_t i = 0; i < out_count(); ++i) xmin = std::fmin(xmin, out()[i].x);
  EXPECT_EQ(xmin, -4.0f);
}

TEST_F(PrimitiveTest, LineCrossingTheViewIsCutWithItsColourInterpolated) {
  const float xy[4] = {-18, 16.5f, 50, 16.5f};
  const float rgba[8] = {1, 0, 0, 1, 0, 0, 1, 1};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FLOAT, 0, rgba);
  draw(GL_LINES, xy, 2);
  std::set<Pixel> want;
  for (int x = 0; x < 32; ++x) want.insert({x, 16});
  std::set<Pixel> got = pixels();
  EXPECT_EQ(got, want);
  EXPECT_EQ(ctx().pipeline->stats.lines, 1u);
  // Colour at the centre of pixel 16: t = (16.5 + 18) / 68 from red to blue.
  for (uint32_t t = 0; t + 2 < out_count(); t += 3) {
    double w[3];
    if (!raster_ref::weights(out() + t, 16.5, 16.5, w)) continue;
    double blue = 0;
    for (int k = 0; k < 3; ++k) blue += w[k] * out()[t + k].color[2];
    EXPECT_NEAR(blue, 34.5 / 68.0, 1e-4);
  }
}

TEST_F(PrimitiveTest, FlatLinesTakeTheColourOfTheirSecondVertex) {
  const float xy[6] = {2.5f, 2.5f, 20.5f, 2.5f, 20.5f, 20.5f};
  const GLubyte rgba[12] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba);
  glShadeModel(GL_FLAT);
  glVertexPointer(2, GL_FLOAT, 0, xy);
  for (GLint first : {0, 1}) {  // the segments 0-1 (green) and 1-2 (blue) of the strip
    ctx().pipeline->out_count = 0;
    glDrawArrays(GL_LINE_STRIP, first, 2);
    ASSERT_GT(out_count(), 0u);
    for (uint32_t i = 0; i < out_count(); ++i) {
      EXPECT_EQ(out()[i].color[1], first == 0 ? 1.0f : 0.0f) << i;
      EXPECT_EQ(out()[i].color[2], first == 0 ? 0.0f : 1.0f) << i;
    }
  }
}

TEST_F(PrimitiveTest, LineLoopClosesAndStripsShareVertices) {
  const float xy[8] = {4.5f, 4.5f, 20.5f, 4.5f, 20.5f, 20.5f, 4.5f, 20.5f};
  draw(GL_LINE_LOOP, xy, 4);
  EXPECT_EQ(ctx().pipeline->stats.lines, 4u);
  EXPECT_EQ(ctx().pipeline->stats.vertices_transformed, 4u);
  draw(GL_LINE_STRIP, xy, 4);
  EXPECT_EQ(ctx().pipeline->stats.lines, 7u);
  draw(GL_LINES, xy, 3);  // the odd vertex is ignored
  EXPECT_EQ(ctx().pipeline->stats.lines, 8u);
}

// Exact coverage of pixel (x, y) by a shape, by 64 x 64 supersampling.
template <typename Inside>
double area_coverage(int x, int y, Inside inside) {
  int n = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) n += inside(x + (i + 0.5) / 64.0, y + (j + 0.5) / 64.0);
  return n / 4096.0;
}

struct ErrorStats {
  double max = 0, mean = 0;
};

template <typename Inside>
ErrorStats coverage_error(const ddi::Vertex* v, uint32_t n, Inside inside) {
  ErrorStats e;
  int counted = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double want = area_coverage(x, y, inside);
      const double got = raster_ref::alpha_at(v, n, x + 0.5, y + 0.5);
      if (want == 0 && got == 0) continue;
      const double err = std::fabs(got - want);
      e.max = std::fmax(e.max, err);
      e.mean += err;
      ++counted;
    }
  if (counted) e.mean /= counted;
  return e;
}

TEST_F(PrimitiveTest, SmoothPointAlphaIsTheDiscCoverageWithinTheMeasuredBound) {
  glEnable(GL_POINT_SMOOTH);
  for (float size : {1.0f, 2.5f, 6.0f, 11.3f}) {
    ctx().pipeline->out_count = 0;
    glPointSize(size);
    const float xy[2] = {16.3f, 15.8f};
    draw(GL_POINTS, xy, 1);
    const double r = size / 2;
    const ErrorStats e = coverage_error(out(), out_count(), [&](double x, double y) {
      return (x - 16.3) * (x - 16.3) + (y - 15.8) * (y - 15.8) <= r * r;
    });
    std::printf("smooth point size %.1f: coverage error max %.3f mean %.3f\n", size, e.max, e.mean);
    EXPECT_LT(e.max, 0.08) << size;
    EXPECT_LT(e.mean, 0.03) << size;
  }
}

TEST_F(PrimitiveTest, SmoothLineAlphaIsTheRectangleCoverageWithinTheMeasuredBound) {
  glEnable(GL_LINE_SMOOTH);
  for (float width : {1.0f, 3.0f}) {
    ctx().pipeline->out_count = 0;
    glLineWidth(width);
    const float xy[4] = {4.2f, 6.1f, 27.7f, 19.4f};
    draw(GL_LINES, xy, 2);
    const double dx = 27.7 - 4.2, dy = 19.4 - 6.1, len = std::sqrt(dx * dx + dy * dy);
    const ErrorStats e = coverage_error(out(), out_count(), [&](double x, double y) {
      const double along = ((x - 4.2) * dx + (y - 6.1) * dy) / len;
      const double across = (-(x - 4.2) * dy + (y - 6.1) * dx) / len;
      return along >= 0 && along <= len && std::fabs(across) <= width / 2;
    });
    std::printf("smooth line width %.1f: coverage error max %.3f mean %.3f\n", width, e.max, e.mean);
    EXPECT_LT(e.max, 0.25) << width;
    EXPECT_LT(e.mean, 0.03) << width;
  }
}

}  // namespace

namespace {

TEST_F(PrimitiveTest, LineBetweenHugeCoordinatesIsCutOntoTheViewEdges) {
  const float xy[4] = {-1e30f, 16.5f, 1e30f, 16.5f};
  draw(GL_LINES, xy, 2);
  std::set<Pixel> want;
  for (int x = 0; x < 32; ++x) want.insert({x, 16});
  EXPECT_EQ(pixels(), want);  // float interpolation alone puts both cut ends near x = 16
}

}  // namespace
