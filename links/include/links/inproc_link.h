// The in-process link: the driver talks to an emulated board living in the
// same process. Bus errors of the board become Status::bus_error with the
// faulting address and kind in last_error(); wait_irq really waits.
#pragma once

#include "ddi/link.h"
#include "host_emu/board.h"

namespace links {

class InprocLink final : public ddi::Link {
 public:
  // params must pass host_emu::check() (open_link validates before building).
  explicit InprocLink(const host_emu::BoardParams& params = {});

  ddi::Status read32(uint32_t addr, uint32_t* value) override;
  ddi::Status write32(uint32_t addr, uint32_t value) override;
  ddi::Status burst_write(uint32_t addr, const void* src, uint32_t bytes) override;
  ddi::Status burst_read(uint32_t addr, void* dst, uint32_t bytes) override;
  ddi::Status wait_irq(uint32_t timeout_us, bool* asserted) override;
  const char* last_error() const override { return error_; }
  const char* name() const override { return "inproc"; }

  host_emu::Board& board() { return board_; }

 private:
  ddi::Status check(host_emu::BusResult r, const char* op, uint32_t bytes);

  host_emu::Board board_;
  char error_[160] = {};
};

}  // namespace links
