// What a device on the board bus looks like from the bus: a register window
// and an interrupt line. Devices see graphics memory directly (they are bus
// masters); the bus only routes register accesses here.
#pragma once

#include <cstdint>

namespace hw {

class MmioDevice {
 public:
  virtual ~MmioDevice() = default;
  // offset is relative to the window base, 4-byte aligned, inside the window.
  virtual uint32_t read32(uint32_t offset) = 0;
  virtual void write32(uint32_t offset, uint32_t value) = 0;
  virtual bool irq() const = 0;
  virtual void reset() = 0;
};

}  // namespace hw
