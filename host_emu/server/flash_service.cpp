// Flash requests on the board: the wire's view (FLASH_* packets, FlashKind)
// mapped onto host_emu's boot loader (check_host_access, activate,
// scan_slots) and its chip. Strategy: decode, guard, execute, encode; every
// refusal carries the flash offset it concerns and a sentence saying why, so
// emdavid-flash can tell its user what to do.
#include "flash_service.h"

#include <cstdio>
#include <cstring>

#include "dispatcher.h"

#include "wire/crc32.h"

namespace board_server {

namespace {

using host_emu::FlashError;

wire::FlashKind to_wire(FlashError e) {
  switch (e) {
    case FlashError::out_of_range: return wire::FlashKind::out_of_range;
    case FlashError::misaligned: return wire::FlashKind::misaligned;
    case FlashError::not_erased: return wire::FlashKind::not_erased;
    case FlashError::write_protected: return wire::FlashKind::write_protected;
    case FlashError::verify_failed: return wire::FlashKind::verify_failed;
    case FlashError::power_lost: return wire::FlashKind::power_lost;
    case FlashError::none:
    case FlashError::io: break;
  }
  return wire::FlashKind::io;
}

// Why the guard refused, in the words a user of emdavid-flash needs.
const char* protected_why(const host_emu::FlashParams& p, const host_emu::BootStatus& boot, uint32_t addr) {
  if (addr < p.sector_bytes) return "the slot table in sector 0 is written only at the factory";
  if (boot.boot_slot != host_emu::kNoSlot) {
    const host_emu::SlotRange r = host_emu::slot_range(p, boot.boot_slot);
    if (addr >= r.offset && addr < r.offset + r.bytes && addr < r.seal_offset())
      return "it lies in the slot the board boots from; write the other slot";
  }
  return "a slot's seal is written only by FLASH_ACTIVATE";
}

}  // namespace

FlashService::FlashService(host_emu::Flash& flash, uint32_t board_id)
    : flash_(flash), board_id_(board_id), boot_(host_emu::scan_slots(flash, board_id)) {}

bool FlashService::handles(uint8_t t) {
  using wire::Type;
  return t == static_cast<uint8_t>(Type::flash_info) || t == static_cast<uint8_t>(Type::flash_erase) ||
         t == static_cast<uint8_t>(Type::flash_write) || t == static_cast<uint8_t>(Type::flash_read) ||
         t == static_cast<uint8_t>(Type::flash_activate);
}

bool FlashService::fail(const host_emu::FlashResult& r, const char* op, uint32_t offset, uint32_t bytes) {
  error_ = r;
  if (r.error == FlashError::io) {
    // The reply has room for the offset and errno; the file is the board's
    // own, so its name goes to the board's log.
    const char* why = r.os_error ? std::strerror(r.os_error) : "the file took no bytes";
    std::snprintf(error_text_, sizeof error_text_,
                  "flash %s 0x%08X+%u failed at 0x%08X: flash file: %s (errno %d); not applied", op, offset, bytes,
                  r.addr, why, r.os_error);
    std::fprintf(stderr,
                 "emdavid-board: flash file %s: %s 0x%08X+%u: write at offset 0x%08X failed: %s (errno %d); "
                 "the chip is unchanged\n",
                 flash_.path().c_str(), op, offset, bytes, r.addr, why, r.os_error);
    return false;
  }
  const char* why = r.error == FlashError::write_protected ? protected_why(flash_.params(), boot_, r.addr)
                                                          : host_emu::to_string(r.error);
  std::snprintf(error_text_, sizeof error_text_, "flash %s 0x%08X+%u refused at 0x%08X: %s", op, offset, bytes, r.addr,
                why);
  return false;
}

bool FlashService::info(wire::FlashInfoReply* ok) {
  // Slot states change with every write, the boot slot only on activation;
  // a scan reports both as the boot loader would see them now.
  const host_emu::BootStatus now = host_emu::scan_slots(flash_, board_id_);
  ok->flash_bytes = flash_.bytes();
  ok->sector_bytes = flash_.params().sector_bytes;
  ok->write_granule = 1;
  for (uint32_t i = 0; i < host_emu::kSlotCount; ++i) {
    const host_emu::SlotRange r = host_emu::slot_range(flash_.params(), i);
    const host_emu::SlotStatus& s = now.slots[i];
    wire::SlotInfo si;
    si.offset = r.offset;
    si.bytes = r.bytes;
    si.valid = s.state == host_emu::SlotState::written || s.state == host_emu::SlotState::bootable;
    si.boot = i == now.boot_slot;
    si.image_bytes = si.valid ? s.header.image_bytes() : 0;
    si.image_crc = si.valid ? s.image_crc : 0;
    si.generation = s.boot_seq;
    si.store(slots_ + i * wire::SlotInfo::kBytes);
  }
  ok->slots = {slots_, host_emu::kSlotCount};
  return true;
}

bool FlashService::erase(const wire::FlashEraseRequest& rq) {
  host_emu::FlashResult r = host_emu::check_host_access(flash_, boot_, host_emu::HostOp::erase, rq.offset, rq.bytes);
  if (r.ok()) r = flash_.erase(rq.offset, rq.bytes);
  return r.ok() || fail(r, "erase", rq.offset, rq.bytes);
}

bool FlashService::write(const wire::FlashWriteRequest& rq, wire::FlashWriteReply* ok) {
  const uint32_t n = rq.data.size;
  host_emu::FlashResult r = host_emu::check_host_access(flash_, boot_, host_emu::HostOp::program, rq.offset, n);
  if (r.ok()) r = flash_.program(rq.offset, rq.data.data, n);
  if (!r.ok()) return fail(r, "write", rq.offset, n);
  flash_.read(rq.offset, data_, n);  // in range: the program above succeeded
  ok->crc = wire::crc32(data_, n);
  return true;
}

bool FlashService::read(const wire::FlashReadRequest& rq, wire::FlashReadReply* ok) {
  if (rq.bytes == 0 || rq.bytes > sizeof data_)
    return fail({FlashError::out_of_range, rq.offset}, "read", rq.offset, rq.bytes);
  if (const host_emu::FlashResult r = flash_.read(rq.offset, data_, rq.bytes); !r.ok())
    return fail(r, "read", rq.offset, rq.bytes);
  ok->data = {data_, rq.bytes};
  return true;
}

bool FlashService::activate(const wire::FlashActivateRequest& rq, wire::FlashActivateReply* ok) {
  const host_emu::FlashResult r =
      host_emu::activate(flash_, board_id_, rq.slot, rq.image_bytes, rq.image_crc, &ok->generation);
  boot_ = host_emu::scan_slots(flash_, board_id_);
  return r.ok() || fail(r, "activate", rq.slot, rq.image_bytes);
}

uint32_t FlashService::serve(const wire::Frame& rq, uint8_t* out) {
  wire::Fault why;
  uint32_t n = 0;
  // One case per type: decode the request (a malformed one is answered with
  // the decoder's fault), run it, encode its OK reply or the flash error.
  auto run = [&](auto request, auto reply, auto&& op) {
    if (!wire::decode(rq, &request, &why))
      n = Dispatcher::error_reply(rq, why.code, why.offset, why.detail, why.reason, out);
    else if (op(request, &reply))
      n = wire::encode(reply, rq.seq, 0, out, wire::kMaxFrameBytes);
    else
      n = Dispatcher::error_reply(rq, wire::ErrorCode::flash_error, error_.addr,
                                  static_cast<uint32_t>(to_wire(error_.error)), error_text_, out);
  };
  switch (static_cast<wire::Type>(rq.type)) {
    case wire::Type::flash_info:
      run(wire::FlashInfoRequest{}, wire::FlashInfoReply{}, [&](auto&, auto* ok) { return info(ok); });
      break;
    case wire::Type::flash_erase:
      run(wire::FlashEraseRequest{}, wire::FlashEraseReply{}, [&](auto& q, auto*) { return erase(q); });
      break;
    case wire::Type::flash_write:
      run(wire::FlashWriteRequest{}, wire::FlashWriteReply{}, [&](auto& q, auto* ok) { return write(q, ok); });
      break;
    case wire::Type::flash_read:
      run(wire::FlashReadRequest{}, wire::FlashReadReply{}, [&](auto& q, auto* ok) { return read(q, ok); });
      break;
    case wire::Type::flash_activate:
      run(wire::FlashActivateRequest{}, wire::FlashActivateReply{}, [&](auto& q, auto* ok) { return activate(q, ok); });
      break;
    default:
      n = Dispatcher::error_reply(rq, wire::ErrorCode::unknown_type, 0, rq.type, "not a flash request", out);
      break;
  }
  return n;
}

}  // namespace board_server
