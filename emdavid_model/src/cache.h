// Tag-only cache model: timing and statistics for the texture, colour and
// depth caches. The functional data always lives in graphics memory; the
// cache only decides which accesses would have gone to DRAM, so it can never
// change a pixel.
//
// Strategy: write-back, write-allocate (a write miss fetches the line, as
// Dinero IV does by default). An access that spans two lines counts as two
// line accesses (Dinero splits them the same way). Ways of a set fill in
// order and are never invalidated one by one (only flush() drops lines), so
// the valid ways of a set are always a prefix; the replacement policy is only
// asked for a victim when the set is full. Lookup scans the set when it is
// small and uses a flat open-addressing index of line addresses otherwise, so
// a fully associative cache of thousands of lines costs O(1) per access. The
// last line touched is remembered so that the common "same line again" case
// (neighbouring texels, span pixels) is a compare and a counter increment.
//
// The replacement policy is a template parameter (see LruPolicy for the
// contract); this file has no dependency on the rest of the model so it can
// move to the standalone cachesim library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace emdavid {

// Geometry as CACHE_n_CFG programs it.
struct CacheGeometry {
  bool enabled = true;
  uint32_t log2_size = 13;  // capacity in bytes, 8..20
  uint32_t log2_line = 5;   // line size in bytes, 3..8
  uint32_t log2_ways = 1;   // associativity; >= log2(lines) means fully associative

  static CacheGeometry decode(uint32_t cfg);

  uint32_t line_bytes() const { return 1u << log2_line; }
  uint32_t log2_lines() const { return log2_size - log2_line; }
  uint32_t lines() const { return 1u << log2_lines(); }
  uint32_t log2_assoc() const { return log2_ways < log2_lines() ? log2_ways : log2_lines(); }
  uint32_t ways() const { return 1u << log2_assoc(); }
  uint32_t sets() const { return 1u << (log2_lines() - log2_assoc()); }

  // Empty when the hardware supports this geometry; otherwise names the
  // offending field and its value (a disabled cache must be valid too, so that
  // enabling it later cannot fail).
  std::string check() const;
};

// What one access cost, for the cycle model.
struct AccessResult {
  bool hit = true;          // every line the access touched was present (never with the cache off)
  bool writeback = false;   // a dirty victim went back to DRAM
  uint32_t transfers = 0;   // DRAM bursts caused: line fills, write-backs, or the uncached access itself
  uint32_t dram_bytes = 0;  // bytes those bursts moved
};

struct CacheStats {
  uint64_t hits = 0;          // line accesses found in the cache
  uint64_t misses = 0;        // line accesses not found (every access when disabled)
  uint64_t writebacks = 0;    // dirty lines written back (evictions and flushes)
  uint64_t read_bytes = 0;    // bytes read from DRAM (line fills, or uncached reads)
  uint64_t write_bytes = 0;   // bytes written to DRAM (write-backs, or uncached writes)
};

// Least recently used, O(1): one intrusive doubly linked list per set, most
// recent at the head. Every way starts in the list, so before a set is full
// the ways filled so far sit ahead of the untouched ones and the tail is the
// true LRU way once it is full.
//
// Policy contract (FIFO would be LruPolicy with an empty touch(); random
// would keep an RNG and ignore both calls). The cache skips touch() for a hit
// on a line that is already the most recent of its set, so touching the most
// recent way again must not change the policy's state:
//   reset(sets, ways)  forget all history
//   touch(set, way)    a hit on that way
//   fill(set, way)     that way now holds a newly fetched line
//   victim(set)        the way to evict from a full set
class LruPolicy {
 public:
  void reset(uint32_t sets, uint32_t ways);
  void touch(uint32_t set, uint32_t way) { move_to_front(set, way); }
  void fill(uint32_t set, uint32_t way) { move_to_front(set, way); }
  uint32_t victim(uint32_t set) const { return tail_[set]; }

 private:
  static constexpr uint32_t kNoWay = 0xFFFFFFFFu;

  void move_to_front(uint32_t set, uint32_t way);

  uint32_t ways_ = 0;
  std::vector<uint32_t> head_, tail_;  // per set: way numbers
  std::vector<uint32_t> prev_, next_;  // per slot (set * ways + way): way numbers, kNoWay at the ends
};

template <class Policy>
class BasicCache {
 public:
  explicit BasicCache(const CacheGeometry& geometry = {});

  // Reprograms the geometry and drops every line without writing it back
  // (CACHE_n_CFG writes reset the cache). Throws std::invalid_argument with
  // check()'s message for an unsupported geometry.
  void configure(const CacheGeometry& geometry);

  // One access of `bytes` bytes (1..line size) at `addr`.
  AccessResult access(uint32_t addr, bool write, uint32_t bytes = 1) {
    const uint32_t line = addr >> geom_.log2_line;
    if (((addr + bytes - 1) >> geom_.log2_line) == line) {
      if (line == recent_[0].line) {
        ++stats_.hits;
        if (write) dirty_[recent_[0].slot] = 1;
        return {};
      }
      if (line == recent_[1].line) {
        hit_second_recent(write);
        return {};
      }
    }
    return access_slow(addr, write, bytes);
  }

  // Writes back every dirty line and invalidates the cache (the FLUSH
  // command); the result carries the write-backs for the cycle model.
  AccessResult flush();

  const CacheGeometry& geometry() const { return geom_; }
  const CacheStats& stats() const { return stats_; }
  void clear_stats() { stats_ = {}; }

 private:
  static constexpr uint32_t kNoLine = 0xFFFFFFFFu;  // never a line address: lines are >= 8 bytes
  static constexpr uint32_t kMaxScanWays = 16;      // above this, lookups use index_

  // The two most recently used distinct lines. recent_[0] is the most recent
  // line of its set; recent_[1] is too, unless it shares recent_[0]'s set, in
  // which case it is second. So a hit on either needs at most one policy
  // touch and no lookup: the bilinear pattern (two rows, two lines) and span
  // pixels stay on this path.
  struct Recent {
    uint32_t line = kNoLine, slot = 0;
  };

  void hit_second_recent(bool write);
  void note_recent(uint32_t line, uint32_t slot);
  AccessResult access_slow(uint32_t addr, bool write, uint32_t bytes);
  void access_line(uint32_t line, bool write, AccessResult& result);
  uint32_t find(uint32_t set, uint32_t line) const;  // slot, or kNoLine
  uint32_t index_home(uint32_t line) const;
  void index_insert(uint32_t line, uint32_t slot);
  void index_erase(uint32_t line);

  CacheGeometry geom_;
  Policy policy_;
  uint32_t ways_ = 1, set_mask_ = 0;
  std::vector<uint32_t> tags_;     // per slot: line address (addr >> log2_line)
  std::vector<uint8_t> dirty_;     // per slot
  std::vector<uint32_t> filled_;   // per set: valid ways, always ways 0..filled-1
  // Open-addressing index line address -> slot, used when ways_ > kMaxScanWays;
  // capacity a power of two at least twice the line count, linear probing,
  // backward-shift deletion (no tombstones).
  std::vector<uint32_t> index_keys_, index_slots_;
  uint32_t index_shift_ = 0;
  Recent recent_[2];
  CacheStats stats_;
};

extern template class BasicCache<LruPolicy>;
using Cache = BasicCache<LruPolicy>;

}  // namespace emdavid
