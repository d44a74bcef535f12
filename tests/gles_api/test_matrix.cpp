// Matrix stacks and constructors against hand-computed matrices.
#include <cmath>

#include "gl_fixture.h"
#include "gles_api/mat4.h"

namespace {

using gles::Mat4;

void expect_matrix(const Mat4& m, const float (&want)[16], float tol = 1e-6f) {
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m.m[i], want[i], tol) << "element " << i << " (column-major)";
}

class MatrixTest : public GlContextTest {};

TEST_F(MatrixTest, TranslateThenScaleComposesRightToLeft) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glScalef(2, 3, 4);
  // T * S: the scale acts first, then the translation.
  const float want[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1};
  expect_matrix(ctx().transform.modelview.top(), want);
}

TEST_F(MatrixTest, RotateNinetyAboutZMapsXToY) {
  glLoadIdentity();
  glRotatef(90, 0, 0, 1);
  const float want[16] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  expect_matrix(ctx().transform.modelview.top(), want);
}

// The axis of an axis-aligned rotation stays exactly 1, as in Mesa:
// glGetFixedv of the scaled result is 2.0, not 1.99998.
TEST_F(MatrixTest, AxisAlignedRotationLeavesItsAxisExact) {
  glRotatex(90 << 16, 0, 0, 1 << 16);
  glScalex(2 << 16, 2 << 16, 2 << 16);
  GLfixed m[16];
  glGetFixedv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[10], 2 << 16);
  EXPECT_EQ(m[1], 2 << 16);  // sin 90 = 1 exactly
  glLoadIdentity();
  glRotatef(-30, 0, 5, 0);  // any length, either sign
  EXPECT_EQ(ctx().transform.modelview.top().m[5], 1.0f);
}

TEST_F(MatrixTest, RotateAboutZeroAxisLeavesMatrixFinite) {
  glLoadIdentity();
  glRotatef(45, 0, 0, 0);
  for (float v : ctx().transform.modelview.top().m) EXPECT_TRUE(std::isfinite(v));
}

TEST_F(MatrixTest, FrustumMatchesTheSpecFormula) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumf(-1, 1, -1, 1, 1, 3);
  // 2n/(r-l) = 1, 2n/(t-b) = 1, -(f+n)/(f-n) = -2, -2fn/(f-n) = -3.
  const float want[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0};
  expect_matrix(ctx().transform.projection.top(), want);
}

TEST_F(MatrixTest, OrthoMapsBoxToUnitCube) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(0, 4, 0, 2, -1, 1);
  const float want[16] = {0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1};
  expect_matrix(ctx().transform.projection.top(), want);
}

TEST_F(MatrixTest, PushPopRestoresTheSavedMatrix) {
  glLoadIdentity();
  glTranslatef(5, 0, 0);
  const Mat4 saved = ctx().transform.modelview.top();
  glPushMatrix();
  glRotatef(30, 1, 0, 0);
  EXPECT_FALSE(ctx().transform.modelview.top() == saved);
  glPopMatrix();
  EXPECT_TRUE(ctx().transform.modelview.top() == saved);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(MatrixTest, ModelviewOverflowAtDepthSixteenLeavesStackUnchanged) {
  for (int i = 1; i < 16; ++i) glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(ctx().transform.modelview.depth, 16u);
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  EXPECT_EQ(ctx().transform.modelview.depth, 16u);
}

TEST_F(MatrixTest, ProjectionAndTextureStacksHoldAtLeastTwo) {
  for (GLenum mode : {GL_PROJECTION, GL_TEXTURE}) {
    glMatrixMode(mode);
    glPushMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "mode 0x" << std::hex << mode;
    glPopMatrix();
  }
}

TEST_F(MatrixTest, PopAtDepthOneIsUnderflowAndKeepsTop) {
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 1, 1);
  const Mat4 top = ctx().transform.projection.top();
  glPopMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  EXPECT_TRUE(ctx().transform.projection.top() == top);
}

TEST_F(MatrixTest, TextureMatrixIsPerActiveUnit) {
  glMatrixMode(GL_TEXTURE);
  glActiveTexture(GL_TEXTURE1);
  glScalef(2, 2, 1);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_TRUE(ctx().transform.texture[0].top().is_identity());
  EXPECT_FALSE(ctx().transform.texture[1].top().is_identity());
}

TEST_F(MatrixTest, LoadMatrixThenMultMatrixIsProduct) {
  const float a[16] = {1, 2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1};
  const float b[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 1, 0, 1};
  glLoadMatrixf(a);
  glMultMatrixf(b);
  // Column j of A*B is A * (column j of B), done by hand:
  const float want[16] = {2, 4, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 3, 1, 0, 1};
  expect_matrix(ctx().transform.modelview.top(), want);
}

TEST_F(MatrixTest, GetReturnsTheTopOfEachStackAndTheLimits) {
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 2, 3);
  glPushMatrix();
  float m[16] = {};
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  EXPECT_EQ(m[12], 1.0f);
  EXPECT_EQ(m[14], 3.0f);
  GLint depth = 0, max_depth = 0, mode = 0;
  glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max_depth);
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  EXPECT_EQ(depth, 2);
  EXPECT_GE(max_depth, 16);
  EXPECT_EQ(mode, GL_PROJECTION);
  GLint vp[4] = {};
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 64);
  EXPECT_EQ(vp[3], 64);
  GLint untouched = 12345;
  glGetIntegerv(0x7777, &untouched);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(untouched, 12345);
}

TEST(NormalMatrix, IsInverseTransposeForNonUniformScale) {
  const gles::NormalMatrix n = gles::normal_matrix(gles::scale_matrix(2, 4, 0.5f));
  EXPECT_FALSE(n.degenerate);
  EXPECT_NEAR(n.n[0][0], 0.5f, 1e-6f);
  EXPECT_NEAR(n.n[1][1], 0.25f, 1e-6f);
  EXPECT_NEAR(n.n[2][2], 2.0f, 1e-6f);
  EXPECT_NEAR(n.n[0][1], 0.0f, 1e-6f);
}

TEST(NormalMatrix, NearSingularModelviewIsTheTrueInverseTransposeWhileFinite) {
  // z squashed to 1e-20: the inverse holds 1e20, finite in float; GL (and
  // Mesa) light with that normal, so without NORMALIZE lighting saturates.
  const gles::NormalMatrix n = gles::normal_matrix(gles::scale_matrix(1, 1, 1e-20f));
  EXPECT_FALSE(n.degenerate);
  EXPECT_EQ(n.n[2][2], 1e20f);
  EXPECT_EQ(n.n[0][0], 1.0f);
}

// The direction of m's normal matrix applied to `in`, for a normal (0.1, 0, 1).
void expect_points_along_z(const gles::NormalMatrix& n, float sign_x) {
  for (auto& row : n.n)
    for (float v : row) EXPECT_TRUE(std::isfinite(v));
  const float in[3] = {0.1f, 0.0f, 1.0f};
  float out[3];
  for (int r = 0; r < 3; ++r) out[r] = n.n[r][0] * in[0] + n.n[r][1] * in[1] + n.n[r][2] * in[2];
  EXPECT_GT(out[2], 1e3f * std::fabs(out[0]));  // (almost) along +z, finite when squared
  EXPECT_LE(out[2] * out[2], 1.0f);
  EXPECT_GE(out[0] * sign_x, 0.0f);
}

TEST(NormalMatrix, BeyondFloatOnlyTheDirectionIsKept) {
  // 1 / 1e-39 overflows float: the normal keeps its direction, to be normalised.
  const gles::NormalMatrix n = gles::normal_matrix(gles::scale_matrix(1, 1, 1e-39f));
  EXPECT_TRUE(n.degenerate);
  expect_points_along_z(n, 1.0f);
}

TEST(NormalMatrix, ForNormalisedNormalsOnlyTheDirectionIsKeptWithTheMirrorsSign) {
  // NORMALIZE: the scale is irrelevant, so the matrix never overflows.
  expect_points_along_z(gles::normal_matrix(gles::scale_matrix(1, 1, 1e-30f), true), 1.0f);
  // A mirror in x flips the x of normals, also when only the direction is kept.
  expect_points_along_z(gles::normal_matrix(gles::scale_matrix(-1, 1, 1e-39f)), -1.0f);
  expect_points_along_z(gles::normal_matrix(gles::scale_matrix(-1, 1, 1e-30f), true), -1.0f);
}

TEST(NormalMatrix, ZeroMatrixGivesZeroNotNaN) {
  Mat4 z{};
  const gles::NormalMatrix n = gles::normal_matrix(z);
  for (auto& row : n.n)
    for (float v : row) EXPECT_EQ(v, 0.0f);
}

}  // namespace
