// Request dispatcher of emdavid-board: one decoded request -> one operation on
// the emulated board -> one encoded reply frame. Bus errors of the board
// become bus_error replies with the faulting address and kind, exactly as the
// in-process link reports them. Sequence numbers and retransmissions are the
// server's (wire::ReplyCache); the dispatcher only ever sees requests to execute.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "faults.h"
#include "host_emu/board.h"
#include "wire/frame.h"

namespace board_server {

class FlashService;

struct BoardIdentity {
  std::string serial = "EMU-0001";  // HELLO's serial (emdavid-boards lists it)
  std::string firmware;             // HELLO's firmware text
};

class Dispatcher {
 public:
  // wait_us(us) sleeps at most us microseconds and returns false when the
  // board is shutting down (WAIT_IRQ uses it). flash may be null (no flash:
  // FLASH_* answer an error saying so).
  Dispatcher(host_emu::Board& board, FlashService* flash, FaultPlan& faults, BoardIdentity identity,
             std::function<bool(uint32_t)> wait_us);

  // Executes request f and writes the reply frame to out (wire::kMaxFrameBytes);
  // returns its size. refuse_as_bus_error: the bus_error fault (not executed).
  uint32_t execute(const wire::Frame& f, bool refuse_as_bus_error, uint8_t* out);

  static uint32_t error_reply(const wire::Frame& request, wire::ErrorCode code, uint32_t addr, uint32_t detail,
                              const char* text, uint8_t* out);
  static uint32_t error_reply_to(uint8_t type, uint32_t seq, wire::ErrorCode code, uint32_t addr, uint32_t detail,
                                 const char* text, uint8_t* out);

  // Called once the reply of the executed request has been sent (or
  // dropped): rings the doorbell a SUBMIT_VB left pending.
  void after_reply();

  uint64_t doorbells() const { return doorbells_; }

 private:
  struct DeviceWait {
    wire::WaitOutcome outcome = wire::WaitOutcome::idle;
    uint32_t status = 0, int_status = 0, error_info = 0, waited_us = 0;
  };
  host_emu::BusResult wait_device(uint32_t want_int, uint32_t ack_int, uint32_t timeout_us, DeviceWait* w);
  // Applies pairs in order; on a bus error writes the error reply (op[i] of n) to out, its size to *n.
  host_emu::BusResult apply_writes(const wire::Frame& f, const char* op, const wire::Array<wire::WritePair>& pairs,
                                   uint8_t* out, uint32_t* n);
  static uint32_t bad_timeout(const wire::Frame& f, uint32_t timeout_us, uint32_t offset, uint8_t* out);
  uint32_t bus_error(const wire::Frame& f, host_emu::BusResult r, const char* op, uint8_t* out);
  host_emu::BusResult write_register(uint32_t addr, uint32_t value);
  uint32_t hello(const wire::Frame& f, uint8_t* out);

  host_emu::Board& board_;
  FlashService* flash_;
  FaultPlan& faults_;
  BoardIdentity identity_;
  std::function<bool(uint32_t)> wait_us_;
  uint64_t doorbells_ = 0;
  bool doorbell_pending_ = false;
  uint8_t read_buffer_[wire::kMaxPayload];  // BURST_READ's data, before it is encoded into the reply
};

// The wire type byte of a lower-case request name ("burst_write"), or -1:
// the fault spec's op= names, taken from the protocol description.
int wire_type_from_name(const std::string& name);

}  // namespace board_server
