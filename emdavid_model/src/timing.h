// The cycle model's pieces: what DRAM, triangle setup and the pixel pipes
// cost, and the accumulator the span routine feeds while the functional core
// renders. It only adds up time; it never sees a pixel.
//
// Overlap assumptions (a two-stage pipeline with a one-triangle buffer):
//  - Setup of triangle i (SETUP_CYCLES + vertices * VERTEX_CYCLES) starts when
//    setup of i-1 is done and i-1 has left the buffer for the span stage, so
//    it overlaps the spans of i-1 and only shows when it is longer.
//  - The span stage of triangle i starts when its setup is done and the spans
//    of i-1 are finished; it takes ceil(fragments / PIPES) cycles plus its
//    stalls. A culled triangle costs its setup only.
//  - Every DRAM transfer (line fill, write-back, uncached access) stalls the
//    pipe for LATENCY per transfer plus ceil(bytes / BYTES_PER_CYCLE): no
//    hit-under-miss, no write buffer, latencies of one access serialise.
//  - Serial work (clears, flushes, frame end) waits for the pipeline to drain
//    and nothing overlaps it.
#pragma once

#include <cstdint>
#include <string>

#include "cache.h"
#include "hw_regs/emdavid_regs.h"

namespace emdavid {

// MEM_TIMING.
struct DramTiming {
  uint32_t latency = hw::emdavid::MEM_TIMING::LATENCY.get(hw::emdavid::MEM_TIMING::kReset);  // cycles to first beat
  uint32_t bytes_per_cycle = hw::emdavid::MEM_TIMING::BYTES_PER_CYCLE.get(hw::emdavid::MEM_TIMING::kReset);  // 1..255

  static DramTiming decode(uint32_t mem_timing);
  std::string check() const;  // empty, or names the bad field and value

  uint64_t cost(const AccessResult& r) const {
    if (r.transfers == 0) return 0;
    return uint64_t{r.transfers} * latency + (uint64_t{r.dram_bytes} + bytes_per_cycle - 1) / bytes_per_cycle;
  }
  uint64_t line_fill_cycles(uint32_t line_bytes) const { return cost({false, false, 1, line_bytes}); }
};

// SETUP_TIMING.
struct SetupTiming {
  // Defaults are the register's reset values, so the two cannot drift apart.
  uint32_t setup_cycles = hw::emdavid::SETUP_TIMING::SETUP_CYCLES.get(hw::emdavid::SETUP_TIMING::kReset);  // per triangle
  uint32_t vertex_cycles = hw::emdavid::SETUP_TIMING::VERTEX_CYCLES.get(hw::emdavid::SETUP_TIMING::kReset);  // per vertex record

  static SetupTiming decode(uint32_t setup_timing);
};

class CycleCounter {
 public:
  // pipes: CONTROL.PIPES, 1..4 (throws std::invalid_argument otherwise).
  explicit CycleCounter(const SetupTiming& setup = {}, const DramTiming& dram = {}, uint32_t pipes = 1);

  // Timing registers may change between triangles; the new values apply from
  // the next call on.
  void set_setup(const SetupTiming& setup) { setup_ = setup; }
  void set_dram(const DramTiming& dram);  // throws std::invalid_argument when dram.check() fails
  const DramTiming& dram() const { return dram_; }
  void set_pipes(uint32_t pipes);

  // Starts triangle setup for a triangle of `vertices` records; closes the
  // previous triangle.
  void begin_triangle(uint32_t vertices);
  void fragments(uint64_t n) { open_fragments_ += n; }
  // Stall of a cache access (or of anything else going to DRAM) made by the
  // span stage of the current triangle (or, with none open, of work that
  // runs after the last one).
  void memory(const AccessResult& r) {
    if (r.transfers == 0) return;
    const uint64_t c = dram_.cost(r);
    open_stall_ += c;
    stall_ += c;
  }
  // Work that drains the pipeline first: busy cycles plus the DRAM cost of
  // what it moved (e.g. the write-backs of Cache::flush()).
  void serial(uint64_t busy_cycles, const AccessResult& r = {});

  uint64_t cycles() const;        // since reset, including the open triangle
  uint64_t stall_cycles() const { return stall_; }
  void reset();

 private:
  void close_triangle();

  SetupTiming setup_;
  DramTiming dram_;
  uint32_t pipes_ = 1;
  uint64_t setup_done_ = 0;       // when the open (or last) triangle's setup finishes
  uint64_t span_start_ = 0;       // span start of the last closed triangle
  uint64_t span_end_ = 0;         // span end of the last closed triangle
  bool open_ = false;
  uint64_t open_fragments_ = 0, open_stall_ = 0;
  uint64_t stall_ = 0;
};

// A unit's path to graphics memory as the cycle model sees it: the access
// goes through the unit's cache and the DRAM cost of the outcome stalls the
// pipe. Without a cache nothing is modelled (the functional access happens
// elsewhere either way); without a counter only the cache statistics move.
struct MemoryPort {
  Cache* cache = nullptr;
  CycleCounter* cycles = nullptr;

  void access(uint32_t addr, bool write, uint32_t bytes) const {
    if (cache == nullptr) return;
    const AccessResult r = cache->access(addr, write, bytes);
    if (cycles != nullptr) cycles->memory(r);
  }
};

// Frames per second a frame of `cycles_per_frame` device cycles allows.
inline double frames_per_second(uint64_t cycles_per_frame, double clock_hz = 100e6) {
  return cycles_per_frame ? clock_hz / static_cast<double>(cycles_per_frame) : 0.0;
}

}  // namespace emdavid
