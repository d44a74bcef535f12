// The model's texture, colour and depth caches: the cachesim library's LRU
// cache, configured from CACHE_n_CFG. The board's caches are write-back,
// write-allocate, LRU; this adapter is the one place that says so, and it
// keeps the model's narrower interface (32-bit addresses, read or write).
#pragma once

#include <cstdint>
#include <string>

#include "cachesim/cache.h"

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
  cachesim::Config config() const;
};

using AccessResult = cachesim::AccessResult;

struct CacheStats {
  uint64_t hits = 0;          // line accesses found in the cache
  uint64_t misses = 0;        // line accesses not found (every access when disabled)
  uint64_t writebacks = 0;    // dirty lines written back (evictions and flushes)
  uint64_t read_bytes = 0;    // bytes read from DRAM (line fills, or uncached reads)
  uint64_t write_bytes = 0;   // bytes written to DRAM (write-backs, or uncached writes)
};

class Cache {
 public:
  explicit Cache(const CacheGeometry& geometry = {});

  // Reprograms the geometry and drops every line without writing it back
  // (CACHE_n_CFG writes reset the cache). Throws std::invalid_argument with
  // check()'s message for an unsupported geometry.
  void configure(const CacheGeometry& geometry);

  // One access of `bytes` bytes (1..line size) at `addr`.
  AccessResult access(uint32_t addr, bool write, uint32_t bytes = 1) {
    return cache_.access(addr, write ? cachesim::AccessType::write : cachesim::AccessType::read, bytes);
  }

  // Writes back every dirty line and invalidates the cache (the FLUSH
  // command); the result carries the write-backs for the cycle model.
  AccessResult flush() { return cache_.flush(); }

  const CacheGeometry& geometry() const { return geom_; }
  CacheStats stats() const;
  void clear_stats() { cache_.clear_stats(); }

 private:
  CacheGeometry geom_;
  cachesim::LruCache cache_;
};

}  // namespace emdavid
