// T&L in isolation: state set through the dispatch table, one vertex through
// prepare_tnl/transform_vertex, compared with the GLES 1.1 equations
// evaluated here independently (matrix products, the lighting equation of
// 2.12.1, point attenuation of 3.3).
#include <cmath>

#include "context.h"
#include "front.h"
#include "front_fixture.h"

namespace simdavid::testing {
namespace {

class Tnl : public Front {
 protected:
  FrontVertex run(const VertexInput& in) {
    Context& c = device.context();
    const TnlSetup s = prepare_tnl(c);
    FrontVertex out;
    transform_vertex(c, s, in, out);
    return out;
  }
  static VertexInput at(double x, double y, double z, std::array<double, 3> n = {0, 0, 1}) {
    VertexInput v;
    v.position = {x, y, z, 1};
    v.normal = n;
    return v;
  }
};

TEST_F(Tnl, PositionIsProjectionTimesModelviewTimesObject) {
  gl.glMatrixMode(GL_PROJECTION);
  gl.glFrustumf(-1, 1, -1, 1, 1, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glTranslatef(1, 2, -5);
  gl.glScalef(2, 2, 2);
  const FrontVertex v = run(at(0.5, -0.25, 1));
  // eye = (1 + 1, 2 - 0.5, -5 + 2) = (2, 1.5, -3)
  EXPECT_DOUBLE_EQ(v.eye[0], 2);
  EXPECT_DOUBLE_EQ(v.eye[1], 1.5);
  EXPECT_DOUBLE_EQ(v.eye[2], -3);
  // glFrustum(-1,1,-1,1,1,10): x_c = x_e, y_c = y_e, z_c = -(11/9) z_e - 20/9, w_c = -z_e
  EXPECT_DOUBLE_EQ(v.clip[0], 2);
  EXPECT_DOUBLE_EQ(v.clip[1], 1.5);
  EXPECT_NEAR(v.clip[2], 11.0 / 9 * 3 - 20.0 / 9, 1e-12);
  EXPECT_DOUBLE_EQ(v.clip[3], 3);
  EXPECT_DOUBLE_EQ(v.window.fog, 3);  // |z_eye|
}

TEST_F(Tnl, RotationKeepsItsAxisExactly) {
  gl.glRotatef(37, 0, 0, 1);
  const FrontVertex v = run(at(0, 0, 1));
  EXPECT_EQ(v.eye[0], 0);
  EXPECT_EQ(v.eye[1], 0);
  EXPECT_EQ(v.eye[2], 1);
  const FrontVertex r = run(at(1, 0, 0));
  EXPECT_NEAR(r.eye[0], std::cos(37 * M_PI / 180), 1e-7);
  EXPECT_NEAR(r.eye[1], std::sin(37 * M_PI / 180), 1e-7);
}

TEST_F(Tnl, MatrixStackOverflowAndUnderflowAreErrorsThatLeaveTheStack) {
  gl.glMatrixMode(GL_PROJECTION);
  gl.glPopMatrix();
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  GLint max = 0;
  gl.glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max);
  for (GLint k = 1; k < max; ++k) gl.glPushMatrix();
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  gl.glPushMatrix();
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  GLint depth = 0;
  gl.glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, max);
}

TEST_F(Tnl, TextureMatrixAppliesPerUnit) {
  gl.glActiveTexture(GL_TEXTURE1);
  gl.glMatrixMode(GL_TEXTURE);
  gl.glScalef(2, 3, 1);
  VertexInput in = at(0, 0, 0);
  in.tex[0] = {0.5, 0.5, 0, 1};
  in.tex[1] = {0.5, 0.5, 0, 1};
  const FrontVertex v = run(in);
  EXPECT_EQ(v.window.tex[0], (Vec4{0.5, 0.5, 0, 1}));
  EXPECT_EQ(v.window.tex[1], (Vec4{1, 1.5, 0, 1}));
}

// The spec's equation written out for one directional light, no spot.
TEST_F(Tnl, DirectionalLightFollowsTheLightingEquation) {
  const float light_dir[4] = {0, 0.6f, 0.8f, 0};
  const float la[4] = {0.1f, 0.2f, 0.3f, 1}, ld[4] = {0.9f, 0.8f, 0.7f, 1}, ls[4] = {0.5f, 0.5f, 0.5f, 1};
  const float ma[4] = {0.3f, 0.3f, 0.3f, 1}, md[4] = {0.6f, 0.5f, 0.4f, 0.75f}, ms[4] = {0.4f, 0.4f, 0.4f, 1},
              me[4] = {0.05f, 0, 0, 1}, model[4] = {0.2f, 0.2f, 0.2f, 1};
  const float shininess = 10;
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  gl.glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  gl.glLightfv(GL_LIGHT0, GL_AMBIENT, la);
  gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
  gl.glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
  gl.glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma);
  gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
  gl.glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
  gl.glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, me);
  gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
  gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model);
  const double n[3] = {0, 0, 1};
  const FrontVertex v = run(at(0.3, 0.1, -2, {0, 0, 1}));
  const double vp[3] = {0, light_dir[1], light_dir[2]};
  const double ndotl = n[0] * vp[0] + n[1] * vp[1] + n[2] * vp[2];
  double h[3] = {vp[0], vp[1], vp[2] + 1};
  const double hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double ndoth = h[2] / hl;
  for (int k = 0; k < 3; ++k) {
    const double expect = double(me[k]) + double(ma[k]) * model[k] + double(ma[k]) * la[k] +
                          ndotl * double(md[k]) * ld[k] + std::pow(ndoth, shininess) * double(ms[k]) * ls[k];
    EXPECT_NEAR(v.window.color[k], std::min(expect, 1.0), 1e-6) << "component " << k;
  }
  EXPECT_NEAR(v.window.color[3], 0.75, 1e-7);  // alpha is the diffuse material's
}

TEST_F(Tnl, PositionalSpotLightAttenuatesAndCutsOff) {
  const float dir[3] = {0, 0, -1};
  diffuse_only(GL_LIGHT1, {0, 0, 0, 1});
  gl.glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
  gl.glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
  gl.glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 2);
  gl.glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.5);
  // A vertex 2 units down the axis, facing the light: att = 1 / (1 + 0.5 * 2), spot = 1.
  EXPECT_NEAR(run(at(0, 0, -2)).window.color[0], 0.5, 1e-12);
  // 20 degrees off the axis: inside the cone, spot = cos(20)^2, n.VP = cos(20) for a normal along +z.
  const double a = 20 * M_PI / 180, d = 2;
  const FrontVertex in = run(at(d * std::sin(a), 0, -d * std::cos(a)));
  EXPECT_NEAR(in.window.color[0], std::pow(std::cos(a), 2) * std::cos(a) / (1 + 0.5 * d), 1e-6);
  // 40 degrees off: outside the 30 degree cone.
  const double b = 40 * M_PI / 180;
  EXPECT_EQ(run(at(d * std::sin(b), 0, -d * std::cos(b))).window.color[0], 0);
}

TEST_F(Tnl, TwoSidedLightingLightsTheBackWithTheFlippedNormal) {
  diffuse_only(GL_LIGHT0, {0, 0, 1, 0});
  gl.glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1);
  // The normal points away from the light: the front gets nothing, the back all.
  const FrontVertex v = run(at(0, 0, -1, {0, 0, -1}));
  EXPECT_EQ(v.window.color[0], 0);
  EXPECT_DOUBLE_EQ(v.back_color[0], 1);
  gl.glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0);
  EXPECT_EQ(run(at(0, 0, -1, {0, 0, -1})).back_color[0], 0);
}

TEST_F(Tnl, ColorMaterialTracksTheVertexColour) {
  diffuse_only(GL_LIGHT0, {0, 0, 1, 0});
  gl.glEnable(GL_COLOR_MATERIAL);
  VertexInput in = at(0, 0, -1);
  in.color = {0.25, 0.5, 0.75, 0.5};
  const FrontVertex v = run(in);
  // Light 0 diffuse is white, its ambient black: colour = the vertex colour.
  EXPECT_NEAR(v.window.color[0], 0.25, 1e-12);
  EXPECT_NEAR(v.window.color[1], 0.5, 1e-12);
  EXPECT_NEAR(v.window.color[2], 0.75, 1e-12);
  EXPECT_NEAR(v.window.color[3], 0.5, 1e-12);
}

TEST_F(Tnl, NormalsUseTheInverseTransposeAndRescaleOrNormalize) {
  diffuse_only(GL_LIGHT0, {1, 0, 0, 0});
  const double s = std::sqrt(0.5);
  gl.glScalef(0.5, 0.5, 0.5);
  // Uniform scale 0.5: the inverse transpose doubles the normal, n.l = 2 s (clamped to 1).
  EXPECT_DOUBLE_EQ(run(at(0, 0, -1, {s, s, 0})).window.color[0], 1);
  gl.glEnable(GL_RESCALE_NORMAL);
  EXPECT_NEAR(run(at(0, 0, -1, {s, s, 0})).window.color[0], s, 1e-12);
  gl.glDisable(GL_RESCALE_NORMAL);
  gl.glEnable(GL_NORMALIZE);
  EXPECT_NEAR(run(at(0, 0, -1, {s, s, 0})).window.color[0], s, 1e-12);
  // Non-uniform scale: the normal of the plane x = y, scaled by (2, 1, 1), is (1/2, 1, 0) normalized.
  gl.glLoadIdentity();
  gl.glScalef(2, 1, 1);
  EXPECT_NEAR(run(at(0, 0, -1, {s, s, 0})).window.color[0], 0.5 / std::sqrt(1.25), 1e-12);
}

TEST_F(Tnl, PointSizeAttenuatesWithEyeDistanceAndClamps) {
  const float att[3] = {1, 0, 0.25f};
  gl.glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  gl.glPointSize(8);
  VertexInput in = at(0, 0, -4);
  in.point_size = 8;
  // d = 4: 8 * sqrt(1 / (1 + 0.25 * 16)) = 8 / sqrt(5)
  EXPECT_NEAR(run(in).window.point_size, 8 / std::sqrt(5.0), 1e-12);
  gl.glPointParameterf(GL_POINT_SIZE_MIN, 5);
  EXPECT_DOUBLE_EQ(run(in).window.point_size, 5);
}

TEST_F(Tnl, ClipPlanesAreStoredInEyeSpace) {
  gl.glTranslatef(0, 0, -5);
  const float plane[4] = {0, 0, 1, 1};  // z_obj >= -1
  gl.glClipPlanef(GL_CLIP_PLANE2, plane);
  float back[4] = {};
  gl.glGetClipPlanef(GL_CLIP_PLANE2, back);
  // In eye space z_obj = z_eye + 5: z_eye + 6 >= 0.
  EXPECT_FLOAT_EQ(back[2], 1);
  EXPECT_FLOAT_EQ(back[3], 6);
}

}  // namespace
}  // namespace simdavid::testing
