// The emulated board: bus with the address map of hw_regs/board.toml,
// graphics memory, and the device register windows. Every access is checked:
// an unmapped address, a misaligned register access or a memory access past
// the configured size is a bus error carrying the address, never UB.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "emdavid_model/model.h"
#include "hw_regs/mmio_device.h"

namespace host_emu {

// register_burst: a burst aimed at a register window (bursts are memory only).
enum class BusError : uint8_t { none, unmapped, misaligned, out_of_range, register_burst };
const char* to_string(BusError e);

struct BusResult {
  BusError error = BusError::none;
  uint32_t addr = 0;  // faulting address when error != none
  bool ok() const { return error == BusError::none; }
};

struct BoardParams {
  uint32_t gmem_bytes = 64u << 20;  // graphics memory, bytes; multiple of 4 KiB, <= kGmemMaxBytes
  emdavid::Params emdavid{};         // rasterizer model parameters (fixed-point formats, timing)
  // Where the display's sink writes each flipped frame as frame_NNNNNN.ppm;
  // empty: frames are shown to nobody (the flip still happens and counts).
  std::string display_dir;
};

// Empty when params describe a board that can be built, else the reason
// naming the bad value. Board's constructor throws std::invalid_argument
// with this text; firmware-style callers (links/) check first.
std::string check(const BoardParams& params);

class Board {
 public:
  explicit Board(const BoardParams& params = {});
  ~Board();
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  BusResult read32(uint32_t addr, uint32_t* value);
  BusResult write32(uint32_t addr, uint32_t value);
  BusResult burst_read(uint32_t addr, void* dst, uint32_t bytes);
  BusResult burst_write(uint32_t addr, const void* src, uint32_t bytes);
  bool irq() const;
  void reset();
  // The display head: shows the buffer SCANOUT_* describe (the board-control
  // window calls it on FLIP). False when the buffer lies outside graphics
  // memory or the stride is too small for a row; the frame is then not shown.
  bool scan_out(uint32_t addr, uint32_t stride, bool rgb565);
  uint32_t frames_shown() const { return frames_shown_; }

  uint8_t* gmem() { return gmem_.get(); }
  uint32_t gmem_bytes() const { return params_.gmem_bytes; }
  emdavid::Model& emdavid() { return *emdavid_; }
  const BoardParams& params() const { return params_; }

 private:
  // One register window of the address map; device == nullptr is a window
  // reserved for a device this board does not have (its accesses are unmapped).
  struct Window {
    uint32_t base = 0, bytes = 0;
    hw::MmioDevice* device = nullptr;
  };
  BusResult check_register(uint32_t addr, hw::MmioDevice** device, uint32_t* offset);
  BusResult check_burst(uint32_t addr, uint32_t bytes);
  BusResult check_memory(uint32_t addr, uint32_t bytes) const;

  BoardParams params_;
  // From calloc: the kernel maps zeroed pages on first touch, so a board
  // costs the memory a program uses, not its configured size, and opening
  // one (every eglInitialize) stays cheap.
  struct FreeDeleter {
    void operator()(uint8_t* p) const { std::free(p); }
  };
  std::unique_ptr<uint8_t[], FreeDeleter> gmem_;
  std::unique_ptr<emdavid::Model> emdavid_;
  std::unique_ptr<hw::MmioDevice> control_;
  Window windows_[4];
  uint32_t frames_shown_ = 0;
  bool sink_failure_reported_ = false;
};

}  // namespace host_emu
