// The register window as the bus sees it, walked from the generated table so
// that a register added to emdavid.toml is covered without touching this file;
// and the run-time FixedFormats parameters of the model.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "hw_regs/emdavid_regs_table.h"
#include "model_harness.h"

namespace emdavid::test {
namespace {

bool is_counter(const hw::RegInfo& r) { return r.offset >= 0x410 && r.offset < 0x410 + 8 * e::kCounterCount; }

TEST(Registers, EveryRegisterOfTheTableResetsToItsResetValue) {
  Harness h;
  for (const auto& r : e::kRegisters) {
    const uint32_t expect = r.access == hw::Access::WO ? 0 : (r.reset & r.defined_bits & ~r.self_clear_bits);
    EXPECT_EQ(h.r(r.offset), expect) << r.name;
  }
}

TEST(Registers, RwRegistersReadBackWhatWasWrittenMaskedByDefinedBits) {
  for (const uint32_t pattern : {0xFFFFFFFFu, 0x5A5A5A5Au, 0xA5A5A5A5u, 0u}) {
    Harness h;
    for (const auto& r : e::kRegisters) {
      if (r.access != hw::Access::RW || r.self_clear_bits != 0) continue;
      if (r.offset == e::CONTROL::kOffset) continue;  // SOFT_RESET is self-clearing; covered below
      h.w(r.offset, pattern);
      EXPECT_EQ(h.r(r.offset), pattern & r.defined_bits) << r.name << " pattern " << std::hex << pattern;
    }
  }
}

TEST(Registers, SelfClearingBitsActAndReadBackZero) {
  Harness h;
  h.w(e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(3));
  EXPECT_EQ(h.r(e::CONTROL::kOffset), e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(3));
  h.w(e::PERF_CTRL::kOffset, e::PERF_CTRL::CLEAR.put(1) | e::PERF_CTRL::FREEZE.put(1));
  EXPECT_EQ(h.r(e::PERF_CTRL::kOffset), e::PERF_CTRL::FREEZE.put(1));
}

TEST(Registers, WriteOnlyRegistersReadZero) {
  Harness h;
  for (const auto& r : e::kRegisters) {
    if (r.access != hw::Access::WO) continue;
    if (r.offset == e::COMMAND::kOffset || r.offset == e::DOORBELL::kOffset) continue;  // they act; tested elsewhere
    h.w(r.offset, 0xFFFFFFFF);
    EXPECT_EQ(h.r(r.offset), 0u) << r.name;
  }
  h.w(e::DOORBELL::kOffset, 1);  // a failing doorbell (VB_LEN 0) must still read 0
  EXPECT_EQ(h.r(e::DOORBELL::kOffset), 0u);
  h.w(e::COMMAND::kOffset, e::COMMAND::FLUSH.put(1));
  EXPECT_EQ(h.r(e::COMMAND::kOffset), 0u);
}

TEST(Registers, ReadOnlyRegistersIgnoreBusWrites) {
  Harness h;
  for (const auto& r : e::kRegisters) {
    if (r.access != hw::Access::RO) continue;
    const uint32_t before = h.r(r.offset);
    h.w(r.offset, ~before);
    EXPECT_EQ(h.r(r.offset), before) << r.name;
  }
}

TEST(Registers, OffsetsWithoutARegisterReadZeroAndIgnoreWrites) {
  Harness h;
  std::vector<bool> mapped(e::kWindowBytes / 4, false);
  for (const auto& r : e::kRegisters) mapped[r.offset / 4] = true;
  uint32_t holes = 0;
  for (uint32_t off = 0; off < e::kWindowBytes; off += 4) {
    if (mapped[off / 4]) continue;
    h.w(off, 0xFFFFFFFF);
    EXPECT_EQ(h.r(off), 0u) << std::hex << off;
    ++holes;
  }
  EXPECT_GT(holes, 0u);
  // ... and the writes to holes changed no register.
  for (const auto& r : e::kRegisters) {
    if (r.access == hw::Access::WO) continue;
    EXPECT_EQ(h.r(r.offset), r.reset & r.defined_bits & ~r.self_clear_bits) << r.name;
  }
}

TEST(Registers, IntStatusIsWriteOneToClearAndDrivesIrqThroughIntEnable) {
  Harness h;
  h.target(8, 8);
  h.command(e::COMMAND::CLEAR_COLOR.put(1) | e::COMMAND::FRAME_END.put(1));
  const uint32_t both = e::INT_STATUS::CMD_DONE.mask() | e::INT_STATUS::FRAME_DONE.mask();
  EXPECT_EQ(h.r(e::INT_STATUS::kOffset), both);
  EXPECT_FALSE(h.model().irq());
  h.w(e::INT_ENABLE::kOffset, e::INT_ENABLE::FRAME_DONE.mask());
  EXPECT_TRUE(h.model().irq());
  h.w(e::INT_STATUS::kOffset, e::INT_STATUS::CMD_DONE.mask());  // clears only the written 1
  EXPECT_EQ(h.r(e::INT_STATUS::kOffset), e::INT_STATUS::FRAME_DONE.mask());
  EXPECT_TRUE(h.model().irq());
  h.w(e::INT_STATUS::kOffset, e::INT_STATUS::FRAME_DONE.mask());
  EXPECT_EQ(h.r(e::INT_STATUS::kOffset), 0u);
  EXPECT_FALSE(h.model().irq());
}

TEST(Registers, SoftResetAndResetRestoreEveryResetValue) {
  for (const bool soft : {true, false}) {
    Harness h;
    for (const auto& r : e::kRegisters)
      if (r.access == hw::Access::RW && r.offset != e::CONTROL::kOffset && r.offset != e::PERF_CTRL::kOffset)
        h.w(r.offset, ~r.reset);
    h.target(4, 4);
    h.command(e::COMMAND::FRAME_END.put(1));  // FRAME_COUNT, STATUS, INT_STATUS change
    ASSERT_EQ(h.r(e::FRAME_COUNT::kOffset), 1u);
    if (soft)
      h.w(e::CONTROL::kOffset, e::CONTROL::SOFT_RESET.put(1));
    else
      h.model().reset();
    for (const auto& r : e::kRegisters) {
      if (r.access == hw::Access::WO) continue;
      EXPECT_EQ(h.r(r.offset), r.reset & r.defined_bits & ~r.self_clear_bits) << r.name << " soft=" << soft;
    }
  }
}

TEST(Registers, CountersReadAsLoThenLatchedHiAndPerfClearZeroesThem) {
  Harness h;
  h.target(16, 16);
  h.command(e::COMMAND::CLEAR_COLOR.put(1));
  EXPECT_GT(h.counter(e::Counter::CYCLES), 0u);
  EXPECT_EQ(h.counter(e::Counter::MEM_WRITE_BYTES), 16u * 16u * 4u);
  for (const auto& r : e::kRegisters) ASSERT_TRUE(!is_counter(r) || r.access == hw::Access::RO) << r.name;
  // HI returns what the last LO read latched, even after the counter moved.
  const uint32_t lo_off = e::counter_offset_lo(e::Counter::MEM_WRITE_BYTES);
  (void)h.r(lo_off);
  h.w(e::PERF_CTRL::kOffset, e::PERF_CTRL::CLEAR.put(1));
  EXPECT_EQ(h.r(lo_off), 0u);
  EXPECT_EQ(h.r(lo_off + 4), 0u);
  EXPECT_EQ(h.counter(e::Counter::CYCLES), 0u);
}

TEST(Registers, PerfFreezeHoldsCounters) {
  Harness h;
  h.target(16, 16);
  h.w(e::PERF_CTRL::kOffset, e::PERF_CTRL::FREEZE.put(1));
  h.command(e::COMMAND::CLEAR_COLOR.put(1));
  EXPECT_EQ(h.counter(e::Counter::MEM_WRITE_BYTES), 0u);
  h.w(e::PERF_CTRL::kOffset, 0);
  h.command(e::COMMAND::CLEAR_COLOR.put(1));
  EXPECT_EQ(h.counter(e::Counter::MEM_WRITE_BYTES), 16u * 16u * 4u);
}

TEST(Registers, ImpossibleTimingSettingsRaiseBadTimingConfigAndKeepThePreviousOne) {
  struct Case {
    uint32_t offset, value;
  } cases[] = {
      {e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(0)},
      {e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(7)},
      {e::MEM_TIMING::kOffset, e::MEM_TIMING::LATENCY.put(20)},  // BYTES_PER_CYCLE = 0
      {e::CACHE_CFG::offset(1), e::CACHE_CFG::ENABLE.put(1) | e::CACHE_CFG::LOG2_SIZE.put(2) |
                                    e::CACHE_CFG::LOG2_LINE.put(5)},  // 4-byte cache of 32-byte lines
  };
  for (const Case& c : cases) {
    Harness h;
    h.w(c.offset, c.value);
    const uint32_t st = h.r(e::STATUS::kOffset);
    EXPECT_EQ(e::STATUS::ERROR.get(st), 1u) << std::hex << c.offset;
    EXPECT_EQ(e::STATUS::ERROR_CODE.get(st), e::ErrorCode::BAD_TIMING_CONFIG) << std::hex << c.offset;
    EXPECT_EQ(h.r(e::ERROR_INFO::kOffset), c.offset);
    // Acknowledging the error leaves a clean STATUS (the old timing still holds).
    h.w(e::INT_STATUS::kOffset, e::INT_STATUS::ERROR.mask());
    EXPECT_EQ(h.r(e::STATUS::kOffset), 0u);
  }
  Harness ok;
  ok.w(e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(4));
  EXPECT_EQ(e::STATUS::ERROR.get(ok.r(e::STATUS::kOffset)), 0u);
}

TEST(Registers, ControlEnableZeroIgnoresTheDoorbell) {
  Harness h;
  h.target(8, 8);
  h.w(e::CONTROL::kOffset, e::CONTROL::PIPES.put(1));  // ENABLE = 0
  h.state({{e::RASTER::kOffset, 0}});
  EXPECT_EQ(h.r(e::VB_COUNT::kOffset), 0u);
  EXPECT_EQ(h.r(e::RASTER::kOffset), e::RASTER::kReset);
  EXPECT_EQ(h.r(e::STATUS::kOffset), 0u);
}

}  // namespace
}  // namespace emdavid::test

namespace emdavid::test {
namespace {

TEST(Formats, SetFormatsRejectsUnsupportedValuesNamingThem) {
  Harness h;
  FixedFormats f;
  f.subpixel_bits = 9;
  try {
    h.model().set_formats(f);
    FAIL() << "subpixel_bits 9 accepted";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("subpixel_bits = 9"), std::string::npos) << ex.what();
  }
  f = {};
  f.z_bits = 33;
  EXPECT_THROW(h.model().set_formats(f), std::invalid_argument);
  f = {};
  f.texcoord_frac_bits = 7;
  EXPECT_THROW(h.model().set_formats(f), std::invalid_argument);
  EXPECT_EQ(h.model().params().formats.z_bits, FixedFormats{}.z_bits);
}

TEST(Formats, SetFormatsAtRunTimeChangesTheDataPath) {
  Harness h;
  h.target(4, 4, e::ColorFormat::RGBA8888, true, e::DepthFormat::Z32);
  h.state({{e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(e::CompareFunc::ALWAYS) |
                                   e::DEPTH::WRITE.put(1)}});
  const std::vector<V> quad = {V{0, 0, 0.3}, V{4, 0, 0.3}, V{0, 4, 0.3}, V{4, 0, 0.3}, V{4, 4, 0.3}, V{0, 4, 0.3}};
  h.draw(0, quad);
  EXPECT_NE(h.zword(1, 1) & 0xFFFF, 0u);  // 32 bits stored
  FixedFormats f;
  f.z_bits = 16;
  h.model().set_formats(f);
  h.draw(0, quad);
  EXPECT_EQ(h.zword(1, 1) & 0xFFFF, 0u);  // now 16
  EXPECT_NEAR(double(h.zword(1, 1)), 0.3 * 4294967295.0, 65536.0);
}

}  // namespace
}  // namespace emdavid::test
