// The boot loader's view of the flash: the slot table in sector 0, the image
// header, the per-slot seal, boot selection and activation. Everything here
// reaches the chip only through Flash::read/erase/program, so it obeys the
// same NOR rules and power-cut budget as a host request.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "host_emu/flash.h"
#include "wire/crc32.h"
#include "wire/frame.h"

namespace host_emu {

namespace {

using wire::get_u16;
using wire::get_u32;
using wire::put_u16;
using wire::put_u32;

// Slot table: u32 magic 'EDFT', u32 layout version, u32 sector bytes, u32
// sector count, u32 slot count, (u32 offset, u32 bytes) per slot, u32 CRC-32.
constexpr uint32_t kTableMagic = 0x54464445;  // "EDFT"
constexpr uint32_t kLayoutVersion = 1;
constexpr uint32_t kTableBytes = 5 * 4 + kSlotCount * 8 + 4;

// Seal: u32 magic 'SEAL', u32 boot sequence, u32 image CRC-32, u32 CRC-32 of the three.
constexpr uint32_t kSealMagic = 0x4C414553;  // "SEAL"

constexpr uint32_t kBuildInfoBytes = kBuildInfoMaxBytes + 1;
constexpr uint32_t kHeaderCrcOffset = kImageHeaderBytes - 4;

bool all_erased(const uint8_t* p, size_t n) {
  return std::all_of(p, p + n, [](uint8_t b) { return b == 0xFF; });
}

bool overlaps(uint32_t a, uint32_t an, uint32_t b, uint32_t bn) {
  return static_cast<uint64_t>(a) < static_cast<uint64_t>(b) + bn &&
         static_cast<uint64_t>(b) < static_cast<uint64_t>(a) + an;
}

void encode_table(const FlashParams& p, uint8_t* t) {
  put_u32(t, kTableMagic);
  put_u32(t + 4, kLayoutVersion);
  put_u32(t + 8, p.sector_bytes);
  put_u32(t + 12, p.sector_count);
  put_u32(t + 16, kSlotCount);
  for (uint32_t i = 0; i < kSlotCount; ++i) {
    const SlotRange r = slot_range(p, i);
    put_u32(t + 20 + 8 * i, r.offset);
    put_u32(t + 24 + 8 * i, r.bytes);
  }
  put_u32(t + kTableBytes - 4, wire::crc32(t, kTableBytes - 4));
}

SlotStatus scan_slot(const Flash& flash, uint32_t board_id, const SlotRange& range) {
  SlotStatus st;
  const uint8_t* slot = flash.contents().data() + range.offset;
  if (all_erased(slot, kImageHeaderBytes)) return st;  // empty
  st.state = SlotState::corrupt;
  if (parse_image(slot, kImageHeaderBytes, &st.header, true) != ImageError::none) return st;
  if (st.header.board_id != board_id || st.header.payload_bytes > range.capacity() - kImageHeaderBytes) return st;
  if (parse_image(slot, st.header.image_bytes(), &st.header) != ImageError::none) return st;
  st.image_crc = wire::crc32(slot, st.header.image_bytes());
  const uint8_t* seal = flash.contents().data() + range.seal_offset();
  if (all_erased(seal, kSealBytes)) {
    st.state = SlotState::written;
    return st;
  }
  if (get_u32(seal) == kSealMagic && get_u32(seal + 12) == wire::crc32(seal, 12) && get_u32(seal + 8) == st.image_crc) {
    st.state = SlotState::bootable;
    st.boot_seq = get_u32(seal + 4);
  }
  return st;
}

}  // namespace

SlotRange slot_range(const FlashParams& p, uint32_t slot) {
  const uint32_t sectors = (p.sector_count - 1) / kSlotCount;
  return {(1 + slot * sectors) * p.sector_bytes, sectors * p.sector_bytes};
}

FlashResult format(Flash& flash) {
  uint8_t table[kTableBytes];
  encode_table(flash.params(), table);
  return flash.program(0, table, kTableBytes);
}

std::string check_format(const Flash& flash) {
  uint8_t want[kTableBytes];
  encode_table(flash.params(), want);
  const uint8_t* have = flash.contents().data();
  if (std::memcmp(want, have, kTableBytes) == 0) return {};
  if (get_u32(have) != kTableMagic) return "sector 0 holds no slot table (not an emDavid flash image)";
  if (get_u32(have + kTableBytes - 4) != wire::crc32(have, kTableBytes - 4)) return "slot table CRC mismatch";
  return "slot table describes " + std::to_string(get_u32(have + 12)) + " sectors of " +
         std::to_string(get_u32(have + 8)) + " bytes, layout version " + std::to_string(get_u32(have + 4)) +
         "; this board expects " + std::to_string(flash.params().sector_count) + " sectors of " +
         std::to_string(flash.params().sector_bytes) + " bytes, layout version " + std::to_string(kLayoutVersion);
}

std::vector<uint8_t> make_image(uint32_t board_id, uint32_t version, const std::string& build_info,
                                const uint8_t* payload, uint32_t payload_bytes) {
  std::vector<uint8_t> img(kImageHeaderBytes + static_cast<size_t>(payload_bytes), 0);
  uint8_t* h = img.data();
  put_u32(h, kImageMagic);
  put_u16(h + 4, kImageFormatVersion);
  put_u16(h + 6, kImageHeaderBytes);
  put_u32(h + 8, board_id);
  put_u32(h + 12, payload_bytes);
  put_u32(h + 16, wire::crc32(payload, payload_bytes));
  put_u32(h + 20, version);
  std::memcpy(h + 24, build_info.data(), std::min<size_t>(build_info.size(), kBuildInfoBytes - 1));
  put_u32(h + kHeaderCrcOffset, wire::crc32(h, kHeaderCrcOffset));
  if (payload_bytes > 0) std::memcpy(h + kImageHeaderBytes, payload, payload_bytes);
  return img;
}

const char* to_string(ImageError e) {
  switch (e) {
    case ImageError::none: return "ok";
    case ImageError::truncated: return "shorter than the 64-byte image header";
    case ImageError::bad_magic: return "no image magic 'EDIM' (not an emDavid image)";
    case ImageError::bad_version: return "unknown image format version or header size";
    case ImageError::bad_header_crc: return "header CRC mismatch";
    case ImageError::size_mismatch: return "length differs from header + the payload size the header gives";
    case ImageError::bad_payload_crc: return "payload CRC mismatch";
  }
  return "?";
}

ImageError parse_image(const uint8_t* b, size_t n, ImageHeader* h, bool header_only) {
  if (n < kImageHeaderBytes) return ImageError::truncated;
  if (get_u32(b) != kImageMagic) return ImageError::bad_magic;
  if (get_u16(b + 4) != kImageFormatVersion || get_u16(b + 6) != kImageHeaderBytes) return ImageError::bad_version;
  if (get_u32(b + kHeaderCrcOffset) != wire::crc32(b, kHeaderCrcOffset)) return ImageError::bad_header_crc;
  h->board_id = get_u32(b + 8);
  h->payload_bytes = get_u32(b + 12);
  h->payload_crc = get_u32(b + 16);
  h->version = get_u32(b + 20);
  const char* info = reinterpret_cast<const char*>(b + 24);
  h->build_info.assign(info, strnlen(info, kBuildInfoBytes));
  if (header_only) return ImageError::none;
  if (n != kImageHeaderBytes + static_cast<uint64_t>(h->payload_bytes)) return ImageError::size_mismatch;
  if (wire::crc32(b + kImageHeaderBytes, h->payload_bytes) != h->payload_crc) return ImageError::bad_payload_crc;
  return ImageError::none;
}

const char* to_string(SlotState s) {
  switch (s) {
    case SlotState::empty: return "empty";
    case SlotState::written: return "written (not activated)";
    case SlotState::bootable: return "bootable";
    case SlotState::corrupt: return "corrupt";
  }
  return "?";
}

BootStatus scan_slots(const Flash& flash, uint32_t board_id) {
  BootStatus boot;
  for (uint32_t i = 0; i < kSlotCount; ++i) {
    boot.slots[i] = scan_slot(flash, board_id, slot_range(flash.params(), i));
    const SlotStatus& s = boot.slots[i];
    if (s.state == SlotState::bootable && (boot.boot_slot == kNoSlot || s.boot_seq > boot.slots[boot.boot_slot].boot_seq))
      boot.boot_slot = i;
  }
  return boot;
}

std::string describe_boot(const BootStatus& boot) {
  char line[160];
  if (boot.boot_slot == kNoSlot) {
    std::string why = "no bootable image (";
    for (uint32_t i = 0; i < kSlotCount; ++i)
      why += (i ? ", slot " : "slot ") + std::to_string(i) + " " + to_string(boot.slots[i].state);
    return why + ")";
  }
  const SlotStatus& s = boot.slots[boot.boot_slot];
  std::snprintf(line, sizeof line,
                "slot %u: image version %u \"%s\" for board 0x%08X, %u bytes, CRC-32 0x%08X, generation %u",
                boot.boot_slot, s.header.version, s.header.build_info.c_str(), s.header.board_id,
                s.header.image_bytes(), s.image_crc, s.boot_seq);
  return line;
}

FlashResult check_host_access(const Flash& flash, const BootStatus& boot, HostOp op, uint32_t offset, uint32_t n) {
  if (static_cast<uint64_t>(offset) + n > flash.bytes()) return {FlashError::out_of_range, offset};
  const FlashParams& p = flash.params();
  if (overlaps(offset, n, 0, p.sector_bytes)) return {FlashError::write_protected, offset};
  for (uint32_t i = 0; i < kSlotCount; ++i) {
    const SlotRange r = slot_range(p, i);
    if (i == boot.boot_slot && overlaps(offset, n, r.offset, r.bytes)) return {FlashError::write_protected, offset};
    if (op == HostOp::program && overlaps(offset, n, r.seal_offset(), kSealBytes))
      return {FlashError::write_protected, r.seal_offset()};
  }
  return {};
}

FlashResult activate(Flash& flash, uint32_t board_id, uint32_t slot, uint32_t image_bytes, uint32_t image_crc,
                     uint32_t* boot_seq) {
  if (slot >= kSlotCount) return {FlashError::out_of_range, slot};
  const SlotRange range = slot_range(flash.params(), slot);
  const BootStatus boot = scan_slots(flash, board_id);
  const SlotStatus& st = boot.slots[slot];
  const bool matches = st.header.image_bytes() == image_bytes && st.image_crc == image_crc;
  if (st.state == SlotState::bootable && slot == boot.boot_slot && matches) {
    *boot_seq = st.boot_seq;
    return {};
  }
  if (st.state != SlotState::written || !matches) return {FlashError::verify_failed, range.offset};
  const uint32_t other = boot.boot_slot;
  const uint32_t seq = (other == kNoSlot ? 0 : boot.slots[other].boot_seq) + 1;
  uint8_t seal[kSealBytes];
  put_u32(seal, kSealMagic);
  put_u32(seal + 4, seq);
  put_u32(seal + 8, image_crc);
  put_u32(seal + 12, wire::crc32(seal, 12));
  if (const FlashResult r = flash.program(range.seal_offset(), seal, kSealBytes); !r.ok()) return r;
  if (scan_slots(flash, board_id).boot_slot != slot) return {FlashError::verify_failed, range.seal_offset()};
  *boot_seq = seq;
  return {};
}

}  // namespace host_emu
