// ddi::Link to a board over any Transport, speaking the wire protocol
// (docs/WIRE.md): one request at a time with sequence numbers, every reply's
// CRC, type and sequence number checked, a timeout per try and a bounded
// number of retransmissions (safe for every request: the board answers a
// retransmitted sequence number from its reply cache, never executing twice).
// Register writes are posted: collected into one WRITE_BATCH, sent before any
// read, burst, VB submit, reset or flash operation, when the batch is full,
// and by flush(), or carried by the next WAIT_IDLE; a failure of a posted
// write is reported by the call that sends it, naming the write. Also the host side of board information and flash
// (emdavid-flash, emdavid-boards). Firmware style: the buffers are members,
// allocated once with the link.
#pragma once

#include <cstdint>

#include "ddi/link.h"
#include "links/transport.h"
#include "wire/frame.h"
#include "wire/packets.h"

namespace links {

// Options every remote back end takes (socket:, usb:), parsed by one function.
struct RemoteOptions {
  uint32_t timeout_ms = 500;  // wait for one reply, ms (WAIT_IRQ adds its own timeout)
  uint32_t retries = 2;       // retransmissions after the first try (3 tries in all)
};

enum class OptionResult : uint8_t { handled, not_mine, bad };
// name=value of a remote spec: handled (stored in *o), not_mine (a transport
// option such as vid=), or bad (value out of range; the reason in err).
OptionResult parse_remote_option(const char* name, const char* value, RemoteOptions* o, char* err,
                                 uint32_t err_bytes);
// "timeout_ms=N (1..60000, default 500), retries=N (0..20, default 2)" for help texts.
const char* remote_options_help();

// The board's answer to HELLO (version, BOARD_ID, gmem, max payload, flash size, serial, firmware).
using BoardInfo = wire::HelloReply;

struct FlashInfo {
  uint32_t flash_bytes = 0;
  uint32_t sector_bytes = 0;
  uint32_t write_granule = 0;
  uint32_t slot_count = 0;
  wire::SlotInfo slots[wire::FlashInfoReply::kMaxSlots];
};

// What the board said when a request failed with an error reply (for flash
// tools that act on the sub-code); board_error false when the failure was
// the link's (timeout, disconnect, malformed replies).
struct RemoteError {
  bool board_error = false;
  wire::ErrorCode code = wire::ErrorCode::internal;
  uint32_t addr = 0;
  uint32_t detail = 0;
};

// Traffic counters (the board-link benchmark reports bytes per frame).
struct LinkCounters {
  uint64_t requests = 0;        // requests completed
  uint64_t retransmits = 0;     // requests sent again
  uint64_t bytes_sent = 0;      // frame bytes written to the transport
  uint64_t bytes_received = 0;  // bytes read from the transport
  uint64_t bytes_skipped = 0;   // received bytes dropped as malformed
  uint64_t stale_replies = 0;   // valid replies to an older sequence number (late, duplicated)
  uint64_t posted_writes = 0;   // register writes sent in WRITE_BATCH
  uint64_t batches = 0;         // WRITE_BATCH requests
};

class RemoteLink final : public ddi::Link {
 public:
  // Takes ownership of transport. Call open() before anything else.
  RemoteLink(Transport* transport, const RemoteOptions& options);
  ~RemoteLink() override;
  RemoteLink(const RemoteLink&) = delete;
  RemoteLink& operator=(const RemoteLink&) = delete;

  // HELLO: negotiates the version, reads the board information. A board
  // serving another client answers busy: link_down, last_error() says "busy".
  ddi::Status open();
  const BoardInfo& board_info() const { return info_; }

  ddi::Status read32(uint32_t addr, uint32_t* value) override;
  ddi::Status write32(uint32_t addr, uint32_t value) override;
  ddi::Status burst_write(uint32_t addr, const void* src, uint32_t bytes) override;
  ddi::Status burst_read(uint32_t addr, void* dst, uint32_t bytes) override;
  ddi::Status wait_irq(uint32_t timeout_us, bool* asserted) override;
  // The handshake steps on the board, one request each: WAIT_IDLE (carrying
  // the posted writes, e.g. a COMMAND) and SUBMIT_VB (VB upload, wait for the
  // VB in flight, doorbell). A wait longer than the board takes (10 s) uses
  // ddi::Link's polling instead.
  ddi::Status wait_idle(const ddi::DeviceWait& wait, ddi::DeviceState* state) override;
  // READ_MULTI, up to 256 registers a request.
  ddi::Status read_multi(const uint32_t* addrs, uint32_t n, uint32_t* values) override;
  ddi::Status submit_vb(uint32_t addr, const void* vb, uint32_t bytes, const ddi::DeviceWait* wait,
                        ddi::DeviceState* state) override;
  const char* last_error() const override { return error_; }
  const char* name() const override { return transport_->name(); }

  // Sends the posted writes now.
  ddi::Status flush();
  ddi::Status reset();

  // Flash (docs/WIRE.md FLASH_*). Writes and reads are split into chunks
  // the board takes; erase offset/bytes must be on sector boundaries.
  ddi::Status flash_info(FlashInfo* out);
  ddi::Status flash_erase(uint32_t offset, uint32_t bytes);
  ddi::Status flash_write(uint32_t offset, const void* src, uint32_t bytes);
  ddi::Status flash_read(uint32_t offset, void* dst, uint32_t bytes);
  ddi::Status flash_activate(uint32_t slot, uint32_t image_bytes, uint32_t image_crc, uint32_t* generation);

  const RemoteError& last_remote_error() const { return remote_error_; }
  const LinkCounters& counters() const { return counters_; }
  // The largest data chunk of one BURST_WRITE / FLASH_WRITE to this board.
  uint32_t max_write_chunk() const;

 private:
  struct Reply;
  ddi::Status transact(uint32_t request_bytes, uint32_t extra_wait_ms, const char* op, uint32_t addr, Reply* reply);
  ddi::Status fail(ddi::Status s, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
  ddi::Status board_failed(const wire::Frame& f, const char* op, uint32_t addr);
  // Appends which posted writes a failed request carried to error_.
  ddi::Status posted_failed(ddi::Status s, uint32_t count, const wire::WritePair& first);
  template <class Request, class ReplyT>
  ddi::Status call(const Request& req, ReplyT* out, const char* op, uint32_t addr, uint32_t extra_wait_ms = 0);
  template <class Request, class ReplyT, class Set>
  ddi::Status read_in_chunks(const char* op, uint32_t base, void* dst, uint32_t bytes, Set set);
  template <class Request, class ReplyT, class Set, class Check>
  ddi::Status write_in_chunks(const char* op, uint32_t base, const void* src, uint32_t bytes, Set set, Check check);

  Transport* transport_;
  RemoteOptions options_;
  BoardInfo info_{};
  bool opened_ = false;
  uint32_t seq_ = 0;
  bool unsure_ = false;  // the last request failed without a board reply: it may not have arrived
  uint32_t max_payload_ = wire::kMaxPayload;
  wire::WritePair posted_first_{};  // the first posted write of the pending batch, for messages
  uint32_t posted_count_ = 0;
  uint8_t posted_[wire::WriteBatchRequest::kMaxPairs * wire::WritePair::kBytes];
  uint8_t tx_[wire::kMaxFrameBytes];
  wire::FrameReader rx_;
  RemoteError remote_error_{};
  LinkCounters counters_{};
  char error_[320] = {};
};

}  // namespace links
