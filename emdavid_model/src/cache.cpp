// CACHE_n_CFG decoding and the mapping of the model's cache onto cachesim.
#include "cache.h"

#include <stdexcept>

#include "hw_regs/emdavid_regs.h"

namespace emdavid {

CacheGeometry CacheGeometry::decode(uint32_t cfg) {
  namespace f = hw::emdavid::CACHE_CFG;
  return {f::ENABLE.get(cfg) != 0, f::LOG2_SIZE.get(cfg), f::LOG2_LINE.get(cfg), f::LOG2_WAYS.get(cfg)};
}

std::string CacheGeometry::check() const {
  if (log2_size < 8 || log2_size > 20)
    return "cache LOG2_SIZE " + std::to_string(log2_size) + " is outside 8..20";
  if (log2_line < 3 || log2_line > 8)
    return "cache LOG2_LINE " + std::to_string(log2_line) + " is outside 3..8";
  return {};
}

cachesim::Config CacheGeometry::config() const {
  cachesim::Config c;
  c.size = uint64_t{1} << log2_size;
  c.line = line_bytes();
  c.assoc = ways();
  c.replacement = cachesim::Replacement::lru;
  c.write_back = true;
  c.write_allocate = cachesim::WriteAllocate::always;
  c.enabled = enabled;
  return c;
}

Cache::Cache(const CacheGeometry& geometry) { configure(geometry); }

void Cache::configure(const CacheGeometry& geometry) {
  if (const std::string why = geometry.check(); !why.empty()) throw std::invalid_argument(why);
  cache_.configure(geometry.config());
  geom_ = geometry;
}

CacheStats Cache::stats() const {
  const cachesim::Stats& s = cache_.stats();
  return {s.total_fetches() - s.total_misses(), s.total_misses(), s.writebacks, s.bytes_read, s.bytes_written};
}

}  // namespace emdavid
