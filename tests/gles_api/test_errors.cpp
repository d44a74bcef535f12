// Every error class of the state, matrix and lighting entry points: the
// spec's error code, and the state exactly as before the call (compared
// through every query-table row, so a setter that stores part of a bad
// call is caught wherever it stored). Valid calls at the edges of each
// range are accepted. Choices checked against Mesa 22.3 are noted.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "gl_fixture.h"
#include "state_snapshot.h"

namespace {

class ErrorTest : public GlContextTest {
 protected:
  std::vector<float> snapshot() {
    std::vector<float> all = query_snapshot();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "taking the snapshot";
    return all;
  }

  // The call raises `want` and changes nothing queryable.
  void expect_error(GLenum want, const std::function<void()>& call, const char* what) {
    const std::vector<float> before = snapshot();
    call();
    EXPECT_EQ(glGetError(), want) << what;
    const std::vector<float> after = snapshot();
    ASSERT_EQ(before.size(), after.size());
    for (size_t i = 0; i < before.size(); ++i) {
      const bool same = before[i] == after[i] || (std::isnan(before[i]) && std::isnan(after[i]));
      EXPECT_TRUE(same) << what << ": value " << i << " changed from " << before[i] << " to " << after[i];
    }
  }
  void expect_ok(const std::function<void()>& call, const char* what) {
    call();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << what;
  }
};

constexpr GLenum kEnum = GL_INVALID_ENUM, kValue = GL_INVALID_VALUE;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST_F(ErrorTest, MatrixStacksOverflowAndUnderflowWithTheStackUnchanged) {
  struct Stack {
    GLenum mode;
    int depth;
  } stacks[] = {{GL_MODELVIEW, 16}, {GL_PROJECTION, 4}, {GL_TEXTURE, 4}};
  for (const Stack& s : stacks) {
    glMatrixMode(s.mode);
    expect_error(GL_STACK_UNDERFLOW, [] { glPopMatrix(); }, "pop at depth 1");
    for (int i = 1; i < s.depth; ++i) glPushMatrix();
    glTranslatef(1, 2, 3);
    expect_error(GL_STACK_OVERFLOW, [] { glPushMatrix(); }, "push at the maximum depth");
    for (int i = 1; i < s.depth; ++i) glPopMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  expect_error(kEnum, [] { glMatrixMode(GL_TEXTURE_2D); }, "matrix mode");
}

TEST_F(ErrorTest, FrustumAndOrthoRejectDegenerateVolumes) {
  glMatrixMode(GL_PROJECTION);
  expect_error(kValue, [] { glFrustumf(1, 1, 0, 1, 1, 2); }, "frustum l == r");
  expect_error(kValue, [] { glFrustumf(0, 1, 2, 2, 1, 2); }, "frustum b == t");
  expect_error(kValue, [] { glFrustumf(0, 1, 0, 1, 0, 2); }, "frustum n == 0");
  expect_error(kValue, [] { glFrustumf(0, 1, 0, 1, -1, 2); }, "frustum n < 0");
  expect_error(kValue, [] { glFrustumf(0, 1, 0, 1, 1, -2); }, "frustum f < 0");
  expect_error(kValue, [] { glFrustumf(0, 1, 0, 1, 2, 2); }, "frustum n == f");
  expect_error(kValue, [] { glFrustumx(0, 1 << 16, 0, 1 << 16, 0, 2 << 16); }, "frustumx n == 0");
  expect_ok([] { glFrustumf(0, 1, 0, 1, 2, 1); }, "frustum n > f (Mesa accepts it too)");
  expect_error(kValue, [] { glOrthof(1, 1, 0, 1, 0, 1); }, "ortho l == r");
  expect_error(kValue, [] { glOrthof(0, 1, 1, 1, 0, 1); }, "ortho b == t");
  expect_error(kValue, [] { glOrthof(0, 1, 0, 1, 3, 3); }, "ortho n == f");
  expect_ok([] { glOrthof(0, 1, 0, 1, -1, -2); }, "ortho with negative planes");
}

TEST_F(ErrorTest, LightParametersOutsideTheirRangesAreInvalidValue) {
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.5f); }, "cutoff 90.5");
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1); }, "cutoff -1");
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179); }, "cutoff 179");
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, kNaN); }, "cutoff NaN");
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.01f); }, "exponent 128.01");
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0.5f); }, "exponent -0.5");
  expect_error(kValue, [] { glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, -1); }, "attenuation -1");
  expect_error(kValue, [] { glLightx(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, -1); }, "attenuation x -1/65536");
  expect_ok([] { glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90); }, "cutoff 90");
  expect_ok([] { glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180); }, "cutoff 180");
  expect_ok([] { glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128); }, "exponent 128");
  expect_ok([] { glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0); }, "attenuation 0");
}

TEST_F(ErrorTest, LightAndModelEnumsAreInvalidEnum) {
  const GLfloat v[4] = {1, 1, 1, 1};
  expect_error(kEnum, [&] { glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v); }, "light 8");
  expect_error(kEnum, [&] { glLightfv(GL_LIGHT0, GL_SHININESS, v); }, "light pname");
  // The scalar forms take one-valued parameters only (Mesa accepts these).
  expect_error(kEnum, [] { glLightf(GL_LIGHT0, GL_POSITION, 1); }, "glLightf position");
  expect_error(kEnum, [] { glLightx(GL_LIGHT0, GL_DIFFUSE, 1); }, "glLightx diffuse");
  expect_error(kEnum, [] { glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1); }, "glLightModelf ambient");
  expect_error(kEnum, [&] { glLightModelfv(0x0B51 /* desktop GL_LIGHT_MODEL_LOCAL_VIEWER */, v); }, "light model pname");
  expect_ok([] { glLightModelx(GL_LIGHT_MODEL_TWO_SIDE, 1); }, "two-side x");
}

TEST_F(ErrorTest, MaterialFaceAndRangeErrors) {
  const GLfloat v[4] = {1, 1, 1, 1};
  expect_error(kEnum, [&] { glMaterialfv(GL_FRONT, GL_DIFFUSE, v); }, "face FRONT (ES: FRONT_AND_BACK only)");
  expect_error(kEnum, [&] { glMaterialfv(GL_BACK, GL_DIFFUSE, v); }, "face BACK");
  expect_error(kEnum, [&] { glMaterialfv(GL_FRONT_AND_BACK, GL_SPOT_EXPONENT, v); }, "material pname");
  expect_error(kEnum, [] { glMaterialf(GL_FRONT_AND_BACK, GL_AMBIENT, 1); }, "glMaterialf ambient");
  expect_error(kValue, [] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 129); }, "shininess 129");
  expect_error(kValue, [] { glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, -1); }, "shininess x < 0");
  expect_error(kValue, [] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, kNaN); }, "shininess NaN");
  expect_ok([] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128); }, "shininess 128");
}

TEST_F(ErrorTest, FragmentFunctionEnumsAreInvalidEnum) {
  expect_error(kEnum, [] { glDepthFunc(GL_NEVER - 1); }, "depth func");
  expect_error(kEnum, [] { glAlphaFunc(GL_ALWAYS + 1, 0.5f); }, "alpha func");
  expect_error(kEnum, [] { glAlphaFuncx(0, 0); }, "alpha func x");
  expect_error(kEnum, [] { glStencilFunc(GL_ALWAYS + 1, 1, 1); }, "stencil func");
  expect_error(kEnum, [] { glStencilOp(GL_KEEP, GL_KEEP, GL_ONE); }, "stencil op zpass");
  expect_error(kEnum, [] { glStencilOp(GL_INCR + 0x100, GL_KEEP, GL_KEEP); }, "stencil op sfail");
  expect_error(kEnum, [] { glLogicOp(GL_SET + 1); }, "logic op");
  expect_error(kEnum, [] { glLogicOp(GL_CLEAR - 1); }, "logic op below");
  expect_error(kEnum, [] { glCullFace(GL_CW); }, "cull face");
  expect_error(kEnum, [] { glFrontFace(GL_BACK); }, "front face");
  expect_error(kEnum, [] { glShadeModel(GL_LINEAR); }, "shade model");
  expect_ok([] { glStencilOp(GL_INCR_WRAP_OES, GL_DECR_WRAP_OES, GL_INVERT); }, "OES_stencil_wrap ops");
}

TEST_F(ErrorTest, BlendFactorsAndEquations) {
  expect_error(kEnum, [] { glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); }, "saturate as destination");
  expect_error(kEnum, [] { glBlendFunc(GL_ONE, GL_ALPHA); }, "not a factor");
  expect_error(kEnum, [] { glBlendFuncSeparateOES(GL_ONE, GL_ONE, GL_ONE, GL_SRC_ALPHA_SATURATE); },
               "separate: saturate as alpha destination");
  expect_error(kEnum, [] { glBlendEquationOES(0x8007 /* GL_MIN_EXT */); }, "MIN is not in the hardware");
  expect_error(kEnum, [] { glBlendEquationSeparateOES(GL_FUNC_ADD_OES, GL_ONE); }, "separate equation");
  // ES 1.1 follows GL 1.5: colour factors are valid on both sides (so does Mesa).
  expect_ok([] { glBlendFunc(GL_SRC_COLOR, GL_DST_COLOR); }, "SRC_COLOR source, DST_COLOR destination");
  expect_ok([] { glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE); }, "saturate as source");
  expect_ok([] { glBlendEquationOES(GL_FUNC_REVERSE_SUBTRACT_OES); }, "reverse subtract");
}

TEST_F(ErrorTest, NegativeSizesAreInvalidValue) {
  expect_error(kValue, [] { glScissor(0, 0, -1, 4); }, "scissor width");
  expect_error(kValue, [] { glScissor(0, 0, 4, -1); }, "scissor height");
  expect_error(kValue, [] { glViewport(0, 0, -1, 4); }, "viewport width");
  expect_error(kValue, [] { glViewport(0, 0, 4, -1); }, "viewport height");
  expect_ok([] { glScissor(-5, -5, 0, 0); }, "scissor at negative origin, empty");
}

TEST_F(ErrorTest, FogErrors) {
  const GLfloat c[4] = {1, 0, 0, 1};
  expect_error(kValue, [] { glFogf(GL_FOG_DENSITY, -0.01f); }, "density < 0");
  expect_error(kValue, [] { glFogx(GL_FOG_DENSITY, -1); }, "density x < 0");
  expect_error(kEnum, [] { glFogf(GL_FOG_MODE, GL_EXP2 + 1); }, "mode");
  expect_error(kEnum, [] { glFogx(GL_FOG_MODE, GL_LINEAR << 16); }, "mode x: the enum is not scaled");
  expect_error(kEnum, [] { glFogf(GL_FOG_COLOR, 1); }, "colour through the scalar form (Mesa accepts it)");
  expect_error(kEnum, [&] { glFogfv(GL_FOG_HINT, c); }, "pname");
  expect_ok([] { glFogx(GL_FOG_MODE, GL_LINEAR); }, "mode x LINEAR");
}

TEST_F(ErrorTest, HintTargetsAndModes) {
  for (GLenum target : {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_FOG_HINT,
                        GL_GENERATE_MIPMAP_HINT})
    for (GLenum mode : {GL_FASTEST, GL_NICEST, GL_DONT_CARE}) {
      glHint(target, mode);
      GLint v = 0;
      glGetIntegerv(target, &v);
      EXPECT_EQ(v, static_cast<GLint>(mode));
    }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  expect_error(kEnum, [] { glHint(GL_FOG_HINT, GL_NICEST + 1); }, "mode");
  expect_error(kEnum, [] { glHint(GL_FOG, GL_NICEST); }, "target");
}

TEST_F(ErrorTest, EnableCapsAndClientArrays) {
  expect_error(kEnum, [] { glEnable(GL_LIGHT0 + 8); }, "light 8");
  expect_error(kEnum, [] { glDisable(GL_TEXTURE_MATRIX); }, "not a cap");
  expect_error(kEnum, [] { glEnable(GL_NORMAL_ARRAY); }, "a client cap through glEnable");
  expect_error(kEnum, [] { glEnableClientState(GL_LIGHTING); }, "a server cap through glEnableClientState");
  expect_error(kEnum, [] { glIsEnabled(GL_FOG_MODE); }, "glIsEnabled of a non-cap");
  for (GLenum cap : {GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
                     GL_POLYGON_OFFSET_FILL, GL_COLOR_LOGIC_OP, GL_RESCALE_NORMAL})
    expect_ok([cap] { glEnable(cap); }, "caps ES 1.1 has");
}

TEST_F(ErrorTest, UnitsAndPixelStore) {
  expect_error(kEnum, [] { glClientActiveTexture(GL_TEXTURE0 + 2); }, "client unit 2 of 2");
  expect_error(kEnum, [] { glMultiTexCoord4f(GL_TEXTURE2, 0, 0, 0, 1); }, "texcoord unit 2");
  expect_error(kEnum, [] { glMultiTexCoord4x(GL_TEXTURE0 - 1, 0, 0, 0, 1); }, "texcoord x unit -1");
  expect_error(kValue, [] { glPixelStorei(GL_PACK_ALIGNMENT, 3); }, "alignment 3");
  expect_error(kEnum, [] { glPixelStorei(0x0D00 /* desktop GL_PACK_SWAP_BYTES */, 4); }, "pixel store pname");
}

TEST_F(ErrorTest, ClampedValuesAreNotErrors) {
  expect_ok([] { glDepthRangef(-1, 2); }, "depth range outside [0, 1]");
  GLfloat dr[2];
  glGetFloatv(GL_DEPTH_RANGE, dr);
  EXPECT_EQ(dr[0], 0.0f);
  EXPECT_EQ(dr[1], 1.0f);
  expect_ok([] { glSampleCoverage(2.0f, GL_TRUE); }, "coverage 2");
  GLfloat cov = 0;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &cov);
  EXPECT_EQ(cov, 1.0f);
  expect_ok([] { glAlphaFunc(GL_LESS, -3); }, "alpha reference below 0");
  expect_ok([] { glClearDepthx(3 << 16); }, "clear depth x 3");
  GLfloat cd = 0;
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &cd);
  EXPECT_EQ(cd, 1.0f);
  expect_ok([] { glPolygonOffset(1e30f, -1e30f); }, "polygon offset is not clamped");
  // NaN is no value in [0, 1]: the clamps take it to 0, so no NaN reaches a register.
  glClearColor(kNaN, 0.5f, kNaN, 1);
  glDepthRangef(kNaN, kNaN);
  glClearDepthf(kNaN);
  GLfloat c[4], r[2], d = -1;
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  glGetFloatv(GL_DEPTH_RANGE, r);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &d);
  EXPECT_EQ((std::vector<float>{c[0], c[1], c[2], c[3], r[0], r[1], d}), (std::vector<float>{0, 0.5f, 0, 1, 0, 0, 0}));
}

TEST_F(ErrorTest, TheFirstErrorIsKeptAndLaterOnesDropped) {
  glFogf(GL_FOG_DENSITY, -1);
  glFrustumf(0, 0, 0, 0, 0, 0);
  glMatrixMode(0);
  EXPECT_EQ(glGetError(), kValue);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glMatrixMode(0);
  glFogf(GL_FOG_DENSITY, -1);
  EXPECT_EQ(glGetError(), kEnum);
}

}  // namespace
