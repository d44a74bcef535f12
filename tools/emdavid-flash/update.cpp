// See update.h. Every request goes through RemoteLink, whose retransmission
// is safe for flash requests too (the board answers a repeated sequence
// number from its reply cache), so this file only sequences the update.
#include "update.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "hw_regs/board_regs.h"
#include "wire/crc32.h"

namespace emdavid_flash {

namespace {

namespace br = hw::board::BOARD_ID;

// Ends every failure before activation: the board's guard never lets the host
// write the slot it boots, so whatever booted before still does.
std::string previous_image(const links::FlashInfo& flash) {
  for (uint32_t i = 0; i < flash.slot_count; ++i)
    if (flash.slots[i].boot) return fmt::format("; slot {}, the image the board boots, was not written", i);
  return "; the board had no bootable image before this update";
}

}  // namespace

std::string describe_board_id(uint32_t id) {
  const bool emdavid = br::CODE.get(id) == hw::board::kDeviceId;
  return fmt::format("0x{:08X} ({} {})", id, emdavid ? "emDavid" : "unknown code",
                     hw::board::to_string(br::KIND.get(id)));
}

std::string refusal(const std::string& name, const std::vector<uint8_t>& image, uint32_t board_id,
                    const links::FlashInfo& flash) {
  host_emu::ImageHeader h;
  if (const host_emu::ImageError e = host_emu::parse_image(image.data(), image.size(), &h);
      e != host_emu::ImageError::none)
    return fmt::format("{}: corrupt image ({} bytes): {}", name, image.size(), host_emu::to_string(e));
  if (h.board_id != board_id)
    return fmt::format("{}: built for board {}, but the board is {}", name, describe_board_id(h.board_id),
                       describe_board_id(board_id));
  if (flash.slot_count == 0) return "the board has no flash slots";
  uint32_t capacity = UINT32_MAX;
  for (uint32_t i = 0; i < flash.slot_count; ++i)
    capacity = std::min(capacity, flash.slots[i].bytes - host_emu::kSealBytes);
  if (image.size() > capacity)
    return fmt::format("{}: image of {} bytes is too large for a flash slot ({} bytes fit)", name, image.size(),
                       capacity);
  return {};
}

UpdateResult update(links::RemoteLink& link, const std::string& name, const std::vector<uint8_t>& image,
                    const Progress& progress) {
  UpdateResult res;
  links::FlashInfo flash;
  if (link.flash_info(&flash) != ddi::Status::ok) {
    res.error = std::string("reading the board's flash information failed: ") + link.last_error();
    return res;
  }
  if (std::string why = refusal(name, image, link.board_info().board_id, flash); !why.empty()) {
    res.error = std::move(why);
    return res;
  }
  const auto bytes = static_cast<uint32_t>(image.size());
  const uint32_t crc = wire::crc32(image.data(), image.size());

  // The slot the board boots is never touched; the other one receives the image.
  uint32_t slot = host_emu::kNoSlot;
  for (uint32_t i = 0; i < flash.slot_count; ++i) {
    const wire::SlotInfo& s = flash.slots[i];
    if (s.boot && s.image_bytes == bytes && s.image_crc == crc) {
      res.ok = res.unchanged = true;
      res.slot = i;
      res.generation = s.generation;
      return res;
    }
    if (!s.boot && slot == host_emu::kNoSlot) slot = i;
  }
  if (slot == host_emu::kNoSlot) {
    res.error = "the board reports no slot it does not boot from";
    return res;
  }
  res.slot = slot;
  const wire::SlotInfo& target = flash.slots[slot];

  // Erase the sectors the image covers and the one holding the slot's seal
  // (a seal left from an older image would not match, but an erased one is
  // what activation programs).
  const uint32_t sector = flash.sector_bytes;
  const uint32_t image_sectors = (bytes + sector - 1) / sector;
  const uint32_t slot_sectors = target.bytes / sector;
  std::vector<uint32_t> erase;
  for (uint32_t i = 0; i < image_sectors; ++i) erase.push_back(target.offset + i * sector);
  if (image_sectors < slot_sectors) erase.push_back(target.offset + (slot_sectors - 1) * sector);
  for (size_t i = 0; i < erase.size(); ++i) {
    if (link.flash_erase(erase[i], sector) != ddi::Status::ok) {
      res.error = fmt::format("erasing slot {} at flash offset 0x{:08X} failed: {}{}", slot, erase[i],
                              link.last_error(), previous_image(flash));
      return res;
    }
    progress("erase", (i + 1) * uint64_t{sector}, erase.size() * uint64_t{sector});
  }

  const uint32_t chunk = link.max_write_chunk();  // > 0: RemoteLink::open refuses a board payload under 64
  for (uint32_t done = 0; done < bytes;) {
    const uint32_t n = std::min(chunk, bytes - done);
    if (link.flash_write(target.offset + done, image.data() + done, n) != ddi::Status::ok) {
      res.error = fmt::format("writing slot {} at flash offset 0x{:08X} ({} bytes) failed: {}{}", slot,
                              target.offset + done, n, link.last_error(), previous_image(flash));
      return res;
    }
    done += n;
    progress("write", done, bytes);
  }

  std::vector<uint8_t> back(chunk);
  for (uint32_t done = 0; done < bytes;) {
    const uint32_t n = std::min(chunk, bytes - done);
    if (link.flash_read(target.offset + done, back.data(), n) != ddi::Status::ok) {
      res.error = fmt::format("reading slot {} back at flash offset 0x{:08X} failed: {}{}", slot,
                              target.offset + done, link.last_error(), previous_image(flash));
      return res;
    }
    if (std::memcmp(back.data(), image.data() + done, n) != 0) {
      const uint32_t at = static_cast<uint32_t>(
          std::mismatch(back.begin(), back.begin() + n, image.begin() + done).first - back.begin());
      res.error = fmt::format("verify failed: slot {} flash offset 0x{:08X} reads 0x{:02X}, the image has 0x{:02X}{}",
                              slot, target.offset + done + at, back[at], image[done + at], previous_image(flash));
      return res;
    }
    done += n;
    progress("verify", done, bytes);
  }

  if (link.flash_activate(slot, bytes, crc, &res.generation) != ddi::Status::ok) {
    res.error = fmt::format("activating slot {} failed (the previous image still boots): {}", slot, link.last_error());
    return res;
  }
  if (link.flash_info(&flash) != ddi::Status::ok || !flash.slots[slot].boot) {
    res.error = fmt::format("slot {} was activated but the board does not report booting it", slot);
    return res;
  }
  res.ok = true;
  return res;
}

}  // namespace emdavid_flash
