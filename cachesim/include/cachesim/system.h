// Several independent caches fed from one or more traces in one pass, e.g.
// the texture, colour and depth caches of a GPU. Each record goes to the
// caches chosen by, in this order:
//   1. the input it came from, when that input is bound to a cache
//      (`cachesim run texture=tex.din`): that cache only;
//   2. its stream tag (binary traces), when a cache claims that tag;
//   3. its address, when it falls in a cache's address ranges (first match);
//   4. otherwise every cache that claims neither a tag nor a range (so two
//      such caches see the same stream: a side-by-side comparison).
// A record no cache takes is counted as unrouted. Copy-back and invalidate
// records of the whole cache (size 0) that are not bound go to every cache.
// The caches do not share a memory level, so the order in which their
// streams are interleaved does not change any count.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "cachesim/cache.h"
#include "cachesim/config.h"
#include "cachesim/trace.h"

namespace cachesim {

// One cache of any replacement policy, chosen at run time.
class AnyCache {
 public:
  explicit AnyCache(const Config& config);

  void feed(const Ref& r) {
    std::visit([&](auto& c) { feed_one(c, r); }, cache_);
  }
  AccessResult copy_back() {
    return std::visit([](auto& c) { return c.copy_back(); }, cache_);
  }
  const Stats& stats() const {
    return std::visit([](const auto& c) -> const Stats& { return c.stats(); }, cache_);
  }
  const Config& config() const {
    return std::visit([](const auto& c) -> const Config& { return c.config(); }, cache_);
  }

 private:
  template <class C>
  static void feed_one(C& c, const Ref& r) {
    switch (r.kind) {
      case RefKind::copy_back:
        r.size == 0 ? c.copy_back() : c.copy_back(r.addr, r.size);
        break;
      case RefKind::invalidate:
        r.size == 0 ? c.invalidate() : c.invalidate(r.addr, r.size);
        break;
      default:
        c.access(r.addr, access_type(r.kind), r.size);
    }
  }

  std::variant<BasicCache<LruPolicy>, BasicCache<FifoPolicy>, BasicCache<RandomPolicy>> cache_;
};

struct AddressRange {
  uint64_t begin = 0, end = 0;  // [begin, end)
  bool contains(uint64_t a) const { return a >= begin && a < end; }
  friend bool operator==(const AddressRange&, const AddressRange&) = default;
};

struct CacheSpec {
  std::string name = "cache";
  Config config;
  std::vector<AddressRange> ranges;  // routing rule 3
  uint8_t stream = 0;                // routing rule 2; 0 = none
  friend bool operator==(const CacheSpec&, const CacheSpec&) = default;
};

class System {
 public:
  // Throws std::invalid_argument for a bad configuration, naming the cache.
  explicit System(std::vector<CacheSpec> specs);

  // Index of the cache called `name`, or -1.
  int find(const std::string& name) const;
  // Routes one record (rule 1 when `bound` >= 0).
  void feed(const Ref& r, int bound = -1);
  // Copies every dirty line back, as Dinero IV does when the trace ends, so
  // that the bytes written to memory include the lines left dirty.
  void finish();
  // Copies back and invalidates every cache (Dinero -flushcount); not a record.
  void flush();

  size_t size() const { return caches_.size(); }
  const CacheSpec& spec(size_t i) const { return specs_[i]; }
  const Stats& stats(size_t i) const { return caches_[i].stats(); }
  uint64_t records() const { return records_; }
  uint64_t unrouted() const { return unrouted_; }

 private:
  std::vector<CacheSpec> specs_;
  std::vector<AnyCache> caches_;
  std::vector<int> defaults_;  // rule 4
  uint64_t records_ = 0, unrouted_ = 0;
};

}  // namespace cachesim
