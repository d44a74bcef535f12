// First-fit heap over a fixed block table; see texture_heap.h.
#include "ddi/texture_heap.h"

namespace ddi {

bool TextureHeap::init(uint32_t base, uint32_t end, uint32_t max_blocks) {
  if (base % kAlign || end % kAlign || end <= base || max_blocks == 0 || max_blocks > kMaxBlocks)
    return false;
  base_ = base;
  end_ = end;
  capacity_ = max_blocks;
  count_ = 1;
  blocks_[0] = {base, end - base, false};
  return true;
}

TextureHeap::Result TextureHeap::alloc(uint32_t bytes, uint32_t* addr) {
  if (bytes == 0 || bytes > 0xFFFFFFFFu - (kAlign - 1)) return Result::no_space;
  const uint32_t need = (bytes + kAlign - 1) & ~(kAlign - 1);
  for (uint32_t i = 0; i < count_; ++i) {
    Block& b = blocks_[i];
    if (b.used || b.bytes < need) continue;
    if (b.bytes > need) {
      // The remainder stays a free block right after this one.
      if (count_ == capacity_) return Result::no_record;
      for (uint32_t j = count_; j > i + 1; --j) blocks_[j] = blocks_[j - 1];
      blocks_[i + 1] = {b.addr + need, b.bytes - need, false};
      ++count_;
      b.bytes = need;
    }
    b.used = true;
    *addr = b.addr;
    return Result::ok;
  }
  return Result::no_space;
}

void TextureHeap::remove(uint32_t i) {
  for (uint32_t j = i; j + 1 < count_; ++j) blocks_[j] = blocks_[j + 1];
  --count_;
}

bool TextureHeap::free(uint32_t addr) {
  for (uint32_t i = 0; i < count_; ++i) {
    if (blocks_[i].addr != addr) continue;
    if (!blocks_[i].used) return false;
    blocks_[i].used = false;
    if (i + 1 < count_ && !blocks_[i + 1].used) {
      blocks_[i].bytes += blocks_[i + 1].bytes;
      remove(i + 1);
    }
    if (i > 0 && !blocks_[i - 1].used) {
      blocks_[i - 1].bytes += blocks_[i].bytes;
      remove(i);
    }
    return true;
  }
  return false;
}

bool TextureHeap::contains(uint32_t addr, uint32_t bytes) const {
  for (uint32_t i = 0; i < count_; ++i) {
    const Block& b = blocks_[i];
    if (addr < b.addr || addr - b.addr >= b.bytes) continue;
    return b.used && bytes <= b.bytes - (addr - b.addr);
  }
  return false;
}

uint32_t TextureHeap::free_bytes() const {
  uint32_t sum = 0;
  for (uint32_t i = 0; i < count_; ++i)
    if (!blocks_[i].used) sum += blocks_[i].bytes;
  return sum;
}

uint32_t TextureHeap::largest_free() const {
  uint32_t best = 0;
  for (uint32_t i = 0; i < count_; ++i)
    if (!blocks_[i].used && blocks_[i].bytes > best) best = blocks_[i].bytes;
  return best;
}

}  // namespace ddi
