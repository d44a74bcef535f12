// The whole stack from EGL down to the emulated board: configs, surfaces,
// a red triangle on blue read back with glReadPixels, the frame statistics
// extension, and the failure of an unopenable back end.
#include <EGL/egl.h>
#include <EGL/eglext_emdavid.h>
#include <GLES/gl.h>
#include <gtest/gtest.h>

#include "hw_regs/emdavid_regs.h"

#include <cstdlib>
#include <vector>

namespace {

class EglTest : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("EMDAVID_BACKEND");
    dpy_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    ASSERT_NE(dpy_, EGL_NO_DISPLAY);
    ASSERT_TRUE(eglInitialize(dpy_, nullptr, nullptr));
  }
  void TearDown() override { eglTerminate(dpy_); }

  EGLConfig choose(EGLint red, EGLint depth) {
    const EGLint attribs[] = {EGL_RED_SIZE, red, EGL_DEPTH_SIZE, depth, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    EXPECT_TRUE(eglChooseConfig(dpy_, attribs, &cfg, 1, &n));
    EXPECT_EQ(n, 1);
    return cfg;
  }
  EGLint attrib(EGLConfig cfg, EGLint a) {
    EGLint v = -1;
    EXPECT_TRUE(eglGetConfigAttrib(dpy_, cfg, a, &v));
    return v;
  }
  // A current 64x64 pbuffer + ES 1 context on cfg.
  void make_current(EGLConfig cfg, EGLint w = 64, EGLint h = 64) {
    const EGLint sattr[] = {EGL_WIDTH, w, EGL_HEIGHT, h, EGL_NONE};
    surf_ = eglCreatePbufferSurface(dpy_, cfg, sattr);
    ASSERT_NE(surf_, EGL_NO_SURFACE);
    const EGLint cattr[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    ctx_ = eglCreateContext(dpy_, cfg, EGL_NO_CONTEXT, cattr);
    ASSERT_NE(ctx_, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglMakeCurrent(dpy_, surf_, surf_, ctx_));
  }

  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLSurface surf_ = EGL_NO_SURFACE;
  EGLContext ctx_ = EGL_NO_CONTEXT;
};

TEST_F(EglTest, OffersRgba8888WithDepthStencilAndRgb565WithAndWithoutDepth) {
  EGLConfig rgba = choose(8, 24);
  EXPECT_EQ(attrib(rgba, EGL_ALPHA_SIZE), 8);
  EXPECT_EQ(attrib(rgba, EGL_STENCIL_SIZE), 8);
  EXPECT_EQ(attrib(rgba, EGL_SURFACE_TYPE) & EGL_PBUFFER_BIT, EGL_PBUFFER_BIT);
  EXPECT_EQ(attrib(rgba, EGL_RENDERABLE_TYPE) & EGL_OPENGL_ES_BIT, EGL_OPENGL_ES_BIT);
  const EGLint want565[] = {EGL_RED_SIZE, 5, EGL_GREEN_SIZE, 6, EGL_BLUE_SIZE, 5, EGL_BUFFER_SIZE, 16,
                            EGL_ALPHA_SIZE, 0, EGL_NONE};
  EGLConfig cfgs[8];
  EGLint n = 0;
  ASSERT_TRUE(eglChooseConfig(dpy_, want565, cfgs, 8, &n));
  bool with_depth = false, without_depth = false;
  for (EGLint i = 0; i < n; ++i) {
    if (attrib(cfgs[i], EGL_RED_SIZE) != 5) continue;
    (attrib(cfgs[i], EGL_DEPTH_SIZE) ? with_depth : without_depth) = true;
  }
  EXPECT_TRUE(with_depth);
  EXPECT_TRUE(without_depth);
  EGLint total = 0;
  ASSERT_TRUE(eglGetConfigs(dpy_, nullptr, 0, &total));
  EXPECT_EQ(total, 4);
}

TEST_F(EglTest, ReadPixelsPadsOddRowsToPackAlignmentEight) {
  make_current(choose(8, 24));
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  // 3 pixels = 12 bytes per row, padded to 16: the padding keeps its bytes.
  std::vector<uint8_t> px(16 * 2, 0xEE);
  glReadPixels(0, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int row = 0; row < 2; ++row) {
    for (int x = 0; x < 3; ++x) {
      const uint8_t* p = &px[row * 16 + x * 4];
      EXPECT_EQ(p[0], 0);
      EXPECT_EQ(p[1], 255) << "row " << row << " pixel " << x;
      EXPECT_EQ(p[3], 255);
    }
    for (int b = 12; b < 16; ++b) EXPECT_EQ(px[row * 16 + b], 0xEE) << "padding byte " << b << " of row " << row;
  }
}

TEST_F(EglTest, UnknownConfigAttributeIsBadAttribute) {
  const EGLint bad[] = {0x7777, 1, EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  EXPECT_FALSE(eglChooseConfig(dpy_, bad, &cfg, 1, &n));
  EXPECT_EQ(eglGetError(), EGL_BAD_ATTRIBUTE);
}

TEST_F(EglTest, PbufferOfZeroIsLegalAndOversizeIsBadAllocUnlessLargestIsAsked) {
  EGLConfig cfg = choose(8, 24);
  const EGLint zero[] = {EGL_WIDTH, 0, EGL_HEIGHT, 16, EGL_NONE};
  EGLSurface empty = eglCreatePbufferSurface(dpy_, cfg, zero);
  ASSERT_NE(empty, EGL_NO_SURFACE);  // EGL allows 0 x 0 (Mesa too); nothing is drawn into it
  EGLint w = -1;
  EXPECT_TRUE(eglQuerySurface(dpy_, empty, EGL_WIDTH, &w));
  EXPECT_EQ(w, 0);
  const EGLint negative[] = {EGL_WIDTH, -1, EGL_HEIGHT, 16, EGL_NONE};
  EXPECT_EQ(eglCreatePbufferSurface(dpy_, cfg, negative), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  const EGLint big[] = {EGL_WIDTH, 4096, EGL_HEIGHT, 16, EGL_NONE};
  EXPECT_EQ(eglCreatePbufferSurface(dpy_, cfg, big), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);
  const EGLint largest[] = {EGL_WIDTH, 4096, EGL_HEIGHT, 16, EGL_LARGEST_PBUFFER, EGL_TRUE, EGL_NONE};
  EGLSurface clamped = eglCreatePbufferSurface(dpy_, cfg, largest);
  ASSERT_NE(clamped, EGL_NO_SURFACE);
  EXPECT_TRUE(eglQuerySurface(dpy_, clamped, EGL_WIDTH, &w));
  EXPECT_EQ(w, static_cast<EGLint>(hw::emdavid::kMaxTargetSide));
}

TEST_F(EglTest, RedTriangleOnBlueReadsBackAtHandComputedPixels) {
  make_current(choose(8, 24));
  glViewport(0, 0, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(0, 64, 0, 64, -1, 1);  // object units = window pixels
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // Right triangle with legs on x = 8 and y = 8; hypotenuse x + 2y = 72.
  const float tri[] = {8, 8, 0, 56, 8, 0, 8, 32, 0};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, tri);
  glColor4f(1, 0, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<uint8_t> px(64 * 64 * 4);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  auto red = [&](int x, int y) {
    const uint8_t* p = &px[(y * 64 + x) * 4];
    if (p[0] == 255 && p[1] == 0 && p[2] == 0) return true;
    EXPECT_TRUE(p[0] == 0 && p[1] == 0 && p[2] == 255) << "pixel (" << x << ", " << y << ") is neither colour";
    return false;
  };
  // Pixel centres (x + .5, y + .5): inside iff x > 8, y > 8, x + 2y < 72.
  EXPECT_TRUE(red(9, 9));
  EXPECT_TRUE(red(50, 9));
  EXPECT_TRUE(red(9, 30));
  EXPECT_TRUE(red(30, 19));   // 30.5 + 2 * 19.5 = 69.5
  EXPECT_FALSE(red(33, 19));  // 33.5 + 39 = 72.5
  EXPECT_FALSE(red(9, 40));   // above: row 0 is the bottom
  EXPECT_FALSE(red(7, 20));
  EXPECT_FALSE(red(20, 7));
  EXPECT_FALSE(red(60, 60));
  // And the whole image agrees with the edge functions.
  int mismatches = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const bool inside = cx > 8 && cy > 8 && cx + 2 * cy < 72;
      mismatches += red(x, y) != inside;
    }
  EXPECT_EQ(mismatches, 0);
}

// A 2x2 texture of four colours on a quad that fills the viewport: each
// quadrant of the image must be one texel (NEAREST, REPLACE), so the upload
// layout, the texture coordinates and the texture matrix all arrive intact.
class TexturedQuadTest : public EglTest {
 protected:
  void SetUp() override {
    EglTest::SetUp();
    make_current(choose(8, 24));
    glMatrixMode(GL_PROJECTION);
    glOrthof(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(1, &tex_);
    glBindTexture(GL_TEXTURE_2D, tex_);
    // Rows bottom-up: (0,0) red, (1,0) green, (0,1) blue, (1,1) white.
    const uint8_t texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  // RGB of pixel (x, y) after drawing the quad.
  std::vector<uint8_t> draw_and_read() {
    static const float quad[] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const float uv[] = {0, 0, 1, 0, 1, 1, 0, 1};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0.5f, 0.5f, 0.5f, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    std::vector<uint8_t> px(64 * 64 * 4);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
  }
  static uint32_t rgb(const std::vector<uint8_t>& px, int x, int y) {
    const uint8_t* p = &px[(y * 64 + x) * 4];
    return p[0] << 16 | p[1] << 8 | p[2];
  }
  GLuint tex_ = 0;
};

TEST_F(TexturedQuadTest, EachQuadrantShowsItsTexel) {
  const auto px = draw_and_read();
  EXPECT_EQ(rgb(px, 16, 16), 0xFF0000u);
  EXPECT_EQ(rgb(px, 48, 16), 0x00FF00u);
  EXPECT_EQ(rgb(px, 16, 48), 0x0000FFu);
  EXPECT_EQ(rgb(px, 48, 48), 0xFFFFFFu);
}

TEST_F(TexturedQuadTest, TextureMatrixMirrorsTheImage) {
  glMatrixMode(GL_TEXTURE);
  glTranslatef(1, 0, 0);
  glScalef(-1, 1, 1);  // s -> 1 - s
  glMatrixMode(GL_MODELVIEW);
  const auto px = draw_and_read();
  EXPECT_EQ(rgb(px, 16, 16), 0x00FF00u);
  EXPECT_EQ(rgb(px, 48, 16), 0xFF0000u);
}

TEST_F(TexturedQuadTest, IncompleteMipChainDisablesTheUnit) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);  // only level 0 exists
  const auto px = draw_and_read();
  EXPECT_EQ(rgb(px, 16, 16), 0x808080u);  // the primary colour, as if texturing were off
  // Completing the chain (2x2, then 1x1) turns it back on.
  const uint8_t one[4] = {10, 20, 30, 255};
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
  EXPECT_EQ(rgb(draw_and_read(), 16, 16), 0xFF0000u);  // magnified: level 0
}

TEST_F(EglTest, SwapReportsTheFrameThroughTheStatsExtension) {
  make_current(choose(8, 24));
  auto query = reinterpret_cast<PFNEGLQUERYFRAMESTATSEMDAVIDPROC>(eglGetProcAddress("eglQueryFrameStatsEMDAVID"));
  ASSERT_NE(query, nullptr);
  glMatrixMode(GL_PROJECTION);
  glOrthof(0, 64, 0, 64, -1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const float tri[] = {8, 8, 0, 56, 8, 0, 8, 32, 0};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, tri);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_TRUE(eglSwapBuffers(dpy_, surf_));
  EGLFrameStatsEMDAVID s{};
  ASSERT_TRUE(query(dpy_, surf_, &s));
  EXPECT_EQ(s.frame_index, 1u);
  EXPECT_EQ(s.counter_count, static_cast<uint32_t>(EGL_EMDAVID_COUNTER_COUNT));
  EXPECT_EQ(s.counters[EGL_EMDAVID_COUNTER_TRIANGLES_IN], 1u);
  EXPECT_EQ(s.triangles_sent, 1u);
  EXPECT_GT(s.counters[EGL_EMDAVID_COUNTER_CYCLES], 0u);
  EXPECT_GT(s.clock_hz, 0.0);
  // Pixel centres inside x > 8, y > 8, x + 2y < 72, counted by hand-rule.
  uint64_t inside = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) inside += (x + 0.5 > 8 && y + 0.5 > 8 && x + 0.5 + 2 * (y + 0.5) < 72);
  EXPECT_EQ(s.counters[EGL_EMDAVID_COUNTER_FRAGMENTS], inside);
  // The second frame starts from zeroed counters.
  ASSERT_TRUE(eglSwapBuffers(dpy_, surf_));
  ASSERT_TRUE(query(dpy_, surf_, &s));
  EXPECT_EQ(s.frame_index, 2u);
  EXPECT_EQ(s.counters[EGL_EMDAVID_COUNTER_TRIANGLES_IN], 0u);
}

TEST(EglBackend, UnopenableBackendFailsInitializeWithNotInitialized) {
  setenv("EMDAVID_BACKEND", "no-such-backend:x", 1);
  EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EXPECT_FALSE(eglInitialize(dpy, nullptr, nullptr));
  EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
  unsetenv("EMDAVID_BACKEND");
  EXPECT_TRUE(eglInitialize(dpy, nullptr, nullptr));
  eglTerminate(dpy);
}

}  // namespace
