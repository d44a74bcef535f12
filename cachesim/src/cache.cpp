// Tag-only cache: policies and the miss path (see cache.h for the strategy
// and the Dinero IV semantics). Only the two-recent-lines hit is inline.
#include "cachesim/cache.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>
#include <utility>

namespace cachesim {

template <bool kTouchOnHit>
void ListPolicy<kTouchOnHit>::configure(uint32_t sets, uint32_t ways, uint64_t) {
  sets_ = sets;
  ways_ = ways;
  forget();
}

template <bool kTouchOnHit>
void ListPolicy<kTouchOnHit>::forget() {
  head_.assign(sets_, 0);
  tail_.assign(sets_, ways_ - 1);
  prev_.resize(size_t{sets_} * ways_);
  next_.resize(size_t{sets_} * ways_);
  for (uint32_t s = 0; s < sets_; ++s) {
    for (uint32_t w = 0; w < ways_; ++w) {
      prev_[size_t{s} * ways_ + w] = w == 0 ? kNoWay : w - 1;
      next_[size_t{s} * ways_ + w] = w + 1 == ways_ ? kNoWay : w + 1;
    }
  }
}

template <bool kTouchOnHit>
void ListPolicy<kTouchOnHit>::move_to_front(uint32_t set, uint32_t way) {
  if (head_[set] == way) return;
  const size_t base = size_t{set} * ways_;
  const uint32_t p = prev_[base + way], n = next_[base + way];
  // way is not the head, so p is a way; n is kNoWay when way is the tail.
  next_[base + p] = n;
  if (n == kNoWay)
    tail_[set] = p;
  else
    prev_[base + n] = p;
  prev_[base + way] = kNoWay;
  next_[base + way] = head_[set];
  prev_[base + head_[set]] = way;
  head_[set] = way;
}

void RandomPolicy::configure(uint32_t, uint32_t ways, uint64_t seed) {
  ways_ = ways;
  state_ = seed;
}

uint32_t RandomPolicy::victim(uint32_t) {
  // SplitMix64 (Steele, Lea, Flood 2014): one add and three mix steps.
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<uint32_t>(z % ways_);
}

template <class Policy>
BasicCache<Policy>::BasicCache(const Config& config) {
  configure(config);
}

template <class Policy>
void BasicCache<Policy>::configure(const Config& config) {
  if (const std::string why = config.check(); !why.empty()) throw std::invalid_argument(why);
  config_ = config;
  log2_line_ = static_cast<uint32_t>(std::countr_zero(config.line));
  ways_ = config.ways();
  const auto sets = static_cast<uint32_t>(config.sets());
  const auto lines = static_cast<uint32_t>(config.lines());
  set_mask_ = sets - 1;
  tags_.assign(lines, kNoLine);
  dirty_.assign(lines, 0);
  filled_.assign(sets, 0);
  holes_.assign(sets, 0);
  policy_.configure(sets, ways_, config.seed);
  if (ways_ > kMaxScanWays) {
    const uint32_t log2_capacity = static_cast<uint32_t>(std::bit_width(lines - 1)) + 1;
    index_.assign(size_t{1} << log2_capacity, IndexEntry{});
    index_shift_ = 64 - log2_capacity;
  } else {
    index_.clear();
  }
  recent_[0] = recent_[1] = {};
  stats_ = {};
}

template <class Policy>
uint32_t BasicCache<Policy>::index_home(uint64_t line) const {
  // Line addresses are mostly consecutive; Fibonacci hashing (top bits of
  // the product) spreads them so that linear probes stay short.
  return static_cast<uint32_t>((line * 0x9E3779B97F4A7C15ull) >> index_shift_);
}

template <class Policy>
AccessResult BasicCache<Policy>::access_slow(uint64_t addr, AccessType type, uint32_t bytes) {
  assert(bytes >= 1);
  if (!config_.enabled) {
    ++stats_.fetches[static_cast<int>(type)];
    ++stats_.misses[static_cast<int>(type)];
    (type == AccessType::write ? stats_.bytes_written : stats_.bytes_read) += bytes;
    return {false, false, 1, bytes};
  }
  AccessResult result;
  const uint64_t first = addr >> log2_line_, last = (addr + bytes - 1) >> log2_line_;
  if (first == last) {
    access_line(first, type, bytes, result);
    return result;
  }
  // Dinero splits an access at each line boundary and handles the pieces
  // one after the other, each a demand fetch of the bytes it covers.
  uint64_t begin = addr;
  for (uint64_t line = first;; ++line) {
    const uint64_t end = std::min(addr + bytes, (line + 1) << log2_line_);
    access_line(line, type, static_cast<uint32_t>(end - begin), result);
    if (line == last) break;
    begin = end;
  }
  stats_.multiblock += last - first;
  return result;
}

template <class Policy>
void BasicCache<Policy>::access_line(uint64_t line, AccessType type, uint32_t bytes, AccessResult& result) {
  const bool write = type == AccessType::write;
  const uint32_t set = static_cast<uint32_t>(line) & set_mask_;
  ++stats_.fetches[static_cast<int>(type)];
  uint32_t slot = find(set, line);
  if (slot != kNoSlot) {
    policy_.touch(set, slot - set * ways_);
  } else {
    ++stats_.misses[static_cast<int>(type)];
    result.hit = false;
    const bool whole_line = bytes == config_.line;
    if (write && (config_.write_allocate == WriteAllocate::never ||
                  (config_.write_allocate == WriteAllocate::nofetch && !whole_line))) {
      write_to_memory(bytes, result);
      return;
    }
    slot = install(set, line, result);
    // A write that covers the whole line needs none of the old contents.
    if (!(write && whole_line)) {
      ++result.transfers;
      result.dram_bytes += config_.line;
      stats_.bytes_read += config_.line;
    }
  }
  if (write) {
    if (config_.write_back)
      dirty_[slot] = 1;
    else
      write_to_memory(bytes, result);
  }
  note_recent(line, slot);
}

template <class Policy>
uint32_t BasicCache<Policy>::install(uint32_t set, uint64_t line, AccessResult& result) {
  const uint32_t base = set * ways_;
  uint32_t way;
  if (filled_[set] < ways_) {
    way = filled_[set]++;
  } else if (holes_[set] != 0) {
    way = 0;
    while (tags_[base + way] != kNoLine) ++way;
    --holes_[set];
  } else {
    way = policy_.victim(set);
    const uint32_t victim = base + way;
    if (dirty_[victim]) {
      result.writeback = true;
      write_back_slot(victim, result);
    }
    if (!index_.empty()) index_erase(tags_[victim]);
    forget_recent(victim);
  }
  const uint32_t slot = base + way;
  tags_[slot] = line;
  dirty_[slot] = 0;
  if (!index_.empty()) index_insert(line, slot);
  policy_.fill(set, way);
  return slot;
}

template <class Policy>
void BasicCache<Policy>::write_to_memory(uint32_t bytes, AccessResult& result) {
  ++result.transfers;
  result.dram_bytes += bytes;
  stats_.bytes_written += bytes;
}

template <class Policy>
void BasicCache<Policy>::write_back_slot(uint32_t slot, AccessResult& result) {
  dirty_[slot] = 0;
  ++stats_.writebacks;
  write_to_memory(config_.line, result);
}

template <class Policy>
void BasicCache<Policy>::note_recent(uint64_t line, uint32_t slot) {
  if (recent_[0].line == line) return;
  recent_[1] = recent_[0];
  recent_[0] = {line, slot};
}

template <class Policy>
void BasicCache<Policy>::forget_recent(uint32_t slot) {
  // Shifting recent_[1] up keeps the invariant: with recent_[0]'s line gone
  // from its set, recent_[1] is the most recent valid line of its own set.
  if (recent_[1].line != kNoLine && recent_[1].slot == slot) recent_[1] = {};
  if (recent_[0].line != kNoLine && recent_[0].slot == slot) {
    recent_[0] = recent_[1];
    recent_[1] = {};
  }
}

template <class Policy>
uint32_t BasicCache<Policy>::hit_second_recent() {
  const uint32_t slot = recent_[1].slot;
  const uint32_t set = static_cast<uint32_t>(recent_[1].line) & set_mask_;
  if (set == (static_cast<uint32_t>(recent_[0].line) & set_mask_)) policy_.touch(set, slot - set * ways_);
  std::swap(recent_[0], recent_[1]);
  return slot;
}

template <class Policy>
uint32_t BasicCache<Policy>::find(uint32_t set, uint64_t line) const {
  if (index_.empty()) {
    const uint32_t base = set * ways_;
    for (uint32_t w = 0; w < filled_[set]; ++w)
      if (tags_[base + w] == line) return base + w;
    return kNoSlot;
  }
  const uint32_t mask = static_cast<uint32_t>(index_.size()) - 1;
  for (uint32_t i = index_home(line);; i = (i + 1) & mask) {
    if (index_[i].line == line) return index_[i].slot;
    if (index_[i].line == kNoLine) return kNoSlot;
  }
}

template <class Policy>
void BasicCache<Policy>::index_insert(uint64_t line, uint32_t slot) {
  const uint32_t mask = static_cast<uint32_t>(index_.size()) - 1;
  uint32_t i = index_home(line);
  while (index_[i].line != kNoLine) i = (i + 1) & mask;
  index_[i] = {line, slot};
}

template <class Policy>
void BasicCache<Policy>::index_erase(uint64_t line) {
  const uint32_t mask = static_cast<uint32_t>(index_.size()) - 1;
  uint32_t i = index_home(line);
  while (index_[i].line != line) i = (i + 1) & mask;
  // Backward-shift deletion: pull later entries of the probe run into the
  // hole unless that would move one before its home position.
  for (uint32_t j = (i + 1) & mask; index_[j].line != kNoLine; j = (j + 1) & mask) {
    const uint32_t home = index_home(index_[j].line);
    const bool home_in_hole_to_j = i <= j ? (home <= i || home > j) : (home <= i && home > j);
    if (home_in_hole_to_j) {
      index_[i] = index_[j];
      i = j;
    }
  }
  index_[i].line = kNoLine;
}

template <class Policy>
template <class Visit>
void BasicCache<Policy>::for_each_slot_in(uint64_t addr, uint64_t bytes, Visit visit) {
  if (bytes == 0) return;
  const uint64_t first = addr >> log2_line_, last = (addr + bytes - 1) >> log2_line_;
  if (last - first >= tags_.size()) {  // a range larger than the cache: look at every line once
    for (uint32_t slot = 0; slot < tags_.size(); ++slot)
      if (tags_[slot] != kNoLine && tags_[slot] >= first && tags_[slot] <= last) visit(slot);
    return;
  }
  for (uint64_t line = first;; ++line) {
    if (const uint32_t slot = find(static_cast<uint32_t>(line) & set_mask_, line); slot != kNoSlot) visit(slot);
    if (line == last) break;
  }
}

template <class Policy>
AccessResult BasicCache<Policy>::copy_back() {
  AccessResult result;
  for (uint32_t slot = 0; slot < dirty_.size(); ++slot)
    if (dirty_[slot]) write_back_slot(slot, result);
  result.writeback = result.transfers != 0;
  return result;
}

template <class Policy>
AccessResult BasicCache<Policy>::copy_back(uint64_t addr, uint64_t bytes) {
  AccessResult result;
  for_each_slot_in(addr, bytes, [&](uint32_t slot) {
    if (dirty_[slot]) write_back_slot(slot, result);
  });
  result.writeback = result.transfers != 0;
  return result;
}

template <class Policy>
void BasicCache<Policy>::invalidate() {
  tags_.assign(tags_.size(), kNoLine);
  dirty_.assign(dirty_.size(), 0);
  filled_.assign(filled_.size(), 0);
  holes_.assign(holes_.size(), 0);
  policy_.forget();
  if (!index_.empty()) index_.assign(index_.size(), IndexEntry{});
  recent_[0] = recent_[1] = {};
}

template <class Policy>
void BasicCache<Policy>::invalidate_slot(uint32_t slot) {
  if (!index_.empty()) index_erase(tags_[slot]);
  tags_[slot] = kNoLine;
  dirty_[slot] = 0;
  ++holes_[slot / ways_];
  forget_recent(slot);
}

template <class Policy>
void BasicCache<Policy>::invalidate(uint64_t addr, uint64_t bytes) {
  for_each_slot_in(addr, bytes, [&](uint32_t slot) { invalidate_slot(slot); });
}

template <class Policy>
AccessResult BasicCache<Policy>::flush() {
  const AccessResult result = copy_back();
  invalidate();
  return result;
}

template class BasicCache<LruPolicy>;
template class BasicCache<FifoPolicy>;
template class BasicCache<RandomPolicy>;

}  // namespace cachesim
