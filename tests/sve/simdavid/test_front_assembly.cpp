// Primitive assembly through the whole device: the spec's primitive counts
// per mode, face determination and culling, the provoking vertex of flat
// shading, two-sided colour choice, viewport/depth-range mapping, polygon
// offset and clipping into fan pieces, observed through the operation counts
// and the post-T&L geometry trace.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "front_fixture.h"
#include "geometry_trace.h"

namespace simdavid::testing {
namespace {

std::string temp_path(const char* tag) {
  return (std::filesystem::temp_directory_path() /
          ("simfront_" + std::string(tag) + "_" + std::to_string(::getpid()) + ".geom"))
      .string();
}

Options traced(const std::string& path) {
  Options o;
  o.geometry_trace_path = path;
  return o;
}

// Six vertices on a hexagon-ish fan around the centre, counter-clockwise.
const std::vector<float> kSix = {0, 0, 0, 1,  0.5f, 0, 0, 1,  0.4f, 0.4f, 0, 1,
                                 0, 0.5f, 0, 1, -0.4f, 0.4f, 0, 1, -0.5f, 0, 0, 1};

class Assembly : public Front {
 protected:
  Assembly() : Front(32, 32, traced(temp_path("asm"))), path_(temp_path("asm")) {}
  ~Assembly() override { std::filesystem::remove(path_); }
  std::vector<GeometryRecord> records() {
    device.swap();
    std::ifstream in(path_);
    return parse_geometry_trace(in);
  }
  std::string path_;
};

struct ModeCount {
  GLenum mode;
  uint64_t triangles, lines, points;
};

TEST_F(Assembly, EachModeAssemblesTheSpecsPrimitiveCount) {
  const ModeCount cases[] = {{GL_TRIANGLES, 2, 0, 0},  {GL_TRIANGLE_STRIP, 4, 0, 0}, {GL_TRIANGLE_FAN, 4, 0, 0},
                             {GL_LINES, 0, 3, 0},      {GL_LINE_STRIP, 0, 5, 0},     {GL_LINE_LOOP, 0, 6, 0},
                             {GL_POINTS, 0, 0, 6}};
  for (const ModeCount& m : cases) {
    device.reset_counts();
    draw(m.mode, kSix);
    const OpCounts& c = device.counts();
    EXPECT_EQ(c.triangles_in, m.triangles) << "mode " << m.mode;
    EXPECT_EQ(c.lines_drawn, m.lines) << "mode " << m.mode;
    EXPECT_EQ(c.points_drawn, m.points) << "mode " << m.mode;
    EXPECT_EQ(c.vertices, 6u);
  }
}

TEST_F(Assembly, StripKeepsOneWindingSoBackFaceCullingKeepsAll) {
  gl.glEnable(GL_CULL_FACE);
  // A counter-clockwise strip: (0,1,2), (2,1,3) after the odd swap.
  draw(GL_TRIANGLE_STRIP, {-0.5f, -0.5f, 0, 1, 0.5f, -0.5f, 0, 1, -0.5f, 0.5f, 0, 1, 0.5f, 0.5f, 0, 1});
  EXPECT_EQ(device.counts().triangles_drawn, 2u);
  EXPECT_EQ(device.counts().triangles_culled, 0u);
}

TEST_F(Assembly, CullFaceAndFrontFaceDecideWhatIsDiscarded) {
  const std::vector<float> ccw = {-0.5f, -0.5f, 0, 1, 0.5f, -0.5f, 0, 1, 0, 0.5f, 0, 1};
  gl.glEnable(GL_CULL_FACE);
  struct Case {
    GLenum front, cull;
    bool drawn;
  } cases[] = {{GL_CCW, GL_BACK, true},  {GL_CCW, GL_FRONT, false}, {GL_CW, GL_BACK, false},
               {GL_CW, GL_FRONT, true},  {GL_CCW, GL_FRONT_AND_BACK, false}};
  for (const Case& k : cases) {
    device.reset_counts();
    gl.glFrontFace(k.front);
    gl.glCullFace(k.cull);
    draw(GL_TRIANGLES, ccw);
    EXPECT_EQ(device.counts().triangles_drawn, k.drawn ? 1u : 0u) << k.front << " " << k.cull;
    EXPECT_EQ(device.counts().triangles_culled, k.drawn ? 0u : 1u);
  }
}

TEST_F(Assembly, ZeroAreaTrianglesAreCulled) {
  draw(GL_TRIANGLES, {0, 0, 0, 1, 0.5f, 0.5f, 0, 1, 0.25f, 0.25f, 0, 1});
  EXPECT_EQ(device.counts().triangles_in, 1u);
  EXPECT_EQ(device.counts().triangles_culled, 1u);
  EXPECT_EQ(device.counts().triangles_drawn, 0u);
}

TEST_F(Assembly, FlatShadingTakesTheProvokingVertexColour) {
  gl.glShadeModel(GL_FLAT);
  const std::vector<float> rgba = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1};
  draw(GL_TRIANGLE_FAN, {-0.5f, -0.5f, 0, 1, 0.5f, -0.5f, 0, 1, 0.5f, 0.5f, 0, 1, -0.5f, 0.5f, 0, 1}, rgba);
  draw(GL_LINE_LOOP, {-0.5f, -0.5f, 0, 1, 0.5f, -0.5f, 0, 1, 0.5f, 0.5f, 0, 1}, rgba);
  const auto r = records();
  ASSERT_EQ(r.size(), 5u);
  // Fan triangle i takes vertex i + 2; a loop segment takes its second vertex,
  // the closing one the first (table 2.2).
  const std::array<double, 4> expect[5] = {{0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 0, 0, 1}};
  for (size_t i = 0; i < r.size(); ++i)
    for (int k = 0; k < r[i].vertex_count; ++k) EXPECT_EQ(r[i].v[k].color, expect[i]) << "record " << i;
  EXPECT_NE(r[0].state.find("shade=flat"), std::string::npos);
}

TEST_F(Assembly, ViewportAndDepthRangeGiveWindowCoordinates) {
  gl.glViewport(4, 8, 16, 8);
  gl.glDepthRangef(0.25f, 0.75f);
  draw(GL_POINTS, {0.5f, -0.5f, 0.5f, 1, 1, 1, -1, 2});
  const auto r = records();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].v[0].x, 4 + (0.5 + 1) * 8);
  EXPECT_DOUBLE_EQ(r[0].v[0].y, 8 + (-0.5 + 1) * 4);
  EXPECT_DOUBLE_EQ(r[0].v[0].z, 0.5 + 0.5 * 0.25);
  // (1, 1, -1, 2) divides by w = 2.
  EXPECT_DOUBLE_EQ(r[1].v[0].x, 4 + 1.5 * 8);
  EXPECT_DOUBLE_EQ(r[1].v[0].z, 0.5 - 0.5 * 0.25);
  EXPECT_DOUBLE_EQ(r[1].v[0].inv_w, 0.5);
}

TEST_F(Assembly, PolygonOffsetAddsSlopeTimesFactorPlusUnits) {
  gl.glEnable(GL_POLYGON_OFFSET_FILL);
  gl.glPolygonOffset(2, 4);
  // z_ndc from -0.5 to 0.5 across x in [-1, 1]: z_w from 0.25 to 0.75 across 32 px.
  draw(GL_TRIANGLES, {-1, -1, -0.5f, 1, 1, -1, 0.5f, 1, -1, 1, -0.5f, 1});
  const auto r = records();
  ASSERT_EQ(r.size(), 1u);
  const double slope = 0.5 / 32, units = 1 / (std::ldexp(1.0, 24) - 1);
  EXPECT_NEAR(r[0].v[0].z, 0.25 + 2 * slope + 4 * units, 1e-12);
  EXPECT_NEAR(r[0].v[1].z, 0.75 + 2 * slope + 4 * units, 1e-12);
}

TEST_F(Assembly, TriangleCrossingAPlaneBecomesFanPieces) {
  draw(GL_TRIANGLES, {-0.5f, -0.5f, 0, 1, 2, -0.5f, 0, 1, -0.5f, 0.5f, 0, 1});
  const OpCounts& c = device.counts();
  EXPECT_EQ(c.primitives, 1u);
  EXPECT_EQ(c.primitives_clipped, 1u);
  EXPECT_EQ(c.clip_vertices, 2u);
  EXPECT_EQ(c.triangles_in, 2u);  // a quad after clipping x <= w
  const auto r = records();
  ASSERT_EQ(r.size(), 2u);
  for (const auto& t : r)
    for (int k = 0; k < 3; ++k) EXPECT_LE(t.v[k].x, 32 + 1e-9);
}

TEST_F(Assembly, TwoSidedLightingGivesBackFacesTheBackColour) {
  diffuse_only(GL_LIGHT0, {0, 0, 1, 0});
  gl.glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1);
  gl.glNormal3f(0, 0, 1);
  // Clockwise in window space: a back face; its normal (toward the light)
  // flipped points away, so the back colour is black, the front white.
  draw(GL_TRIANGLES, {-0.5f, -0.5f, 0, 1, 0, 0.5f, 0, 1, 0.5f, -0.5f, 0, 1});
  const auto r = records();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].v[0].color, (std::array<double, 4>{0, 0, 0, 1}));
}

TEST_F(Assembly, GeometryTraceRoundTripsEveryNumber) {
  gl.glEnable(GL_DEPTH_TEST);
  const std::vector<float> rgba = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1, 0, 0.25f};
  gl.glMultiTexCoord4f(GL_TEXTURE1, 0.125f, 0.375f, 0.5f, 2);
  draw(GL_TRIANGLES, {-0.7f, -0.3f, 0.1f, 1.3f, 0.6f, -0.2f, -0.3f, 1.1f, 0.1f, 0.8f, 0.6f, 0.9f}, rgba);
  const auto r = records();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, GeometryRecord::Kind::triangle);
  EXPECT_EQ(r[0].frame, 0u);  // drawn before the first swap
  EXPECT_NE(r[0].state.find("depth=LESS,write"), std::string::npos);
  // The colours travel unchanged (no lighting), float to double exactly.
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 4; ++i) EXPECT_EQ(r[0].v[k].color[i], double(rgba[k * 4 + i]));
  EXPECT_EQ(r[0].v[2].tex[1], (std::array<double, 4>{0.125, 0.375, 0.5, 2}));
  EXPECT_DOUBLE_EQ(r[0].v[1].inv_w, 1 / double(1.1f));
}

TEST(GeometryTraceFormat, MalformedLinesNameTheirLineNumber) {
  std::istringstream bad("# header\nD 0 TRIANGLES\nT 1 2 3\n");
  try {
    parse_geometry_trace(bad);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::istringstream unknown("X 1\n");
  EXPECT_THROW(parse_geometry_trace(unknown), std::runtime_error);
}

}  // namespace
}  // namespace simdavid::testing
