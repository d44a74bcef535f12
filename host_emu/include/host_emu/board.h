// The emulated board: bus with the address map of hw_regs/board.toml,
// graphics memory, and the device register windows. Every access is checked:
// an unmapped address, a misaligned register access or a memory access past
// the configured size is a bus error carrying the address, never UB.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emdavid_model/model.h"
#include "hw_regs/mmio_device.h"

namespace host_emu {

enum class BusError : uint8_t { none, unmapped, misaligned, out_of_range };
const char* to_string(BusError e);

struct BusResult {
  BusError error = BusError::none;
  uint32_t addr = 0;  // faulting address when error != none
  bool ok() const { return error == BusError::none; }
};

struct BoardParams {
  uint32_t gmem_bytes = 64u << 20;  // graphics memory, bytes; multiple of 4 KiB, <= kGmemMaxBytes
  emdavid::Params emdavid{};         // rasterizer model parameters (fixed-point formats, timing)
};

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

  uint8_t* gmem() { return gmem_.data(); }
  uint32_t gmem_bytes() const { return static_cast<uint32_t>(gmem_.size()); }
  emdavid::Model& emdavid() { return *emdavid_; }
  const BoardParams& params() const { return params_; }

 private:
  struct Window;
  Window* find_window(uint32_t addr, uint32_t* offset);

  BoardParams params_;
  std::vector<uint8_t> gmem_;
  std::unique_ptr<emdavid::Model> emdavid_;
  std::unique_ptr<hw::MmioDevice> control_;
  uint32_t scratch_ = 0;
};

}  // namespace host_emu
