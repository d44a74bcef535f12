// See session.h. Faults are decided per arriving request (retransmissions
// count too) and applied to what is sent, never to what is cached, so the
// retransmission of a corrupted or dropped reply gets the good one.
#include "session.h"

#include <cstdio>
#include <cstring>

namespace board_server {

Session::Session(Dispatcher& dispatcher, FaultPlan& faults, SessionStats& stats, uint64_t id, bool verbose)
    : dispatcher_(dispatcher), faults_(faults), stats_(stats), id_(id), verbose_(verbose) {}

bool Session::send(Port& port, const uint8_t* bytes, uint32_t n) {
  if (!port.send(bytes, n)) return false;
  stats_.bytes_out += n;
  return true;
}

bool Session::serve(const wire::Frame& f, Port& port) {
  ++stats_.requests;
  ++stats_.by_type[f.type];
  ++requests_;
  last_type_ = f.type;
  last_seq_ = f.seq;
  char line[200] = "";
  if (verbose_ || !faults_.empty()) wire::format_frame(f, line, sizeof line);
  if (verbose_) std::fprintf(stderr, "emdavid-board: client %llu: %s\n", static_cast<unsigned long long>(id_), line);
  const RequestFaults fault = faults_.on_request(f.type);
  if (fault.any()) {
    ++stats_.faults;
    std::fprintf(stderr, "emdavid-board: client %llu: fault %s on %s\n", static_cast<unsigned long long>(id_),
                 fault.fired.c_str(), line);
  }
  if (fault.drop_request) return true;

  const uint8_t* out = reply_;
  uint32_t n = 0;
  wire::Fault why;
  switch (cache_.admit(f, &why)) {
    case wire::ReplyCache::Verdict::replay:
      ++stats_.replayed;
      out = cache_.replay(&n);
      if (verbose_ || !faults_.empty())
        std::fprintf(stderr, "emdavid-board: client %llu: seq %u answered from the reply cache (not executed again)\n",
                     static_cast<unsigned long long>(id_), f.seq);
      break;
    case wire::ReplyCache::Verdict::reject:
      ++stats_.refused;
      n = Dispatcher::error_reply(f, why.code, 0, why.detail, why.reason, reply_);
      std::fprintf(stderr, "emdavid-board: client %llu: refused seq %u: %s\n", static_cast<unsigned long long>(id_),
                   f.seq, why.reason);
      break;
    case wire::ReplyCache::Verdict::execute:
      ++stats_.executed;
      n = dispatcher_.execute(f, fault.bus_error, reply_);
      cache_.remember(f.seq, reply_, n);
      break;
  }
  const bool open = deliver(port, fault, out, n);
  // Whatever became of the reply, the request was executed: finish it.
  dispatcher_.after_reply();
  return open;
}

bool Session::deliver(Port& port, const RequestFaults& fault, const uint8_t* out, uint32_t n) {
  if (fault.delay_ms && !port.pause_us(fault.delay_ms * 1000)) return true;  // shutting down
  if (fault.drop) return true;
  if (fault.disconnect_after != -1) {
    const uint32_t cut = fault.disconnect_after == -2 ? n / 2
                         : static_cast<uint64_t>(fault.disconnect_after) < n ? static_cast<uint32_t>(fault.disconnect_after)
                                                                             : n;
    send(port, out, cut);
    std::fprintf(stderr, "emdavid-board: client %llu: disconnecting after %u of %u reply bytes (fault)\n",
                 static_cast<unsigned long long>(id_), cut, n);
    return false;
  }
  if (fault.corrupt_bit >= 0) {
    std::memcpy(damaged_, out, n);
    const uint64_t bit = static_cast<uint64_t>(fault.corrupt_bit) % (uint64_t{n} * 8);
    damaged_[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    out = damaged_;
  }
  if (!send(port, out, n)) return false;
  return !fault.duplicate || send(port, out, n);
}

bool Session::commit(uint32_t n, Port& port) {
  stats_.bytes_in += n;
  reader_.commit(n);
  for (;;) {
    wire::Frame f;
    wire::Fault why;
    switch (reader_.next(&f, &why)) {
      case wire::FrameReader::Result::need_more: return true;
      case wire::FrameReader::Result::skipped:
        stats_.skipped_bytes += why.detail;
        std::fprintf(stderr, "emdavid-board: client %llu: skipped %u bytes: %s\n", static_cast<unsigned long long>(id_),
                     why.detail, why.reason);
        continue;
      case wire::FrameReader::Result::frame:
        if (f.is_reply()) {
          std::fprintf(stderr, "emdavid-board: client %llu: ignored a reply frame (seq %u) sent to the board\n",
                       static_cast<unsigned long long>(id_), f.seq);
          continue;
        }
        if (!serve(f, port)) return false;
        continue;
    }
  }
}

}  // namespace board_server
