// Routing of trace records to several caches (the rules are in system.h).
#include "cachesim/system.h"

#include <stdexcept>

namespace cachesim {

namespace {

std::variant<BasicCache<LruPolicy>, BasicCache<FifoPolicy>, BasicCache<RandomPolicy>> make_cache(const Config& config) {
  switch (config.replacement) {
    case Replacement::fifo: return BasicCache<FifoPolicy>(config);
    case Replacement::random: return BasicCache<RandomPolicy>(config);
    case Replacement::lru: break;
  }
  return BasicCache<LruPolicy>(config);
}

}  // namespace

AnyCache::AnyCache(const Config& config) : cache_(make_cache(config)) {}

System::System(std::vector<CacheSpec> specs) : specs_(std::move(specs)) {
  if (specs_.empty()) throw std::invalid_argument("no cache configured");
  for (size_t i = 0; i < specs_.size(); ++i) {
    const CacheSpec& s = specs_[i];
    if (const std::string why = s.config.check(); !why.empty())
      throw std::invalid_argument("cache '" + s.name + "': " + why);
    for (size_t j = 0; j < i; ++j)
      if (specs_[j].name == s.name) throw std::invalid_argument("two caches are called '" + s.name + "'");
    for (const AddressRange& r : s.ranges)
      if (r.begin >= r.end) throw std::invalid_argument("cache '" + s.name + "': empty address range");
    caches_.emplace_back(s.config);
    if (s.ranges.empty() && s.stream == 0) defaults_.push_back(static_cast<int>(i));
  }
}

int System::find(const std::string& name) const {
  for (size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return static_cast<int>(i);
  return -1;
}

void System::feed(const Ref& r, int bound) {
  ++records_;
  if (bound >= 0) {
    caches_[bound].feed(r);
    return;
  }
  const bool whole_cache = !is_demand(r.kind) && r.size == 0;
  if (whole_cache) {
    for (AnyCache& c : caches_) c.feed(r);
    return;
  }
  bool taken = false;
  if (r.stream != 0) {
    for (size_t i = 0; i < specs_.size(); ++i)
      if (specs_[i].stream == r.stream) {
        caches_[i].feed(r);
        taken = true;
      }
    if (taken) return;
  }
  for (size_t i = 0; i < specs_.size(); ++i)
    for (const AddressRange& range : specs_[i].ranges)
      if (range.contains(r.addr)) {
        caches_[i].feed(r);
        return;
      }
  for (const int i : defaults_) {
    caches_[i].feed(r);
    taken = true;
  }
  if (!taken) ++unrouted_;
}

void System::finish() {
  for (AnyCache& c : caches_) c.copy_back();
}

void System::flush() {
  for (AnyCache& c : caches_) {
    c.feed({0, 0, RefKind::copy_back, 0});
    c.feed({0, 0, RefKind::invalidate, 0});
  }
}

}  // namespace cachesim
