// In-process link: forwards to host_emu::Board and turns its BusResult into
// ddi::Status plus a message naming the address, the access kind and size.
#include "links/inproc_link.h"

#include <chrono>
#include <cstdio>
#include <thread>

namespace links {

InprocLink::InprocLink(const host_emu::BoardParams& params) : board_(params) {}

ddi::Status InprocLink::check(host_emu::BusResult r, const char* op, uint32_t bytes) {
  if (r.ok()) return ddi::Status::ok;
  if (bytes)
    std::snprintf(error_, sizeof error_, "bus error: %s 0x%08X (%s of %u bytes)", host_emu::to_string(r.error),
                  r.addr, op, bytes);
  else
    std::snprintf(error_, sizeof error_, "bus error: %s 0x%08X (%s)", host_emu::to_string(r.error), r.addr, op);
  return ddi::Status::bus_error;
}

ddi::Status InprocLink::read32(uint32_t addr, uint32_t* value) {
  return check(board_.read32(addr, value), "read32", 0);
}

ddi::Status InprocLink::write32(uint32_t addr, uint32_t value) {
  return check(board_.write32(addr, value), "write32", 0);
}

ddi::Status InprocLink::burst_write(uint32_t addr, const void* src, uint32_t bytes) {
  return check(board_.burst_write(addr, src, bytes), "burst_write", bytes);
}

ddi::Status InprocLink::burst_read(uint32_t addr, void* dst, uint32_t bytes) {
  return check(board_.burst_read(addr, dst, bytes), "burst_read", bytes);
}

ddi::Status InprocLink::wait_irq(uint32_t timeout_us, bool* asserted) {
  // The in-process model finishes work inside the register write that starts
  // it, so the line only changes from this thread; still sleep in short
  // steps so the wait costs what a real link's would and stays bounded.
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::microseconds(timeout_us);
  for (;;) {
    if (board_.irq()) {
      *asserted = true;
      return ddi::Status::ok;
    }
    const auto now = Clock::now();
    if (now >= deadline) break;
    const auto step = std::chrono::microseconds(200);
    std::this_thread::sleep_for(deadline - now < step ? deadline - now : step);
  }
  *asserted = false;
  return ddi::Status::ok;
}

}  // namespace links
