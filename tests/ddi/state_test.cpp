#include <set>

#include "common.h"

namespace {

namespace em = hw::emdavid;
using fake::DriverFixture;

std::vector<fake::StateWrite> all_state(const std::vector<fake::ParsedVb>& vbs) {
  std::vector<fake::StateWrite> out;
  for (const auto& v : vbs) {
    EXPECT_EQ(v.error, "");
    out.insert(out.end(), v.state.begin(), v.state.end());
  }
  return out;
}

// Needs a triangle after the state so that the VB is not empty.
ddi::Vertex plain_vertex(float x, float y) {
  ddi::Vertex v{};
  v.x = x;
  v.y = y;
  v.z = 0.5f;
  v.inv_w = 1.0f;
  for (float& c : v.color) c = 1.0f;
  v.fog = 1.0f;
  return v;
}

struct StateTest : DriverFixture {
  void draw_one() {
    const ddi::Vertex tri[3] = {plain_vertex(1, 1), plain_vertex(10, 1), plain_vertex(1, 10)};
    ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
  }
};

TEST_F(StateTest, GlDefaultsAfterResetSendOnlyTheWordsWhoseResetValueDiffers) {
  // GL's default min filter (NEAREST_MIPMAP_LINEAR) differs from TEXn_CTRL's
  // reset value; every other default equals the register reset.
  ASSERT_EQ(dev.set_state(ddi::RasterState{}), ddi::Status::ok) << msg();
  draw_one();
  const auto writes = all_state(flush_and_parse());
  std::set<uint32_t> offsets;
  for (const auto& w : writes) offsets.insert(w.offset);
  EXPECT_EQ(offsets, (std::set<uint32_t>{em::TEX_CTRL::offset(0), em::TEX_CTRL::offset(1)}));
  for (const auto& w : writes)
    EXPECT_EQ(em::TEX_CTRL::MIN_FILTER.get(w.value), em::TexMinFilter::NEAREST_MIPMAP_LINEAR);
}

TEST_F(StateTest, SettingTheSameStateTwiceWritesNothingTheSecondTime) {
  ddi::RasterState s;
  s.depth_test = true;
  s.blend = true;
  s.blend_src_rgb = em::BlendFactor::SRC_ALPHA;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  draw_one();
  ASSERT_FALSE(all_state(flush_and_parse()).empty());
  const uint64_t writes_before = dev.stats().state_writes;
  const uint64_t saved_before = dev.stats().state_writes_saved;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  draw_one();
  EXPECT_TRUE(all_state(flush_and_parse()).empty());
  EXPECT_EQ(dev.stats().state_writes, writes_before);
  EXPECT_EQ(dev.stats().state_writes_saved - saved_before, 13u + 7u * ddi::kTexUnits);
}

TEST_F(StateTest, ChangingOneFieldWritesExactlyThatRegisterWord) {
  ddi::RasterState s;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  draw_one();
  flush_and_parse();
  s.stencil_ref = 0x5A;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  draw_one();
  const auto writes = all_state(flush_and_parse());
  ASSERT_EQ(writes.size(), 1u);
  EXPECT_EQ(writes[0].offset, em::STENCIL::kOffset);
  EXPECT_EQ(em::STENCIL::REF.get(writes[0].value), 0x5Au);
  EXPECT_EQ(em::STENCIL::MASK.get(writes[0].value), 0xFFu);
}

TEST_F(StateTest, StateWordsDecodeBackToTheMembersThatWereSet) {
  ddi::RasterState s;
  s.cull_enable = true;
  s.cull_face = em::CullFace::FRONT;
  s.front_cw = true;
  s.depth_test = true;
  s.depth_func = em::CompareFunc::GEQUAL;
  s.depth_write = false;
  s.scissor = true;
  s.scissor_x0 = 3;
  s.scissor_y0 = 4;
  s.scissor_x1 = 4096;
  s.scissor_y1 = 100;
  s.tex[1].enable = true;
  s.tex[1].base = 0x1230;
  s.tex[1].log2_w = 11;
  s.tex[1].levels = 12;
  s.tex[1].combine_alpha.src[2] = em::CombineSource::TEXTURE1;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
  draw_one();
  std::map<uint32_t, uint32_t> reg;
  for (const auto& w : all_state(flush_and_parse())) reg[w.offset] = w.value;
  const uint32_t raster = reg.at(em::RASTER::kOffset);
  EXPECT_EQ(em::RASTER::CULL_ENABLE.get(raster), 1u);
  EXPECT_EQ(em::RASTER::CULL_FACE.get(raster), em::CullFace::FRONT);
  EXPECT_EQ(em::RASTER::FRONT_CW.get(raster), 1u);
  const uint32_t depth = reg.at(em::DEPTH::kOffset);
  EXPECT_EQ(em::DEPTH::FUNC.get(depth), em::CompareFunc::GEQUAL);
  EXPECT_EQ(em::DEPTH::WRITE.get(depth), 0u);
  EXPECT_EQ(em::SCISSOR_MIN::X.get(reg.at(em::SCISSOR_MIN::kOffset)), 3u);
  EXPECT_EQ(em::SCISSOR_MIN::Y.get(reg.at(em::SCISSOR_MIN::kOffset)), 4u);
  EXPECT_EQ(em::SCISSOR_MAX::Y.get(reg.at(em::SCISSOR_MAX::kOffset)), 100u);
  EXPECT_EQ(reg.count(em::SCISSOR_MAX::kOffset) ? em::SCISSOR_MAX::X.get(reg[em::SCISSOR_MAX::kOffset]) : 0, 4096u);
  EXPECT_EQ(em::TEX_CTRL::LEVELS.get(reg.at(em::TEX_CTRL::offset(1))), 12u);
  EXPECT_EQ(em::TEX_SIZE::LOG2_W.get(reg.at(em::TEX_SIZE::offset(1))), 11u);
  EXPECT_EQ(reg.at(em::TEX_BASE::offset(1)), 0x1230u);
  EXPECT_EQ(em::TEX_COMBINE_ALPHA::SRC2.get(reg.at(em::TEX_COMBINE_ALPHA::offset(1))),
            em::CombineSource::TEXTURE1);
  // Unit 0 was not touched.
  EXPECT_EQ(reg.count(em::TEX_BASE::offset(0)), 0u);
}

TEST_F(StateTest, RejectsAValueThatDoesNotFitItsFieldAndNamesTheMember) {
  ddi::RasterState s;
  s.tex[0].log2_w = 12;
  EXPECT_EQ(dev.set_state(s), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("tex[0].log2_w = 12"), std::string::npos) << msg();
  ddi::RasterState t;
  t.tex[1].base = 0x1008;
  EXPECT_EQ(dev.set_state(t), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("tex[1].base"), std::string::npos) << msg();
  ddi::RasterState u;
  u.tex[0].combine_alpha.func = em::CombineFunc::DOT3_RGBA;
  EXPECT_EQ(dev.set_state(u), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("combine_alpha.func"), std::string::npos) << msg();
}

TEST_F(StateTest, RejectsWhatTheDeviceWouldRejectAtDrawTimeNamingTheMember) {
  ddi::RasterState s;
  s.tex[1].log2_w = 3;
  s.tex[1].log2_h = 2;
  s.tex[1].levels = 5;  // an 8x4 chain has 4 levels
  EXPECT_EQ(dev.set_state(s), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("tex[1].levels = 5, outside 1..4"), std::string::npos) << msg();
  ddi::RasterState t;
  t.tex[0].combine_alpha.op[1] = em::CombineOperand::ONE_MINUS_SRC_COLOR;
  EXPECT_EQ(dev.set_state(t), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("tex[0].combine_alpha.op[1]"), std::string::npos) << msg();
}

TEST_F(StateTest, StatePacketClosesTheOpenTrianglePacketSoLaterTrianglesSeeTheNewState) {
  ASSERT_EQ(dev.set_state(ddi::RasterState{}), ddi::Status::ok);
  draw_one();
  ddi::RasterState s;
  s.alpha_test = true;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  draw_one();
  const auto vbs = flush_and_parse();
  ASSERT_EQ(vbs.size(), 1u);
  EXPECT_EQ(vbs[0].order, (std::vector<int>{0, 1, 0, 1}));
}

}  // namespace
