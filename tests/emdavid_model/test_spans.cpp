// The specialised span stages against the generic routine: identical pixels,
// depth/stencil words and counters (cache statistics included) on random
// states and random geometry.
#include <gtest/gtest.h>

#include <random>

#include "model_harness.h"

namespace emdavid::test {
namespace {

struct Scene {
  std::vector<std::pair<uint32_t, uint32_t>> regs;
  uint32_t attrs = 0;
  std::vector<V> verts;
};

Scene random_scene(std::mt19937& rng, uint32_t tex_base) {
  auto bit = [&](uint32_t one_in) { return rng() % one_in == 0; };
  Scene s;
  const uint32_t cm = bit(4) ? rng() % 32 : (e::COLOR_MASK::kReset | (rng() % 2) << 4);
  s.regs = {
      {e::RASTER::kOffset, rng() % 32},
      {e::DEPTH::kOffset, rng() % 32},
      {e::STENCIL::kOffset, static_cast<uint32_t>(rng()) & 0xFFFFFF0F},
      {e::STENCIL_OP::kOffset, static_cast<uint32_t>(rng()) & 0x777},
      {e::ALPHA_TEST::kOffset, (bit(3) ? 1u : 0u) | (rng() % 8) << 1 | (rng() % 256) << 8},
      {e::BLEND::kOffset, (bit(2) ? 1u : 0u) | (rng() % 11) << 4 | (rng() % 11) << 8 | (rng() % 11) << 12 |
                              (rng() % 11) << 16 | (rng() % 3) << 20 | (rng() % 3) << 24},
      {e::FOG::kOffset, rng() % 2},
      {e::FOG_COLOR::kOffset, static_cast<uint32_t>(rng())},
      {e::COLOR_MASK::kOffset, cm},
      {e::SCISSOR_CTRL::kOffset, rng() % 2},
      {e::SCISSOR_MIN::kOffset, (rng() % 20) | (rng() % 20) << 16},
      {e::SCISSOR_MAX::kOffset, (20 + rng() % 60) | (20 + rng() % 60) << 16},
      {e::LOGIC_OP::kOffset, (bit(4) ? 1u : 0u) | (rng() % 16) << 4},
  };
  for (uint32_t u = 0; u < 2; ++u) {
    const bool on = bit(2);
    const uint32_t ctrl = (on ? 1u : 0u) | (rng() % 8) << 1 | (rng() % 4) << 4 | (rng() % 6) << 8 |
                          (rng() % 2) << 11 | 5u << 12;  // 5 levels of a 16x16 texture
    s.regs.push_back({e::TEX_CTRL::offset(u), ctrl});
    s.regs.push_back({e::TEX_SIZE::offset(u), 4u | 4u << 4});
    s.regs.push_back({e::TEX_BASE::offset(u), tex_base});
    s.regs.push_back({e::TEX_ENV::offset(u), rng() % 5});  // REPLACE..ADD (COMBINE is a2's test)
    s.regs.push_back({e::TEX_ENV_COLOR::offset(u), static_cast<uint32_t>(rng())});
    if (on) s.attrs |= u == 0 ? e::vb::kAttrTex0 : e::vb::kAttrTex1;
  }
  s.attrs |= e::vb::kAttrColor | e::vb::kAttrFog | e::vb::kAttrQ;
  std::uniform_real_distribution<double> pos(-10, 90), unit(0, 1), tc(-3, 3);
  for (int i = 0; i < 60; ++i) {
    V v;
    v.x = pos(rng), v.y = pos(rng), v.z = unit(rng), v.color = static_cast<uint32_t>(rng());
    v.q = 0.1 + 0.9 * unit(rng), v.fog = unit(rng), v.s0 = tc(rng), v.t0 = tc(rng), v.s1 = tc(rng), v.t1 = tc(rng);
    s.verts.push_back(v);
  }
  return s;
}

TEST(Spans, SpecialisedAndGenericRoutinesGiveIdenticalPixelsAndCounters) {
  std::mt19937 rng(2024);
  int with_fragments = 0;
  for (int iter = 0; iter < 150; ++iter) {
    const auto fb = static_cast<e::ColorFormat>(rng() % e::kColorFormatCount);  // all four formats
    const auto zf = rng() % 2 ? e::DepthFormat::Z24S8 : e::DepthFormat::Z32;
    const bool depth = rng() % 4 != 0;
    Params ps, pg;
    pg.specialised_spans = false;
    Harness hs(1u << 20, ps), hg(1u << 20, pg);
    for (Harness* h : {&hs, &hg}) h->target(80, 80, fb, depth, zf);
    const uint32_t tex = hs.free_base();
    const Scene scene = random_scene(rng, tex);
    // Same random texels, depth and colour contents in both.
    std::mt19937 fill(iter);
    for (uint32_t i = 0; i < tex + 4096; ++i) {
      const uint8_t b = static_cast<uint8_t>(fill());
      hs.gmem()[i] = hg.gmem()[i] = b;
    }
    for (Harness* h : {&hs, &hg}) {
      h->state(scene.regs);
      h->draw(scene.attrs, scene.verts);
    }
    ASSERT_EQ(hs.error_code(), e::ErrorCode::NONE) << "iter " << iter;
    ASSERT_EQ(hg.error_code(), e::ErrorCode::NONE) << "iter " << iter;
    ASSERT_EQ(std::memcmp(hs.gmem(), hg.gmem(), tex), 0) << "iter " << iter;
    for (uint32_t c = 0; c < e::kCounterCount; ++c)
      EXPECT_EQ(hs.counter(static_cast<e::Counter>(c)), hg.counter(static_cast<e::Counter>(c)))
          << "iter " << iter << " counter " << e::to_string(static_cast<e::Counter>(c));
    if (hs.counter(e::Counter::FRAGMENTS) > 0) ++with_fragments;
  }
  // Culling both faces or an empty scissor leaves some scenes blank; most
  // must have drawn something for the comparison to mean anything.
  EXPECT_GT(with_fragments, 100);
}

}  // namespace
}  // namespace emdavid::test
