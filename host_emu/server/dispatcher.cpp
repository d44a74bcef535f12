// See dispatcher.h. Every request type of wire/packets.toml has one case
// here; decode() has already checked lengths and enum ranges, so what is left
// to check is what only the board knows (its memory size, its registers).
#include "dispatcher.h"

#include <chrono>
#include <cstdio>
#include <cstring>

#include "flash_service.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"

namespace board_server {
namespace {

namespace bm = hw::board::map;
namespace e = hw::emdavid;

// WAIT_IRQ: the longest the board waits (packets.toml: "the board caps it at 1 s").
constexpr uint32_t kMaxIrqWaitUs = 1000000;
// WAIT_IDLE / SUBMIT_VB: the longest device wait one request may ask for
// (packets.toml: "1..10,000,000"), and the longest sleep between two polls.
constexpr uint32_t kMaxDeviceWaitUs = 10000000;
constexpr uint32_t kPollSliceUs = 1000;

template <class Reply>
uint32_t ok_reply(const Reply& r, const wire::Frame& f, uint8_t* out) {
  return wire::encode(r, f.seq, 0, out, wire::kMaxFrameBytes);
}

template <class Request>
bool decode_or_refuse(const wire::Frame& f, Request* req, uint8_t* out, uint32_t* n) {
  wire::Fault why;
  if (wire::decode(f, req, &why)) return true;
  *n = Dispatcher::error_reply(f, why.code, why.offset, why.detail, why.reason, out);
  return false;
}

}  // namespace

int wire_type_from_name(const std::string& name) {
  wire::Type t{};
  return wire::type_from_name(name.c_str(), &t) ? static_cast<int>(t) : -1;
}

Dispatcher::Dispatcher(host_emu::Board& board, FlashService* flash, FaultPlan& faults, BoardIdentity identity,
                       std::function<bool(uint32_t)> wait_us)
    : board_(board), flash_(flash), faults_(faults), identity_(std::move(identity)), wait_us_(std::move(wait_us)) {}

uint32_t Dispatcher::error_reply_to(uint8_t type, uint32_t seq, wire::ErrorCode code, uint32_t addr, uint32_t detail,
                                    const char* text, uint8_t* out) {
  wire::ErrorReply r;
  r.code = code;
  r.addr = addr;
  r.detail = detail;
  const uint32_t len = static_cast<uint32_t>(std::strlen(text));
  r.text.data = reinterpret_cast<const uint8_t*>(text);
  r.text.size = len < 120 ? len : 120;
  return wire::encode(r, type, seq, 0, out, wire::kMaxFrameBytes);
}

uint32_t Dispatcher::error_reply(const wire::Frame& request, wire::ErrorCode code, uint32_t addr, uint32_t detail,
                                 const char* text, uint8_t* out) {
  return error_reply_to(request.type, request.seq, code, addr, detail, text, out);
}

uint32_t Dispatcher::bad_timeout(const wire::Frame& f, uint32_t timeout_us, uint32_t offset, uint8_t* out) {
  char text[80];
  std::snprintf(text, sizeof text, "%s: timeout_us %u outside 1..%u", wire::to_string(static_cast<wire::Type>(f.type)),
                timeout_us, kMaxDeviceWaitUs);
  return error_reply(f, wire::ErrorCode::bad_field, timeout_us, offset, text, out);
}

uint32_t Dispatcher::bus_error(const wire::Frame& f, host_emu::BusResult r, const char* op, uint8_t* out) {
  char text[120];
  std::snprintf(text, sizeof text, "bus error: %s 0x%08X (%s)", host_emu::to_string(r.error), r.addr, op);
  return error_reply(f, wire::ErrorCode::bus_error, r.addr, static_cast<uint32_t>(r.error), text, out);
}

host_emu::BusResult Dispatcher::write_register(uint32_t addr, uint32_t value) {
  if (addr == bm::kEmdavidBase + e::DOORBELL::kOffset && e::DOORBELL::KICK.get(value)) {
    ++doorbells_;
    std::string fired;
    if (faults_.on_doorbell(&fired)) {
      // The device_error fault: the VB the doorbell names arrives with its
      // header damaged, as a memory or DMA fault would leave it. The model then
      // stops with STATUS.ERROR = BAD_MAGIC by itself: the error the driver
      // sees is the device's own, not one the board makes up.
      uint32_t vb = 0, word = 0;
      if (board_.read32(bm::kEmdavidBase + e::VB_ADDR::kOffset, &vb).ok() && board_.burst_read(vb, &word, 4).ok()) {
        word ^= e::VB_HEADER::MAGIC.mask();
        board_.burst_write(vb, &word, 4);
        std::fprintf(stderr, "emdavid-board: fault %s: doorbell %llu: VB header at 0x%08X damaged\n", fired.c_str(),
                     static_cast<unsigned long long>(doorbells_), vb);
      }
    }
  }
  return board_.write32(addr, value);
}

host_emu::BusResult Dispatcher::apply_writes(const wire::Frame& f, const char* op, const wire::Array<wire::WritePair>& pairs,
                                             uint8_t* out, uint32_t* n) {
  for (uint32_t i = 0; i < pairs.count; ++i) {
    const wire::WritePair p = pairs.at(i);
    const host_emu::BusResult b = write_register(p.addr, p.value);
    if (!b.ok()) {
      char what[48];
      std::snprintf(what, sizeof what, "%s[%u] of %u", op, i, pairs.count);
      *n = bus_error(f, b, what, out);
      return b;
    }
  }
  return {};
}

// The board's half of the handshake wait (the driver's rule, DESIGN.md): an
// error bit ends it at once, idle needs BUSY clear and every wanted bit; the
// model finishes inside the doorbell write, so on the emulated board only a
// stuck or failed device ever makes it sleep.
host_emu::BusResult Dispatcher::wait_device(uint32_t want_int, uint32_t ack_int, uint32_t timeout_us, DeviceWait* w) {
  using clock = std::chrono::steady_clock;
  const clock::time_point start = clock::now();
  const auto reg = [&](uint32_t offset, uint32_t* v) { return board_.read32(bm::kEmdavidBase + offset, v); };
  for (;;) {
    if (const host_emu::BusResult b = reg(e::STATUS::kOffset, &w->status); !b.ok()) return b;
    if (const host_emu::BusResult b = reg(e::INT_STATUS::kOffset, &w->int_status); !b.ok()) return b;
    const auto elapsed =
        static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(clock::now() - start).count());
    w->waited_us = static_cast<uint32_t>(elapsed);
    if (e::STATUS::ERROR.get(w->status) || e::INT_STATUS::ERROR.get(w->int_status)) {
      w->outcome = wire::WaitOutcome::device_error;
      return reg(e::ERROR_INFO::kOffset, &w->error_info);
    }
    if (!e::STATUS::BUSY.get(w->status) && (w->int_status & want_int) == want_int) {
      w->outcome = wire::WaitOutcome::idle;
      const uint32_t ack = w->int_status & ack_int;
      return ack ? board_.write32(bm::kEmdavidBase + e::INT_STATUS::kOffset, ack) : host_emu::BusResult{};
    }
    if (elapsed >= timeout_us || !wait_us_(static_cast<uint32_t>(
                                     timeout_us - elapsed < kPollSliceUs ? timeout_us - elapsed : kPollSliceUs))) {
      w->outcome = wire::WaitOutcome::timeout;
      return reg(e::ERROR_INFO::kOffset, &w->error_info);
    }
  }
}

void Dispatcher::after_reply() {
  if (!doorbell_pending_) return;
  doorbell_pending_ = false;
  const host_emu::BusResult b =
      write_register(bm::kEmdavidBase + e::DOORBELL::kOffset, e::DOORBELL::KICK.put(1));
  // The doorbell is the board's own register: refusing it is a board defect.
  if (!b.ok())
    std::fprintf(stderr, "emdavid-board: SUBMIT_VB doorbell refused: %s 0x%08X\n", host_emu::to_string(b.error),
                 b.addr);
}

uint32_t Dispatcher::hello(const wire::Frame& f, uint8_t* out) {
  wire::HelloRequest req;
  uint32_t n = 0;
  if (!decode_or_refuse(f, &req, out, &n)) return n;
  if (req.min_version > wire::kVersion || req.max_version < wire::kVersion) {
    char text[120];
    std::snprintf(text, sizeof text, "board speaks protocol version %u only; host offers %u..%u", wire::kVersion,
                  req.min_version, req.max_version);
    return error_reply(f, wire::ErrorCode::bad_version, 0, wire::kVersion, text, out);
  }
  wire::HelloReply r;
  r.version = wire::kVersion;
  board_.read32(bm::kBoardBase + hw::board::BOARD_ID::kOffset, &r.board_id);
  r.gmem_bytes = board_.gmem_bytes();
  r.max_payload = wire::kMaxPayload;
  r.flash_bytes = flash_ ? flash_->flash_bytes() : 0;
  std::snprintf(r.serial, sizeof r.serial, "%s", identity_.serial.c_str());
  std::snprintf(r.firmware, sizeof r.firmware, "%s", identity_.firmware.c_str());
  return ok_reply(r, f, out);
}

uint32_t Dispatcher::execute(const wire::Frame& f, bool refuse_as_bus_error, uint8_t* out) {
  if (!wire::is_known_type(f.type)) {
    char text[64];
    std::snprintf(text, sizeof text, "unknown request type %u", f.type);
    return error_reply(f, wire::ErrorCode::unknown_type, 0, f.type, text, out);
  }
  const auto type = static_cast<wire::Type>(f.type);
  if (refuse_as_bus_error) {
    // The bus_error fault: the access is refused as the bus would refuse an
    // unmapped address, at the address the request names (payload's first word).
    const uint32_t addr = f.payload_bytes >= 4 ? wire::get_u32(f.payload) : 0;
    if (type == wire::Type::write_batch && f.payload_bytes >= 4) {
      wire::WriteBatchRequest req;
      wire::Fault why;
      if (wire::decode(f, &req, &why) && req.pairs.count) return bus_error(f, {host_emu::BusError::unmapped, req.pairs.at(0).addr}, "write_batch[0] (injected)", out);
    }
    return bus_error(f, {host_emu::BusError::unmapped, addr}, "injected fault", out);
  }
  uint32_t n = 0;
  switch (type) {
    case wire::Type::hello: return hello(f, out);
    case wire::Type::read32: {
      wire::Read32Request req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      wire::Read32Reply r;
      const host_emu::BusResult b = board_.read32(req.addr, &r.value);
      return b.ok() ? ok_reply(r, f, out) : bus_error(f, b, "read32", out);
    }
    case wire::Type::read_multi: {
      wire::ReadMultiRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      uint8_t values[wire::ReadMultiReply::kMaxValues * wire::RegValue::kBytes];
      for (uint32_t i = 0; i < req.addrs.count; ++i) {
        wire::RegValue v;
        const host_emu::BusResult b = board_.read32(req.addrs.at(i).addr, &v.value);
        if (!b.ok()) {
          char op[48];
          std::snprintf(op, sizeof op, "read_multi[%u] of %u", i, req.addrs.count);
          return bus_error(f, b, op, out);
        }
        v.store(values + i * wire::RegValue::kBytes);
      }
      wire::ReadMultiReply r;
      r.values = {values, req.addrs.count};
      return ok_reply(r, f, out);
    }
    case wire::Type::write32: {
      wire::Write32Request req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      const host_emu::BusResult b = write_register(req.addr, req.value);
      return b.ok() ? ok_reply(wire::Write32Reply{}, f, out) : bus_error(f, b, "write32", out);
    }
    case wire::Type::write_batch: {
      wire::WriteBatchRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      if (!apply_writes(f, "write_batch", req.pairs, out, &n).ok()) return n;
      wire::WriteBatchReply r;
      r.applied = req.pairs.count;
      return ok_reply(r, f, out);
    }
    case wire::Type::wait_idle: {
      wire::WaitIdleRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      if (req.timeout_us < 1 || req.timeout_us > kMaxDeviceWaitUs)
        return bad_timeout(f, req.timeout_us, 8, out);
      if (!apply_writes(f, "wait_idle", req.pairs, out, &n).ok()) return n;
      DeviceWait w;
      if (const host_emu::BusResult b = wait_device(req.want_int, req.ack_int, req.timeout_us, &w); !b.ok())
        return bus_error(f, b, "wait_idle", out);
      return ok_reply(wire::WaitIdleReply{w.outcome, w.status, w.int_status, w.error_info, w.waited_us}, f, out);
    }
    case wire::Type::submit_vb: {
      wire::SubmitVbRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      if (req.vb_addr % 16)
        return error_reply(f, wire::ErrorCode::bad_field, req.vb_addr, 0, "submit_vb: vb_addr not 16-byte aligned", out);
      if (req.vb.size == 0 || req.vb.size % 4)
        return error_reply(f, wire::ErrorCode::bad_field, req.vb.size, wire::SubmitVbRequest::kFixedBytes,
                           "submit_vb: the VB must be 4..4096 bytes, a multiple of 4", out);
      if (req.wait > 1) return error_reply(f, wire::ErrorCode::bad_field, req.wait, 16, "submit_vb: wait must be 0 or 1", out);
      if (req.wait && (req.timeout_us < 1 || req.timeout_us > kMaxDeviceWaitUs))
        return bad_timeout(f, req.timeout_us, 12, out);
      if (const host_emu::BusResult b = board_.burst_write(req.vb_addr, req.vb.data, req.vb.size); !b.ok())
        return bus_error(f, b, "submit_vb: VB upload", out);
      DeviceWait w;
      if (req.wait) {
        if (const host_emu::BusResult b = wait_device(req.want_int, req.ack_int, req.timeout_us, &w); !b.ok())
          return bus_error(f, b, "submit_vb: wait", out);
      }
      wire::SubmitVbReply r{w.outcome, w.status, w.int_status, w.error_info, w.waited_us};
      if (w.outcome != wire::WaitOutcome::idle) return ok_reply(r, f, out);
      host_emu::BusResult b = write_register(bm::kEmdavidBase + e::VB_ADDR::kOffset, e::VB_ADDR::ADDR.put(req.vb_addr));
      if (b.ok()) b = write_register(bm::kEmdavidBase + e::VB_LEN::kOffset, e::VB_LEN::BYTES.put(req.vb.size));
      if (!b.ok()) return bus_error(f, b, "submit_vb: VB_ADDR/VB_LEN", out);
      // Rung after the reply has left (after_reply), so the host fills the
      // next VB while the device renders this one.
      doorbell_pending_ = true;
      r.rung = 1;
      return ok_reply(r, f, out);
    }
    case wire::Type::burst_write: {
      wire::BurstWriteRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      const host_emu::BusResult b = board_.burst_write(req.addr, req.data.data, req.data.size);
      return b.ok() ? ok_reply(wire::BurstWriteReply{}, f, out) : bus_error(f, b, "burst_write", out);
    }
    case wire::Type::burst_read: {
      wire::BurstReadRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      if (req.bytes == 0 || req.bytes > wire::kMaxPayload) {
        char text[80];
        std::snprintf(text, sizeof text, "burst_read of %u bytes: 1..%u per request", req.bytes, wire::kMaxPayload);
        return error_reply(f, wire::ErrorCode::bad_field, req.bytes, wire::kHeaderBytes + 4, text, out);
      }
      const host_emu::BusResult b = board_.burst_read(req.addr, read_buffer_, req.bytes);
      if (!b.ok()) return bus_error(f, b, "burst_read", out);
      wire::BurstReadReply r;
      r.data.data = read_buffer_;
      r.data.size = req.bytes;
      return ok_reply(r, f, out);
    }
    case wire::Type::wait_irq: {
      wire::WaitIrqRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      // The model finishes its work inside the register write that starts
      // it, so the line cannot rise while the board waits: wait the timeout
      // (as a real board would, and as InprocLink does) and answer.
      wire::WaitIrqReply r;
      if (!board_.irq()) {
        r.waited_us = req.timeout_us < kMaxIrqWaitUs ? req.timeout_us : kMaxIrqWaitUs;
        wait_us_(r.waited_us);
      }
      r.asserted = board_.irq() ? 1 : 0;
      return ok_reply(r, f, out);
    }
    case wire::Type::reset: {
      wire::ResetRequest req;
      if (!decode_or_refuse(f, &req, out, &n)) return n;
      board_.reset();
      return ok_reply(wire::ResetReply{}, f, out);
    }
    case wire::Type::flash_info:
    case wire::Type::flash_erase:
    case wire::Type::flash_write:
    case wire::Type::flash_read:
    case wire::Type::flash_activate:
      if (!flash_) return error_reply(f, wire::ErrorCode::internal, 0, 0, "this board has no flash", out);
      return flash_->serve(f, out);
  }
  return error_reply(f, wire::ErrorCode::internal, 0, f.type, "request type without a handler", out);
}

}  // namespace board_server
