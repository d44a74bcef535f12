// Points, lines and draw-texture rectangles through the real driver and the
// rasterizer model, read back with glReadPixels: the device draws exactly
// the pixels Mesa 22.3 llvmpipe drew for the same calls (white on black,
// 32 x 32 window region, glOrthof(0, 32, 0, 32, -1, 1)).
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tex_fixture.h"
#include "tnl.h"

namespace {

using Pixel = std::pair<int, int>;

class GeomRenderTest : public TexTest {
 protected:
  void SetUp() override {
    TexTest::SetUp();
    glViewport(0, 0, 32, 32);
    glMatrixMode(GL_PROJECTION);
    glOrthof(0, 32, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnableClientState(GL_VERTEX_ARRAY);
  }
  const ddi::Vertex* out() const { return ctx_->pipeline->out; }
  uint32_t out_count() const { return ctx_->pipeline->out_count; }
  // Pixels of the 32 x 32 region whose red is not 0.
  std::set<Pixel> lit() {
    std::vector<GLubyte> px(32 * 32 * 4);
    glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    std::set<Pixel> out;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        if (px[(y * 32 + x) * 4]) out.insert({x, y});
    return out;
  }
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

TEST_F(GeomRenderTest, DevicePixelsOfPointsAndLinesAreLlvmpipes) {
  for (const CoverageCase& c : kMesaCoverage) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(c.size);
    glLineWidth(c.size);
    glVertexPointer(2, GL_FLOAT, 0, c.xy);
    glDrawArrays(c.mode, 0, c.vertices);
    EXPECT_EQ(lit(), parse(c.mesa_pixels))
        << (c.mode == GL_POINTS ? "point" : "line") << " size " << c.size << " at " << c.xy[0] << "," << c.xy[1];
  }
}

}  // namespace

namespace {

// ---- OES_draw_texture

TEST_F(GeomRenderTest, DrawTextureSendsAWindowRectangleTexturedThroughTheCropRect) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const std::vector<GLubyte> texels(4 * 4 * 4, 255);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  const GLint crop[4] = {1, 1, 2, 3};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
  glEnable(GL_TEXTURE_2D);
  glColor4f(0.5f, 1, 1, 1);
  glDepthRangef(0.25f, 0.75f);
  glDrawTexiOES(4, 6, 0, 8, 10);
  ASSERT_EQ(out_count(), 6u);
  for (uint32_t i = 0; i < out_count(); ++i) {
    const ddi::Vertex& v = out()[i];
    const bool right = v.x == 12.0f, top = v.y == 16.0f;
    EXPECT_TRUE(right || v.x == 4.0f);
    EXPECT_TRUE(top || v.y == 6.0f);
    EXPECT_EQ(v.tex[0][0], right ? 0.75f : 0.25f);
    EXPECT_EQ(v.tex[0][1], top ? 1.0f : 0.25f);
    EXPECT_EQ(v.z, 0.25f);
    EXPECT_EQ(v.color[0], 0.5f);
  }
  std::set<Pixel> rect;
  for (int y = 6; y < 16; ++y)
    for (int x = 4; x < 12; ++x) rect.insert({x, y});
  EXPECT_EQ(lit(), rect);
  const GLfixed fx[5] = {4 << 16, 6 << 16, 2 << 16, 8 << 16, 10 << 16};
  glDrawTexxvOES(fx);  // z beyond 1 is the far end of the depth range
  ASSERT_EQ(out_count(), 6u);
  EXPECT_EQ(out()[0].z, 0.75f);
  glDrawTexfOES(0, 0, 0, 0, 4);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glDrawTexsOES(0, 0, 0, 4, -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
}

}  // namespace
