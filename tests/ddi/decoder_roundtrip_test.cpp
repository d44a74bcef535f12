// The driver's VBs through the model's own decoder (emdavid_model/
// vb_decoder.h): the device accepts every VB the driver writes, and reads
// back the same state words and vertex records the test's independent
// parser (vb_parse.h) finds.
#include <cmath>

#include "common.h"
#include "emdavid_model/vb_decoder.h"

namespace {

namespace em = hw::emdavid;
using fake::DriverFixture;

struct Collect {
  std::vector<fake::StateWrite> writes;
  std::vector<uint32_t> records;
  std::vector<uint32_t> attrs;
  emdavid::VbResult state(uint32_t, uint32_t reg, uint32_t value) {
    writes.push_back({reg, value});
    return {};
  }
  emdavid::VbResult triangles(uint32_t, uint32_t a, const uint32_t* rec, uint32_t vertices) {
    attrs.push_back(a);
    records.insert(records.end(), rec, rec + vertices * em::vb::record_words(a));
    return {};
  }
  void nop(uint32_t) {}
  void end(uint32_t) {}
};

ddi::Vertex vertex(int i) {
  ddi::Vertex v{};
  v.x = 3.3f * i;
  v.y = 100.0f - 1.7f * i;
  v.z = std::fmod(0.37f * i, 1.0f);
  v.inv_w = 1.0f / (1.0f + i % 5);
  for (int c = 0; c < 4; ++c) v.color[c] = std::fmod(0.11f * (i + c), 1.0f);
  v.fog = std::fmod(0.07f * i, 1.0f);
  for (int u = 0; u < 2; ++u) {
    v.tex[u][0] = 0.5f * i - 3.0f * u;
    v.tex[u][1] = -0.25f * i;
    v.tex[u][2] = 0.125f * i;
    v.tex[u][3] = 1.0f;
  }
  return v;
}

TEST_F(DriverFixture, EveryVbTheDriverWritesDecodesInTheModelToTheSameWords) {
  std::vector<ddi::Vertex> v;
  for (int i = 0; i < 3 * 150; ++i) v.push_back(vertex(i));
  ddi::RasterState s;
  // Passes add fog, the units, a cube-map unit 0 (R0 words) and projective
  // q on unit 1 (Q1 words on the triangles whose q differ).
  for (int pass = 0; pass < 6; ++pass) {
    s.tex[0].enable = pass >= 1;
    s.fog = pass >= 2;
    s.tex[1].enable = pass >= 3;
    s.tex[1].wrap_t = em::TexWrap::CLAMP_TO_EDGE;
    s.tex[0].cube = pass >= 4;
    s.stencil_ref = static_cast<uint8_t>(pass);
    if (pass == 5)
      for (size_t i = 0; i < v.size(); ++i) v[i].tex[1][3] = i % 6 < 3 ? 2.0f : 1.0f + 0.25f * static_cast<float>(i % 3);
    ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
    ASSERT_EQ(dev.draw_triangles(v.data(), static_cast<uint32_t>(v.size())), ddi::Status::ok) << msg();
  }
  ASSERT_EQ(dev.finish(), ddi::Status::ok) << msg();
  ASSERT_GE(board.vbs.size(), 4u);
  const auto board_vbs = board.vbs;
  uint32_t model_vertices = 0;
  for (const auto& words : board.vbs) {
    Collect c;
    const emdavid::VbResult r = emdavid::decode_vb(words.data(), static_cast<uint32_t>(words.size()), c);
    ASSERT_TRUE(r.ok()) << em::to_string(r.code) << " at VB byte " << r.info;
    const fake::ParsedVb p = fake::parse_vb(words);
    ASSERT_EQ(p.error, "");
    ASSERT_EQ(c.writes.size(), p.state.size());
    for (size_t i = 0; i < c.writes.size(); ++i) {
      EXPECT_EQ(c.writes[i].offset, p.state[i].offset);
      EXPECT_EQ(c.writes[i].value, p.state[i].value);
    }
    std::vector<uint32_t> parsed;
    for (const auto& t : p.triangles) {
      parsed.insert(parsed.end(), t.words.begin(), t.words.end());
      model_vertices += t.vertices;
    }
    EXPECT_EQ(c.records, parsed);
  }
  EXPECT_EQ(model_vertices + 3 * dev.dropped_triangles(), 6u * v.size());
  EXPECT_EQ(dev.dropped_triangles(), 0u);
  // The per-triangle layouts: R0 with the cube unit, Q1 only where q varies.
  uint32_t with_r0 = 0, with_q1 = 0;
  for (const auto& words : board_vbs)
    for (const auto& t : fake::parse_vb(words).triangles) {
      with_r0 += (t.attrs & em::vb::kAttrR0) ? t.vertices : 0;
      with_q1 += (t.attrs & em::vb::kAttrQ1) ? t.vertices : 0;
    }
  EXPECT_EQ(with_r0, 2u * v.size());
  EXPECT_EQ(with_q1, v.size() / 2);
}

}  // namespace
