// Tag-only cache: which accesses would have gone to memory, and what they
// moved. There is no data; a cache can never change what a program reads.
//
// Semantics follow Dinero IV's d4ref for a single-level cache with demand
// fetch (docs/CACHESIM.md has the derivation): an access spanning n lines is
// n demand fetches (n - 1 of them counted as multi-block); a miss fetches the
// whole line, except a write covering the whole line; a write-through write
// sends its bytes to memory; a no-allocate write miss sends its bytes to
// memory and leaves the cache alone; a dirty victim is written back whole.
//
// Strategy: ways of a set fill in order, so the valid ways of a set are a
// prefix apart from lines invalidated one by one ("holes", reused before the
// policy is asked for a victim); the replacement policy is only asked for a
// victim when the set is full. Lookup scans the set when it is small and
// uses a flat open-addressing index of line addresses otherwise, so a fully
// associative cache of thousands of lines costs O(1) per access. The two
// lines touched last are remembered, so that the common "same line again"
// case (neighbouring texels, span pixels) is a compare and a counter
// increment, inline in this header.
//
// The replacement policy is a template parameter (see ListPolicy for the
// contract; adding a policy: write the five members, instantiate BasicCache
// for it at the end of cache.cpp, add it to Replacement and AnyCache).
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include "cachesim/config.h"

namespace cachesim {

// What one access cost, for a cycle model.
struct AccessResult {
  bool hit = true;          // every line the access touched was present (never without a cache)
  bool writeback = false;   // a dirty victim went back to memory
  uint32_t transfers = 0;   // memory transfers: line fills, write-backs, write-throughs, or the uncached access
  uint32_t dram_bytes = 0;  // bytes those transfers moved
};

struct Stats {
  std::array<uint64_t, kAccessTypes> fetches{};  // demand line accesses, by AccessType
  std::array<uint64_t, kAccessTypes> misses{};   // of those, the ones not found in the cache
  uint64_t multiblock = 0;     // line accesses beyond the first of accesses that spanned lines
  uint64_t bytes_read = 0;     // bytes read from memory (line fills, uncached reads)
  uint64_t bytes_written = 0;  // bytes written to memory (write-backs, write-throughs, uncached writes)
  uint64_t writebacks = 0;     // dirty lines written back (evictions and copy-backs)

  uint64_t total_fetches() const { return fetches[0] + fetches[1] + fetches[2] + fetches[3]; }
  uint64_t total_misses() const { return misses[0] + misses[1] + misses[2] + misses[3]; }
  friend bool operator==(const Stats&, const Stats&) = default;
};

// Least recently used (kTouchOnHit) or first in first out, O(1): one
// intrusive doubly linked list per set, most recent at the head. Every way
// starts in the list, so before a set is full the ways filled so far sit
// ahead of the untouched ones, and the tail is the true victim once it is.
//
// Policy contract. The cache skips touch() for a hit on a line that is
// already the most recent of its set, so touching the most recent way again
// must not change the policy's state:
//   configure(sets, ways, seed)  new geometry, forget all history
//   forget()                     forget all history (the cache was invalidated)
//   touch(set, way)              a hit on that way
//   fill(set, way)               that way now holds a newly fetched line
//   victim(set)                  the way to evict from a full set
template <bool kTouchOnHit>
class ListPolicy {
 public:
  void configure(uint32_t sets, uint32_t ways, uint64_t seed);
  void forget();
  void touch(uint32_t set, uint32_t way) {
    if constexpr (kTouchOnHit) move_to_front(set, way);
  }
  void fill(uint32_t set, uint32_t way) { move_to_front(set, way); }
  uint32_t victim(uint32_t set) const { return tail_[set]; }

 private:
  static constexpr uint32_t kNoWay = 0xFFFFFFFFu;

  void move_to_front(uint32_t set, uint32_t way);

  uint32_t sets_ = 0, ways_ = 0;
  std::vector<uint32_t> head_, tail_;  // per set: way numbers
  std::vector<uint32_t> prev_, next_;  // per slot (set * ways + way): way numbers, kNoWay at the ends
};
using LruPolicy = ListPolicy<true>;
using FifoPolicy = ListPolicy<false>;

// Uniform random victim from a seeded generator (SplitMix64), so a run is
// reproducible; the sequence is not Dinero IV's (libc random()).
class RandomPolicy {
 public:
  void configure(uint32_t sets, uint32_t ways, uint64_t seed);
  void forget() {}
  void touch(uint32_t, uint32_t) {}
  void fill(uint32_t, uint32_t) {}
  uint32_t victim(uint32_t set);

 private:
  uint32_t ways_ = 1;
  uint64_t state_ = 0;
};

template <class Policy>
class BasicCache {
 public:
  explicit BasicCache(const Config& config = {});

  // Drops every line without writing it back and clears the statistics.
  // Throws std::invalid_argument with Config::check()'s message.
  void configure(const Config& config);

  // One demand access of `bytes` (>= 1) bytes at `addr`.
  AccessResult access(uint64_t addr, AccessType type, uint32_t bytes) {
    assert(bytes >= 1);
    const uint64_t line = addr >> log2_line_;
    if (((addr + bytes - 1) >> log2_line_) == line) {
      if (line == recent_[0].line) {
        ++stats_.fetches[static_cast<int>(type)];
        return type == AccessType::write ? write_hit(recent_[0].slot, bytes) : AccessResult{};
      }
      if (line == recent_[1].line) {
        ++stats_.fetches[static_cast<int>(type)];
        const uint32_t slot = hit_second_recent();
        return type == AccessType::write ? write_hit(slot, bytes) : AccessResult{};
      }
    }
    return access_slow(addr, type, bytes);
  }

  // Writes every dirty line back to memory; the lines stay valid and clean.
  AccessResult copy_back();
  // The same for the lines overlapping [addr, addr + bytes).
  AccessResult copy_back(uint64_t addr, uint64_t bytes);
  // Drops every line (or those overlapping the range) without writing back.
  void invalidate();
  void invalidate(uint64_t addr, uint64_t bytes);
  // copy_back() then invalidate(): the emDavid FLUSH command.
  AccessResult flush();

  const Config& config() const { return config_; }
  const Stats& stats() const { return stats_; }
  void clear_stats() { stats_ = {}; }

 private:
  static constexpr uint64_t kNoLine = ~uint64_t{0};    // never a line address: lines are >= 2 bytes
  static constexpr uint32_t kNoSlot = 0xFFFFFFFFu;
  static constexpr uint32_t kMaxScanWays = 16;         // above this, lookups use the index

  // The two most recently used distinct lines. recent_[0] is the most recent
  // valid line of its set; recent_[1] is too, unless it shares recent_[0]'s
  // set, in which case it is second. So a hit on either needs at most one
  // policy touch and no lookup: the bilinear pattern (two rows, two lines)
  // and span pixels stay on this path.
  struct Recent {
    uint64_t line = kNoLine;
    uint32_t slot = 0;
  };

  AccessResult write_hit(uint32_t slot, uint32_t bytes) {
    if (config_.write_back) {
      dirty_[slot] = 1;
      return {};
    }
    stats_.bytes_written += bytes;
    return {true, false, 1, bytes};
  }
  uint32_t hit_second_recent();
  void note_recent(uint64_t line, uint32_t slot);
  void forget_recent(uint32_t slot);
  AccessResult access_slow(uint64_t addr, AccessType type, uint32_t bytes);
  void access_line(uint64_t line, AccessType type, uint32_t bytes, AccessResult& result);
  uint32_t install(uint32_t set, uint64_t line, AccessResult& result);
  void write_to_memory(uint32_t bytes, AccessResult& result);
  void write_back_slot(uint32_t slot, AccessResult& result);
  void invalidate_slot(uint32_t slot);
  template <class Visit>
  void for_each_slot_in(uint64_t addr, uint64_t bytes, Visit visit);
  uint32_t find(uint32_t set, uint64_t line) const;  // slot, or kNoSlot
  uint32_t index_home(uint64_t line) const;
  void index_insert(uint64_t line, uint32_t slot);
  void index_erase(uint64_t line);

  Config config_;
  Policy policy_;
  uint32_t log2_line_ = 0, ways_ = 1, set_mask_ = 0;
  std::vector<uint64_t> tags_;    // per slot: line address (addr >> log2_line), kNoLine when invalid
  std::vector<uint8_t> dirty_;    // per slot
  std::vector<uint32_t> filled_;  // per set: ways 0..filled-1 have been filled since the last invalidation
  std::vector<uint32_t> holes_;   // per set: filled ways invalidated one by one since
  // Open-addressing index line address -> slot, used when ways_ > kMaxScanWays;
  // capacity a power of two at least twice the line count, linear probing,
  // backward-shift deletion (no tombstones).
  struct IndexEntry {
    uint64_t line = kNoLine;
    uint32_t slot = 0;
  };
  std::vector<IndexEntry> index_;  // key and slot together: one cache line per probe
  uint32_t index_shift_ = 0;
  Recent recent_[2];
  Stats stats_;
};

extern template class BasicCache<LruPolicy>;
extern template class BasicCache<FifoPolicy>;
extern template class BasicCache<RandomPolicy>;
using LruCache = BasicCache<LruPolicy>;

}  // namespace cachesim
