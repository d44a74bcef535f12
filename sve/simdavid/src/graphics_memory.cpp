// Graphics memory, its allocator and the din writers (graphics_memory.h).
#include "graphics_memory.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>

#include "huge_pages.h"

namespace simdavid {

const char* stream_name(Stream s) {
  switch (s) {
    case Stream::texture: return "texture";
    case Stream::color: return "color";
    case Stream::depth: return "depth";
  }
  return "?";
}

DinWriter::DinWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot create memory trace " + path + ": " + std::strerror(errno));
}

DinWriter::~DinWriter() {
  try {
    flush();
  } catch (const std::exception&) {
    // A destructor cannot report; flush_traces() is the checked path.
  }
  std::fclose(file_);
}

namespace {

char* put_hex(char* p, uint32_t v) {
  static constexpr char kHex[] = "0123456789abcdef";
  int shift = 28;
  while (shift > 0 && ((v >> shift) & 0xF) == 0) shift -= 4;
  for (; shift >= 0; shift -= 4) *p++ = kHex[(v >> shift) & 0xF];
  return p;
}

}  // namespace

size_t DinWriter::format(char* out, bool write, uint32_t addr, uint32_t bytes) {
  char* p = out;
  *p++ = write ? '1' : '0';
  *p++ = ' ';
  p = put_hex(p, addr);
  *p++ = ' ';
  p = put_hex(p, bytes);
  *p++ = '\n';
  return static_cast<size_t>(p - out);
}

void DinWriter::drain() {
  if (used_ && std::fwrite(buffer_, 1, used_, file_) != used_)
    throw std::runtime_error("cannot write memory trace " + path_ + ": " + std::strerror(errno));
  used_ = 0;
}

void DinWriter::flush() {
  drain();
  if (std::fflush(file_) != 0) throw std::runtime_error("cannot write memory trace " + path_ + ": " + std::strerror(errno));
}

Memory::Memory(uint64_t bytes, const std::string& din_base, OpCounts* counts) : size_(bytes), counts_(counts) {
  if (bytes > (uint64_t{1} << 32)) throw std::invalid_argument("graphics memory is limited to 4 GiB (32-bit addresses)");
  bytes_ = static_cast<uint8_t*>(map_huge(bytes ? bytes : 1));
  try {
    if (!din_base.empty())
      for (int s = 0; s < kStreams; ++s)
        din_[s] = std::make_unique<DinWriter>(din_base + "." + stream_name(static_cast<Stream>(s)) + ".din");
  } catch (...) {
    unmap_huge(bytes_, size_ ? size_ : 1);
    throw;
  }
}

Memory::~Memory() { unmap_huge(bytes_, size_ ? size_ : 1); }

uint32_t Memory::allocate(uint32_t bytes, uint32_t align) {
  if (bytes == 0) bytes = 1;
  uint64_t candidate = 0;
  for (const auto& [addr, len] : blocks_) {
    if (candidate + bytes <= addr) break;
    candidate = (uint64_t{addr} + len + align - 1) & ~uint64_t{align - 1};
  }
  if (candidate + bytes > size_)
    throw std::length_error("simDavid graphics memory full: " + std::to_string(bytes) + " bytes do not fit into " +
                            std::to_string(size_));
  const auto addr = static_cast<uint32_t>(candidate);
  blocks_.emplace(addr, bytes);
  // Only reused memory needs zeroing: writing never-used pages would fault
  // them all in (a 640x480 surface costs more to zero than to draw).
  if (candidate < touched_)
    std::memset(at(addr), 0, static_cast<size_t>(std::min<uint64_t>(bytes, touched_ - candidate)));
  touched_ = std::max<uint64_t>(touched_, candidate + bytes);
  return addr;
}

void Memory::release(uint32_t addr) { blocks_.erase(addr); }

void Memory::flush_traces() {
  for (auto& d : din_)
    if (d) d->flush();
}

}  // namespace simdavid
