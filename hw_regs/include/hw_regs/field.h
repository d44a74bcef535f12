// Typed register fields. The generated headers describe every register word
// as Field<T>{lsb, width}; the driver and the models build and pick apart words
// only through these, with masks and shifts rather than compiler bit-fields so
// that ARM and x86 builds lay words out identically.
#pragma once

#include <cassert>
#include <cstdint>

namespace hw {

enum class Access : uint8_t { RO, RW, WO, W1C };

template <typename T>
struct Field {
  uint8_t lsb;
  uint8_t width;

  constexpr uint32_t low_mask() const { return width >= 32 ? 0xFFFFFFFFu : ((1u << width) - 1u); }
  constexpr uint32_t mask() const { return low_mask() << lsb; }
  constexpr bool fits(uint32_t v) const { return (v & ~low_mask()) == 0; }
  constexpr T get(uint32_t word) const { return static_cast<T>((word >> lsb) & low_mask()); }
  // Debug builds trap a value that does not fit: a silently truncated field
  // would program the device with something the caller never asked for.
  constexpr uint32_t put(T v) const {
    assert(fits(static_cast<uint32_t>(v)) && "value does not fit its register field");
    return (static_cast<uint32_t>(v) & low_mask()) << lsb;
  }
  constexpr uint32_t set(uint32_t word, T v) const { return (word & ~mask()) | put(v); }
};

// One row of a generated decode table (hw_regs/<dev>_regs_table.h).
struct RegInfo {
  const char* name;
  uint32_t offset;
  Access access;
  uint32_t reset;
  uint32_t defined_bits;     // union of the field masks; other bits read 0
  uint32_t self_clear_bits;  // command bits that read back 0 after the write acts
  bool vb_writable;          // a STATE packet may write it
};

}  // namespace hw
