// The bus as the driver sees it. A Link moves 32-bit register words and bursts
// of graphics memory between the driver and one board, and waits for the
// board's interrupt line. Implementations: links/ (in-process board, socket to
// a board process, USB). Addresses are board addresses (hw_regs/board.toml).
#pragma once

#include <cstdint>

#include "ddi/status.h"

namespace ddi {

class Link {
 public:
  virtual ~Link() = default;
  virtual Status read32(uint32_t addr, uint32_t* value) = 0;
  virtual Status write32(uint32_t addr, uint32_t value) = 0;
  virtual Status burst_write(uint32_t addr, const void* src, uint32_t bytes) = 0;
  virtual Status burst_read(uint32_t addr, void* dst, uint32_t bytes) = 0;
  // Returns ok with *asserted = true as soon as the IRQ line is high, or ok
  // with *asserted = false after timeout_us; an error only if the link failed.
  virtual Status wait_irq(uint32_t timeout_us, bool* asserted) = 0;
  // What went wrong on the last failing call, e.g. the faulting address.
  virtual const char* last_error() const = 0;
  virtual const char* name() const = 0;
};

}  // namespace ddi
