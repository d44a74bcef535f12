// RasterState -> the vb-writable register words of emdavid.toml. The driver
// keeps the packed words of the current state and compares them one by one
// with its shadow of the device, so this file is the only place that knows
// which RasterState member lands in which field.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ddi/device.h"

namespace ddi::detail {

inline constexpr uint32_t kGlobalStateWords = 13;
inline constexpr uint32_t kUnitStateWords = 7;
inline constexpr uint32_t kStateWords = kGlobalStateWords + kUnitStateWords * kTexUnits;

// Register byte offset of packed word i, in register order.
uint32_t state_offset(uint32_t i);
// Reset value the device holds for word i after SOFT_RESET.
uint32_t state_reset(uint32_t i);

// Validates every member against its field (names the member and value in
// why) and packs; false leaves words unspecified.
bool pack_state(const RasterState& s, uint32_t words[kStateWords], char* why, size_t why_bytes);

}  // namespace ddi::detail
