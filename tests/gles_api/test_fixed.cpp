// The fixed-point forms: the same calls made with floats in one context and
// with GLfixed in another leave states no query can tell apart; the 16.16
// conversion is exact where a float can hold the value; enums through a
// GLfixed are unscaled; OES_query_matrix's mantissa/exponent form and status.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "gl_fixture.h"
#include "state_snapshot.h"

namespace {

constexpr GLfixed X(double v) { return static_cast<GLfixed>(v * 65536.0); }

class FixedTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    other_ = gles::create_context();
    ASSERT_NE(other_, nullptr);
    gles::bind_surface(*other_, nullptr, 64, 64);
  }
  void TearDown() override {
    gles::destroy_context(other_);
    GlContextTest::TearDown();
  }
  // Runs float_calls in the fixture's context and fixed_calls in the other,
  // then compares every queryable value.
  void expect_same_state(const std::function<void()>& float_calls, const std::function<void()>& fixed_calls) {
    gles::set_current_context(ctx_);
    float_calls();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "float forms";
    const std::vector<float> want = query_snapshot();
    gles::set_current_context(other_);
    fixed_calls();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "fixed forms";
    const std::vector<float> got = query_snapshot();
    gles::set_current_context(ctx_);
    ASSERT_EQ(want.size(), got.size());
    for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(want[i], got[i]) << "value " << i;
  }
  gles::Context* other_ = nullptr;
};

TEST_F(FixedTest, StateFormsMatchTheFloatForms) {
  expect_same_state(
      [] {
        glAlphaFunc(GL_GREATER, 0.25f);
        glClearColor(0.5f, 0.25f, 0.125f, 1);
        glClearDepthf(0.75f);
        glDepthRangef(0.25f, 0.5f);
        glPolygonOffset(1.5f, -2);
        glSampleCoverage(0.5f, GL_TRUE);
        glFogf(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_DENSITY, 0.5f);
        glFogf(GL_FOG_START, -3);
        glFogf(GL_FOG_END, 100.25f);
        const GLfloat fog[4] = {0.5f, 0.75f, 1, 0.25f};
        glFogfv(GL_FOG_COLOR, fog);
        glColor4f(0.5f, -1, 2, 0.0625f);
        glNormal3f(0, -0.5f, 3);
        glMultiTexCoord4f(GL_TEXTURE1, 1, 2, -3, 0.5f);
      },
      [] {
        glAlphaFuncx(GL_GREATER, X(0.25));
        glClearColorx(X(0.5), X(0.25), X(0.125), X(1));
        glClearDepthx(X(0.75));
        glDepthRangex(X(0.25), X(0.5));
        glPolygonOffsetx(X(1.5), X(-2));
        glSampleCoveragex(X(0.5), GL_TRUE);
        glFogx(GL_FOG_MODE, GL_LINEAR);  // an enum: not scaled
        glFogx(GL_FOG_DENSITY, X(0.5));
        glFogx(GL_FOG_START, X(-3));
        const GLfixed end = X(100.25);
        glFogxv(GL_FOG_END, &end);
        const GLfixed fog[4] = {X(0.5), X(0.75), X(1), X(0.25)};
        glFogxv(GL_FOG_COLOR, fog);
        glColor4x(X(0.5), X(-1), X(2), X(0.0625));
        glNormal3x(0, X(-0.5), X(3));
        glMultiTexCoord4x(GL_TEXTURE1, X(1), X(2), X(-3), X(0.5));
      });
}

TEST_F(FixedTest, MatrixFormsMatchTheFloatForms) {
  const GLfloat m[16] = {1, 2, 3, 0, -4, 5, 0.5f, 0, 0, 0, 1, 0, 7, -8, 9, 1};
  GLfixed mx[16];
  for (int i = 0; i < 16; ++i) mx[i] = X(m[i]);
  expect_same_state(
      [&] {
        glMatrixMode(GL_PROJECTION);
        glFrustumf(-1, 1, -0.5f, 0.5f, 1, 10);
        glPushMatrix();
        glOrthof(-2, 2, -1, 1, -4, 4);
        glMatrixMode(GL_TEXTURE);
        glLoadMatrixf(m);
        glMatrixMode(GL_MODELVIEW);
        glMultMatrixf(m);
        glTranslatef(1, 2.5f, -3);
        glRotatef(30, 0, 0.5f, 1);
        glScalef(2, 0.5f, -4);
      },
      [&] {
        glMatrixMode(GL_PROJECTION);
        glFrustumx(X(-1), X(1), X(-0.5), X(0.5), X(1), X(10));
        glPushMatrix();
        glOrthox(X(-2), X(2), X(-1), X(1), X(-4), X(4));
        glMatrixMode(GL_TEXTURE);
        glLoadMatrixx(mx);
        glMatrixMode(GL_MODELVIEW);
        glMultMatrixx(mx);
        glTranslatex(X(1), X(2.5), X(-3));
        glRotatex(X(30), 0, X(0.5), X(1));
        glScalex(X(2), X(0.5), X(-4));
      });
}

TEST_F(FixedTest, LightingFormsMatchTheFloatForms) {
  expect_same_state(
      [] {
        glTranslatef(0, 0, -2);
        const GLfloat pos[4] = {1, 2, 3, 1}, dir[3] = {0, -1, 0}, diffuse[4] = {0.5f, 0.25f, 1, 1};
        glLightfv(GL_LIGHT3, GL_POSITION, pos);
        glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, dir);
        glLightfv(GL_LIGHT3, GL_DIFFUSE, diffuse);
        glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 45);
        glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, 128);
        const GLfloat lin = 0.125f;
        glLightfv(GL_LIGHT3, GL_LINEAR_ATTENUATION, &lin);
        const GLfloat ambient[4] = {0.25f, 0.5f, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
        glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1);
        const GLfloat red[4] = {1, 0, 0, 0.5f};
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.5f);
      },
      [] {
        glTranslatex(0, 0, X(-2));
        const GLfixed pos[4] = {X(1), X(2), X(3), X(1)}, dir[3] = {0, X(-1), 0};
        const GLfixed diffuse[4] = {X(0.5), X(0.25), X(1), X(1)};
        glLightxv(GL_LIGHT3, GL_POSITION, pos);
        glLightxv(GL_LIGHT3, GL_SPOT_DIRECTION, dir);
        glLightxv(GL_LIGHT3, GL_DIFFUSE, diffuse);
        glLightx(GL_LIGHT3, GL_SPOT_CUTOFF, X(45));
        glLightx(GL_LIGHT3, GL_SPOT_EXPONENT, X(128));
        const GLfixed lin = X(0.125);
        glLightxv(GL_LIGHT3, GL_LINEAR_ATTENUATION, &lin);
        const GLfixed ambient[4] = {X(0.25), X(0.5), 0, X(1)};
        glLightModelxv(GL_LIGHT_MODEL_AMBIENT, ambient);
        glLightModelx(GL_LIGHT_MODEL_TWO_SIDE, 1);
        const GLfixed red[4] = {X(1), 0, 0, X(0.5)};
        glMaterialxv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
        glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, X(10.5));
      });
}

TEST_F(FixedTest, SixteenSixteenConvertsExactlyAtTheExtremes) {
  glTranslatex(1, -1, 0x7FFFFFFF);  // 2^-16, -2^-16, the largest GLfixed
  const gles::Mat4& m = ctx().transform.modelview.top();
  EXPECT_EQ(m.m[12], std::ldexp(1.0f, -16));
  EXPECT_EQ(m.m[13], -std::ldexp(1.0f, -16));
  EXPECT_EQ(m.m[14], 32768.0f);  // 32767.99998 rounded once, to the nearest float
  glLoadIdentity();
  glTranslatex(INT32_MIN, X(255.99998474121094), 0);
  EXPECT_EQ(m.m[12], -32768.0f);
  EXPECT_EQ(m.m[13], 255.99998474121094f);  // below 2^24 / 2^16: exact
}

TEST_F(FixedTest, QueryMatrixGivesMantissaAndExponent) {
  glScalef(3.0f, 0.1f, -1e-30f);
  glTranslatef(1e30f, 0, 0);
  GLfixed mant[16];
  GLint exp[16];
  EXPECT_EQ(glQueryMatrixxOES(mant, exp), 0u);
  // Mesa's answers for the same matrix.
  EXPECT_EQ(mant[0], 49152);  // 3 = 0.75 * 2^2
  EXPECT_EQ(exp[0], 2);
  EXPECT_EQ(mant[5], 52428);  // 0.1 = 0.8 * 2^-3, truncated
  EXPECT_EQ(exp[5], -3);
  EXPECT_EQ(mant[10], -41538);
  EXPECT_EQ(exp[10], -99);
  EXPECT_EQ(mant[12], 38774);
  EXPECT_EQ(exp[12], 102);
  EXPECT_EQ(mant[1], 0);  // zero is 0 * 2^0
  EXPECT_EQ(exp[1], 0);
  EXPECT_EQ(mant[15], 32768);  // 1 = 0.5 * 2^1
  EXPECT_EQ(exp[15], 1);
  for (int i = 0; i < 16; ++i) {
    const double v = std::ldexp(mant[i] / 65536.0, exp[i]);
    const double want = ctx().transform.modelview.top().m[i];
    EXPECT_LE(std::fabs(v - want), std::fabs(want) * std::ldexp(1.0, -15)) << i;
  }
}

TEST_F(FixedTest, QueryMatrixFlagsNonFiniteElementsAndReadsTheCurrentMode) {
  const float inf = std::numeric_limits<float>::infinity();
  GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m[3] = std::numeric_limits<float>::quiet_NaN();
  m[6] = inf;
  m[9] = -inf;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(m);
  GLfixed mant[16];
  GLint exp[16];
  EXPECT_EQ(glQueryMatrixxOES(mant, exp), (1u << 3) | (1u << 6) | (1u << 9));
  EXPECT_EQ(mant[0], 32768);
  glMatrixMode(GL_MODELVIEW);
  EXPECT_EQ(glQueryMatrixxOES(mant, exp), 0u);
}

TEST_F(FixedTest, GetFixedvAgreesWithGetFloatvWithinOneStep) {
  glFogf(GL_FOG_START, 1.2345f);
  GLfloat f = 0;
  GLfixed x = 0;
  glGetFloatv(GL_FOG_START, &f);
  glGetFixedv(GL_FOG_START, &x);
  EXPECT_LE(std::fabs(x / 65536.0 - f), 1.0 / 65536);
}

}  // namespace
