// Cycle model: register decoding and the two-stage setup/span pipeline (the
// overlap rules are in timing.h).
#include "timing.h"

#include <algorithm>
#include <stdexcept>

#include "hw_regs/emdavid_regs.h"

namespace emdavid {

DramTiming DramTiming::decode(uint32_t mem_timing) {
  namespace f = hw::emdavid::MEM_TIMING;
  return {f::LATENCY.get(mem_timing), f::BYTES_PER_CYCLE.get(mem_timing)};
}

std::string DramTiming::check() const {
  if (bytes_per_cycle == 0) return "MEM_TIMING.BYTES_PER_CYCLE is 0 (must be 1..255)";
  return {};
}

SetupTiming SetupTiming::decode(uint32_t setup_timing) {
  namespace f = hw::emdavid::SETUP_TIMING;
  return {f::SETUP_CYCLES.get(setup_timing), f::VERTEX_CYCLES.get(setup_timing)};
}

CycleCounter::CycleCounter(const SetupTiming& setup, const DramTiming& dram, uint32_t pipes) : setup_(setup) {
  set_dram(dram);
  set_pipes(pipes);
}

void CycleCounter::set_dram(const DramTiming& dram) {
  if (const std::string why = dram.check(); !why.empty()) throw std::invalid_argument(why);
  dram_ = dram;
}

void CycleCounter::set_pipes(uint32_t pipes) {
  if (pipes < 1 || pipes > 4)
    throw std::invalid_argument("CONTROL.PIPES " + std::to_string(pipes) + " is outside 1..4");
  pipes_ = pipes;
}

void CycleCounter::begin_triangle(uint32_t vertices) {
  close_triangle();
  // The buffer between the stages holds one triangle: setup may start once
  // the previous triangle has moved on to the span stage.
  setup_done_ = std::max(setup_done_, span_start_) + setup_.setup_cycles + uint64_t{vertices} * setup_.vertex_cycles;
  open_ = true;
}

void CycleCounter::close_triangle() {
  // Work fed while no triangle is open (e.g. cache traffic of a clear) is
  // span-stage work of its own.
  if (!open_ && open_fragments_ == 0 && open_stall_ == 0) return;
  span_start_ = std::max(setup_done_, span_end_);
  span_end_ = span_start_ + (open_fragments_ + pipes_ - 1) / pipes_ + open_stall_;
  open_ = false;
  open_fragments_ = open_stall_ = 0;
}

void CycleCounter::serial(uint64_t busy_cycles, const AccessResult& r) {
  close_triangle();
  const uint64_t stall = dram_.cost(r);
  stall_ += stall;
  span_end_ = std::max(span_end_, setup_done_) + busy_cycles + stall;
  span_start_ = setup_done_ = span_end_;
}

uint64_t CycleCounter::cycles() const {
  return std::max(setup_done_, span_end_) + (open_fragments_ + pipes_ - 1) / pipes_ + open_stall_;
}

void CycleCounter::reset() {
  setup_done_ = span_start_ = span_end_ = 0;
  open_ = false;
  open_fragments_ = open_stall_ = stall_ = 0;
}

}  // namespace emdavid
