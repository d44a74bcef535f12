// Tag-only cache model: hand-computed traces for each organisation, the
// flush and disabled paths, and a cross-check of the O(1) structures against
// a naive list-based LRU model on random traces.
#include <gtest/gtest.h>

#include <algorithm>
#include <list>
#include <random>
#include <stdexcept>
#include <vector>

#include "cache.h"
#include "hw_regs/emdavid_regs.h"

namespace emdavid {
namespace {

CacheGeometry geometry(uint32_t log2_size, uint32_t log2_line, uint32_t log2_ways, bool enabled = true) {
  return {enabled, log2_size, log2_line, log2_ways};
}

TEST(CacheGeometry, DecodesTheResetWordOfCacheCfg) {
  const CacheGeometry g = CacheGeometry::decode(hw::emdavid::CACHE_CFG::kReset);
  EXPECT_TRUE(g.enabled);
  EXPECT_EQ(g.log2_size, 13u);
  EXPECT_EQ(g.log2_line, 5u);
  EXPECT_EQ(g.log2_ways, 1u);
  EXPECT_EQ(g.lines(), 256u);
  EXPECT_EQ(g.ways(), 2u);
  EXPECT_EQ(g.sets(), 128u);
}

TEST(CacheGeometry, WaysAtOrBeyondTheLineCountMeanFullyAssociative) {
  const CacheGeometry g = geometry(8, 5, 20);  // 8 lines
  EXPECT_EQ(g.ways(), 8u);
  EXPECT_EQ(g.sets(), 1u);
}

TEST(CacheGeometry, RejectsUnsupportedSizesNamingTheValue) {
  EXPECT_NE(geometry(7, 3, 0).check().find("LOG2_SIZE 7"), std::string::npos);
  EXPECT_NE(geometry(21, 3, 0).check().find("LOG2_SIZE 21"), std::string::npos);
  EXPECT_NE(geometry(10, 2, 0).check().find("LOG2_LINE 2"), std::string::npos);
  EXPECT_NE(geometry(10, 9, 0).check().find("LOG2_LINE 9"), std::string::npos);
  EXPECT_TRUE(geometry(8, 8, 0).check().empty());
  EXPECT_THROW(Cache(geometry(10, 9, 0)), std::invalid_argument);
}

TEST(Cache, DirectMappedTraceCountsConflictMissesAndDirtyEvictions) {
  Cache c(geometry(8, 5, 0));  // 8 sets of one 32-byte line
  EXPECT_FALSE(c.access(0x000, false).hit);
  EXPECT_TRUE(c.access(0x004, false).hit);   // same line
  EXPECT_FALSE(c.access(0x100, false).hit);  // set 0 again: evicts line 0x000 (clean)
  EXPECT_FALSE(c.access(0x000, false).hit);  // and back
  EXPECT_FALSE(c.access(0x020, true).hit);   // set 1, write-allocate, dirty
  const AccessResult r = c.access(0x120, false);  // set 1: the dirty line goes back
  EXPECT_FALSE(r.hit);
  EXPECT_TRUE(r.writeback);
  EXPECT_EQ(r.transfers, 2u);
  EXPECT_EQ(r.dram_bytes, 64u);
  const CacheStats& s = c.stats();
  EXPECT_EQ(s.hits, 1u);
  EXPECT_EQ(s.misses, 5u);
  EXPECT_EQ(s.writebacks, 1u);
  EXPECT_EQ(s.read_bytes, 5u * 32);
  EXPECT_EQ(s.write_bytes, 32u);
}

TEST(Cache, TwoWayTraceEvictsTheLeastRecentlyUsedWay) {
  Cache c(geometry(8, 5, 1));  // 4 sets x 2 ways; 0x000, 0x080, 0x100 share set 0
  const uint32_t a = 0x000, b = 0x080, d = 0x100;
  EXPECT_FALSE(c.access(a, false).hit);
  EXPECT_FALSE(c.access(b, false).hit);
  EXPECT_TRUE(c.access(a, true).hit);   // a becomes most recent and dirty
  EXPECT_FALSE(c.access(d, false).hit);  // evicts b (FIFO would evict a)
  const AccessResult r = c.access(b, false);  // evicts a, which is dirty
  EXPECT_FALSE(r.hit);
  EXPECT_TRUE(r.writeback);
  EXPECT_FALSE(c.access(a, false).hit);  // evicts d
  EXPECT_TRUE(c.access(b, false).hit);
  EXPECT_FALSE(c.access(d, false).hit);  // evicts a
  const CacheStats& s = c.stats();
  EXPECT_EQ(s.hits, 2u);
  EXPECT_EQ(s.misses, 6u);
  EXPECT_EQ(s.writebacks, 1u);
}

TEST(Cache, FullyAssociativeLruThrashesOnALoopOneLineLargerThanTheCache) {
  Cache c(geometry(8, 5, 5));  // 8 lines, one set
  for (int pass = 0; pass < 2; ++pass)
    for (uint32_t line = 0; line < 9; ++line) c.access(line * 32, false);
  EXPECT_EQ(c.stats().hits, 0u);
  EXPECT_EQ(c.stats().misses, 18u);

  Cache fits(geometry(8, 5, 5));
  for (int pass = 0; pass < 2; ++pass)
    for (uint32_t line = 0; line < 8; ++line) fits.access(line * 32 + 4, false);
  EXPECT_EQ(fits.stats().hits, 8u);
  EXPECT_EQ(fits.stats().misses, 8u);
}

TEST(Cache, LargeFullyAssociativeCacheUsesTheIndexAndKeepsExactLruOrder) {
  Cache c(geometry(12, 3, 31));  // 512 lines of 8 bytes, one set: lookups go through the hash index
  for (int pass = 0; pass < 2; ++pass)
    for (uint32_t line = 0; line < 512; ++line) c.access(line * 8, false);
  EXPECT_EQ(c.stats().misses, 512u);
  EXPECT_EQ(c.stats().hits, 512u);
  EXPECT_FALSE(c.access(512 * 8, false).hit);  // evicts line 0
  EXPECT_TRUE(c.access(1 * 8, false).hit);
  EXPECT_FALSE(c.access(0 * 8, false).hit);  // evicts line 2, now the oldest
  EXPECT_FALSE(c.access(2 * 8, false).hit);  // evicts line 3
  EXPECT_TRUE(c.access(4 * 8, false).hit);
  EXPECT_FALSE(c.access(3 * 8, false).hit);
  EXPECT_EQ(c.stats().misses, 516u);
  EXPECT_EQ(c.stats().hits, 514u);
}

TEST(Cache, WriteHittingTheLastLineStillMarksItDirty) {
  Cache c(geometry(8, 5, 0));
  c.access(0x40, false);
  EXPECT_TRUE(c.access(0x44, true).hit);  // the same-line fast path
  const AccessResult r = c.access(0x140, false);  // same set: evicts it
  EXPECT_TRUE(r.writeback);
  EXPECT_EQ(c.stats().writebacks, 1u);
}

TEST(Cache, AccessSpanningTwoLinesCountsBothLines) {
  Cache c(geometry(8, 5, 1));
  const AccessResult r = c.access(30, false, 4);  // bytes 30..33
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.transfers, 2u);
  EXPECT_EQ(c.stats().misses, 2u);
  EXPECT_TRUE(c.access(31, false, 3).hit);
  EXPECT_EQ(c.stats().hits, 2u);
}

TEST(Cache, FlushWritesBackEveryDirtyLineAndInvalidates) {
  Cache c(geometry(10, 5, 1));
  c.access(0x000, true);
  c.access(0x020, false);
  c.access(0x040, true);
  c.access(0x044, true);  // same line again: still one dirty line
  c.access(0x200, true);
  const AccessResult r = c.flush();
  EXPECT_TRUE(r.writeback);
  EXPECT_EQ(r.transfers, 3u);
  EXPECT_EQ(r.dram_bytes, 96u);
  EXPECT_EQ(c.stats().writebacks, 3u);
  EXPECT_EQ(c.stats().write_bytes, 96u);
  EXPECT_FALSE(c.access(0x020, false).hit);  // clean lines are gone too
  EXPECT_FALSE(c.access(0x200, false).hit);
  EXPECT_EQ(c.flush().transfers, 0u);       // nothing dirty any more
  EXPECT_EQ(c.stats().writebacks, 3u);
}

TEST(Cache, DisabledCacheSendsEveryAccessToDram) {
  Cache c(geometry(10, 5, 1, false));
  for (int i = 0; i < 3; ++i) {
    const AccessResult r = c.access(0x100, false, 4);
    EXPECT_FALSE(r.hit);
    EXPECT_EQ(r.transfers, 1u);
    EXPECT_EQ(r.dram_bytes, 4u);
  }
  c.access(0x100, true, 2);
  EXPECT_EQ(c.stats().hits, 0u);
  EXPECT_EQ(c.stats().misses, 4u);
  EXPECT_EQ(c.stats().read_bytes, 12u);
  EXPECT_EQ(c.stats().write_bytes, 2u);
  EXPECT_EQ(c.stats().writebacks, 0u);
  EXPECT_EQ(c.flush().transfers, 0u);
}

TEST(Cache, ConfigureDropsLinesWithoutWritingThemBack) {
  Cache c(geometry(10, 5, 1));
  c.access(0x000, true);
  c.configure(geometry(10, 5, 1));
  EXPECT_EQ(c.stats().misses, 0u);
  EXPECT_FALSE(c.access(0x000, false).hit);
  EXPECT_EQ(c.flush().transfers, 0u);
}

// Naive LRU: each set a list, most recent first.
class ReferenceLru {
 public:
  explicit ReferenceLru(const CacheGeometry& g) : g_(g), sets_(g.sets()) {}
  void access(uint32_t addr, bool write) {
    const uint32_t line = addr >> g_.log2_line;
    auto& set = sets_[line % g_.sets()];
    auto it = std::find_if(set.begin(), set.end(), [&](const Entry& e) { return e.line == line; });
    if (it != set.end()) {
      ++stats.hits;
      Entry e = *it;
      set.erase(it);
      e.dirty |= write;
      set.push_front(e);
      return;
    }
    ++stats.misses;
    if (set.size() == g_.ways()) {
      if (set.back().dirty) ++stats.writebacks;
      set.pop_back();
    }
    set.push_front({line, write});
  }
  CacheStats stats;

 private:
  struct Entry {
    uint32_t line;
    bool dirty;
  };
  CacheGeometry g_;
  std::vector<std::list<Entry>> sets_;
};

TEST(Cache, MatchesANaiveLruModelOnRandomTracesForEveryAssociativity) {
  std::mt19937 rng(1234);
  for (uint32_t log2_ways : {0u, 1u, 2u, 4u, 5u, 6u, 20u}) {
    const CacheGeometry g = geometry(11, 4, log2_ways);  // 128 lines
    Cache c(g);
    ReferenceLru ref(g);
    uint32_t addr = 0, row = 0;
    for (int i = 0; i < 40000; ++i) {
      // First half: mostly nearby addresses (hits and same-line repeats),
      // sometimes a jump. Second half: a bilinear-like walk alternating
      // between two rows, some in the same set, some not.
      uint32_t a;
      if (i < 20000) {
        addr = rng() % 8 == 0 ? rng() % (1u << 14) : (addr + rng() % 48) % (1u << 14);
        a = addr;
      } else {
        if (i % 2 == 0) addr = rng() % 16 == 0 ? rng() % (1u << 14) : (addr + rng() % 12) % (1u << 14);
        if (i % 64 == 0) row = 16u << (rng() % 9);
        a = i % 2 == 0 ? addr : (addr + row) % (1u << 14);
      }
      const bool write = rng() % 4 == 0;
      c.access(a, write);
      ref.access(a, write);
    }
    EXPECT_EQ(c.stats().hits, ref.stats.hits) << "log2_ways " << log2_ways;
    EXPECT_EQ(c.stats().misses, ref.stats.misses) << "log2_ways " << log2_ways;
    EXPECT_EQ(c.stats().writebacks, ref.stats.writebacks) << "log2_ways " << log2_ways;
    EXPECT_GT(c.stats().hits, 0u);
    EXPECT_GT(c.stats().misses, 0u);
  }
}

}  // namespace
}  // namespace emdavid
