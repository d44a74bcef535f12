// Fragment state reaches the device: each test sets one piece of state
// through GL, draws a quad over a 16x16 pbuffer through the whole stack
// (EGL -> gles_api -> ddi -> board -> model) and reads the centre pixel
// back. The expected values are the GL equations worked by hand; the
// surface queries (RED_BITS, ...) describe the config the surface was
// made with.
#include <EGL/egl.h>
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>

namespace {

class RenderStateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("EMDAVID_BACKEND");
    dpy_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    ASSERT_TRUE(eglInitialize(dpy_, nullptr, nullptr));
  }
  void TearDown() override {
    eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(dpy_);
  }
  // A current 16x16 pbuffer on the config with these red and depth sizes.
  void make_current(EGLint red, EGLint depth) {
    EGLConfig configs[16];
    EGLint n = 0;
    ASSERT_TRUE(eglGetConfigs(dpy_, configs, 16, &n));
    EGLConfig cfg = nullptr;
    for (EGLint i = 0; i < n; ++i) {
      EGLint r = -1, d = -1;
      eglGetConfigAttrib(dpy_, configs[i], EGL_RED_SIZE, &r);
      eglGetConfigAttrib(dpy_, configs[i], EGL_DEPTH_SIZE, &d);
      if (r == red && d == depth) cfg = configs[i];
    }
    ASSERT_NE(cfg, nullptr) << "no config with red " << red << ", depth " << depth;
    const EGLint sattr[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    EGLSurface surf = eglCreatePbufferSurface(dpy_, cfg, sattr);
    ASSERT_NE(surf, EGL_NO_SURFACE);
    const EGLint cattr[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy_, cfg, EGL_NO_CONTEXT, cattr);
    ASSERT_NE(ctx, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglMakeCurrent(dpy_, surf, surf, ctx));
    glMatrixMode(GL_PROJECTION);
    glOrthof(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  // RGBA8888 + Z24S8: the config most tests draw on.
  void make_default_current() { make_current(8, 24); }

  static void quad(float r, float g, float b, float a) {
    static const float v[] = {0, 0, 16, 0, 0, 16, 16, 16};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColor4f(r, g, b, a);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  // Applies op to every pixel's stencil (colour writes off), then draws
  // (r, g, 0) where the stencil equals want.
  static void stencil_then_draw(GLenum op, GLint want, float r, float g) {
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilOp(GL_KEEP, GL_KEEP, op);
    quad(0, 0, 0, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, want, 0xFF);
    quad(r, g, 0, 1);
  }
  static std::array<int, 4> centre() {
    uint8_t p[4] = {};
    glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return {p[0], p[1], p[2], p[3]};
  }
  static std::array<GLint, 6> surface_bits() {
    const GLenum pnames[6] = {GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS};
    std::array<GLint, 6> bits{};
    for (int i = 0; i < 6; ++i) glGetIntegerv(pnames[i], &bits[i]);
    return bits;
  }
  static void expect_near(const std::array<int, 4>& got, const std::array<int, 4>& want) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1) << "channel " << i;
  }

  EGLDisplay dpy_ = EGL_NO_DISPLAY;
};

TEST_F(RenderStateTest, BlendSubtractAndReverseSubtract) {
  make_default_current();
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glClearColor(0.25f, 0.75f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBlendEquationOES(GL_FUNC_SUBTRACT_OES);  // src - dst, clamped at 0
  quad(0.5f, 0.5f, 0.5f, 1);
  expect_near(centre(), {64, 0, 0, 0});
  glClear(GL_COLOR_BUFFER_BIT);
  glBlendEquationOES(GL_FUNC_REVERSE_SUBTRACT_OES);  // dst - src
  quad(0.5f, 0.5f, 0.5f, 0.25f);
  expect_near(centre(), {0, 63, 0, 191});
}

TEST_F(RenderStateTest, SeparateBlendFunctionsAndEquationsWeighAlphaApart) {
  make_default_current();
  glEnable(GL_BLEND);
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBlendFuncSeparateOES(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE);  // colour replaced, alpha kept
  quad(1, 0.25f, 0, 1);
  expect_near(centre(), {255, 64, 0, 128});
  glBlendFuncSeparateOES(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  glBlendEquationSeparateOES(GL_FUNC_ADD_OES, GL_FUNC_REVERSE_SUBTRACT_OES);
  quad(0, 0.25f, 0, 0.25f);  // rgb: add; alpha: 128 - 64
  expect_near(centre(), {255, 128, 0, 64});
}

TEST_F(RenderStateTest, StencilWrapOpsWrapWhereTheSaturatingOnesStop) {
  make_default_current();
  glClearStencil(0);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  stencil_then_draw(GL_DECR_WRAP_OES, 255, 1, 0);  // 0 -> 255 (DECR would stay at 0)
  expect_near(centre(), {255, 0, 0, 255});
  stencil_then_draw(GL_INCR_WRAP_OES, 0, 0, 1);  // 255 -> 0 (INCR would stay at 255)
  expect_near(centre(), {0, 255, 0, 255});
}

TEST_F(RenderStateTest, LogicOpColourMaskAndAlphaTest) {
  make_default_current();
  glClearColor(1, 0, 1, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  quad(1, 1, 0, 1);  // ff00ff00 ^ ffff00ff
  expect_near(centre(), {0, 255, 255, 255});
  glDisable(GL_COLOR_LOGIC_OP);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
  quad(1, 0, 1, 0);  // only green is written
  expect_near(centre(), {0, 0, 255, 255});
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  quad(1, 1, 1, 0.25f);  // fails the test
  expect_near(centre(), {0, 0, 255, 255});
  quad(1, 1, 1, 0.75f);
  expect_near(centre(), {255, 255, 255, 191});
}

TEST_F(RenderStateTest, SurfaceBitsDescribeTheConfig) {
  make_current(8, 24);
  EXPECT_EQ(surface_bits(), (std::array<GLint, 6>{8, 8, 8, 8, 24, 8}));
  glStencilFunc(GL_LESS, 1000, 0xFF);
  GLint ref = 0;
  glGetIntegerv(GL_STENCIL_REF, &ref);
  EXPECT_EQ(ref, 255);  // clamped to the 8-bit stencil buffer
}

TEST_F(RenderStateTest, SurfaceBitsOfRgb565WithoutDepth) {
  make_current(5, 0);
  EXPECT_EQ(surface_bits(), (std::array<GLint, 6>{5, 6, 5, 0, 0, 0}));
}

// Extension entry points come from eglGetProcAddress, as on Mesa; the OES
// names of OES_fixed_point and OES_single_precision are the core functions.
TEST_F(RenderStateTest, ExtensionEntryPointsResolveAndOesAliasesAreTheCoreFunctions) {
  for (const char* name : {"glBlendEquationOES", "glBlendEquationSeparateOES", "glBlendFuncSeparateOES",
                           "glQueryMatrixxOES"})
    EXPECT_NE(eglGetProcAddress(name), nullptr) << name;
  struct Alias {
    const char* oes;
    void (*core)();
  };
  const Alias aliases[] = {
      {"glColor4xOES", reinterpret_cast<void (*)()>(&glColor4x)},
      {"glFrustumxOES", reinterpret_cast<void (*)()>(&glFrustumx)},
      {"glGetFixedvOES", reinterpret_cast<void (*)()>(&glGetFixedv)},
      {"glLightModelxvOES", reinterpret_cast<void (*)()>(&glLightModelxv)},
      {"glSampleCoveragexOES", reinterpret_cast<void (*)()>(&glSampleCoveragex)},
      {"glFrustumfOES", reinterpret_cast<void (*)()>(&glFrustumf)},
      {"glClearDepthfOES", reinterpret_cast<void (*)()>(&glClearDepthf)},
  };
  for (const Alias& a : aliases) EXPECT_EQ(eglGetProcAddress(a.oes), a.core) << a.oes;
  // Every entry point the two extensions define (GLES/glext.h).
  const char* const all[] = {
      "glAlphaFuncxOES",
      "glClearColorxOES",
      "glClearDepthxOES",
      "glClipPlanexOES",
      "glColor4xOES",
      "glDepthRangexOES",
      "glFogxOES",
      "glFogxvOES",
      "glFrustumxOES",
      "glGetClipPlanexOES",
      "glGetFixedvOES",
      "glGetTexEnvxvOES",
      "glGetTexParameterxvOES",
      "glLightModelxOES",
      "glLightModelxvOES",
      "glLightxOES",
      "glLightxvOES",
      "glLineWidthxOES",
      "glLoadMatrixxOES",
      "glMaterialxOES",
      "glMaterialxvOES",
      "glMultMatrixxOES",
      "glMultiTexCoord4xOES",
      "glNormal3xOES",
      "glOrthoxOES",
      "glPointParameterxvOES",
      "glPointSizexOES",
      "glPolygonOffsetxOES",
      "glRotatexOES",
      "glScalexOES",
      "glTexEnvxOES",
      "glTexEnvxvOES",
      "glTexParameterxOES",
      "glTexParameterxvOES",
      "glTranslatexOES",
      "glGetLightxvOES",
      "glGetMaterialxvOES",
      "glPointParameterxOES",
      "glSampleCoveragexOES",
      "glGetTexGenxvOES",
      "glTexGenxOES",
      "glTexGenxvOES",
      "glClearDepthfOES",
      "glClipPlanefOES",
      "glDepthRangefOES",
      "glFrustumfOES",
      "glGetClipPlanefOES",
      "glOrthofOES",
  };
  for (const char* name : all) EXPECT_NE(eglGetProcAddress(name), nullptr) << name;
}

}  // namespace
