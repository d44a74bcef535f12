// The bus as the driver sees it. A Link moves 32-bit register words and bursts
// of graphics memory between the driver and one board, and waits for the
// board's interrupt line. Implementations: links/ (in-process board, socket to
// a board process, USB). Addresses are board addresses (hw_regs/board.toml).
#pragma once

#include <cstdint>

#include "ddi/status.h"

namespace ddi {

// One wait on the emDavid device (DESIGN.md handshake): until STATUS.BUSY
// is clear and every want_int bit of INT_STATUS is set, or an error bit is
// set, or timeout_us passes. On idle the INT_STATUS bits seen that are in
// ack_int are written back (W1C).
struct DeviceWait {
  uint32_t want_int = 0;
  uint32_t ack_int = 0;
  uint32_t timeout_us = 0;
};

// What the wait found: the registers as last read (ERROR_INFO on error and
// timeout only), for the driver's messages and ErrorContext.
struct DeviceState {
  enum class Outcome : uint8_t { idle, device_error, timeout };
  Outcome outcome = Outcome::idle;
  uint32_t status = 0, int_status = 0, error_info = 0;
};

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

  // The handshake steps, one call each. The defaults do them with the calls
  // above (wait_idle_by_polling, submit_vb_by_registers below), so a link to
  // a board in the same address space needs nothing more; a remote link
  // overrides them to do each step on the board in one request
  // (links/remote_link.h). A Status other than ok is the link's failure; the
  // device's answer is in *state.
  //
  // wait_idle: the writes posted so far reach the board first, then the wait.
  virtual Status wait_idle(const DeviceWait& wait, DeviceState* state);
  // submit_vb: writes the VB (bytes, a multiple of 4) to graphics memory at
  // addr; when wait is not null, waits as wait_idle does; then, only if the
  // device is idle, writes VB_ADDR, VB_LEN and rings DOORBELL. ok with
  // state->outcome idle means the doorbell was rung.
  virtual Status submit_vb(uint32_t addr, const void* vb, uint32_t bytes, const DeviceWait* wait, DeviceState* state);

  // Reads n registers in the order given (one request on a remote link).
  virtual Status read_multi(const uint32_t* addrs, uint32_t n, uint32_t* values) {
    for (uint32_t i = 0; i < n; ++i) {
      if (const Status s = read32(addrs[i], &values[i]); s != Status::ok) return s;
    }
    return Status::ok;
  }

  // What went wrong on the last failing call, e.g. the faulting address.
  virtual const char* last_error() const = 0;
  virtual const char* name() const = 0;
};

// The handshake steps in register reads and writes over any link (polling
// STATUS/INT_STATUS with sleeps on the IRQ between polls; ddi/src/link.cpp).
Status wait_idle_by_polling(Link& link, const DeviceWait& wait, DeviceState* state);
Status submit_vb_by_registers(Link& link, uint32_t addr, const void* vb, uint32_t bytes, const DeviceWait* wait,
                              DeviceState* state);

// Inline, so that Link keeps no key function: ddi builds without RTTI, its
// users may not.
inline Status Link::wait_idle(const DeviceWait& wait, DeviceState* state) {
  return wait_idle_by_polling(*this, wait, state);
}
inline Status Link::submit_vb(uint32_t addr, const void* vb, uint32_t bytes, const DeviceWait* wait,
                              DeviceState* state) {
  return submit_vb_by_registers(*this, addr, vb, bytes, wait, state);
}

}  // namespace ddi
