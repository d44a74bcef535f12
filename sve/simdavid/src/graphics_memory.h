// simDavid's graphics memory: one linear byte-addressed space, like the
// board's (the first allocation, normally the first surface's colour
// buffer, is at address 0), holding colour, depth/stencil buffers and
// texture levels at real addresses. Every texel, colour and depth access
// of the back end goes through here, so the memory traces (Dinero IV din,
// one file per stream) and the byte counts see exactly what a memory
// system behind the pipeline would.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "simdavid/counts.h"

namespace simdavid {

enum class Stream : uint8_t { texture, color, depth };
inline constexpr int kStreams = 3;
const char* stream_name(Stream s);

// Buffered writer of Dinero IV extended din lines "label address size"
// (label 0 = read, 1 = write; address and size in hex). Throws std::runtime_error
// naming the file when it cannot be opened or written.
class DinWriter {
 public:
  explicit DinWriter(const std::string& path);
  ~DinWriter();
  DinWriter(const DinWriter&) = delete;
  DinWriter& operator=(const DinWriter&) = delete;
  void access(bool write, uint32_t addr, uint32_t bytes) {
    if (used_ + kMaxLine > sizeof buffer_) drain();
    used_ += format(buffer_ + used_, write, addr, bytes);
  }
  void flush();

 private:
  static constexpr size_t kMaxLine = 24;
  static size_t format(char* out, bool write, uint32_t addr, uint32_t bytes);
  void drain();
  std::string path_;
  std::FILE* file_ = nullptr;
  size_t used_ = 0;
  char buffer_[1 << 16];
};

class Memory {
 public:
  // din_base "" = no traces; else <din_base>.<stream>.din per stream.
  Memory(uint64_t bytes, const std::string& din_base, OpCounts* counts);
  ~Memory();
  Memory(const Memory&) = delete;
  Memory& operator=(const Memory&) = delete;

  // First fit, `align` a power of two. Throws std::length_error when no gap fits.
  uint32_t allocate(uint32_t bytes, uint32_t align);
  void release(uint32_t addr);
  uint64_t size() const { return size_; }

  uint8_t* at(uint32_t addr) { return bytes_ + addr; }
  const uint8_t* at(uint32_t addr) const { return bytes_ + addr; }

  // An access of the pipeline: counted in mem_*_bytes and traced.
  void read(Stream s, uint32_t addr, uint32_t bytes) {
    counts_->mem_read_bytes += bytes;
    if (din_[static_cast<int>(s)]) din_[static_cast<int>(s)]->access(false, addr, bytes);
  }
  void write(Stream s, uint32_t addr, uint32_t bytes) {
    counts_->mem_write_bytes += bytes;
    if (din_[static_cast<int>(s)]) din_[static_cast<int>(s)]->access(true, addr, bytes);
  }
  // `n` writes of `bytes` at addr, addr + bytes, ...: the same counts and
  // trace lines as n calls of write().
  void write_run(Stream s, uint32_t addr, uint32_t bytes, uint32_t n) {
    counts_->mem_write_bytes += uint64_t{bytes} * n;
    if (DinWriter* d = din_[static_cast<int>(s)].get())
      for (uint32_t k = 0; k < n; ++k) d->access(true, addr + k * bytes, bytes);
  }
  void flush_traces();

 private:
  uint64_t size_;
  // map_huge (huge_pages.h): the kernel's zero pages, so an unused 64 MiB
  // costs nothing, and a surface's first touch a few faults.
  uint8_t* bytes_;
  std::map<uint32_t, uint32_t> blocks_;  // allocated: address -> bytes
  uint64_t touched_ = 0;  // bytes below this may have been used; above is still the mapping's zero
  std::unique_ptr<DinWriter> din_[kStreams];
  OpCounts* counts_;
};

}  // namespace simdavid
