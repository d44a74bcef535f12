#include <cmath>
#include <limits>

#include "common.h"

namespace {

namespace em = hw::emdavid;
namespace vb = em::vb;
using fake::DriverFixture;

ddi::Vertex vertex(float x, float y, float z, float inv_w) {
  ddi::Vertex v{};
  v.x = x;
  v.y = y;
  v.z = z;
  v.inv_w = inv_w;
  v.color[0] = 1.0f;
  v.color[1] = 0.5f;
  v.color[2] = 0.25f;
  v.color[3] = 0.0f;
  v.fog = 0.75f;
  return v;
}

// Record words of vertex i of the first triangle packet.
struct Record {
  uint32_t attrs;
  const uint32_t* w;
  uint32_t at(uint32_t bit) const {
    // Words follow X, Y, Z in VERTEX_ATTR bit order; TEX units take two.
    uint32_t k = 3;
    for (uint32_t b : {vb::kAttrQ, vb::kAttrColor, vb::kAttrFog, vb::kAttrTex0, vb::kAttrTex1}) {
      if (b == bit) return k;
      if (attrs & b) k += (b == vb::kAttrTex0 || b == vb::kAttrTex1) ? 2 : 1;
    }
    return k;
  }
};

double s15_16(uint32_t w) { return static_cast<int32_t>(w) / 65536.0; }

struct VertexTest : DriverFixture {
  std::vector<fake::TrianglePacket> draw(const ddi::RasterState& s, const std::vector<ddi::Vertex>& v) {
    EXPECT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
    EXPECT_EQ(dev.draw_triangles(v.data(), static_cast<uint32_t>(v.size())), ddi::Status::ok) << msg();
    std::vector<fake::TrianglePacket> out;
    for (const auto& p : flush_and_parse()) {
      EXPECT_EQ(p.error, "");
      out.insert(out.end(), p.triangles.begin(), p.triangles.end());
    }
    return out;
  }
};

TEST_F(VertexTest, UntexturedRecordsCarryColourOnlyAndRoundXYToNearestSubpixel) {
  const std::vector<ddi::Vertex> v = {vertex(10.3f, 20.7f, 0.0f, 1), vertex(100.0f, 20.0f, 1.0f, 1),
                                      vertex(-3.25f, 50.0f, 0.5f, 1)};
  const auto pk = draw(ddi::RasterState{}, v);
  ASSERT_EQ(pk.size(), 1u);
  EXPECT_EQ(pk[0].attrs, vb::kAttrColor);
  ASSERT_EQ(pk[0].vertices, 3u);
  const uint32_t rw = vb::record_words(pk[0].attrs);
  for (int i = 0; i < 3; ++i) {
    const uint32_t* w = pk[0].words.data() + i * rw;
    EXPECT_EQ(static_cast<int32_t>(w[0]), std::lround(double{v[i].x} * 65536.0));
    EXPECT_EQ(static_cast<int32_t>(w[1]), std::lround(double{v[i].y} * 65536.0));
    EXPECT_EQ(w[3], 0x004080FFu);  // R=255, G=128, B=64, A=0, R in the low byte
  }
  EXPECT_EQ(pk[0].words[2], 0u);
  EXPECT_EQ(pk[0].words[rw + 2], 0xFFFFFFFFu);
  EXPECT_EQ(pk[0].words[2 * rw + 2], 0x80000000u);
}

TEST_F(VertexTest, QIsNormalisedPerTriangleSoTheLargestIsExactlyOne) {
  ddi::RasterState s;
  s.tex[0].enable = true;
  s.fog = true;
  std::vector<ddi::Vertex> v = {vertex(0, 0, 0.5f, 0.001f), vertex(10, 0, 0.5f, 0.004f),
                                vertex(0, 10, 0.5f, 0.002f)};
  for (int i = 0; i < 3; ++i) {
    v[i].tex[0][0] = 0.25f * i;
    v[i].tex[0][1] = 1.0f - 0.5f * i;
  }
  const auto pk = draw(s, v);
  ASSERT_EQ(pk.size(), 1u);
  EXPECT_EQ(pk[0].attrs, vb::kAttrQ | vb::kAttrColor | vb::kAttrFog | vb::kAttrTex0);  // no TEX1
  const uint32_t rw = vb::record_words(pk[0].attrs);
  const Record r{pk[0].attrs, nullptr};
  const double qmax = 0.004;
  for (int i = 0; i < 3; ++i) {
    const uint32_t* w = pk[0].words.data() + i * rw;
    const double q = w[r.at(vb::kAttrQ)] / 2147483648.0;
    EXPECT_NEAR(q, v[i].inv_w / qmax, 1e-7);
    EXPECT_EQ(w[r.at(vb::kAttrFog)], static_cast<uint32_t>(std::lround(0.75 * 65535)));
    // s and t come back when divided by Q, to s15.16 precision.
    EXPECT_NEAR(s15_16(w[r.at(vb::kAttrTex0)]) / q, v[i].tex[0][0], 1.0 / 65536 / q);
    EXPECT_NEAR(s15_16(w[r.at(vb::kAttrTex0) + 1]) / q, v[i].tex[0][1], 1.0 / 65536 / q);
  }
  EXPECT_EQ(pk[0].words[1 * rw + r.at(vb::kAttrQ)], vb::kQOne);
}

TEST_F(VertexTest, RepeatedTexCoordsFarOutsideRangeAreShiftedByAnIntegerPeriod) {
  ddi::RasterState s;
  s.tex[0].enable = true;  // REPEAT by default
  std::vector<ddi::Vertex> v = {vertex(0, 0, 0.5f, 1), vertex(10, 0, 0.5f, 1), vertex(0, 10, 0.5f, 1)};
  const float s0[3] = {100000.25f, 100001.75f, 100000.5f};
  for (int i = 0; i < 3; ++i) v[i].tex[0][0] = s0[i];
  const auto pk = draw(s, v);
  ASSERT_EQ(pk.size(), 1u);
  const uint32_t rw = vb::record_words(pk[0].attrs);
  const Record r{pk[0].attrs, nullptr};
  const double first = s15_16(pk[0].words[r.at(vb::kAttrTex0)]);
  double shift = double{s0[0]} - first;
  EXPECT_EQ(shift, std::floor(shift)) << "the shift is a whole number of periods";
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(s15_16(pk[0].words[i * rw + r.at(vb::kAttrTex0)]) + shift, s0[i]);
  EXPECT_EQ(dev.stats().tex_coords_saturated, 0u);
}

TEST_F(VertexTest, ClampedTexCoordsBeyondS15_16SaturateAndAreCounted) {
  ddi::RasterState s;
  s.tex[0].enable = true;
  s.tex[0].wrap_s = em::TexWrap::CLAMP_TO_EDGE;
  std::vector<ddi::Vertex> v = {vertex(0, 0, 0.5f, 1), vertex(10, 0, 0.5f, 1), vertex(0, 10, 0.5f, 1)};
  v[1].tex[0][0] = 1e6f;
  const auto pk = draw(s, v);
  ASSERT_EQ(pk.size(), 1u);
  const Record r{pk[0].attrs, nullptr};
  EXPECT_EQ(pk[0].words[vb::record_words(pk[0].attrs) + r.at(vb::kAttrTex0)], 0x7FFFFFFFu);
  EXPECT_EQ(dev.stats().tex_coords_saturated, 1u);
}

TEST_F(VertexTest, TrianglesWithNonFiniteOrOutOfRangeValuesAreDroppedAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<ddi::Vertex> v;
  auto add = [&](ddi::Vertex bad) {
    v.push_back(vertex(0, 0, 0.5f, 1));
    v.push_back(bad);
    v.push_back(vertex(0, 10, 0.5f, 1));
  };
  add(vertex(nan, 0, 0.5f, 1));
  add(vertex(10, inf, 0.5f, 1));
  add(vertex(10, 0, 1.5f, 1));      // z outside [0, 1]
  add(vertex(40000.0f, 0, 0.5f, 1));  // beyond s15.16
  add(vertex(10, 0, 1.0f + 1e-7f, 1));  // float error: kept, clamped to 1
  const auto pk = draw(ddi::RasterState{}, v);
  EXPECT_EQ(dev.dropped_triangles(), 4u);
  ASSERT_EQ(pk.size(), 1u);
  EXPECT_EQ(pk[0].vertices, 3u);
  EXPECT_EQ(pk[0].words[vb::record_words(pk[0].attrs) + 2], 0xFFFFFFFFu);
}

TEST_F(VertexTest, ATrianglePacketNeverSpansTwoVbs) {
  ddi::RasterState s;
  s.tex[0].enable = true;
  s.tex[1].enable = true;
  s.fog = true;
  std::vector<ddi::Vertex> v;
  for (int i = 0; i < 3 * 200; ++i) v.push_back(vertex(static_cast<float>(i % 50), static_cast<float>(i % 7), 0.5f, 1));
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  ASSERT_EQ(dev.draw_triangles(v.data(), static_cast<uint32_t>(v.size())), ddi::Status::ok);
  const auto vbs = flush_and_parse();
  ASSERT_GE(vbs.size(), 2u);  // 200 x 30-word triangles need several 4 KB VBs
  uint32_t vertices = 0;
  for (const auto& p : vbs) {
    EXPECT_EQ(p.error, "");
    EXPECT_LE(p.words * 4, ddi::kVbBytes);
    for (const auto& t : p.triangles) {
      EXPECT_EQ(t.attrs, vb::kAttrQ | vb::kAttrColor | vb::kAttrFog | vb::kAttrTex0 | vb::kAttrTex1);
      vertices += t.vertices;
    }
  }
  EXPECT_EQ(vertices, 600u);
  EXPECT_EQ(dev.stats().triangles, 200u);
}

TEST_F(VertexTest, CountThatIsNotAMultipleOfThreeIsRejected) {
  const ddi::Vertex v[2] = {vertex(0, 0, 0, 1), vertex(1, 1, 0, 1)};
  EXPECT_EQ(dev.draw_triangles(v, 2), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("count 2"), std::string::npos);
}

}  // namespace
