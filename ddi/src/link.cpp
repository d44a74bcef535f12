// The default handshake steps of ddi::Link, in register reads and writes:
// what the driver did itself before the steps became Link calls, access for
// access, so the in-process board sees the same bus traffic (and keeps the
// same device counters) as before. emdavid-board does the same steps on the
// board for WAIT_IDLE and SUBMIT_VB (host_emu/server/dispatcher.cpp).
#include <chrono>

#include "ddi/link.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"

namespace ddi {
namespace {

namespace bm = hw::board::map;
using namespace hw::emdavid;

// Longest sleep on the IRQ line between two polls: a link whose IRQ is not
// wired still finishes within a poll slice of the device.
constexpr uint32_t kPollSliceUs = 1000;

uint64_t now_us() {
  using namespace std::chrono;
  return static_cast<uint64_t>(duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count());
}

}  // namespace

Status wait_idle_by_polling(Link& link, const DeviceWait& wait, DeviceState* state) {
  const uint64_t start = now_us();
  *state = DeviceState{};
  for (;;) {
    if (const Status s = link.read32(bm::kEmdavidBase + STATUS::kOffset, &state->status); s != Status::ok) return s;
    if (const Status s = link.read32(bm::kEmdavidBase + INT_STATUS::kOffset, &state->int_status); s != Status::ok)
      return s;
    const bool error = STATUS::ERROR.get(state->status) || INT_STATUS::ERROR.get(state->int_status);
    if (!error && !STATUS::BUSY.get(state->status) && (state->int_status & wait.want_int) == wait.want_int) {
      state->outcome = DeviceState::Outcome::idle;
      const uint32_t ack = state->int_status & wait.ack_int;
      return ack ? link.write32(bm::kEmdavidBase + INT_STATUS::kOffset, ack) : Status::ok;
    }
    const uint64_t elapsed = now_us() - start;
    if (error || elapsed >= wait.timeout_us) {
      state->outcome = error ? DeviceState::Outcome::device_error : DeviceState::Outcome::timeout;
      return link.read32(bm::kEmdavidBase + ERROR_INFO::kOffset, &state->error_info);
    }
    const uint64_t left = wait.timeout_us - elapsed;
    bool asserted = false;
    if (const Status s = link.wait_irq(static_cast<uint32_t>(left < kPollSliceUs ? left : kPollSliceUs), &asserted);
        s != Status::ok)
      return s;
  }
}

Status submit_vb_by_registers(Link& link, uint32_t addr, const void* vb, uint32_t bytes, const DeviceWait* wait,
                              DeviceState* state) {
  *state = DeviceState{};
  // Upload into a slot the device is not reading, then wait for the VB in
  // flight: the copy overlaps with its rendering.
  if (const Status s = link.burst_write(addr, vb, bytes); s != Status::ok) return s;
  if (wait) {
    if (const Status s = link.wait_idle(*wait, state); s != Status::ok) return s;
    if (state->outcome != DeviceState::Outcome::idle) return Status::ok;
  }
  Status s = link.write32(bm::kEmdavidBase + VB_ADDR::kOffset, VB_ADDR::ADDR.put(addr));
  if (s == Status::ok) s = link.write32(bm::kEmdavidBase + VB_LEN::kOffset, VB_LEN::BYTES.put(bytes));
  return s == Status::ok ? link.write32(bm::kEmdavidBase + DOORBELL::kOffset, DOORBELL::KICK.put(1)) : s;
}

}  // namespace ddi
