// Cycle model: register decoding, DRAM costs and the setup/span pipeline
// against cycle totals worked out by hand from the rules in timing.h.
#include <gtest/gtest.h>

#include <stdexcept>

#include "cache.h"
#include "hw_regs/emdavid_regs.h"
#include "timing.h"

namespace emdavid {
namespace {

TEST(DramTiming, DecodesTheResetWordOfMemTiming) {
  const DramTiming d = DramTiming::decode(hw::emdavid::MEM_TIMING::kReset);
  EXPECT_EQ(d.latency, 20u);
  EXPECT_EQ(d.bytes_per_cycle, 8u);
  EXPECT_TRUE(d.check().empty());
  EXPECT_NE(DramTiming::decode(0x14).check().find("BYTES_PER_CYCLE is 0"), std::string::npos);
}

TEST(DramTiming, LineFillCostsLatencyPlusBytesOverBandwidthRoundedUp) {
  EXPECT_EQ((DramTiming{20, 8}.line_fill_cycles(32)), 24u);
  EXPECT_EQ((DramTiming{20, 3}.line_fill_cycles(32)), 31u);   // 20 + ceil(32 / 3)
  EXPECT_EQ((DramTiming{7, 255}.line_fill_cycles(256)), 9u);  // 7 + ceil(256 / 255)
}

TEST(DramTiming, EachTransferPaysTheLatency) {
  const DramTiming d{20, 8};
  EXPECT_EQ(d.cost({false, true, 2, 64}), 2u * 20 + 8);  // fill + write-back of 32-byte lines
  EXPECT_EQ(d.cost({}), 0u);                           // a hit
}

TEST(SetupTiming, DecodesTheResetWordOfSetupTiming) {
  const SetupTiming s = SetupTiming::decode(hw::emdavid::SETUP_TIMING::kReset);
  EXPECT_EQ(s.setup_cycles, 16u);  // 16 + 3 * 3 = 25 cycles: 4 M triangles/s at 100 MHz
  EXPECT_EQ(s.vertex_cycles, 3u);
}

TEST(CycleCounter, SetupOverlapsThePreviousTrianglesSpans) {
  CycleCounter cc({24, 4}, {20, 8}, 1);  // setup 24 + 3 * 4 = 36 per triangle
  cc.begin_triangle(3);  // setup 0..36
  cc.fragments(100);     // spans 36..136
  cc.begin_triangle(3);  // setup 36..72, hidden behind the spans
  cc.fragments(10);      // spans 136..146
  cc.begin_triangle(3);  // culled; setup may start once triangle 2 entered spans: 136..172
  EXPECT_EQ(cc.cycles(), 172u);
  EXPECT_EQ(cc.stall_cycles(), 0u);
}

TEST(CycleCounter, ShortTrianglesAreSetupBound) {
  CycleCounter cc({24, 4}, {20, 8}, 1);
  for (int i = 0; i < 4; ++i) {
    cc.begin_triangle(3);
    cc.fragments(5);
  }
  // Setups back to back end at 36, 72, 108, 144; the last spans take 5 more.
  EXPECT_EQ(cc.cycles(), 149u);
}

TEST(CycleCounter, FragmentsShareThePipesRoundedUpPerTriangle) {
  CycleCounter cc({10, 0}, {20, 8}, 4);
  cc.begin_triangle(3);
  cc.fragments(100);  // 25 cycles: 10..35
  cc.begin_triangle(3);
  cc.fragments(10);   // ceil(10 / 4) = 3 cycles: 35..38
  EXPECT_EQ(cc.cycles(), 38u);
}

TEST(CycleCounter, CacheMissesStallTheSpanStage) {
  CycleCounter cc({24, 4}, {20, 8}, 1);
  Cache tcache(CacheGeometry{true, 10, 5, 1});
  cc.begin_triangle(3);
  cc.fragments(100);
  cc.memory(tcache.access(0x000, false));  // miss: 24
  cc.memory(tcache.access(0x004, false));  // hit: 0
  cc.memory(tcache.access(0x040, false));  // miss: 24
  EXPECT_EQ(cc.stall_cycles(), 48u);
  EXPECT_EQ(cc.cycles(), 36u + 100 + 48);
  cc.begin_triangle(3);  // setup 36..72, the first triangle's spans end at 184
  cc.fragments(1);
  EXPECT_EQ(cc.cycles(), 185u);
}

TEST(CycleCounter, SerialWorkDrainsThePipelineAndAddsItsDramCost) {
  CycleCounter cc({24, 4}, {20, 8}, 1);
  cc.begin_triangle(3);
  cc.fragments(100);  // ends at 136
  Cache color(CacheGeometry{true, 10, 5, 1});
  color.access(0x000, true);
  color.access(0x100, true);
  cc.serial(50, color.flush());  // 136 + 50 + 2 * 20 + 64 / 8 = 234
  EXPECT_EQ(cc.cycles(), 234u);
  EXPECT_EQ(cc.stall_cycles(), 48u);
  cc.begin_triangle(3);  // a new triangle after the flush: setup 234..270
  EXPECT_EQ(cc.cycles(), 270u);
}

TEST(CycleCounter, TimingChangesApplyToLaterTriangles) {
  CycleCounter cc({24, 4}, {20, 8}, 1);
  cc.begin_triangle(3);  // 36
  cc.set_setup({100, 0});
  cc.set_pipes(2);
  cc.begin_triangle(3);  // setup 36..136
  cc.fragments(10);      // 5 cycles
  EXPECT_EQ(cc.cycles(), 141u);
}

TEST(CycleCounter, ResetStartsFromZero) {
  CycleCounter cc({24, 4}, {20, 8}, 1);
  cc.begin_triangle(3);
  cc.memory({false, false, 1, 32});
  cc.reset();
  EXPECT_EQ(cc.cycles(), 0u);
  EXPECT_EQ(cc.stall_cycles(), 0u);
}

TEST(CycleCounter, RejectsPipesOutsideOneToFourAndZeroBandwidth) {
  EXPECT_THROW(CycleCounter({}, {}, 0), std::invalid_argument);
  CycleCounter cc;
  EXPECT_THROW(cc.set_pipes(5), std::invalid_argument);
  EXPECT_THROW(CycleCounter({}, DramTiming{20, 0}, 1), std::invalid_argument);
  EXPECT_THROW(cc.set_dram(DramTiming{20, 0}), std::invalid_argument);
}

TEST(Timing, FramesPerSecondAtTheDeviceClock) {
  EXPECT_DOUBLE_EQ(frames_per_second(1'000'000), 100.0);
  EXPECT_DOUBLE_EQ(frames_per_second(2'000'000, 50e6), 25.0);
  EXPECT_EQ(frames_per_second(0), 0.0);
}

}  // namespace
}  // namespace emdavid
