// One client connection's protocol state, independent of the transport:
// received bytes -> frames (wire::FrameReader) -> fault plan -> sequence and
// retransmission rules (wire::ReplyCache) -> Dispatcher -> reply bytes handed
// to a Port. The socket server and the USB board double (tests/usb) both
// drive it, so every transport gets the same cache, faults and log.
#pragma once

#include <cstdint>

#include "dispatcher.h"
#include "faults.h"
#include "wire/frame.h"

namespace board_server {

// Traffic and outcome counters, summed over the sessions of one board.
struct SessionStats {
  uint64_t requests = 0, executed = 0, replayed = 0, refused = 0, faults = 0, skipped_bytes = 0;
  uint64_t bytes_in = 0, bytes_out = 0;
  uint64_t by_type[256] = {};  // requests per wire type byte
};

// Where a session's replies go. send: all n bytes or false (the connection is
// lost); pause_us: sleeps (fault delays, WAIT_IRQ), false when the board is
// shutting down.
class Port {
 public:
  virtual ~Port() = default;
  virtual bool send(const uint8_t* bytes, uint32_t n) = 0;
  virtual bool pause_us(uint32_t us) = 0;
};

class Session {
 public:
  // id names the client in the log; verbose logs every request.
  Session(Dispatcher& dispatcher, FaultPlan& faults, SessionStats& stats, uint64_t id, bool verbose);

  // Received bytes go to space(&room) (up to room of them), then commit(n)
  // serves every complete request they finish. false: close the connection
  // (the port failed or a disconnect fault fired).
  uint8_t* space(uint32_t* room) { return reader_.space(room); }
  bool commit(uint32_t n, Port& port);

  uint64_t id() const { return id_; }
  uint64_t requests() const { return requests_; }
  uint8_t last_type() const { return last_type_; }
  uint32_t last_seq() const { return last_seq_; }

 private:
  bool serve(const wire::Frame& f, Port& port);
  bool send(Port& port, const uint8_t* bytes, uint32_t n);
  // Sends reply out (n bytes) as the request's faults say; false: close the connection.
  bool deliver(Port& port, const RequestFaults& fault, const uint8_t* out, uint32_t n);

  Dispatcher& dispatcher_;
  FaultPlan& faults_;
  SessionStats& stats_;
  uint64_t id_;
  bool verbose_;
  uint64_t requests_ = 0;
  uint8_t last_type_ = 0;
  uint32_t last_seq_ = 0;
  wire::FrameReader reader_;
  wire::ReplyCache cache_;
  uint8_t reply_[wire::kMaxFrameBytes];
  uint8_t damaged_[wire::kMaxFrameBytes];  // the corrupt fault's copy: the cached reply stays good
};

}  // namespace board_server
