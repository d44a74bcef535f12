// Tag-only cache: geometry decoding and the miss path (see cache.h for the
// strategy). Only the "same line as last time" hit is inline in the header.
#include "cache.h"

#include <cassert>
#include <stdexcept>
#include <utility>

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

void LruPolicy::reset(uint32_t sets, uint32_t ways) {
  ways_ = ways;
  head_.assign(sets, 0);
  tail_.assign(sets, ways - 1);
  prev_.resize(size_t{sets} * ways);
  next_.resize(size_t{sets} * ways);
  for (uint32_t s = 0; s < sets; ++s) {
    for (uint32_t w = 0; w < ways; ++w) {
      prev_[size_t{s} * ways + w] = w == 0 ? kNoWay : w - 1;
      next_[size_t{s} * ways + w] = w + 1 == ways ? kNoWay : w + 1;
    }
  }
}

void LruPolicy::move_to_front(uint32_t set, uint32_t way) {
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

template <class Policy>
BasicCache<Policy>::BasicCache(const CacheGeometry& geometry) {
  configure(geometry);
}

template <class Policy>
void BasicCache<Policy>::configure(const CacheGeometry& geometry) {
  if (const std::string why = geometry.check(); !why.empty()) throw std::invalid_argument(why);
  geom_ = geometry;
  ways_ = geom_.ways();
  set_mask_ = geom_.sets() - 1;
  tags_.assign(geom_.lines(), kNoLine);
  dirty_.assign(geom_.lines(), 0);
  filled_.assign(geom_.sets(), 0);
  policy_.reset(geom_.sets(), ways_);
  if (ways_ > kMaxScanWays) {
    index_keys_.assign(size_t{geom_.lines()} * 2, kNoLine);
    index_shift_ = 32 - (geom_.log2_lines() + 1);
    index_slots_.assign(index_keys_.size(), 0);
  } else {
    index_keys_.clear();
    index_slots_.clear();
  }
  recent_[0] = recent_[1] = {};
  stats_ = {};
}

template <class Policy>
uint32_t BasicCache<Policy>::index_home(uint32_t line) const {
  // Line addresses are mostly consecutive; Fibonacci hashing (top bits of
  // the product) spreads them so that linear probes stay short.
  return (line * 0x9E3779B1u) >> index_shift_;
}

template <class Policy>
AccessResult BasicCache<Policy>::access_slow(uint32_t addr, bool write, uint32_t bytes) {
  assert(bytes >= 1 && bytes <= geom_.line_bytes());
  AccessResult result;
  if (!geom_.enabled) {
    ++stats_.misses;
    (write ? stats_.write_bytes : stats_.read_bytes) += bytes;
    return {false, false, 1, bytes};
  }
  const uint32_t first = addr >> geom_.log2_line, last = (addr + bytes - 1) >> geom_.log2_line;
  access_line(first, write, result);
  if (last != first) access_line(last, write, result);
  return result;
}

template <class Policy>
void BasicCache<Policy>::access_line(uint32_t line, bool write, AccessResult& result) {
  const uint32_t set = line & set_mask_;
  uint32_t slot = find(set, line);
  if (slot != kNoLine) {
    ++stats_.hits;
    policy_.touch(set, slot - set * ways_);
  } else {
    ++stats_.misses;
    result.hit = false;
    uint32_t way;
    if (filled_[set] < ways_) {
      way = filled_[set]++;
      slot = set * ways_ + way;
    } else {
      way = policy_.victim(set);
      slot = set * ways_ + way;
      if (dirty_[slot]) {
        result.writeback = true;
        ++result.transfers;
        result.dram_bytes += geom_.line_bytes();
        ++stats_.writebacks;
        stats_.write_bytes += geom_.line_bytes();
      }
      if (!index_keys_.empty()) index_erase(tags_[slot]);
      // The victim is never the most recent line of another set, but it may
      // be one of the remembered lines of this set.
      for (Recent& r : recent_)
        if (r.slot == slot) r = {};
    }
    tags_[slot] = line;
    dirty_[slot] = 0;
    if (!index_keys_.empty()) index_insert(line, slot);
    policy_.fill(set, way);
    ++result.transfers;
    result.dram_bytes += geom_.line_bytes();
    stats_.read_bytes += geom_.line_bytes();
  }
  if (write) dirty_[slot] = 1;
  note_recent(line, slot);
}

template <class Policy>
void BasicCache<Policy>::note_recent(uint32_t line, uint32_t slot) {
  if (recent_[0].line == line) return;
  recent_[1] = recent_[0];
  recent_[0] = {line, slot};
}

template <class Policy>
void BasicCache<Policy>::hit_second_recent(bool write) {
  ++stats_.hits;
  const uint32_t slot = recent_[1].slot, set = slot / ways_;
  if (set == recent_[0].slot / ways_) policy_.touch(set, slot - set * ways_);
  if (write) dirty_[slot] = 1;
  std::swap(recent_[0], recent_[1]);
}

template <class Policy>
uint32_t BasicCache<Policy>::find(uint32_t set, uint32_t line) const {
  if (index_keys_.empty()) {
    const uint32_t base = set * ways_;
    for (uint32_t w = 0; w < filled_[set]; ++w)
      if (tags_[base + w] == line) return base + w;
    return kNoLine;
  }
  const uint32_t mask = static_cast<uint32_t>(index_keys_.size()) - 1;
  for (uint32_t i = index_home(line);; i = (i + 1) & mask) {
    if (index_keys_[i] == line) return index_slots_[i];
    if (index_keys_[i] == kNoLine) return kNoLine;
  }
}

template <class Policy>
void BasicCache<Policy>::index_insert(uint32_t line, uint32_t slot) {
  const uint32_t mask = static_cast<uint32_t>(index_keys_.size()) - 1;
  uint32_t i = index_home(line);
  while (index_keys_[i] != kNoLine) i = (i + 1) & mask;
  index_keys_[i] = line;
  index_slots_[i] = slot;
}

template <class Policy>
void BasicCache<Policy>::index_erase(uint32_t line) {
  const uint32_t mask = static_cast<uint32_t>(index_keys_.size()) - 1;
  uint32_t i = index_home(line);
  while (index_keys_[i] != line) i = (i + 1) & mask;
  // Backward-shift deletion: pull later entries of the probe run into the
  // hole unless that would move one before its home position.
  for (uint32_t j = (i + 1) & mask; index_keys_[j] != kNoLine; j = (j + 1) & mask) {
    const uint32_t home = index_home(index_keys_[j]);
    const bool home_in_hole_to_j = i <= j ? (home <= i || home > j) : (home <= i && home > j);
    if (home_in_hole_to_j) {
      index_keys_[i] = index_keys_[j];
      index_slots_[i] = index_slots_[j];
      i = j;
    }
  }
  index_keys_[i] = kNoLine;
}

template <class Policy>
AccessResult BasicCache<Policy>::flush() {
  AccessResult result;
  for (uint32_t slot = 0; slot < tags_.size(); ++slot) {
    if (!dirty_[slot]) continue;
    ++result.transfers;
    result.dram_bytes += geom_.line_bytes();
    ++stats_.writebacks;
    stats_.write_bytes += geom_.line_bytes();
  }
  result.writeback = result.transfers != 0;
  tags_.assign(tags_.size(), kNoLine);
  dirty_.assign(dirty_.size(), 0);
  filled_.assign(filled_.size(), 0);
  policy_.reset(geom_.sets(), ways_);
  if (!index_keys_.empty()) index_keys_.assign(index_keys_.size(), kNoLine);
  recent_[0] = recent_[1] = {};
  return result;
}

template class BasicCache<LruPolicy>;

}  // namespace emdavid
