// A fake board behind ddi::Link for driver tests: a register file for the
// emDavid and board-control windows, a small graphics memory, and a device
// whose completion behaviour the test picks (instant, slow, stuck, error).
// It records every access in order, and every VB it was rung for, so tests
// can check the handshake sequence and decode what the driver sent.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "ddi/link.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"

namespace fake {

namespace em = hw::emdavid;
namespace bm = hw::board::map;

enum class Behaviour { instant, slow, stuck, error };

struct Event {
  enum Kind { read, write, burst_write, burst_read, wait_irq } kind;
  uint32_t addr;
  uint32_t value;    // written value or burst length
  bool device_busy;  // the fake device was BUSY when the access happened
};

class FakeBoard final : public ddi::Link {
 public:
  explicit FakeBoard(uint32_t gmem_bytes = 8u << 20) : gmem_(gmem_bytes, 0) { soft_reset(); }

  Behaviour behaviour = Behaviour::instant;
  uint32_t slow_us = 5000;  // completion delay of Behaviour::slow
  em::ErrorCode error_code = em::ErrorCode::BAD_REGISTER;
  uint32_t error_info = 24;
  uint32_t id = em::ID::kReset;
  uint32_t version = em::VERSION::kReset;
  uint32_t board_id = hw::board::BOARD_ID::kReset;
  bool refuse_bursts = false;  // every burst is a bus error

  std::vector<Event> events;
  std::vector<std::vector<uint32_t>> vbs;  // words of every VB rung, in order
  uint32_t commands = 0;                   // COMMAND words written, OR-ed

  uint8_t* gmem() { return gmem_.data(); }
  uint32_t reg(uint32_t offset) const {
    auto it = regs_.find(offset);
    return it == regs_.end() ? 0 : it->second;
  }
  bool busy() const { return em::STATUS::BUSY.get(regs_.at(em::STATUS::kOffset)) != 0; }

  ddi::Status read32(uint32_t addr, uint32_t* value) override {
    progress();
    log(Event::read, addr, 0);
    if (addr >= bm::kBoardBase && addr < bm::kBoardBase + hw::board::kWindowBytes) {
      const uint32_t off = addr - bm::kBoardBase;
      *value = off == hw::board::BOARD_ID::kOffset    ? board_id
               : off == hw::board::GMEM_SIZE::kOffset ? static_cast<uint32_t>(gmem_.size())
                                                      : 0;
      return ddi::Status::ok;
    }
    if (!in_emdavid(addr)) return bus_error(addr);
    const uint32_t off = addr - bm::kEmdavidBase;
    *value = off == em::ID::kOffset ? id : off == em::VERSION::kOffset ? version : reg(off);
    return ddi::Status::ok;
  }

  ddi::Status write32(uint32_t addr, uint32_t value) override {
    progress();
    log(Event::write, addr, value);
    if (!in_emdavid(addr)) return bus_error(addr);
    const uint32_t off = addr - bm::kEmdavidBase;
    if (off == em::INT_STATUS::kOffset) {
      regs_[off] &= ~value;
      if (em::INT_STATUS::ERROR.get(value)) {
        regs_[em::STATUS::kOffset] &= ~(em::STATUS::ERROR.mask() | em::STATUS::ERROR_CODE.mask());
      }
    } else if (off == em::CONTROL::kOffset && em::CONTROL::SOFT_RESET.get(value)) {
      soft_reset();
    } else if (off == em::DOORBELL::kOffset) {
      const uint32_t a = reg(em::VB_ADDR::kOffset), n = reg(em::VB_LEN::kOffset);
      std::vector<uint32_t> words(n / 4);
      std::memcpy(words.data(), gmem_.data() + a, n);
      vbs.push_back(words);
      start(em::INT_STATUS::VB_DONE.mask());
    } else if (off == em::COMMAND::kOffset) {
      commands |= value;
      start(em::COMMAND::FRAME_END.get(value) ? em::INT_STATUS::FRAME_DONE.mask()
                                              : em::INT_STATUS::CMD_DONE.mask());
    } else {
      regs_[off] = value;
    }
    return ddi::Status::ok;
  }

  ddi::Status burst_write(uint32_t addr, const void* src, uint32_t bytes) override {
    progress();
    log(Event::burst_write, addr, bytes);
    if (refuse_bursts || addr > gmem_.size() || bytes > gmem_.size() - addr) return bus_error(addr);
    std::memcpy(gmem_.data() + addr, src, bytes);
    return ddi::Status::ok;
  }

  ddi::Status burst_read(uint32_t addr, void* dst, uint32_t bytes) override {
    progress();
    log(Event::burst_read, addr, bytes);
    if (addr > gmem_.size() || bytes > gmem_.size() - addr) return bus_error(addr);
    std::memcpy(dst, gmem_.data() + addr, bytes);
    return ddi::Status::ok;
  }

  ddi::Status wait_irq(uint32_t timeout_us, bool* asserted) override {
    log(Event::wait_irq, 0, timeout_us);
    progress();
    if (!line()) std::this_thread::sleep_for(std::chrono::microseconds(timeout_us));
    progress();
    *asserted = line();
    return ddi::Status::ok;
  }

  const char* last_error() const override { return error_.c_str(); }
  const char* name() const override { return "fake"; }

 private:
  using Clock = std::chrono::steady_clock;

  static bool in_emdavid(uint32_t addr) {
    return addr >= bm::kEmdavidBase && addr < bm::kEmdavidBase + em::kWindowBytes && addr % 4 == 0;
  }
  ddi::Status bus_error(uint32_t addr) {
    error_ = "fake bus error at " + std::to_string(addr);
    return ddi::Status::bus_error;
  }
  void log(Event::Kind k, uint32_t addr, uint32_t value) {
    events.push_back({k, addr, value, regs_.count(em::STATUS::kOffset) && busy()});
  }
  bool line() const { return (reg(em::INT_STATUS::kOffset) & reg(em::INT_ENABLE::kOffset)) != 0; }

  void soft_reset() {
    regs_.clear();
    regs_[em::STATUS::kOffset] = 0;
    pending_ = 0;
  }

  void start(uint32_t done_bit) {
    regs_[em::STATUS::kOffset] = em::STATUS::BUSY.mask();
    pending_ = done_bit;
    started_ = Clock::now();
    if (behaviour == Behaviour::instant || behaviour == Behaviour::error) progress();
  }

  // Moves the device on: completes or fails the pending job per behaviour.
  void progress() {
    if (!pending_) return;
    if (behaviour == Behaviour::stuck) return;
    if (behaviour == Behaviour::slow && Clock::now() - started_ < std::chrono::microseconds(slow_us)) return;
    if (behaviour == Behaviour::error) {
      regs_[em::STATUS::kOffset] = em::STATUS::ERROR.mask() | em::STATUS::ERROR_CODE.put(error_code);
      regs_[em::ERROR_INFO::kOffset] = error_info;
      regs_[em::INT_STATUS::kOffset] |= em::INT_STATUS::ERROR.mask();
    } else {
      uint32_t st = 0;
      if (pending_ == em::INT_STATUS::VB_DONE.mask()) st |= em::STATUS::VB_DONE.mask();
      if (pending_ == em::INT_STATUS::FRAME_DONE.mask()) st |= em::STATUS::FRAME_DONE.mask();
      regs_[em::STATUS::kOffset] = st;
      regs_[em::INT_STATUS::kOffset] |= pending_;
    }
    pending_ = 0;
  }

  std::vector<uint8_t> gmem_;
  std::map<uint32_t, uint32_t> regs_;
  uint32_t pending_ = 0;
  Clock::time_point started_{};
  std::string error_;
};

}  // namespace fake
