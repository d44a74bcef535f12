#include "regfile.h"

#include <cstddef>
#include <iterator>

namespace emdavid {

RegFile::RegFile() {
  row_.fill(-1);
  for (std::size_t i = 0; i < std::size(hw::emdavid::kRegisters); ++i)
    row_[hw::emdavid::kRegisters[i].offset >> 2] = static_cast<int16_t>(i);
  reset();
}

void RegFile::reset() {
  regs_.fill(0);
  for (const auto& r : hw::emdavid::kRegisters) regs_[r.offset >> 2] = r.reset & ~r.self_clear_bits;
}

const hw::RegInfo* RegFile::info(uint32_t offset) const {
  if ((offset & 3) != 0 || offset >= hw::emdavid::kWindowBytes) return nullptr;
  const int16_t i = row_[offset >> 2];
  return i < 0 ? nullptr : &hw::emdavid::kRegisters[i];
}

uint32_t RegFile::store(const hw::RegInfo& r, uint32_t value) {
  const uint32_t v = value & r.defined_bits & ~r.self_clear_bits;
  regs_[r.offset >> 2] = v;
  return v;
}

void RegFile::clear_bits(const hw::RegInfo& r, uint32_t value) {
  regs_[r.offset >> 2] &= ~(value & r.defined_bits);
}

}  // namespace emdavid
