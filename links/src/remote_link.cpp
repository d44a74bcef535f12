// RemoteLink: the driver's bus over the wire protocol. Every public call is
// one or more transactions: encode the request into tx_ with the next
// sequence number, send, and read frames until the reply with that number
// arrives, the try's timeout passes (then retransmit, flagged, up to
// options_.retries times) or the transport fails. The retry rule and the
// board's reply cache are in docs/WIRE.md ("Retries are always safe").
#include "links/remote_link.h"

#include <time.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "wire/crc32.h"

namespace links {

namespace {

uint64_t now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

const struct OptionRow {
  const char* name;
  uint32_t lo, hi;
  uint32_t RemoteOptions::*field;
} kRemoteOptions[] = {
    {"timeout_ms", 1, 60000, &RemoteOptions::timeout_ms},
    {"retries", 0, 20, &RemoteOptions::retries},
};

// The ddi status a board's error reply stands for (the lead's mapping: the
// GLES layer turns these into EGL/GL errors).
ddi::Status status_of(wire::ErrorCode c) {
  switch (c) {
    case wire::ErrorCode::bus_error: return ddi::Status::bus_error;
    case wire::ErrorCode::device_error:
    case wire::ErrorCode::flash_error:
    case wire::ErrorCode::internal: return ddi::Status::device_error;
    case wire::ErrorCode::bad_field:
    case wire::ErrorCode::bad_length: return ddi::Status::invalid_argument;
    case wire::ErrorCode::bad_version:
    case wire::ErrorCode::unknown_type: return ddi::Status::unsupported;
    case wire::ErrorCode::bad_crc:
    case wire::ErrorCode::seq_out_of_order:
    case wire::ErrorCode::hello_required:
    case wire::ErrorCode::busy: return ddi::Status::link_down;
  }
  return ddi::Status::link_down;
}

}  // namespace

OptionResult parse_remote_option(const char* name, const char* value, RemoteOptions* o, char* err,
                                 uint32_t err_bytes) {
  for (const OptionRow& r : kRemoteOptions) {
    if (std::strcmp(name, r.name) != 0) continue;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(value, &end, 10);
    if (end == value || *end || value[0] == '-' || v < r.lo || v > r.hi) {
      if (err_bytes)
        std::snprintf(err, err_bytes, "%s=%s: expected a whole number in %u..%u", r.name, value, r.lo, r.hi);
      return OptionResult::bad;
    }
    o->*r.field = static_cast<uint32_t>(v);
    return OptionResult::handled;
  }
  return OptionResult::not_mine;
}

const char* remote_options_help() {
  return "timeout_ms=N (1..60000, default 500: wait for one reply), retries=N (0..20, default 2: retransmissions)";
}

// A reply that arrived for the current request: a view into rx_, valid until
// the next transaction.
struct RemoteLink::Reply {
  wire::Frame frame;
};

RemoteLink::RemoteLink(Transport* transport, const RemoteOptions& options)
    : transport_(transport), options_(options) {}

RemoteLink::~RemoteLink() {
  // Posted writes must not vanish with the link (the last flip of a program).
  if (opened_ && posted_count_) flush();
  delete transport_;
}

ddi::Status RemoteLink::fail(ddi::Status s, const char* fmt, ...) {
  char what[256];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  std::snprintf(error_, sizeof error_, "%s: %s", transport_->name(), what);
  return s;
}

uint32_t RemoteLink::max_write_chunk() const { return max_payload_ - wire::BurstWriteRequest::kFixedBytes; }

ddi::Status RemoteLink::board_failed(const wire::Frame& f, const char* op, uint32_t addr) {
  wire::ErrorReply e;
  wire::Fault why;
  if (!wire::decode(f, &e, &why)) return fail(ddi::Status::link_down, "%s: malformed error reply: %s", op, why.reason);
  remote_error_ = {true, e.code, e.addr, e.detail};
  char detail[48];
  switch (e.code) {
    case wire::ErrorCode::bus_error:
      std::snprintf(detail, sizeof detail, "%s", wire::to_string(static_cast<wire::BusKind>(e.detail)));
      break;
    case wire::ErrorCode::flash_error:
      std::snprintf(detail, sizeof detail, "%s", wire::to_string(static_cast<wire::FlashKind>(e.detail)));
      break;
    default: std::snprintf(detail, sizeof detail, "0x%x", static_cast<unsigned>(e.detail));
  }
  return fail(status_of(e.code), "%s addr 0x%08x seq %u: board error %s (addr 0x%08x, detail %s): %.*s", op,
              static_cast<unsigned>(addr), static_cast<unsigned>(f.seq), wire::to_string(e.code),
              static_cast<unsigned>(e.addr), detail, static_cast<int>(e.text.size),
              reinterpret_cast<const char*>(e.text.data));
}

ddi::Status RemoteLink::transact(uint32_t request_bytes, uint32_t extra_wait_ms, const char* op, uint32_t addr,
                                 Reply* reply) {
  const uint32_t seq = wire::get_u32(tx_ + 8);
  const uint8_t type = tx_[3];
  const uint32_t tries = options_.retries + 1;
  char arrived[128] = "nothing";
  remote_error_ = {};
  for (uint32_t attempt = 0; attempt < tries; ++attempt) {
    if (attempt) {
      // Same sequence number, flagged: the board replays its cached reply if
      // it executed the first copy.
      tx_[4] |= wire::kFlagRetransmit;
      wire::put_u32(tx_ + request_bytes - wire::kCrcBytes, wire::crc32(tx_, request_bytes - wire::kCrcBytes));
      ++counters_.retransmits;
    }
    if (const ddi::Status s = transport_->send(tx_, request_bytes); s != ddi::Status::ok)
      return fail(s, "%s seq %u addr 0x%08x: %s", op, static_cast<unsigned>(seq), static_cast<unsigned>(addr),
                  transport_->last_error());
    counters_.bytes_sent += request_bytes;
    const uint64_t deadline = now_ms() + options_.timeout_ms + extra_wait_ms;
    bool resend = false;
    while (!resend) {
      wire::Frame f;
      wire::Fault why;
      const wire::FrameReader::Result r = rx_.next(&f, &why);
      if (r == wire::FrameReader::Result::skipped) {
        counters_.bytes_skipped += why.detail;
        std::snprintf(arrived, sizeof arrived, "%s", why.reason);
        continue;
      }
      if (r == wire::FrameReader::Result::frame) {
        if (!f.is_reply()) {
          std::snprintf(arrived, sizeof arrived, "a request frame (type %u) from the board", f.type);
          continue;
        }
        if (f.is_error()) {
          wire::ErrorReply e;
          // busy comes with whatever number the board saw (or 0): it ends the connection.
          if (wire::decode(f, &e, &why) && e.code == wire::ErrorCode::busy) return board_failed(f, op, addr);
          if (f.seq == seq && e.code == wire::ErrorCode::bad_crc) {
            std::snprintf(arrived, sizeof arrived, "bad_crc from the board (the request arrived damaged)");
            resend = true;
            continue;
          }
        }
        if (f.seq != seq) {
          ++counters_.stale_replies;
          std::snprintf(arrived, sizeof arrived, "a reply to seq %u", static_cast<unsigned>(f.seq));
          continue;
        }
        if (f.type != type) {
          std::snprintf(arrived, sizeof arrived, "a reply of type %u to seq %u", f.type, static_cast<unsigned>(seq));
          continue;
        }
        ++counters_.requests;
        if (f.is_error()) return board_failed(f, op, addr);
        reply->frame = f;
        return ddi::Status::ok;
      }
      const uint64_t now = now_ms();
      if (now >= deadline) break;
      uint32_t room = 0;
      uint8_t* at = rx_.space(&room);
      uint32_t got = 0;
      const ddi::Status s = transport_->receive(at, room, &got, static_cast<uint32_t>(deadline - now));
      if (s == ddi::Status::ok) {
        rx_.commit(got);
        counters_.bytes_received += got;
      } else if (s != ddi::Status::timeout) {
        return fail(s, "%s seq %u addr 0x%08x: %s", op, static_cast<unsigned>(seq), static_cast<unsigned>(addr),
                    transport_->last_error());
      }
    }
  }
  return fail(ddi::Status::timeout, "no reply to %s seq %u addr 0x%08x after %u tries (timeout %u ms); last: %s", op,
              static_cast<unsigned>(seq), static_cast<unsigned>(addr), static_cast<unsigned>(tries),
              static_cast<unsigned>(options_.timeout_ms + extra_wait_ms), arrived);
}

template <class Request, class ReplyT>
ddi::Status RemoteLink::call(const Request& req, ReplyT* out, const char* op, uint32_t addr,
                             uint32_t extra_wait_ms) {
  if (!opened_ && Request::kType != wire::Type::hello)
    return fail(ddi::Status::link_down, "%s before open(): no HELLO exchanged", op);
  const uint32_t seq = seq_ + 1;
  const uint32_t n = wire::encode(req, seq, 0, tx_, sizeof tx_);
  if (n == 0) return fail(ddi::Status::invalid_argument, "%s addr 0x%08x: request does not fit a frame", op, addr);
  Reply reply;
  ddi::Status s = transact(n, extra_wait_ms, op, addr, &reply);
  if (s != ddi::Status::ok && unsure_ && remote_error_.board_error &&
      remote_error_.code == wire::ErrorCode::seq_out_of_order && remote_error_.detail == seq_) {
    // The request that failed before never reached the board, which still
    // waits for its number: this one takes it (nothing ran twice).
    unsure_ = false;
    seq_ -= 1;
    return call(req, out, op, addr, extra_wait_ms);
  }
  // The number is used whether or not the request got through: if it did,
  // the board expects the next one; if not, the rule above takes it back.
  seq_ = seq;
  unsure_ = s != ddi::Status::ok && !remote_error_.board_error;
  if (s != ddi::Status::ok) return s;
  wire::Fault why;
  if (!wire::decode(reply.frame, out, &why))
    return fail(ddi::Status::link_down, "%s seq %u addr 0x%08x: malformed reply: %s", op, static_cast<unsigned>(seq),
                static_cast<unsigned>(addr), why.reason);
  return ddi::Status::ok;
}

ddi::Status RemoteLink::open() {
  wire::HelloRequest req;
  req.min_version = wire::kVersion;
  req.max_version = wire::kVersion;
  req.host_max_payload = wire::kMaxPayload;
  wire::HelloReply rep;
  rx_.clear();
  if (const ddi::Status s = call(req, &rep, "HELLO", 0); s != ddi::Status::ok) {
    // A board of protocol version 1 drops a HELLO framed as another version.
    if (s == ddi::Status::timeout) {
      const size_t len = std::strlen(error_);
      std::snprintf(error_ + len, sizeof error_ - len,
                    " (a board speaking protocol version 1 does not answer a version %u host)", wire::kVersion);
    }
    return s;
  }
  if (rep.version != wire::kVersion)
    return fail(ddi::Status::unsupported, "HELLO: the board chose protocol version %u, this host speaks %u",
                rep.version, wire::kVersion);
  if (rep.max_payload < 64 || rep.max_payload > wire::kMaxPayload)
    return fail(ddi::Status::unsupported, "HELLO: board max payload %u outside 64..%u", rep.max_payload,
                wire::kMaxPayload);
  info_ = rep;
  max_payload_ = rep.max_payload;
  opened_ = true;
  return ddi::Status::ok;
}

ddi::Status RemoteLink::flush() {
  if (posted_count_ == 0) return ddi::Status::ok;
  wire::WriteBatchRequest req;
  req.pairs = {posted_, posted_count_};
  wire::WriteBatchReply rep;
  const uint32_t count = posted_count_;
  const wire::WritePair first = posted_first_;
  posted_count_ = 0;
  ++counters_.batches;
  counters_.posted_writes += count;
  const ddi::Status s = call(req, &rep, "WRITE_BATCH", first.addr);
  if (s != ddi::Status::ok) return posted_failed(s, count, first);
  if (rep.applied != count)
    return fail(ddi::Status::link_down, "WRITE_BATCH: the board applied %u of %u writes", rep.applied, count);
  return ddi::Status::ok;
}

ddi::Status RemoteLink::posted_failed(ddi::Status s, uint32_t count, const wire::WritePair& first) {
  // The caller of this call did not make these writes: say which they were
  // (the board's error names the faulting address and the index).
  const size_t len = std::strlen(error_);
  std::snprintf(error_ + len, sizeof error_ - len, " [posted writes: %u, the first 0x%08x to 0x%08x]",
                static_cast<unsigned>(count), static_cast<unsigned>(first.value), static_cast<unsigned>(first.addr));
  return s;
}

ddi::Status RemoteLink::read32(uint32_t addr, uint32_t* value) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::Read32Request req;
  req.addr = addr;
  wire::Read32Reply rep;
  const ddi::Status s = call(req, &rep, "READ32", addr);
  if (s == ddi::Status::ok) *value = rep.value;
  return s;
}

ddi::Status RemoteLink::read_multi(const uint32_t* addrs, uint32_t n, uint32_t* values) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  constexpr uint32_t kMax = wire::ReadMultiRequest::kMaxAddrs;
  uint8_t packed[kMax * wire::RegAddr::kBytes];
  for (uint32_t done = 0; done < n;) {
    const uint32_t k = n - done < kMax ? n - done : kMax;
    for (uint32_t i = 0; i < k; ++i) wire::RegAddr{addrs[done + i]}.store(packed + i * wire::RegAddr::kBytes);
    wire::ReadMultiRequest req;
    req.addrs = {packed, k};
    wire::ReadMultiReply rep;
    if (const ddi::Status s = call(req, &rep, "READ_MULTI", addrs[done]); s != ddi::Status::ok) return s;
    if (rep.values.count != k)
      return fail(ddi::Status::link_down, "READ_MULTI at 0x%08x: %u registers asked, %u came",
                  static_cast<unsigned>(addrs[done]), k, rep.values.count);
    for (uint32_t i = 0; i < k; ++i) values[done + i] = rep.values.at(i).value;
    done += k;
  }
  return ddi::Status::ok;
}

ddi::Status RemoteLink::write32(uint32_t addr, uint32_t value) {
  if (!opened_) return fail(ddi::Status::link_down, "WRITE32 before open(): no HELLO exchanged");
  if (posted_count_ == wire::WriteBatchRequest::kMaxPairs) {
    if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  }
  const wire::WritePair w{addr, value};
  if (posted_count_ == 0) posted_first_ = w;
  w.store(posted_ + posted_count_ * wire::WritePair::kBytes);
  ++posted_count_;
  return ddi::Status::ok;
}

// Bursts and flash transfers: one request per chunk of at most what one
// frame carries, in address order; set() fills a request's address field
// (addr or offset) and length or data.
template <class Request, class ReplyT, class Set>
ddi::Status RemoteLink::read_in_chunks(const char* op, uint32_t base, void* dst, uint32_t bytes, Set set) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  auto* p = static_cast<uint8_t*>(dst);
  for (uint32_t done = 0; done < bytes;) {
    const uint32_t n = bytes - done < max_payload_ ? bytes - done : max_payload_;
    Request req;
    set(req, base + done, n);
    ReplyT rep;
    if (const ddi::Status s = call(req, &rep, op, base + done); s != ddi::Status::ok) return s;
    if (rep.data.size != n)
      return fail(ddi::Status::link_down, "%s at 0x%08x: %u bytes asked, %u came", op, base + done, n, rep.data.size);
    std::memcpy(p + done, rep.data.data, n);
    done += n;
  }
  return ddi::Status::ok;
}

// check(reply, chunk, n, at) vets each chunk's reply (ok to go on).
template <class Request, class ReplyT, class Set, class Check>
ddi::Status RemoteLink::write_in_chunks(const char* op, uint32_t base, const void* src, uint32_t bytes, Set set,
                                        Check check) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  const auto* p = static_cast<const uint8_t*>(src);
  const uint32_t chunk = max_payload_ - Request::kFixedBytes;
  for (uint32_t done = 0; done < bytes;) {
    const uint32_t n = bytes - done < chunk ? bytes - done : chunk;
    Request req;
    set(req, base + done, wire::Bytes{p + done, n});
    ReplyT rep;
    if (const ddi::Status s = call(req, &rep, op, base + done); s != ddi::Status::ok) return s;
    if (const ddi::Status s = check(rep, p + done, n, base + done); s != ddi::Status::ok) return s;
    done += n;
  }
  return ddi::Status::ok;
}

ddi::Status RemoteLink::burst_write(uint32_t addr, const void* src, uint32_t bytes) {
  return write_in_chunks<wire::BurstWriteRequest, wire::BurstWriteReply>(
      "BURST_WRITE", addr, src, bytes,
      [](wire::BurstWriteRequest& r, uint32_t at, wire::Bytes data) {
        r.addr = at;
        r.data = data;
      },
      [](const wire::BurstWriteReply&, const uint8_t*, uint32_t, uint32_t) { return ddi::Status::ok; });
}

ddi::Status RemoteLink::burst_read(uint32_t addr, void* dst, uint32_t bytes) {
  return read_in_chunks<wire::BurstReadRequest, wire::BurstReadReply>(
      "BURST_READ", addr, dst, bytes, [](wire::BurstReadRequest& r, uint32_t at, uint32_t n) {
        r.addr = at;
        r.bytes = n;
      });
}

ddi::Status RemoteLink::wait_irq(uint32_t timeout_us, bool* asserted) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::WaitIrqRequest req;
  req.timeout_us = timeout_us;
  wire::WaitIrqReply rep;
  const ddi::Status s = call(req, &rep, "WAIT_IRQ", 0, timeout_us / 1000 + 1);
  if (s == ddi::Status::ok) *asserted = rep.asserted != 0;
  return s;
}

namespace {

// The longest device wait one WAIT_IDLE / SUBMIT_VB may ask the board for
// (packets.toml: timeout_us 1..10,000,000).
constexpr uint32_t kBoardMaxWaitUs = 10000000;

bool board_can_wait(uint32_t timeout_us) { return timeout_us >= 1 && timeout_us <= kBoardMaxWaitUs; }

// WaitOutcome and DeviceState::Outcome list the same endings in the same order.
template <class Reply>
void take_state(const Reply& rep, ddi::DeviceState* state) {
  state->outcome = static_cast<ddi::DeviceState::Outcome>(rep.outcome);
  state->status = rep.status;
  state->int_status = rep.int_status;
  state->error_info = rep.error_info;
}
static_assert(static_cast<int>(wire::WaitOutcome::idle) == static_cast<int>(ddi::DeviceState::Outcome::idle) &&
              static_cast<int>(wire::WaitOutcome::device_error) ==
                  static_cast<int>(ddi::DeviceState::Outcome::device_error) &&
              static_cast<int>(wire::WaitOutcome::timeout) == static_cast<int>(ddi::DeviceState::Outcome::timeout));

}  // namespace

ddi::Status RemoteLink::wait_idle(const ddi::DeviceWait& wait, ddi::DeviceState* state) {
  if (!board_can_wait(wait.timeout_us)) return ddi::wait_idle_by_polling(*this, wait, state);
  if (posted_count_ > wire::WaitIdleRequest::kMaxPairs) {
    if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  }
  wire::WaitIdleRequest req;
  req.want_int = wait.want_int;
  req.ack_int = wait.ack_int;
  req.timeout_us = wait.timeout_us;
  req.pairs = {posted_, posted_count_};
  const uint32_t count = posted_count_;
  const wire::WritePair first = posted_first_;
  posted_count_ = 0;
  counters_.posted_writes += count;
  wire::WaitIdleReply rep;
  const ddi::Status s = call(req, &rep, "WAIT_IDLE", count ? first.addr : 0, wait.timeout_us / 1000 + 1);
  if (s != ddi::Status::ok) return count ? posted_failed(s, count, first) : s;
  take_state(rep, state);
  return ddi::Status::ok;
}

ddi::Status RemoteLink::submit_vb(uint32_t addr, const void* vb, uint32_t bytes, const ddi::DeviceWait* wait,
                                  ddi::DeviceState* state) {
  if (bytes > wire::SubmitVbRequest::kMaxVb || (wait && !board_can_wait(wait->timeout_us)))
    return ddi::submit_vb_by_registers(*this, addr, vb, bytes, wait, state);
  // Writes posted before the VB (a target switch) must reach the device before its doorbell.
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::SubmitVbRequest req;
  req.vb_addr = addr;
  req.wait = wait ? 1 : 0;
  if (wait) {
    req.want_int = wait->want_int;
    req.ack_int = wait->ack_int;
    req.timeout_us = wait->timeout_us;
  }
  req.vb = {static_cast<const uint8_t*>(vb), bytes};
  wire::SubmitVbReply rep;
  if (const ddi::Status s = call(req, &rep, "SUBMIT_VB", addr, wait ? wait->timeout_us / 1000 + 1 : 0);
      s != ddi::Status::ok)
    return s;
  take_state(rep, state);
  if ((rep.outcome == wire::WaitOutcome::idle) != (rep.rung == 1))
    return fail(ddi::Status::link_down, "SUBMIT_VB addr 0x%08x seq %u: the board answered outcome %s with rung %u",
                static_cast<unsigned>(addr), static_cast<unsigned>(seq_), wire::to_string(rep.outcome), rep.rung);
  return ddi::Status::ok;
}

ddi::Status RemoteLink::reset() {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::ResetReply rep;
  return call(wire::ResetRequest{}, &rep, "RESET", 0);
}

ddi::Status RemoteLink::flash_info(FlashInfo* out) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::FlashInfoReply rep;
  if (const ddi::Status s = call(wire::FlashInfoRequest{}, &rep, "FLASH_INFO", 0); s != ddi::Status::ok) return s;
  *out = FlashInfo{};
  out->flash_bytes = rep.flash_bytes;
  out->sector_bytes = rep.sector_bytes;
  out->write_granule = rep.write_granule;
  out->slot_count = rep.slots.count;
  for (uint32_t i = 0; i < rep.slots.count; ++i) out->slots[i] = rep.slots.at(i);
  return ddi::Status::ok;
}

ddi::Status RemoteLink::flash_erase(uint32_t offset, uint32_t bytes) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::FlashEraseRequest req;
  req.offset = offset;
  req.bytes = bytes;
  wire::FlashEraseReply rep;
  // Erasing is slow on real NOR (up to seconds per sector): allow for it.
  const uint32_t sectors_ms = bytes / 4096 * 2;
  return call(req, &rep, "FLASH_ERASE", offset, sectors_ms);
}

ddi::Status RemoteLink::flash_write(uint32_t offset, const void* src, uint32_t bytes) {
  // The board answers each chunk with the CRC of what it reads back after
  // programming: a chunk that did not land as sent fails here.
  return write_in_chunks<wire::FlashWriteRequest, wire::FlashWriteReply>(
      "FLASH_WRITE", offset, src, bytes,
      [](wire::FlashWriteRequest& r, uint32_t at, wire::Bytes data) {
        r.offset = at;
        r.data = data;
      },
      [this](const wire::FlashWriteReply& rep, const uint8_t* chunk, uint32_t n, uint32_t at) {
        const uint32_t want = wire::crc32(chunk, n);
        if (rep.crc == want) return ddi::Status::ok;
        return fail(ddi::Status::device_error, "FLASH_WRITE offset 0x%08x: read-back CRC 0x%08x, wrote 0x%08x", at,
                    rep.crc, want);
      });
}

ddi::Status RemoteLink::flash_read(uint32_t offset, void* dst, uint32_t bytes) {
  return read_in_chunks<wire::FlashReadRequest, wire::FlashReadReply>(
      "FLASH_READ", offset, dst, bytes, [](wire::FlashReadRequest& r, uint32_t at, uint32_t n) {
        r.offset = at;
        r.bytes = n;
      });
}

ddi::Status RemoteLink::flash_activate(uint32_t slot, uint32_t image_bytes, uint32_t image_crc, uint32_t* generation) {
  if (const ddi::Status s = flush(); s != ddi::Status::ok) return s;
  wire::FlashActivateRequest req;
  req.slot = slot;
  req.image_bytes = image_bytes;
  req.image_crc = image_crc;
  wire::FlashActivateReply rep;
  const ddi::Status s = call(req, &rep, "FLASH_ACTIVATE", slot);
  if (s == ddi::Status::ok && generation) *generation = rep.generation;
  return s;
}

}  // namespace links
