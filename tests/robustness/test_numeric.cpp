// Stiff and extreme inputs through the whole stack (GL -> T&L -> driver ->
// checking link -> board -> model): non-finite attributes, w -> 0 across the
// near plane, coordinates of 1e30 and 1e-30, near-singular modelviews, spot
// exponent and shininess 128, GLfixed overflow, huge texture coordinates.
// Every test also proves, through the checking link, that no register write
// or vertex record the driver produced was out of range (stack.h
// expect_clean), and compares pixels with a reference run or an analytic
// value rather than only "did not crash".
#include <GLES/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "entry_points.h"
#include "scene_util.h"
#include "stack.h"

namespace robust {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr uint16_t kSide = 64;

class Numeric : public ::testing::Test {
 protected:
  void SetUp() override {
    stack_ = std::make_unique<Stack>(kSide, kSide);
    ASSERT_TRUE(stack_->ok());
    reset_transform();
  }
  void TearDown() override { stack_->expect_clean(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  std::vector<uint32_t> frame() { return stack_->pixels(); }
  std::unique_ptr<Stack> stack_;
};

// Four triangles, one per quadrant, in four colours; triangle 2's middle
// vertex is the one the tests spoil.
std::vector<Vtx> quadrant_triangles() {
  const float centre[4][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {-0.5f, 0.5f}, {0.5f, 0.5f}};
  const float colour[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};
  std::vector<Vtx> v;
  for (int t = 0; t < 4; ++t) {
    const float cx = centre[t][0], cy = centre[t][1];
    const float corner[3][2] = {{cx - 0.4f, cy - 0.4f}, {cx + 0.4f, cy - 0.4f}, {cx, cy + 0.4f}};
    const float st[3][2] = {{0, 0}, {1, 0}, {0.5f, 1}};
    for (int k = 0; k < 3; ++k) {
      Vtx p = vtx(corner[k][0], corner[k][1]);
      for (int c = 0; c < 4; ++c) p.color[c] = colour[t][c];
      p.tex[0] = st[k][0];
      p.tex[1] = st[k][1];
      v.push_back(p);
    }
  }
  return v;
}

constexpr size_t kSpoiled = 7;  // triangle 2, middle vertex

enum class Attr { kPositionX, kPositionW, kColor, kNormal, kTexS, kTexQ };

struct BadInput {
  Attr attr;
  float value;
  const char* name;
};

class NonFiniteAttribute : public Numeric, public ::testing::WithParamInterface<BadInput> {
 protected:
  // The state each attribute needs to be read at all: lighting for the
  // normal (colour material keeps the four colours), a texture for s and q.
  uint32_t enable_consumer(Attr a) {
    if (a == Attr::kNormal) {
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glEnable(GL_COLOR_MATERIAL);
      return kColorArray | kNormalArray;
    }
    if (a == Attr::kTexS || a == Attr::kTexQ) {
      checker_texture();
      return kColorArray | kTexArray;
    }
    return kColorArray;
  }
};

void spoil(Vtx& v, Attr a, float value) {
  switch (a) {
    case Attr::kPositionX: v.pos[0] = value; break;
    case Attr::kPositionW: v.pos[3] = value; break;
    case Attr::kColor: v.color[1] = value; break;
    case Attr::kNormal: v.normal[2] = value; break;
    case Attr::kTexS: v.tex[0] = value; break;
    case Attr::kTexQ: v.tex[3] = value; break;
  }
}

// The contract: the primitive holding a NaN or infinity is dropped
// and nothing else changes, so the frame equals a frame drawn without it.
TEST_P(NonFiniteAttribute, DropsOnlyItsTriangle) {
  const BadInput& in = GetParam();
  const uint32_t arrays = enable_consumer(in.attr);
  std::vector<Vtx> without = quadrant_triangles();
  without.erase(without.begin() + 6, without.begin() + 9);
  clear_to(0, 0, 0);
  draw(without, arrays);
  const std::vector<uint32_t> reference = frame();

  std::vector<Vtx> with = quadrant_triangles();
  spoil(with[kSpoiled], in.attr, in.value);
  clear_to(0, 0, 0);
  draw(with, arrays);
  const std::vector<uint32_t> spoiled = frame();
  EXPECT_EQ(count_differing(reference, spoiled), 0u) << in.name;
  EXPECT_GT(count_equal(reference, rgba(0, 0, 0)), 0u);
}

const BadInput kBadInputs[] = {
    {Attr::kPositionX, kNaN, "position_x_nan"}, {Attr::kPositionX, kInf, "position_x_inf"},
    {Attr::kPositionW, kNaN, "position_w_nan"}, {Attr::kPositionW, -kInf, "position_w_minus_inf"},
    {Attr::kColor, kNaN, "color_nan"},          {Attr::kColor, kInf, "color_inf"},
    {Attr::kNormal, kNaN, "normal_nan"},        {Attr::kNormal, -kInf, "normal_minus_inf"},
    {Attr::kTexS, kNaN, "texcoord_s_nan"},      {Attr::kTexS, kInf, "texcoord_s_inf"},
    {Attr::kTexQ, kNaN, "texcoord_q_nan"},      {Attr::kTexQ, kInf, "texcoord_q_inf"},
};
INSTANTIATE_TEST_SUITE_P(Robust, NonFiniteAttribute, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return std::string(i.param.name); });

// A non-finite current attribute spoils every primitive drawn with it; once
// it is replaced, drawing is exactly as if it had never been set.
class NonFiniteCurrent : public NonFiniteAttribute {};

TEST_P(NonFiniteCurrent, DropsItsDrawAndNothingAfter) {
  const BadInput& in = GetParam();
  const uint32_t arrays = enable_consumer(in.attr) & ~(kColorArray | kNormalArray | kTexArray);
  std::vector<Vtx> first = quadrant_triangles();
  first.resize(3);
  const auto set_current = [&](float bad) {
    switch (in.attr) {
      case Attr::kColor: glColor4f(0.5f, bad, 0.5f, 1); break;
      case Attr::kNormal: glNormal3f(0, 0, bad); break;
      case Attr::kTexS: glMultiTexCoord4f(GL_TEXTURE0, bad, 0.5f, 0, 1); break;
      default: glMultiTexCoord4f(GL_TEXTURE0, 0.5f, 0.5f, 0, bad); break;
    }
  };
  clear_to(0, 0, 0);
  set_current(1);
  draw(first, arrays);
  const std::vector<uint32_t> reference = frame();

  clear_to(0, 0, 0);
  set_current(in.value);
  draw(quadrant_triangles(), arrays);
  EXPECT_EQ(count_equal(frame(), rgba(0, 0, 0)), size_t{kSide} * kSide) << in.name << ": nothing may be drawn";
  set_current(1);
  draw(first, arrays);
  EXPECT_EQ(count_differing(reference, frame()), 0u) << in.name;
}

const BadInput kBadCurrent[] = {
    {Attr::kColor, kNaN, "color_nan"},   {Attr::kColor, -kInf, "color_minus_inf"},
    {Attr::kNormal, kNaN, "normal_nan"}, {Attr::kNormal, kInf, "normal_inf"},
    {Attr::kTexS, kNaN, "texcoord_nan"}, {Attr::kTexQ, kInf, "texcoord_q_inf"},
};
INSTANTIATE_TEST_SUITE_P(Robust, NonFiniteCurrent, ::testing::ValuesIn(kBadCurrent),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return std::string(i.param.name); });

// Values GL clamps to [0, 1] when they are set stay in [0, 1] for NaN and
// infinities too: a NaN clear colour must not reach the driver's unorm
// conversion (a float-to-integer cast of NaN is undefined behaviour).
TEST_F(Numeric, ClampedStateNeverHoldsNaN) {
  glClearColor(kNaN, kInf, -kInf, kNaN);
  glClearDepthf(kNaN);
  glDepthRangef(kNaN, kInf);
  glAlphaFunc(GL_LESS, kNaN);
  struct Query {
    GLenum pname;
    int count;
  };
  for (const Query q : {Query{GL_COLOR_CLEAR_VALUE, 4}, Query{GL_DEPTH_CLEAR_VALUE, 1}, Query{GL_DEPTH_RANGE, 2},
                        Query{GL_ALPHA_TEST_REF, 1}}) {
    GLfloat v[4] = {-1, -1, -1, -1};
    glGetFloatv(q.pname, v);
    for (int i = 0; i < q.count; ++i)
      EXPECT_TRUE(v[i] >= 0.0f && v[i] <= 1.0f) << "pname 0x" << std::hex << q.pname << "[" << i << "] = " << v[i];
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const std::vector<uint32_t> px = frame();
  EXPECT_EQ(count_equal(px, px[0]), px.size()) << "a clear is one colour";
}

// A floor quad at y = -1 reaching from behind the eye (w < 0) to the far
// plane: clipped at the near plane it covers exactly the rows below the
// horizon (the far edge projects to y_ndc = -1/900, inside row 31), and no
// clipped vertex leaves the viewport.
TEST_F(Numeric, FloorCrossingTheNearPlaneCoversExactlyTheRowsBelowTheHorizon) {
  glMatrixMode(GL_PROJECTION);
  glFrustumf(-1, 1, -1, 1, 1, 1000);
  glMatrixMode(GL_MODELVIEW);
  clear_to(0, 0, 0);
  std::vector<Vtx> floor = {vtx(-1e4f, -1, 50), vtx(1e4f, -1, 50),   vtx(1e4f, -1, -900),
                            vtx(-1e4f, -1, 50), vtx(1e4f, -1, -900), vtx(-1e4f, -1, -900)};
  draw(floor, 0);
  const std::vector<uint32_t> px = frame();
  for (int y = 0; y < kSide; ++y) {
    size_t lit = 0;
    for (int x = 0; x < kSide; ++x) lit += px[static_cast<size_t>(y) * kSide + x] == rgba(255, 255, 255);
    EXPECT_EQ(lit, y < kSide / 2 ? size_t{kSide} : 0u) << "row " << y;
  }
}

// Vertices at eye distance 1e-7 (w -> 0, behind the near plane) and
// homogeneous positions with w = 1e-30, 0 and -1e-30: clipping keeps every
// surviving vertex in the viewport with Q in (0, 1] (checking link), and the
// part in front of the near plane is drawn.
TEST_F(Numeric, WNearZeroIsClippedToFiniteVerticesInsideTheViewport) {
  glMatrixMode(GL_PROJECTION);
  glFrustumf(-1, 1, -1, 1, 1, 1000);
  glMatrixMode(GL_MODELVIEW);
  checker_texture();  // the records then carry Q
  clear_to(0, 0, 0);
  std::vector<Vtx> v = {vtx(-1e4f, -1, -1e-7f), vtx(1e4f, -1, -1e-7f), vtx(0, -1, -900)};
  for (Vtx& p : v) p.tex[0] = p.tex[1] = 0.25f;  // white texel
  draw(v, kTexArray);
  const std::vector<uint32_t> px = frame();
  EXPECT_EQ(px[kSide / 2], rgba(255, 255, 255)) << "bottom centre lies on the floor";
  EXPECT_EQ(px[static_cast<size_t>(kSide - 1) * kSide + kSide / 2], rgba(0, 0, 0)) << "above the horizon";

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  for (float w : {1e-30f, 0.0f, -1e-30f, 1e-6f}) {
    std::vector<Vtx> h = {vtx(-0.5f, -0.5f), vtx(0.5f, -0.5f), vtx(0.5f, 0.5f, 0, w)};
    draw(h, kTexArray);
  }
  glFinish();
  EXPECT_GT(stack_->check().counts().vertices, 3u);
}

// Coordinates of 1e30 and 1e-30 in object space, scaled back by the
// modelview, draw the same triangle as unit coordinates up to edge pixels;
// a clip-space triangle of +-1e30 covers the whole viewport even with face
// culling on (its orientation must not overflow to NaN).
TEST_F(Numeric, HugeAndTinyCoordinatesDrawTheTriangleTheyDescribe) {
  const auto tri = [](float s) {
    return std::vector<Vtx>{vtx(-0.5f * s, -0.5f * s), vtx(0.5f * s, -0.5f * s), vtx(0, 0.5f * s)};
  };
  clear_to(0, 0, 0);
  draw(tri(1), 0);
  const std::vector<uint32_t> reference = frame();
  const size_t covered = size_t{kSide} * kSide - count_equal(reference, rgba(0, 0, 0));
  ASSERT_GT(covered, 500u);
  for (float s : {1e30f, 1e-30f}) {
    clear_to(0, 0, 0);
    glLoadIdentity();
    glScalef(1 / s, 1 / s, 1);
    draw(tri(s), 0);
    EXPECT_LE(count_differing(reference, frame()), 4u) << "object scale " << s;
  }
  glLoadIdentity();

  clear_to(0, 0, 0);
  glEnable(GL_CULL_FACE);
  draw({vtx(-1e30f, -1e30f), vtx(1e30f, -1e30f), vtx(0, 1e30f)}, 0);
  EXPECT_EQ(count_equal(frame(), rgba(255, 255, 255)), size_t{kSide} * kSide) << "CCW front face of 1e30";
  glDisable(GL_CULL_FACE);

  clear_to(0, 0, 0);
  draw({vtx(-1e-30f, -1e-30f), vtx(1e-30f, -1e-30f), vtx(0, 1e-30f)}, 0);
  EXPECT_LE(size_t{kSide} * kSide - count_equal(frame(), rgba(0, 0, 0)), 1u) << "a 1e-30 triangle is sub-pixel";

  clear_to(0, 0, 0);
  draw({vtx(-1, -1, 1e30f), vtx(1, -1, 1e30f), vtx(0, 1, 1e30f)}, 0);
  EXPECT_EQ(count_equal(frame(), rgba(0, 0, 0)), size_t{kSide} * kSide) << "beyond the far plane";
}

// Lines and points get the same treatment as triangles: a line from -1e30
// to +1e30 is clipped to the row it crosses (wide and smooth as well as
// thin), one with a NaN or infinite end is dropped, a point at 1e30 is
// outside; none of them may take longer than the pixels it covers.
TEST_F(Numeric, HugeAndNonFiniteLinesAndPointsAreClippedOrDropped) {
  stack_->allow_reach(7.0 / 2 + 1);  // the widest line below, smoothed
  for (const bool smooth : {false, true}) {
    for (const float width : {1.0f, 7.0f}) {
      smooth ? glEnable(GL_LINE_SMOOTH) : glDisable(GL_LINE_SMOOTH);
      glLineWidth(width);
      const size_t row = kSide / 2;
      const auto lit_in_row = [&](const std::vector<uint32_t>& px) {
        size_t lit = 0;
        for (int x = 0; x < kSide; ++x) lit += px[row * kSide + x] != rgba(0, 0, 0);
        return lit;
      };
      clear_to(0, 0, 0);
      draw({vtx(-1.5f, 0.01f), vtx(1.5f, 0.01f)}, 0, GL_LINES);
      EXPECT_EQ(lit_in_row(frame()), size_t{kSide}) << "a +-1.5 line; smooth " << smooth << " width " << width;
      clear_to(0, 0, 0);
      draw({vtx(-1e30f, 0.01f), vtx(1e30f, 0.01f), vtx(kNaN, 0.5f), vtx(1, 0.5f), vtx(-kInf, -0.5f), vtx(1, -0.5f)},
           0, GL_LINES);
      const std::vector<uint32_t> px = frame();
      EXPECT_EQ(lit_in_row(px), size_t{kSide}) << "the +-1e30 line; smooth " << smooth << " width " << width;
      size_t elsewhere = 0;
      for (size_t y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x)
          elsewhere += (y + 6 < row || y > row + 6) && px[y * kSide + x] != rgba(0, 0, 0);
      EXPECT_EQ(elsewhere, 0u) << "the non-finite lines are dropped";
    }
  }
  glDisable(GL_LINE_SMOOTH);
  glLineWidth(1);
  glPointSize(64);
  clear_to(0, 0, 0);
  draw({vtx(1e30f, 1e30f), vtx(kNaN, 0), vtx(0, kInf), vtx(-1e30f, 0)}, 0, GL_POINTS);
  EXPECT_EQ(count_equal(frame(), rgba(0, 0, 0)), size_t{kSide} * kSide);
  glPointSize(1);
}

// Clip coordinates of seeded random streams (EMDAVID_RANDOM_SEED=3, 12, 15 at
// 200,000 calls) whose matrices were nearly of rank one: every vertex lies
// close to one line through the clip-space origin, so an edge's visible part
// is tiny beside its length. Cut in float, their clipped ends landed far
// outside the viewport (x = 386 for a viewport ending at 95, -2.7e8) or
// were lost. Given as positions with identity matrices, each must draw what
// its exact clipping (rational arithmetic on these floats) draws: the same
// primitive given by its exact visible corners in NDC.
TEST_F(Numeric, PrimitivesNearTheClipSpaceOriginDrawTheirExactlyClippedShape) {
  stack_->allow_reach(1.0 / 2 + 1);  // smooth lines' fringe
  const auto same_frame = [&](const std::vector<Vtx>& clipped, const std::vector<Vtx>& exact, GLenum mode,
                              const char* what) {
    clear_to(0, 0, 0);
    draw(clipped, 0, mode);
    const std::vector<uint32_t> got = frame();
    clear_to(0, 0, 0);
    if (!exact.empty()) draw(exact, 0, mode);
    const std::vector<uint32_t> want = frame();
    EXPECT_EQ(count_differing(got, want), 0u) << what;
    EXPECT_EQ(count_equal(want, rgba(0, 0, 0)) < want.size(), exact.size() > 0) << what << ": the reference draws";
  };
  for (const bool smooth : {false, true}) {
    smooth ? glEnable(GL_LINE_SMOOTH) : glDisable(GL_LINE_SMOOTH);
    // Seed 3, call 76256: exactly, this segment misses the view volume.
    same_frame({vtx(-8.82870402e+31f, 5.50658051e+32f, 6.51006457e+31f, -1.32350805e+31f),
                vtx(3.64919771e+32f, -2.27605319e+33f, -2.6908267e+32f, 5.47050007e+31f)},
               {}, GL_LINES, "segment outside the volume");
    same_frame({vtx(-6.0236995e+12f, 1.09587884e+13f, -1.79174459e+13f, -1.9889205e+13f),
                vtx(1.52645678e+12f, -2.77705051e+12f, 4.54043317e+12f, 5.04009484e+12f)},
               {vtx(-0.15202333901458515f, -0.02813104675781482f), vtx(0.3028627094485946f, -0.5509917178618023f)},
               GL_LINES, "segment cut behind the eye");
  }
  glDisable(GL_LINE_SMOOTH);
  same_frame({vtx(-1.78478816e+38f, -253693.453f, 67929.5312f, -1.91001991e+34f),
              vtx(1.31031526e+38f, 186263.609f, -49867.8789f, 1.40225516e+34f),
              vtx(3.12150543e+38f, 443675.781f, -118781.109f, 3.3405292e+34f)},
             {vtx(-1, 0), vtx(1, 0), vtx(1, 0.6387105619355896f), vtx(-1, 0.6387105619355896f)}, GL_TRIANGLE_FAN,
             "seed 12 triangle");
  same_frame({vtx(1.20389491e+09f, -5.26928384e+09f, -1.42378982e+09f, 1.77982336e+09f),
              vtx(1.6816631e+09f, -7.36041011e+09f, -1.98882368e+09f, 2.48614963e+09f),
              vtx(-308640832.0f, 1.35087872e+09f, 365014944.0f, -456290720.0f)},
             {vtx(-1, -1), vtx(-1, 0.6300162219240714f), vtx(-0.23895908091342302f, -1)}, GL_TRIANGLES,
             "seed 15 triangle");
}

// One directional light along +z on a triangle in the xy plane with normal
// +z; material diffuse (0.8, 0.6, 0.4).
void setup_lit_triangle(bool normalize) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  if (normalize) glEnable(GL_NORMALIZE);
  const float diffuse[4] = {0.8f, 0.6f, 0.4f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glNormal3f(0, 0, 1);
}

const std::vector<Vtx> kBigTriangle = {vtx(-0.9f, -0.9f), vtx(0.9f, -0.9f), vtx(0, 0.9f)};

// A modelview that squashes z by 1e-20 (or to 0) leaves a triangle in the
// xy plane and its normalised normal unchanged: the lit image equals the
// identity one to the LSB. The inverse transpose of the near-singular
// matrix must not turn the normal into Inf or NaN on the way.
TEST_F(Numeric, NearSingularModelviewLightsAsTheLimitDoes) {
  setup_lit_triangle(true);
  clear_to(0, 0, 0);
  draw(kBigTriangle, 0);
  const std::vector<uint32_t> reference = frame();
  const size_t covered = size_t{kSide} * kSide - count_equal(reference, rgba(0, 0, 0));
  ASSERT_GT(covered, 1000u);
  for (float squash : {1e-20f, 1e-38f, 0.0f}) {
    clear_to(0, 0, 0);
    glLoadIdentity();
    glScalef(1, 1, squash);
    draw(kBigTriangle, 0);
    const std::vector<uint32_t> px = frame();
    int worst = 0;
    for (size_t i = 0; i < px.size(); ++i) worst = std::max(worst, channel_delta(px[i], reference[i]));
    EXPECT_LE(worst, 1) << "z scale " << squash;
  }
}

// Without NORMALIZE the same squash leaves a normal of length 1e20: every
// diffuse term saturates, and the colour clamp gives exactly white.
TEST_F(Numeric, NearSingularModelviewWithoutNormalizeSaturatesToWhite) {
  setup_lit_triangle(false);
  glScalef(1, 1, 1e-20f);
  clear_to(0, 0, 0);
  draw(kBigTriangle, 0);
  const std::vector<uint32_t> px = frame();
  EXPECT_GT(count_equal(px, rgba(255, 255, 255)), 1000u);
  EXPECT_EQ(count_equal(px, rgba(255, 255, 255)) + count_equal(px, rgba(0, 0, 0)), px.size());
}

// Spot exponent and shininess at their maximum, 128, against the GL
// lighting equation evaluated in double at the provoking vertex (flat
// shading, so every pixel carries exactly that vertex's colour).
TEST_F(Numeric, SpotExponentAndShininess128MatchTheLightingEquation) {
  glMatrixMode(GL_PROJECTION);
  glOrthof(-1, 1, -1, 1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glShadeModel(GL_FLAT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float zero[4] = {0, 0, 0, 1}, one[4] = {1, 1, 1, 1};
  const float light_pos[4] = {0, 0, 5, 1}, spot_dir[3] = {0, 0, -1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, one);
  glLightfv(GL_LIGHT0, GL_SPECULAR, one);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_dir);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128);
  const float diffuse[4] = {0.4f, 0.2f, 0.0f, 1}, specular[4] = {0.5f, 0.5f, 0.5f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);
  glNormal3f(0, 0, 1);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  for (float px_x : {0.1f, 0.5f, 0.9f}) {
    // Provoking vertex P = (px_x, 0, 0); L = light - P; ES has no local
    // viewer, so the half vector is normalize(L^ + (0, 0, 1)).
    const double lx = -px_x, lz = 5, len = std::sqrt(lx * lx + lz * lz);
    const double spot = std::pow(lz / len, 128);  // -L^ . (0, 0, -1)
    const double ndotl = lz / len;
    const double hx = lx / len, hz = lz / len + 1, hlen = std::sqrt(hx * hx + hz * hz);
    const double spec = std::pow(hz / hlen, 128);
    clear_to(0, 0, 0);
    draw({vtx(-0.9f, -0.9f), vtx(-0.9f, 0.9f), vtx(px_x, 0)}, 0);
    const std::vector<uint32_t> px = frame();
    const uint32_t centre = px[static_cast<size_t>(kSide / 2) * kSide + kSide / 8];
    for (int c = 0; c < 3; ++c) {
      const double want = std::min(1.0, spot * (diffuse[c] * ndotl + specular[c] * spec));
      const int got = static_cast<int>((centre >> (8 * c)) & 0xFF);
      EXPECT_NEAR(got, want * 255, 1.0) << "P.x " << px_x << " channel " << c;
    }
  }
}

// GLfixed results that do not fit s15.16 saturate (glGetFixedv of a matrix
// scaled past 32768, of a frustum with a 2/65536 wide near plane, of fog
// distances of 1e10), and geometry made with such matrices stays clean.
TEST_F(Numeric, FixedPointOverflowSaturates) {
  if (!exists(glGetFixedv)) GTEST_SKIP() << "glGetFixedv is not implemented yet";
  GLfixed m[16];
  glScalex(0x7FFFFFFF, 0x10000, 0x10000);
  glScalex(0x7FFFFFFF, 0x10000, 0x10000);
  glGetFixedv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 0x7FFFFFFF);
  EXPECT_EQ(m[5], 0x10000);
  glScalex(static_cast<GLfixed>(0x80000000), 0x10000, 0x10000);
  glGetFixedv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], static_cast<GLfixed>(0x80000000));
  clear_to(0, 0, 0);
  draw(kBigTriangle, 0);  // x spans +-1e13: clipped to the viewport
  glLoadIdentity();
  for (int i = 0; i < 4; ++i) glTranslatex(0x7FFFFFFF, 0, 0);
  glGetFixedv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 0x7FFFFFFF);
  draw(kBigTriangle, 0);  // far off to the right
  glLoadIdentity();

  glMatrixMode(GL_PROJECTION);
  glFrustumx(-1, 1, -0x10000, 0x10000, 0x7FFF0000, 0x7FFFFFFF);
  glGetFixedv(GL_PROJECTION_MATRIX, m);
  EXPECT_EQ(m[0], 0x7FFFFFFF) << "2n / (r - l) = 2^31 * 32767";
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);

  glFogf(GL_FOG_END, 1e10f);
  glFogf(GL_FOG_START, -1e10f);
  GLfixed f = 0;
  glGetFixedv(GL_FOG_END, &f);
  EXPECT_EQ(f, 0x7FFFFFFF);
  glGetFixedv(GL_FOG_START, &f);
  EXPECT_EQ(f, static_cast<GLfixed>(0x80000000));
  const std::vector<uint32_t> px = frame();
  EXPECT_GT(count_equal(px, rgba(255, 255, 255)), 1000u);
}

// A GL_FIXED position array at the ends of the s15.16 range (+-32768) is a
// triangle that covers the whole viewport.
TEST_F(Numeric, FixedVertexArrayAtTheRangeEndsCoversTheViewport) {
  const GLfixed big = 0x7FFFFFFF, small = static_cast<GLfixed>(0x80000000);
  const GLfixed pos[6] = {small, small, big, small, 0, big};
  clear_to(0, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FIXED, 0, pos);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
  EXPECT_EQ(count_equal(frame(), rgba(255, 255, 255)), size_t{kSide} * kSide);
}

// REPEAT makes the image invariant under an integer shift of the texture
// coordinates, and the driver exploits exactly that: coordinates near
// 65536 give the image of coordinates near 0, bit for bit. Coordinates of
// 1e30 saturate but still sample only texels; CLAMP_TO_EDGE at 1e30 is the
// corner texel everywhere.
TEST_F(Numeric, HugeTextureCoordinatesStayExactUnderRepeatAndBoundedOtherwise) {
  checker_texture();
  const auto textured = [](float offset, float scale) {
    std::vector<Vtx> v = kBigTriangle;
    const float st[3][2] = {{0, 0}, {2, 0}, {1, 2}};
    for (int k = 0; k < 3; ++k) {
      v[k].tex[0] = offset + scale * st[k][0];
      v[k].tex[1] = offset + scale * st[k][1];
    }
    return v;
  };
  clear_to(1, 0, 0);
  draw(textured(0, 1), kTexArray);
  const std::vector<uint32_t> reference = frame();
  clear_to(1, 0, 0);
  draw(textured(65536, 1), kTexArray);
  EXPECT_EQ(count_differing(reference, frame()), 0u);

  const uint32_t red = rgba(255, 0, 0), white = rgba(255, 255, 255), black = rgba(0, 0, 0);
  clear_to(1, 0, 0);
  draw(textured(0, 1e30f), kTexArray);
  std::vector<uint32_t> px = frame();
  EXPECT_EQ(count_equal(px, red) + count_equal(px, white) + count_equal(px, black), px.size());
  EXPECT_EQ(count_equal(px, red), count_equal(reference, red)) << "the triangle is still drawn";

  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  clear_to(1, 0, 0);
  draw(textured(1e30f, 0), kTexArray);
  px = frame();
  EXPECT_EQ(count_equal(px, white), px.size() - count_equal(reference, red)) << "texel (1, 1) everywhere";
}

}  // namespace
}  // namespace robust
