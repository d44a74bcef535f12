// Register storage of the emDavid window, decoded from the generated table
// hw::emdavid::kRegisters: one word per 4-byte slot, an index from offset to
// table row, and the bus-visible rules (defined bits, access kinds, self-clear
// bits) in one place. What a write *does* (doorbell, commands, resets) is the
// model's job; this class only stores and masks.
#pragma once

#include <array>
#include <cstdint>

#include "hw_regs/emdavid_regs.h"
#include "hw_regs/emdavid_regs_table.h"

namespace emdavid {

class RegFile {
 public:
  static constexpr uint32_t kSlots = hw::emdavid::kWindowBytes / 4;

  RegFile();
  void reset();

  // nullptr for offsets with no register (they read 0 and ignore writes).
  const hw::RegInfo* info(uint32_t offset) const;

  // Device-side access: the value as stored, no access rules.
  uint32_t get(uint32_t offset) const { return regs_[offset >> 2]; }
  void set(uint32_t offset, uint32_t value) { regs_[offset >> 2] = value; }

  // Bus-side store of an RW/WO write: keeps defined bits, drops self-clear
  // bits (they act, then read back 0). Returns the stored value.
  uint32_t store(const hw::RegInfo& r, uint32_t value);
  // W1C write: clears the written 1s.
  void clear_bits(const hw::RegInfo& r, uint32_t value);

 private:
  std::array<uint32_t, kSlots> regs_{};
  std::array<int16_t, kSlots> row_{};  // kRegisters index, -1 = no register
};

}  // namespace emdavid
