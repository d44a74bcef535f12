// The graphics-memory heap the driver carves colour, depth and texture
// storage from. A fixed table of blocks sorted by address covers the heap
// without gaps; allocation is first fit, freeing merges a block with free
// neighbours so the table never holds two adjacent free blocks. Every block
// starts on a 16-byte boundary (what TEX_BASE and the mip layout require).
#pragma once

#include <cstdint>

namespace ddi {

class TextureHeap {
 public:
  static constexpr uint32_t kMaxBlocks = 1024;
  static constexpr uint32_t kAlign = 16;

  enum class Result : uint8_t { ok, no_space, no_record };

  // Covers [base, end); both must be 16-byte aligned. max_blocks (1..kMaxBlocks)
  // is how many blocks, used or free, the table may hold.
  bool init(uint32_t base, uint32_t end, uint32_t max_blocks);
  Result alloc(uint32_t bytes, uint32_t* addr);
  // False when addr is not the start of a used block.
  bool free(uint32_t addr);
  // True when [addr, addr + bytes) lies inside one used block.
  bool contains(uint32_t addr, uint32_t bytes) const;

  uint32_t free_bytes() const;
  uint32_t largest_free() const;
  uint32_t block_count() const { return count_; }
  uint32_t max_blocks() const { return capacity_; }
  uint32_t base() const { return base_; }
  uint32_t end() const { return end_; }

 private:
  struct Block {
    uint32_t addr, bytes;
    bool used;
  };
  void remove(uint32_t i);

  Block blocks_[kMaxBlocks] = {};
  uint32_t count_ = 0;
  uint32_t capacity_ = 0;
  uint32_t base_ = 0, end_ = 0;
};

}  // namespace ddi
