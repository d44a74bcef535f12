// The board's configuration flash: an emulated NOR chip, the layout of two
// image slots on it, the image format, and the boot selection.
//
// Strategy: the NOR device (Flash) knows only sectors, erase and program; the
// layout functions below it (format, scan_slots, activate, check_host_access)
// are the board's boot loader policy written on top of those two primitives,
// so a power cut can only ever leave states that real NOR could be left in.
// An update never touches the slot the board boots: the host writes the
// other slot, the board verifies it and only then programs its seal, one
// 16-byte record whose CRC makes a half-programmed seal read as "not sealed".
// docs/FLASH.md explains the layout and why every cut point is safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace host_emu {

struct FlashParams {
  uint32_t sector_bytes = 64u << 10;  // erase unit, bytes; power of two, 4 KiB .. 1 MiB
  uint32_t sector_count = 64;         // sectors on the chip; odd counts leave the last one unused; 3 .. 4096
};

// Empty when params describe a chip that can be built, else the reason naming the bad value.
std::string check(const FlashParams& params);

// The same values as the wire's FlashKind (the detail of a flash_error reply).
enum class FlashError : uint8_t {
  none = 0,
  out_of_range = 1,     // the range leaves the chip (activate: no such slot; addr is the slot)
  misaligned = 2,       // an erase that does not start and end on sector boundaries
  not_erased = 3,       // a program that would need a bit to go from 0 to 1
  write_protected = 4,  // the slot table, the booted slot or a seal, written from outside the boot loader
  verify_failed = 5,    // activate: header, board ID, length or CRC do not check
  power_lost = 6,       // the simulated supply was cut; nothing more is written
  io = 7,               // the backing file did not take the bytes; the chip was not changed (FlashResult::os_error)
};
const char* to_string(FlashError e);

struct FlashResult {
  FlashError error = FlashError::none;
  uint32_t addr = 0;  // flash offset the failure concerns (io: the first byte the file did not take)
  int os_error = 0;   // io: errno of the failed write (0: the file took no bytes and gave no reason)
  bool ok() const { return error == FlashError::none; }
};

// Simulated power loss: once either budget is spent, nothing more reaches the
// array and every erase or program answers power_lost. An operation that
// runs out of byte budget half way is applied up to that byte (a program
// writes its first bytes; an erase clears the start of its sector and leaves
// the rest as it was), which is how an interrupted NOR operation looks.
struct PowerBudget {
  uint32_t operations = UINT32_MAX;  // erases + programs that may start
  uint64_t bytes = UINT64_MAX;       // bytes erased + programmed
};

// NOR semantics: erase sets a whole sector to 0xFF; program can only clear
// bits. Real NOR ANDs a program over unerased bits silently; this chip
// refuses such a program (not_erased, nothing written) so a mis-sequenced
// update shows up as an error instead of as a corrupt image later.
class Flash {
 public:
  // An erased chip in memory (not even the slot table: see formatted()).
  explicit Flash(const FlashParams& params = {});
  // A chip in memory as it leaves the factory: erased, slot table written.
  static Flash formatted(const FlashParams& params = {});
  // The chip persisted in `path`: a missing file is created erased and
  // formatted (temp file + rename), an existing one must have the size of
  // params. Every erase/program writes the bytes it changes to the file in
  // place first and changes the chip only when the file took them all, so a
  // killed board process leaves the file as a power cut would leave the chip,
  // and a failed write (disk full, I/O error, file-size limit) answers io
  // with the chip as it was; the file then holds at most a prefix of the
  // operation's bytes, as after a power cut during it. Throws
  // std::runtime_error naming the file and the reason.
  static Flash open_file(const std::string& path, const FlashParams& params = {});

  Flash(Flash&&) noexcept;
  Flash& operator=(Flash&&) noexcept;
  Flash(const Flash&) = delete;
  Flash& operator=(const Flash&) = delete;
  ~Flash();

  const FlashParams& params() const { return params_; }
  const std::string& path() const { return path_; }  // the backing file; empty for a chip in memory
  uint32_t bytes() const { return params_.sector_bytes * params_.sector_count; }

  FlashResult read(uint32_t offset, void* dst, uint32_t n) const;
  // [offset, offset + n) must be whole sectors.
  FlashResult erase(uint32_t offset, uint32_t n);
  FlashResult program(uint32_t offset, const void* src, uint32_t n);

  void set_power_budget(const PowerBudget& budget) { budget_ = budget; }
  // What is left of it (tests count an update's operations with it).
  const PowerBudget& power_budget() const { return budget_; }
  bool powered() const { return budget_.operations > 0 && budget_.bytes > 0; }
  // The array as it is now (what the chip holds after a power cut).
  const std::vector<uint8_t>& contents() const { return array_; }
  // A chip holding `contents`, powered again: a reboot after a power cut.
  static Flash with_contents(const FlashParams& params, std::vector<uint8_t> contents);

 private:
  // Spends budget for an operation of n bytes; returns how many of them happen.
  uint32_t spend(uint32_t n);
  // Writes n bytes to the backing file at offset (src == nullptr: erased
  // bytes); io with the first byte not written and errno when it fails.
  FlashResult persist(uint32_t offset, const uint8_t* src, uint32_t n);

  FlashParams params_;
  std::string path_;
  std::vector<uint8_t> array_;
  PowerBudget budget_;
  int fd_ = -1;  // backing file, or -1 for a chip in memory
};

// ---- layout: sector 0 holds the slot table, the rest two equal slots ------

inline constexpr uint32_t kSlotCount = 2;
inline constexpr uint32_t kImageHeaderBytes = 64;
inline constexpr uint32_t kSealBytes = 16;  // at the very end of each slot
inline constexpr uint32_t kImageFormatVersion = 1;

struct SlotRange {
  uint32_t offset = 0;  // flash offset of the slot's first byte (its image header)
  uint32_t bytes = 0;   // whole slot, seal included
  uint32_t capacity() const { return bytes - kSealBytes; }  // largest image (header + payload)
  uint32_t seal_offset() const { return offset + bytes - kSealBytes; }
};

// Slot i covers sectors [1 + i*n, 1 + (i+1)*n), n = (sector_count - 1) / 2.
SlotRange slot_range(const FlashParams& params, uint32_t slot);

// Writes the slot table to an erased chip (a factory step; Flash::open_file
// does it for a new file). Fails if sector 0 is not erased.
FlashResult format(Flash& flash);
// Empty when sector 0 holds the slot table of flash.params(), else what differs.
std::string check_format(const Flash& flash);

// ---- image: a 64-byte header, then the payload (bitstream or firmware) ----
//
//   u32 magic 'EDIM'   u16 format version   u16 header bytes (64)
//   u32 board ID (BOARD_ID register word: CODE << 16 | KIND)
//   u32 payload bytes  u32 payload CRC-32   u32 image version
//   char build info[32] (NUL padded)   u32 reserved (0)   u32 header CRC-32
// All little endian. An image file is exactly header + payload.

inline constexpr uint32_t kImageMagic = 0x4D494445;  // "EDIM"
inline constexpr uint32_t kBuildInfoMaxBytes = 31;    // the header's char[32], NUL padded

struct ImageHeader {
  uint32_t board_id = 0;
  uint32_t payload_bytes = 0;
  uint32_t payload_crc = 0;
  uint32_t version = 0;
  std::string build_info;  // at most kBuildInfoMaxBytes survive encoding
  uint32_t image_bytes() const { return kImageHeaderBytes + payload_bytes; }
};

// Header + payload, CRCs filled in.
std::vector<uint8_t> make_image(uint32_t board_id, uint32_t version, const std::string& build_info,
                                const uint8_t* payload, uint32_t payload_bytes);

enum class ImageError : uint8_t { none, truncated, bad_magic, bad_version, bad_header_crc, size_mismatch, bad_payload_crc };
const char* to_string(ImageError e);

// Decodes and checks a header (the first kImageHeaderBytes of `bytes`); when
// the whole image is given (n >= header + payload), also its size and payload CRC.
ImageError parse_image(const uint8_t* bytes, size_t n, ImageHeader* header, bool header_only = false);

// ---- boot selection ------------------------------------------------------

enum class SlotState : uint8_t {
  empty = 0,     // header erased
  written = 1,   // image verifies, not sealed yet
  bootable = 2,  // image verifies and the seal matches it
  corrupt = 3,   // anything else: bad header or CRC, foreign board ID, torn seal
};
const char* to_string(SlotState s);

struct SlotStatus {
  SlotState state = SlotState::empty;
  uint32_t boot_seq = 0;   // from the seal; bootable slots only
  uint32_t image_crc = 0;  // CRC-32 of header + payload, when the image checks
  ImageHeader header;      // decoded when the header checks
};

inline constexpr uint32_t kNoSlot = 0xFFFFFFFFu;

struct BootStatus {
  SlotStatus slots[kSlotCount];
  uint32_t boot_slot = kNoSlot;  // the bootable slot with the highest boot_seq
};

// What the boot loader finds: every slot verified (header, board ID, payload
// CRC, seal) and the newest bootable one selected.
BootStatus scan_slots(const Flash& flash, uint32_t board_id);

// The boot loader's selection in one line, as the board logs it at start-up:
// "slot 1: image version 7 \"build\" for board 0xB0A20000, 4160 bytes, CRC-32
// 0x1234ABCD, generation 2", or "no bootable image (slot 0 empty, slot 1
// corrupt)".
std::string describe_boot(const BootStatus& boot);

enum class HostOp : uint8_t { erase, program };
// The boot loader's guard for erase/program requests from the host: refuses
// the slot table, the slot the board boots and (for a program) any seal;
// out_of_range for a range off the chip. Reads are never restricted.
FlashResult check_host_access(const Flash& flash, const BootStatus& boot, HostOp op, uint32_t offset, uint32_t n);

// Verifies `slot` again (it must hold an image of image_bytes with CRC-32
// image_crc over header + payload, built for board_id) and seals it with the
// next boot sequence number, so the next scan boots it. Activating the booted
// slot again succeeds without a write (a retried request); any other sealed
// slot is verify_failed (it must be erased and written first).
FlashResult activate(Flash& flash, uint32_t board_id, uint32_t slot, uint32_t image_bytes, uint32_t image_crc,
                     uint32_t* boot_seq);

}  // namespace host_emu
