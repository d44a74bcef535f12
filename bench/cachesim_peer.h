// The benchmark peer of cachesim: a deliberately straightforward
// implementation of Dinero IV's algorithm for one cache, written from its
// documented behaviour (not from its code): each set is a stack of blocks,
// most recent first, searched linearly on every access, as d4 does for
// small sets. Demand fetch; LRU or FIFO (random needs Dinero's own random
// numbers, so it is left out); write-back or write-through; write-allocate
// always, never or nofetch. Its counts must equal the library's on the same
// trace (tests/cachesim checks it); its speed is the benchmark's baseline.
#pragma once

#include <cstdint>
#include <vector>

#include "cachesim/cache.h"
#include "cachesim/config.h"

namespace cachesim_peer {

class PeerCache {
 public:
  // Throws std::invalid_argument for random replacement or a bad config.
  explicit PeerCache(const cachesim::Config& config);

  void access(uint64_t addr, cachesim::AccessType type, uint32_t bytes);
  void copy_back_all();  // what Dinero does when the trace ends
  const cachesim::Stats& stats() const { return stats_; }

 private:
  struct Block {
    uint64_t line;
    bool dirty;
  };
  void access_piece(uint64_t line, cachesim::AccessType type, uint32_t bytes);

  cachesim::Config config_;
  std::vector<std::vector<Block>> sets_;  // each most recently used (LRU) or filled (FIFO) first
  cachesim::Stats stats_;
};

}  // namespace cachesim_peer
