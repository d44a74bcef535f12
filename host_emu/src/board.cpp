// The emulated board: address decoding, graphics memory and the board-control
// window. Strategy: every access is classified before it touches anything
// (memory, a register window, or a bus error with the faulting address), so a
// bad address from the driver is an answer, never UB in the emulator.
#include "host_emu/board.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

#include "hw_regs/board_regs.h"
#include "hw_regs/board_regs_table.h"
#include "hw_regs/emdavid_regs.h"

namespace host_emu {
namespace {

namespace bm = hw::board::map;
namespace br = hw::board;

// Board control: the registers of board.toml, with reset values and access
// rules taken from the generated table. Offsets inside the window that name
// no register read 0 and ignore writes, like the other devices' windows.
class BoardControl final : public hw::MmioDevice {
 public:
  BoardControl(Board& board, uint32_t gmem_bytes, uint32_t clock_hz)
      : board_(board), gmem_bytes_(gmem_bytes), clock_hz_(clock_hz) {
    reset();
  }

  uint32_t read32(uint32_t offset) override {
    const hw::RegInfo* r = find(offset);
    if (!r || r->access == hw::Access::WO) return 0;
    switch (offset) {
      case br::GMEM_SIZE::kOffset: return br::GMEM_SIZE::BYTES.put(gmem_bytes_);
      case br::CLOCK_HZ::kOffset: return br::CLOCK_HZ::HZ.put(clock_hz_);
      case br::SCRATCH::kOffset: return scratch_;
      case br::IRQ_SOURCES::kOffset: return br::IRQ_SOURCES::EMDAVID.put(board_.emdavid().irq() ? 1 : 0);
      case br::SCANOUT_BASE::kOffset: return scanout_base_;
      case br::SCANOUT_STRIDE::kOffset: return scanout_stride_;
      case br::SCANOUT_FORMAT::kOffset: return br::SCANOUT_FORMAT::FORMAT.put(scanout_format_);
      case br::SCANOUT_STATUS::kOffset:
        return br::SCANOUT_STATUS::FRAMES.put(board_.frames_shown() & br::SCANOUT_STATUS::FRAMES.low_mask()) |
               br::SCANOUT_STATUS::ERROR.put(scanout_error_ ? 1 : 0);
      default: return r->reset;
    }
  }

  void write32(uint32_t offset, uint32_t value) override {
    const hw::RegInfo* r = find(offset);
    if (!r || r->access == hw::Access::RO) return;
    if (offset == br::SCRATCH::kOffset) scratch_ = value & r->defined_bits;
    if (offset == br::BOARD_RESET::kOffset && br::BOARD_RESET::ALL.get(value)) board_.reset();
    if (offset == br::SCANOUT_BASE::kOffset) scanout_base_ = value;
    if (offset == br::SCANOUT_STRIDE::kOffset) scanout_stride_ = value;
    if (offset == br::SCANOUT_FORMAT::kOffset) scanout_format_ = br::SCANOUT_FORMAT::FORMAT.get(value);
    if (offset == br::SCANOUT_FLIP::kOffset && br::SCANOUT_FLIP::FLIP.get(value))
      scanout_error_ = !board_.scan_out(scanout_base_, scanout_stride_, scanout_format_ == br::ScanoutFormat::RGB565);
  }

  bool irq() const override { return false; }
  void reset() override {
    scratch_ = br::SCRATCH::kReset;
    scanout_base_ = br::SCANOUT_BASE::kReset;
    scanout_stride_ = br::SCANOUT_STRIDE::kReset;
    scanout_format_ = br::SCANOUT_FORMAT::FORMAT.get(br::SCANOUT_FORMAT::kReset);
    scanout_error_ = false;
  }

 private:
  static const hw::RegInfo* find(uint32_t offset) {
    for (const hw::RegInfo& r : br::kRegisters)
      if (r.offset == offset) return &r;
    return nullptr;
  }

  Board& board_;
  uint32_t gmem_bytes_;
  uint32_t clock_hz_;
  uint32_t scratch_ = 0;
  uint32_t scanout_base_ = 0, scanout_stride_ = 0;
  br::ScanoutFormat scanout_format_ = br::ScanoutFormat::RGBA8888;
  bool scanout_error_ = false;
};

}  // namespace

const char* to_string(BusError e) {
  switch (e) {
    case BusError::none: return "none";
    case BusError::unmapped: return "unmapped address";
    case BusError::misaligned: return "misaligned access";
    case BusError::out_of_range: return "past the end of graphics memory";
    case BusError::register_burst: return "burst into a register window";
  }
  return "?";
}

std::string check(const BoardParams& p) {
  if (p.gmem_bytes == 0 || p.gmem_bytes % 4096 != 0 || p.gmem_bytes > bm::kGmemMaxBytes)
    return "gmem_bytes = " + std::to_string(p.gmem_bytes) + ": must be a non-zero multiple of 4096 up to " +
           std::to_string(bm::kGmemMaxBytes);
  if (!(p.emdavid.clock_hz >= 1.0 && p.emdavid.clock_hz <= 4294967295.0))
    return "emdavid.clock_hz = " + std::to_string(p.emdavid.clock_hz) + ": must be 1..2^32-1";
  return {};
}

Board::Board(const BoardParams& params) : params_(params) {
  if (const std::string why = check(params); !why.empty()) throw std::invalid_argument("host_emu::Board: " + why);
  gmem_.reset(static_cast<uint8_t*>(std::calloc(params.gmem_bytes, 1)));
  if (!gmem_) throw std::bad_alloc();
  emdavid_ = std::make_unique<emdavid::Model>(gmem_.get(), params.gmem_bytes, params.emdavid);
  control_ = std::make_unique<BoardControl>(*this, params.gmem_bytes,
                                            static_cast<uint32_t>(params.emdavid.clock_hz));
  windows_[0] = {bm::kEmdavidBase, hw::emdavid::kWindowBytes, emdavid_.get()};
  windows_[1] = {bm::kShaderBase, 0, nullptr};
  windows_[2] = {bm::kVolumeBase, 0, nullptr};
  windows_[3] = {bm::kBoardBase, br::kWindowBytes, control_.get()};
  static_assert(bm::kWindowCount == 4);
}

Board::~Board() = default;

BusResult Board::check_memory(uint32_t addr, uint32_t bytes) const {
  const uint32_t size = gmem_bytes();
  if (addr >= bm::kGmemMaxBytes) return {BusError::unmapped, addr};
  if (addr >= size) return {BusError::out_of_range, addr};
  // Report the first byte that does not exist; this also catches a burst
  // whose end wraps past 2^32.
  if (bytes > size - addr) return {BusError::out_of_range, size};
  return {};
}

BusResult Board::check_register(uint32_t addr, hw::MmioDevice** device, uint32_t* offset) {
  for (const Window& w : windows_) {
    if (!w.device || addr < w.base || addr - w.base >= w.bytes) continue;
    if (addr % 4) return {BusError::misaligned, addr};
    *device = w.device;
    *offset = addr - w.base;
    return {};
  }
  return {BusError::unmapped, addr};
}

BusResult Board::read32(uint32_t addr, uint32_t* value) {
  if (addr < bm::kGmemMaxBytes) {
    if (addr % 4) return {BusError::misaligned, addr};
    const BusResult r = check_memory(addr, 4);
    if (r.ok()) std::memcpy(value, gmem_.get() + addr, 4);
    return r;
  }
  hw::MmioDevice* dev = nullptr;
  uint32_t off = 0;
  const BusResult r = check_register(addr, &dev, &off);
  if (r.ok()) *value = dev->read32(off);
  return r;
}

BusResult Board::write32(uint32_t addr, uint32_t value) {
  if (addr < bm::kGmemMaxBytes) {
    if (addr % 4) return {BusError::misaligned, addr};
    const BusResult r = check_memory(addr, 4);
    if (r.ok()) std::memcpy(gmem_.get() + addr, &value, 4);
    return r;
  }
  hw::MmioDevice* dev = nullptr;
  uint32_t off = 0;
  const BusResult r = check_register(addr, &dev, &off);
  if (r.ok()) dev->write32(off, value);
  return r;
}

// Bursts move graphics memory only; one aimed at a register window is its
// own error kind, so the message tells a driver bug from a wild address.
BusResult Board::check_burst(uint32_t addr, uint32_t bytes) {
  if (addr < bm::kGmemMaxBytes) return check_memory(addr, bytes);
  hw::MmioDevice* dev = nullptr;
  uint32_t off = 0;
  const BusResult r = check_register(addr, &dev, &off);
  return r.ok() ? BusResult{BusError::register_burst, addr} : r;
}

BusResult Board::burst_read(uint32_t addr, void* dst, uint32_t bytes) {
  const BusResult r = check_burst(addr, bytes);
  if (r.ok() && bytes) std::memcpy(dst, gmem_.get() + addr, bytes);
  return r;
}

BusResult Board::burst_write(uint32_t addr, const void* src, uint32_t bytes) {
  const BusResult r = check_burst(addr, bytes);
  if (r.ok() && bytes) std::memcpy(gmem_.get() + addr, src, bytes);
  return r;
}

bool Board::irq() const { return emdavid_->irq(); }

bool Board::scan_out(uint32_t addr, uint32_t stride, bool rgb565) {
  const uint32_t mode = br::DISPLAY_MODE::kReset;
  const uint32_t w = br::DISPLAY_MODE::WIDTH.get(mode), h = br::DISPLAY_MODE::HEIGHT.get(mode);
  const uint32_t bpp = rgb565 ? 2 : 4;
  if (addr % 4 || stride < w * bpp || !check_memory(addr, stride * (h - 1) + w * bpp).ok()) return false;
  ++frames_shown_;
  if (params_.display_dir.empty()) return true;
  // PPM, top row first; graphics memory holds the bottom row first.
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06u.ppm", frames_shown_ - 1);
  const std::string header = "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  std::vector<uint8_t> ppm(header.begin(), header.end());
  ppm.reserve(header.size() + size_t{w} * h * 3);
  for (uint32_t row = h; row-- > 0;) {
    const uint8_t* p = gmem_.get() + addr + size_t{row} * stride;
    for (uint32_t x = 0; x < w; ++x, p += bpp) {
      if (rgb565) {  // replicate the top bits into the low ones, as the colour path does
        const uint32_t v = p[0] | (p[1] << 8), r = v >> 11, g = (v >> 5) & 63, b = v & 31;
        ppm.insert(ppm.end(), {static_cast<uint8_t>(r << 3 | r >> 2), static_cast<uint8_t>(g << 2 | g >> 4),
                               static_cast<uint8_t>(b << 3 | b >> 2)});
      } else {
        ppm.insert(ppm.end(), {p[0], p[1], p[2]});
      }
    }
  }
  const std::string path = params_.display_dir + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  const bool written = f && std::fwrite(ppm.data(), 1, ppm.size(), f) == ppm.size();
  if (f) std::fclose(f);
  if (!written && !sink_failure_reported_) {  // the frame was shown; only its copy is lost
    std::fprintf(stderr, "emdavid board: cannot write display frame %s\n", path.c_str());
    sink_failure_reported_ = true;
  }
  return true;
}

void Board::reset() {
  emdavid_->reset();
  control_->reset();
  frames_shown_ = 0;
}

}  // namespace host_emu
