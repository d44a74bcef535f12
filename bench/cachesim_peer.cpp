// The straightforward peer (cachesim_peer.h).
#include "cachesim_peer.h"

#include <algorithm>
#include <stdexcept>

namespace cachesim_peer {

using cachesim::AccessType;
using cachesim::WriteAllocate;

PeerCache::PeerCache(const cachesim::Config& config) : config_(config) {
  if (const std::string why = config.check(); !why.empty()) throw std::invalid_argument(why);
  if (config.replacement == cachesim::Replacement::random) throw std::invalid_argument("the peer has no random replacement");
  sets_.resize(config.sets());
}

void PeerCache::access(uint64_t addr, AccessType type, uint32_t bytes) {
  // Split at every block boundary; each piece is a demand fetch of its own.
  uint64_t at = addr;
  const uint64_t end = addr + bytes;
  while (at < end) {
    const uint64_t line = at / config_.line;
    const uint64_t piece_end = std::min(end, (line + 1) * config_.line);
    if (at != addr) ++stats_.multiblock;
    access_piece(line, type, static_cast<uint32_t>(piece_end - at));
    at = piece_end;
  }
}

void PeerCache::access_piece(uint64_t line, AccessType type, uint32_t bytes) {
  std::vector<Block>& stack = sets_[line % sets_.size()];
  const bool write = type == AccessType::write;
  const bool whole = bytes == config_.line;
  ++stats_.fetches[static_cast<int>(type)];
  size_t i = 0;
  while (i < stack.size() && stack[i].line != line) ++i;
  if (i < stack.size()) {
    if (config_.replacement == cachesim::Replacement::lru) {
      std::rotate(stack.begin(), stack.begin() + static_cast<ptrdiff_t>(i), stack.begin() + static_cast<ptrdiff_t>(i) + 1);
      i = 0;
    }
  } else {
    ++stats_.misses[static_cast<int>(type)];
    const bool allocate = !write || config_.write_allocate == WriteAllocate::always ||
                          (config_.write_allocate == WriteAllocate::nofetch && whole);
    if (!allocate) {
      stats_.bytes_written += bytes;
      return;
    }
    if (!(write && whole)) stats_.bytes_read += config_.line;
    if (stack.size() == config_.ways()) {
      if (stack.back().dirty) {
        stats_.bytes_written += config_.line;
        ++stats_.writebacks;
      }
      stack.pop_back();
    }
    stack.insert(stack.begin(), Block{line, false});
    i = 0;
  }
  if (write) {
    if (config_.write_back)
      stack[i].dirty = true;
    else
      stats_.bytes_written += bytes;
  }
}

void PeerCache::copy_back_all() {
  for (std::vector<Block>& stack : sets_)
    for (Block& b : stack)
      if (b.dirty) {
        b.dirty = false;
        stats_.bytes_written += config_.line;
        ++stats_.writebacks;
      }
}

}  // namespace cachesim_peer
