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
#include <sstream>
#include <string>

#include "gl_fixture.h"
#include "raster_ref.h"

namespace {

using raster_ref::Pixel;

class PrimitiveTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    glViewport(0, 0, 32, 32);
    glMatrixMode(GL_PROJECTION);
    glOrthof(0, 32, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnableClientState(GL_VERTEX_ARRAY);
  }
  void draw(GLenum mode, const float* xy, GLsizei n) {
    glVertexPointer(2, GL_FLOAT, 0, xy);
    glDrawArrays(mode, 0, n);
  }
  std::set<Pixel> pixels() const { return raster_ref::covered(out(), out_count(), 32); }
};

std::set<Pixel> parse(const char* s) {
  std::set<Pixel> out;
  std::istringstream in(s);
  std::string tok;
  while (in >> tok) {
    int x = 0, y = 0;
    std::sscanf(tok.c_str(), "%d,%d", &x, &y);
    out.insert({x, y});
  }
  return out;
}

struct CoverageCase {
  GLenum mode;
  float size;
  float xy[4];
  GLsizei vertices;
  const char* mesa_pixels;
};

const CoverageCase kMesaCoverage[] = {
    {GL_POINTS, 1, {10.f, 10.f}, 1, "10,10"},
    {GL_POINTS, 1, {10.25f, 10.75f}, 1, "10,10"},
    {GL_POINTS, 2, {10.5f, 10.5f}, 1, "10,10 10,11 11,10 11,11"},
    {GL_POINTS, 2, {10.f, 10.f}, 1, "9,9 9,10 10,9 10,10"},
    {GL_POINTS, 3, {10.f, 10.f}, 1, "9,9 9,10 9,11 10,9 10,10 10,11 11,9 11,10 11,11"},
    {GL_POINTS, 2.5, {10.5f, 10.5f}, 1, "10,10 10,11 11,10 11,11"},
    {GL_POINTS, 4, {10.7f, 10.2f}, 1, "9,8 9,9 9,10 9,11 10,8 10,9 10,10 10,11 11,8 11,9 11,10 11,11 12,8 12,9 12,10 12,11"},
    {GL_POINTS, 2, {10.4999f, 10.5f}, 1, "10,10 10,11 11,10 11,11"},
    {GL_POINTS, 1.5, {10.5f, 10.5f}, 1, "10,10"},
    {GL_POINTS, 5, {3.3f, 27.8f}, 1, "1,25 1,26 1,27 1,28 1,29 2,25 2,26 2,27 2,28 2,29 3,25 3,26 3,27 3,28 3,29 4,25 4,26 4,27 4,28 4,29 5,25 5,26 5,27 5,28 5,29"},
    {GL_LINES, 1, {5.5f, 10.5f, 15.5f, 10.5f}, 2, "5,10 6,10 7,10 8,10 9,10 10,10 11,10 12,10 13,10 14,10"},
    {GL_LINES, 1, {5.f, 10.f, 15.f, 10.f}, 2, "5,9 6,9 7,9 8,9 9,9 10,9 11,9 12,9 13,9 14,9"},
    {GL_LINES, 1, {5.5f, 5.5f, 15.5f, 15.5f}, 2, "5,5 6,6 7,7 8,8 9,9 10,10 11,11 12,12 13,13 14,14"},
    {GL_LINES, 1, {15.5f, 15.5f, 5.5f, 5.5f}, 2, "6,6 7,7 8,8 9,9 10,10 11,11 12,12 13,13 14,14 15,15"},
    {GL_LINES, 1, {5.f, 5.f, 15.f, 15.f}, 2, "5,5 6,6 7,7 8,8 9,9 10,10 11,11 12,12 13,13 14,14"},
    {GL_LINES, 3, {5.5f, 10.5f, 15.5f, 10.5f}, 2, "5,9 5,10 5,11 6,9 6,10 6,11 7,9 7,10 7,11 8,9 8,10 8,11 9,9 9,10 9,11 10,9 10,10 10,11 11,9 11,10 11,11 12,9 12,10 12,11 13,9 13,10 13,11 14,9 14,10 14,11"},
    {GL_LINES, 2, {5.5f, 10.5f, 15.5f, 10.5f}, 2, "5,9 5,10 6,9 6,10 7,9 7,10 8,9 8,10 9,9 9,10 10,9 10,10 11,9 11,10 12,9 12,10 13,9 13,10 14,9 14,10"},
    {GL_LINES, 1, {10.5f, 5.5f, 10.5f, 15.5f}, 2, "10,5 10,6 10,7 10,8 10,9 10,10 10,11 10,12 10,13 10,14"},
    {GL_LINES, 1, {10.5f, 15.5f, 10.5f, 5.5f}, 2, "10,6 10,7 10,8 10,9 10,10 10,11 10,12 10,13 10,14 10,15"},
    {GL_LINES, 1, {3.2f, 4.7f, 20.9f, 11.3f}, 2, "3,4 4,5 5,5 6,5 7,6 8,6 9,7 10,7 11,7 12,8 13,8 14,8 15,9 16,9 17,10 18,10 19,10 20,11"},
    {GL_LINES, 2.5, {3.2f, 4.7f, 20.9f, 11.3f}, 2, "3,3 3,4 3,5 4,4 4,5 4,6 5,4 5,5 5,6 6,4 6,5 6,6 7,5 7,6 7,7 8,5 8,6 8,7 9,6 9,7 9,8 10,6 10,7 10,8 11,6 11,7 11,8 12,7 12,8 12,9 13,7 13,8 13,9 14,7 14,8 14,9 15,8 15,9 15,10 16,8 16,9 16,10 17,9 17,10 17,11 18,9 18,10 18,11 19,9 19,10 19,11 20,10 20,11 20,12"},
    {GL_LINES, 1, {20.9f, 11.3f, 3.2f, 4.7f}, 2, "3,4 4,5 5,5 6,5 7,6 8,6 9,7 10,7 11,7 12,8 13,8 14,8 15,9 16,9 17,10 18,10 19,10 20,11"},
    {GL_LINES, 1, {7.3f, 2.1f, 12.6f, 25.4f}, 2, "7,2 7,3 7,4 8,5 8,6 8,7 8,8 8,9 9,10 9,11 9,12 9,13 10,14 10,15 10,16 10,17 11,18 11,19 11,20 11,21 11,22 12,23 12,24"},
    {GL_LINES, 3, {12.6f, 25.4f, 7.3f, 2.1f}, 2, "6,2 6,3 6,4 7,2 7,3 7,4 7,5 7,6 7,7 7,8 7,9 8,2 8,3 8,4 8,5 8,6 8,7 8,8 8,9 8,10 8,11 8,12 8,13 9,5 9,6 9,7 9,8 9,9 9,10 9,11 9,12 9,13 9,14 9,15 9,16 9,17 10,10 10,11 10,12 10,13 10,14 10,15 10,16 10,17 10,18 10,19 10,20 10,21 10,22 11,14 11,15 11,16 11,17 11,18 11,19 11,20 11,21 11,22 11,23 11,24 11,25 12,18 12,19 12,20 12,21 12,22 12,23 12,24 12,25 13,23 13,24 13,25"},
    {GL_LINES, 1, {5.5f, 20.5f, 15.5f, 10.5f}, 2, "5,20 6,19 7,18 8,17 9,16 10,15 11,14 12,13 13,12 14,11"},
    {GL_LINES, 1, {25.f, 3.f, 4.f, 28.f}, 2, "4,27 5,26 6,24 6,25 7,23 8,22 9,21 10,20 11,18 11,19 12,17 13,16 14,15 15,14 16,13 17,11 17,12 18,10 19,9 20,8 21,7 22,5 22,6 23,4 24,3"},
    {GL_LINES, 4, {2.25f, 16.75f, 29.5f, 15.f}, 2, "2,15 2,16 2,17 2,18 3,15 3,16 3,17 3,18 4,15 4,16 4,17 4,18 5,15 5,16 5,17 5,18 6,14 6,15 6,16 6,17 7,14 7,15 7,16 7,17 8,14 8,15 8,16 8,17 9,14 9,15 9,16 9,17 10,14 10,15 10,16 10,17 11,14 11,15 11,16 11,17 12,14 12,15 12,16 12,17 13,14 13,15 13,16 13,17 14,14 14,15 14,16 14,17 15,14 15,15 15,16 15,17 16,14 16,15 16,16 16,17 17,14 17,15 17,16 17,17 18,14 18,15 18,16 18,17 19,14 19,15 19,16 19,17 20,14 20,15 20,16 20,17 21,14 21,15 21,16 21,17 22,13 22,14 22,15 22,16 23,13 23,14 23,15 23,16 24,13 24,14 24,15 24,16 25,13 25,14 25,15 25,16 26,13 26,14 26,15 26,16 27,13 27,14 27,15 27,16 28,13 28,14 28,15 28,16"},
};

TEST_F(PrimitiveTest, AliasedPointsAndLinesCoverTheSamePixelsAsLlvmpipe) {
  for (const CoverageCase& c : kMesaCoverage) {
    ctx().pipeline->out_count = 0;
    glPointSize(c.size);
    glLineWidth(c.size);
    draw(c.mode, c.xy, c.vertices);
    EXPECT_EQ(pixels(), parse(c.mesa_pixels))
        << (c.mode == GL_POINTS ? "point" : "line") << " size " << c.size << " at " << c.xy[0] << "," << c.xy[1]
        << (c.mode == GL_LINES ? " to " + std::to_string(c.xy[2]) + "," + std::to_string(c.xy[3]) : "");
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
