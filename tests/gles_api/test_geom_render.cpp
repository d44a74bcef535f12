// Points, lines and draw-texture rectangles through the real driver and the
// rasterizer model, read back with glReadPixels: the device draws exactly
// the pixels Mesa 22.3 llvmpipe drew for the same calls (white on black,
// 32 x 32 window region, glOrthof(0, 32, 0, 32, -1, 1)).
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <set>
#include <vector>

#include "array_types.h"
#include "mesa_pixels.h"
#include "tex_fixture.h"
#include "tnl.h"

namespace {

using raster_ref::Pixel;

class GeomRenderTest : public TexTest {
 protected:
  void SetUp() override {
    TexTest::SetUp();
    mesa_pixels::use_case_window();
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

TEST_F(GeomRenderTest, DevicePixelsOfPointsAndLinesAreLlvmpipes) {
  for (const mesa_pixels::CoverageCase& c : mesa_pixels::kCoverage) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(c.size);
    glLineWidth(c.size);
    glVertexPointer(2, GL_FLOAT, 0, c.xy);
    glDrawArrays(c.mode, 0, c.vertices);
    EXPECT_EQ(lit(), mesa_pixels::parse(c.pixels)) << mesa_pixels::describe(c);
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

namespace {

// OES_byte_coordinates and the other texture-coordinate types: what T&L
// hands the driver for an active unit (a complete texture is needed, hence
// the device).
TEST_F(GeomRenderTest, TexCoordArraysOfEveryTypeAndSizeDecodeToSTRQ) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLubyte white[4] = {255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  const float xy[6] = {2, 2, 20, 2, 2, 20};
  glVertexPointer(2, GL_FLOAT, 0, xy);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  const array_types::Copies v({3, -2, 5, 2, 3, -2, 5, 2, 3, -2, 5, 2});
  for (int t = 0; t < 4; ++t)
    for (GLint size = 2; size <= 4; ++size) {
      glFinish();  // empties the output batch
      glTexCoordPointer(size, array_types::kTypes[t], 4 * array_types::kBytes[t], v.data(t));
      glDrawArrays(GL_TRIANGLES, 0, 3);
      ASSERT_EQ(out_count(), 3u);
      const float* c = out()[1].tex[0];
      EXPECT_EQ(c[0], 3.0f) << array_types::kTypes[t] << " size " << size;
      EXPECT_EQ(c[1], -2.0f);
      EXPECT_EQ(c[2], size >= 3 ? 5.0f : 0.0f);
      EXPECT_EQ(c[3], size == 4 ? 2.0f : 1.0f);
    }
}

}  // namespace
