// GLES 1.1 lighting through the GL entry points, against vertex colours
// worked out by hand from the spec's lighting equation (section 2.12.1).
// Eye space = object space here (modelview identity) unless a test says so;
// an orthographic projection keeps every test vertex inside the frustum.
#include <cmath>

#include "gl_fixture.h"

namespace {

class LightingTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    glMatrixMode(GL_PROJECTION);
    glOrthof(-4, 4, -4, 4, -4, 4);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const float black[] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);  // specular off unless a test wants it
  }
  // Lit colour of vertex 0 of a triangle at p with normal n.
  void lit(const float p[3], const float n[3], float color[4]) {
    const float pos[9] = {p[0], p[1], p[2], p[0] + 0.1f, p[1], p[2], p[0], p[1] + 0.1f, p[2]};
    const float nrm[9] = {n[0], n[1], n[2], n[0], n[1], n[2], n[0], n[1], n[2]};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    ctx().pipeline->out_count = 0;
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ASSERT_EQ(out_count(), 3u);
    for (int c = 0; c < 4; ++c) color[c] = out()[0].color[c];
  }
};

constexpr float kGlobal = 0.2f * 0.2f;  // light-model ambient x default material ambient

TEST_F(LightingTest, DirectionalDiffuseIsNDotLTimesMaterialDiffuse) {
  const float dir[] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  const float p[] = {0, 0, 0}, n[] = {0, 0.6f, 0.8f};
  float c[4];
  lit(p, n, c);
  // 0.2 * 0.2 + (n.L = 0.8) * 0.8 * 1
  EXPECT_NEAR(c[0], kGlobal + 0.8f * 0.8f, 1e-5f);
  EXPECT_NEAR(c[1], kGlobal + 0.8f * 0.8f, 1e-5f);
  EXPECT_NEAR(c[3], 1.0f, 1e-6f);  // alpha = material diffuse alpha
}

TEST_F(LightingTest, PointLightIsAttenuatedByDistance) {
  const float pos[] = {0, 0, 2, 1}, amb[] = {0.3f, 0.3f, 0.3f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25f);
  const float p[] = {0, 0, 0}, n[] = {0, 0, 1};
  float c[4];
  lit(p, n, c);
  // d = 2: 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3, times (0.2 * 0.3 + 1 * 0.8).
  EXPECT_NEAR(c[0], kGlobal + (0.06f + 0.8f) / 3.0f, 1e-5f);
}

TEST_F(LightingTest, SpotLightInsideConeUsesExponentOutsideAddsNothing) {
  const float pos[] = {0, 0, 2, 1}, down[] = {0, 0, -1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2);
  const float n[] = {0, 0, 1};
  float c[4];
  const float inside[] = {0.5f, 0, 0};
  lit(inside, n, c);
  // L = (-0.5, 0, 2) / sqrt(4.25); cos = 2 / sqrt(4.25) > cos 30 degrees.
  const double cos_a = 2.0 / std::sqrt(4.25);
  EXPECT_NEAR(c[0], kGlobal + cos_a * cos_a * 0.8 * cos_a, 1e-5);
  const float outside[] = {2.0f, 0, 0};
  lit(outside, n, c);
  // cos = 2 / sqrt(8) = 0.707 < cos 30: the light contributes nothing.
  EXPECT_NEAR(c[0], kGlobal, 1e-6f);
}

TEST_F(LightingTest, SpecularWithShininess128) {
  const float dir[] = {0, 0, 1, 0}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  const float a = 0.1f;
  const float p[] = {0, 0, 0}, n[] = {std::sin(a), 0, std::cos(a)};
  float c[4];
  lit(p, n, c);
  // No local viewer in ES: h = normalize(L + (0, 0, 1)) = (0, 0, 1).
  EXPECT_NEAR(c[0], std::pow(std::cos(0.1), 128.0), 1e-4);
  EXPECT_EQ(c[3], 1.0f);  // alpha is the material diffuse alpha (black has alpha 1)
}

TEST_F(LightingTest, SpecularWithFractionalShininessAndSpotExponent) {
  // Whole exponents take repeated squaring, fractional ones powf: both must
  // follow the same formula.
  const float pos[] = {0, 0, 2, 1}, down[] = {0, 0, -1}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.5f);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.5f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  const float p[] = {0.5f, 0, 0}, n[] = {0, 0, 1};
  float c[4];
  lit(p, n, c);
  // L = (-0.5, 0, 2) / |.|; h = normalize(L + (0, 0, 1)); spot = (-L.s)^3.5.
  const double len = std::sqrt(4.25), lx = -0.5 / len, lz = 2.0 / len;
  const double hl = std::sqrt(lx * lx + (lz + 1) * (lz + 1));
  const double ndoth = (lz + 1) / hl;
  EXPECT_NEAR(c[0], std::pow(lz, 3.5) * std::pow(ndoth, 12.5), 1e-5);
}

TEST_F(LightingTest, LightPositionIsTransformedByModelviewAtSetTime) {
  glLoadIdentity();
  glRotatef(90, 0, 1, 0);  // about y: object -x becomes eye +z
  const float dir[] = {-1, 0, 0, 0};  // after the rotation: (0, 0, 1) in eye space
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLoadIdentity();
  const float p[] = {0, 0, 0}, n[] = {0, 0, 1};
  float c[4];
  lit(p, n, c);
  EXPECT_NEAR(c[0], kGlobal + 0.8f, 1e-5f);
}

TEST_F(LightingTest, TwoSidedLightingLightsBackFacesWithTheFlippedNormal) {
  const float dir[] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1);
  // Clockwise in window space = back facing; the normal points away from the light.
  const float pos[9] = {0, 0, 0, 0, 0.5f, 0, 0.5f, 0, 0};
  const float nrm[9] = {0, 0, -1, 0, 0, -1, 0, 0, -1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos);
  glNormalPointer(GL_FLOAT, 0, nrm);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(out_count(), 3u);
  EXPECT_NEAR(out()[0].color[0], kGlobal + 0.8f, 1e-5f);  // lit as if facing the light
}

TEST_F(LightingTest, ColorMaterialTracksTheCurrentColor) {
  const float dir[] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0.5f, 0.25f, 1.0f, 0.5f);
  const float p[] = {0, 0, 0}, n[] = {0, 0, 1};
  float c[4];
  lit(p, n, c);
  // ambient and diffuse follow the colour: 0.2 * col + 1 * col.
  EXPECT_NEAR(c[0], 1.2f * 0.5f, 1e-5f);
  EXPECT_NEAR(c[1], 1.2f * 0.25f, 1e-5f);
  EXPECT_NEAR(c[2], 1.0f, 1e-6f);  // 1.2 clamped to 1
  EXPECT_NEAR(c[3], 0.5f, 1e-6f);
}

// GL 2.12.3: while COLOR_MATERIAL is on, the current colour IS the
// material's ambient and diffuse: queries show it, enabling takes the colour
// current at the call, and the material keeps the last one when it goes off.
TEST_F(LightingTest, ColorMaterialWritesTheMaterialAndKeepsItWhenDisabled) {
  glColor4f(0.7f, 0.6f, 0.5f, 1);
  glEnable(GL_COLOR_MATERIAL);
  float m[4];
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
  EXPECT_EQ(m[0], 0.7f);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, m);
  EXPECT_EQ(m[1], 0.2f);
  const float white[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);  // tracked: dropped
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
  EXPECT_EQ(m[1], 0.2f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDisable(GL_COLOR_MATERIAL);
  glColor4f(1, 1, 1, 1);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
  EXPECT_EQ(m[3], 0.4f);
  // Lit without colour material now: the kept diffuse (0.1, 0.2, 0.3, 0.4).
  const float dir[] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  const float p[] = {0, 0, 0}, n[] = {0, 0, 1};
  float c[4];
  lit(p, n, c);
  EXPECT_NEAR(c[0], 0.2f * 0.1f + 0.1f, 1e-6f);  // model ambient * kept ambient + diffuse
  EXPECT_NEAR(c[3], 0.4f, 1e-6f);
}

// Spec 2.11.3: RESCALE_NORMAL multiplies the eye normal by 1 / |third row
// of M^-1|, so a non-unit normal keeps its length under a uniform scale,
// where NORMALIZE would make it unit and neither would leave it scaled.
TEST_F(LightingTest, RescaleNormalUndoesAUniformScaleWithoutNormalising) {
  const float dir[] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glScalef(2, 2, 2);
  const float p[] = {0, 0, 0}, half[] = {0, 0, 0.5f};
  float c[4];
  lit(p, half, c);
  EXPECT_NEAR(c[0], kGlobal + 0.25f * 0.8f, 1e-5f);  // n_eye = n / 2
  glEnable(GL_RESCALE_NORMAL);
  lit(p, half, c);
  EXPECT_NEAR(c[0], kGlobal + 0.5f * 0.8f, 1e-5f);  // rescaled back to 0.5
  glEnable(GL_NORMALIZE);  // wins over rescale
  lit(p, half, c);
  EXPECT_NEAR(c[0], kGlobal + 0.8f, 1e-5f);
}

}  // namespace
