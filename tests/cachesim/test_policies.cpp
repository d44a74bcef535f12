// Every policy combination on one hand-checked trace: organisation (direct
// mapped, 2-way, fully associative) x replacement (LRU, FIFO, random with
// seed 1) x write-back/write-through x write-allocate/no-write-allocate,
// with Dinero IV's counting (docs/CACHESIM.md), plus the corner cases of
// that counting: accesses spanning lines, whole-line writes, nofetch
// allocation, copy-back and invalidation of ranges, the disabled cache.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cachesim/cache.h"
#include "cachesim/system.h"

namespace cachesim {
namespace {

// 64-byte cache of four 16-byte lines. Ln = line n = address 16n.
//   direct: set = n % 4 (L0, L4, L8 share set 0; L2, L6 set 2; L1 set 1)
//   2-way:  set = n % 2 (every even line in set 0, L1 in set 1)
//   full:   one set of four
struct Access {
  AccessType type;
  uint64_t addr;
};
constexpr AccessType R = AccessType::read, W = AccessType::write;
const std::vector<Access> kTrace = {
    {R, 0x00},  // 1 L0
    {W, 0x24},  // 2 L2
    {R, 0x40},  // 3 L4
    {W, 0x04},  // 4 L0
    {R, 0x64},  // 5 L6
    {W, 0x48},  // 6 L4
    {R, 0x20},  // 7 L2
    {R, 0x10},  // 8 L1
    {W, 0x84},  // 9 L8
    {R, 0x00},  // 10 L0
};

struct Case {
  const char* name;
  uint32_t assoc;
  Replacement replacement;
  bool write_back;
  WriteAllocate allocate;
  uint64_t misses, bytes_from, bytes_to;  // bytes_to includes the copy-back at the end of the trace
};

// Derivation. Every access is 4 bytes, so no write covers a whole line and
// every allocating miss fetches one 16-byte line (bytes_from = 16 x fills).
// Write-through: bytes_to = 4 per write (4 writes: 16), nothing is dirty.
// Write-back: bytes_to = 16 per dirty line evicted or left at the end, plus
// 4 per write miss that is not allocated. Sets are listed most recent (LRU)
// or newest (FIFO) first, * = dirty, "out X" = X evicted.
//
// direct (one way: replacement cannot matter), allocate: every access
//   misses (10 misses, 160 from); dirty lines out: L2 at 5, L0 at 6, L4 at
//   9, L8 at 10: 64 to.
// direct, no-allocate: writes 2, 4, 9 miss and go to memory (12); 6 hits
//   L4 (read at 3) and dirties it; 10 evicts it from set 0 (16): 9 misses,
//   6 fills = 96 from, 28 to.
// 2-way LRU, allocate: 1 m [L0]; 2 m [L2* L0]; 3 out L0 [L4 L2*]; 4 out L2*
//   [L0* L4]; 5 out L4 [L6 L0*]; 6 out L0* [L4* L6]; 7 out L6 [L2 L4*];
//   8 m (set 1); 9 out L4* [L8* L2]; 10 out L2; end L8*: 10 misses, 160
//   from, 3 x 16 + 16 = 64 to.
// 2-way FIFO, no-allocate: 1 m [L0]; 2 to memory; 3 m [L4 L0]; 4 hit L0*;
//   5 out L0* [L6 L4]; 6 hit L4*; 7 out L4* [L2 L6]; 8 m; 9 to memory;
//   10 out L6: 8 misses, 6 fills = 96 from, 4 + 16 + 16 + 4 = 40 to.
// full LRU, allocate: 1 2 3 m, 4 hit, 5 m (L6 L0* L4 L2*), 6 hit L4*, 7 hit
//   L2 (L2* L4* L6 L0*); 8 out L0*; 9 out L6; 10 out L4*; end L2* L8*:
//   7 misses, 112 from, 64 to.
// Random (SplitMix64, seed 1, one generator per cache) victim ways, from
//   the generator's published definition: mod 2: 1 1 0 1 1 0, mod 4:
//   1 3 2 3 1 0. 2-way, allocate: 3 out way 1 (L2*); 5 out way 1 (L4);
//   6 out way 0 (L0*); 7 out way 1 (L6); 8 m (set 1 has a free way); 9 out
//   way 1 (L2); 10 out way 0 (L4*); end L8*: 9 misses, 144 from, 64 to.
// The remaining rows were derived the same way and checked against an
// independent 40-line Python model of these rules (not this library).
const Case kCases[] = {
    {"direct_lru_wb_wa", 1, Replacement::lru, true, WriteAllocate::always, 10, 160, 64},
    {"direct_lru_wb_nwa", 1, Replacement::lru, true, WriteAllocate::never, 9, 96, 28},
    {"direct_lru_wt_wa", 1, Replacement::lru, false, WriteAllocate::always, 10, 160, 16},
    {"direct_lru_wt_nwa", 1, Replacement::lru, false, WriteAllocate::never, 9, 96, 16},
    {"direct_fifo_wb_wa", 1, Replacement::fifo, true, WriteAllocate::always, 10, 160, 64},
    {"direct_fifo_wb_nwa", 1, Replacement::fifo, true, WriteAllocate::never, 9, 96, 28},
    {"direct_fifo_wt_wa", 1, Replacement::fifo, false, WriteAllocate::always, 10, 160, 16},
    {"direct_fifo_wt_nwa", 1, Replacement::fifo, false, WriteAllocate::never, 9, 96, 16},
    {"direct_random_wb_wa", 1, Replacement::random, true, WriteAllocate::always, 10, 160, 64},
    {"direct_random_wb_nwa", 1, Replacement::random, true, WriteAllocate::never, 9, 96, 28},
    {"direct_random_wt_wa", 1, Replacement::random, false, WriteAllocate::always, 10, 160, 16},
    {"direct_random_wt_nwa", 1, Replacement::random, false, WriteAllocate::never, 9, 96, 16},
    {"2way_lru_wb_wa", 2, Replacement::lru, true, WriteAllocate::always, 10, 160, 64},
    {"2way_lru_wb_nwa", 2, Replacement::lru, true, WriteAllocate::never, 9, 96, 28},
    {"2way_lru_wt_wa", 2, Replacement::lru, false, WriteAllocate::always, 10, 160, 16},
    {"2way_lru_wt_nwa", 2, Replacement::lru, false, WriteAllocate::never, 9, 96, 16},
    {"2way_fifo_wb_wa", 2, Replacement::fifo, true, WriteAllocate::always, 10, 160, 64},
    {"2way_fifo_wb_nwa", 2, Replacement::fifo, true, WriteAllocate::never, 8, 96, 40},
    {"2way_fifo_wt_wa", 2, Replacement::fifo, false, WriteAllocate::always, 10, 160, 16},
    {"2way_fifo_wt_nwa", 2, Replacement::fifo, false, WriteAllocate::never, 8, 96, 16},
    {"2way_random_wb_wa", 2, Replacement::random, true, WriteAllocate::always, 9, 144, 64},
    {"2way_random_wb_nwa", 2, Replacement::random, true, WriteAllocate::never, 8, 80, 28},
    {"2way_random_wt_wa", 2, Replacement::random, false, WriteAllocate::always, 9, 144, 16},
    {"2way_random_wt_nwa", 2, Replacement::random, false, WriteAllocate::never, 8, 80, 16},
    {"full_lru_wb_wa", 0, Replacement::lru, true, WriteAllocate::always, 7, 112, 64},
    {"full_lru_wb_nwa", 0, Replacement::lru, true, WriteAllocate::never, 8, 96, 40},
    {"full_lru_wt_wa", 0, Replacement::lru, false, WriteAllocate::always, 7, 112, 16},
    {"full_lru_wt_nwa", 0, Replacement::lru, false, WriteAllocate::never, 8, 96, 16},
    {"full_fifo_wb_wa", 0, Replacement::fifo, true, WriteAllocate::always, 7, 112, 64},
    {"full_fifo_wb_nwa", 0, Replacement::fifo, true, WriteAllocate::never, 8, 96, 40},
    {"full_fifo_wt_wa", 0, Replacement::fifo, false, WriteAllocate::always, 7, 112, 16},
    {"full_fifo_wt_nwa", 0, Replacement::fifo, false, WriteAllocate::never, 8, 96, 16},
    {"full_random_wb_wa", 0, Replacement::random, true, WriteAllocate::always, 6, 96, 64},
    {"full_random_wb_nwa", 0, Replacement::random, true, WriteAllocate::never, 7, 80, 40},
    {"full_random_wt_wa", 0, Replacement::random, false, WriteAllocate::always, 6, 96, 16},
    {"full_random_wt_nwa", 0, Replacement::random, false, WriteAllocate::never, 7, 80, 16},
};

Config tiny(uint32_t assoc, Replacement r = Replacement::lru, bool wb = true, WriteAllocate a = WriteAllocate::always) {
  Config c;
  c.size = 64;
  c.line = 16;
  c.assoc = assoc;
  c.replacement = r;
  c.seed = 1;
  c.write_back = wb;
  c.write_allocate = a;
  return c;
}

class EveryPolicy : public testing::TestWithParam<Case> {};

TEST_P(EveryPolicy, HandCheckedTraceGivesDinerosCounts) {
  const Case& k = GetParam();
  AnyCache cache(tiny(k.assoc, k.replacement, k.write_back, k.allocate));
  for (const Access& a : kTrace) cache.feed({a.addr, 4, static_cast<RefKind>(a.type), 0});
  cache.copy_back();  // Dinero copies everything back when the trace ends
  const Stats& s = cache.stats();
  EXPECT_EQ(s.total_fetches(), 10u);
  EXPECT_EQ(s.fetches[static_cast<int>(W)], 4u);
  EXPECT_EQ(s.total_misses(), k.misses);
  EXPECT_EQ(s.bytes_read, k.bytes_from);
  EXPECT_EQ(s.bytes_written, k.bytes_to);
}

INSTANTIATE_TEST_SUITE_P(Cachesim, EveryPolicy, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(RandomReplacement, SameSeedSameVictimsOtherSeedOtherVictims) {
  const auto misses = [](uint64_t seed) {
    Config c = tiny(0, Replacement::random);
    c.size = 256;  // 16 lines, one set
    c.seed = seed;
    BasicCache<RandomPolicy> cache(c);
    for (uint64_t i = 0; i < 2000; ++i) cache.access(((i * 7) % 29) * 16, R, 4);
    return cache.stats().total_misses();
  };
  EXPECT_EQ(misses(1), misses(1));
  // Seeds 1 and 2 happen to give the same total here; 3 and 4 do not.
  EXPECT_NE(misses(1), misses(3));
  EXPECT_NE(misses(3), misses(4));
}

TEST(Split, AccessSpanningLinesIsOneDemandFetchPerLineAndCountsAsMultiBlock) {
  LruCache c(tiny(0));
  EXPECT_FALSE(c.access(0x0C, R, 8).hit);   // bytes 0x0C..0x13: L0 and L1
  EXPECT_FALSE(c.access(0x1C, R, 24).hit);  // 0x1C..0x33: L1 (hit), L2, L3
  const Stats& s = c.stats();
  EXPECT_EQ(s.total_fetches(), 5u);
  EXPECT_EQ(s.total_misses(), 4u);
  EXPECT_EQ(s.multiblock, 3u);
  EXPECT_EQ(s.bytes_read, 64u);
}

TEST(WriteAllocate, WriteCoveringTheWholeLineNeedsNoFetch) {
  LruCache c(tiny(0));
  EXPECT_FALSE(c.access(0x10, W, 16).hit);  // whole L1: allocated, nothing read
  EXPECT_EQ(c.stats().bytes_read, 0u);
  EXPECT_FALSE(c.access(0x24, W, 4).hit);  // part of L2: fetched first
  EXPECT_EQ(c.stats().bytes_read, 16u);
}

TEST(WriteAllocate, NofetchAllocatesOnlyWholeLineWrites) {
  LruCache c(tiny(0, Replacement::lru, true, WriteAllocate::nofetch));
  c.access(0x24, W, 4);  // partial: to memory, not allocated
  EXPECT_EQ(c.stats().bytes_written, 4u);
  EXPECT_FALSE(c.access(0x24, R, 4).hit);
  c.access(0x30, W, 16);  // whole L3: allocated without a fetch, dirty
  EXPECT_TRUE(c.access(0x34, R, 4).hit);
  EXPECT_EQ(c.stats().bytes_read, 16u);  // only the read of L2
  EXPECT_EQ(c.copy_back().dram_bytes, 16u);
}

TEST(CopyBackAndInvalidate, RangesTouchOnlyTheirLinesAndAHoleIsReusedFirst) {
  LruCache c(tiny(0));
  for (uint64_t line = 0; line < 4; ++line) c.access(line * 16, W, 4);  // L0..L3 dirty
  const AccessResult back = c.copy_back(0x10, 0x14);                    // L1 and L2
  EXPECT_EQ(back.transfers, 2u);
  EXPECT_EQ(c.stats().writebacks, 2u);
  EXPECT_TRUE(c.access(0x10, R, 4).hit);  // still valid after a copy-back
  c.invalidate(0x30, 1);                  // drop L3 (dirty) without writing it
  EXPECT_EQ(c.stats().writebacks, 2u);
  // L0 is the LRU line now, but the miss takes L3's free way instead.
  EXPECT_FALSE(c.access(0x40, R, 4).hit);
  EXPECT_TRUE(c.access(0x00, R, 4).hit);
  EXPECT_FALSE(c.access(0x30, R, 4).hit);  // L3 was really dropped; evicts the LRU line, L2
  EXPECT_TRUE(c.access(0x10, R, 4).hit);
  EXPECT_FALSE(c.access(0x20, R, 4).hit);
  EXPECT_EQ(c.copy_back().transfers, 1u);  // L0, still dirty
}

TEST(CopyBackAndInvalidate, InvalidatingTheRememberedLinesKeepsTheFastPathHonest) {
  LruCache c(tiny(2));
  c.access(0x00, R, 4);
  c.access(0x20, R, 4);  // same set (0), both remembered
  c.invalidate(0x20, 4);
  EXPECT_FALSE(c.access(0x20, R, 4).hit);
  EXPECT_TRUE(c.access(0x00, R, 4).hit);
  c.invalidate();
  EXPECT_FALSE(c.access(0x00, R, 4).hit);
}

TEST(Disabled, EveryAccessGoesToMemoryAsItIs) {
  Config off = tiny(0);
  off.enabled = false;
  LruCache c(off);
  EXPECT_FALSE(c.access(0x00, R, 4).hit);
  EXPECT_FALSE(c.access(0x00, W, 2).hit);
  EXPECT_EQ(c.stats().total_misses(), 2u);
  EXPECT_EQ(c.stats().bytes_read, 4u);
  EXPECT_EQ(c.stats().bytes_written, 2u);
}

TEST(ConfigCheck, NamesTheParameterThatCannotBeSimulated) {
  Config c = tiny(0);
  c.line = 24;
  EXPECT_NE(c.check().find("line size 24"), std::string::npos);
  c = tiny(3);
  EXPECT_NE(c.check().find("associativity 3"), std::string::npos);
  c = tiny(0);
  c.size = 40;
  EXPECT_NE(c.check().find("cache size 40"), std::string::npos);
  EXPECT_THROW(LruCache{c}, std::invalid_argument);
  EXPECT_EQ(tiny(8).ways(), 4u);  // more ways than lines: fully associative
}

}  // namespace
}  // namespace cachesim
