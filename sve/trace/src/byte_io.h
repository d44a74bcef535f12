// Little-endian fixed-width integers, LEB128 varints (signed values zigzag)
// and raw floats: the encodings of the trace format (docs/TRACE.md).
// ByteReader never reads past its end: a short or malformed field throws
// DecodeError naming the position inside the buffer.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace sve::io {

inline void put_u8(std::vector<uint8_t>& out, uint8_t v) { out.push_back(v); }
inline void put_u16(std::vector<uint8_t>& out, uint16_t v) {
  out.push_back(static_cast<uint8_t>(v));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
inline void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 0; s < 32; s += 8) out.push_back(static_cast<uint8_t>(v >> s));
}
inline void put_varint(std::vector<uint8_t>& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<uint8_t>(v));
}
inline void put_zigzag(std::vector<uint8_t>& out, int64_t v) {
  put_varint(out, (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63));
}
inline void put_f32(std::vector<uint8_t>& out, float f) { put_u32(out, std::bit_cast<uint32_t>(f)); }
inline void put_bytes(std::vector<uint8_t>& out, const void* p, std::size_t n) {
  const auto* b = static_cast<const uint8_t*>(p);
  out.insert(out.end(), b, b + n);
}

struct DecodeError : std::runtime_error {
  DecodeError(const std::string& what, std::size_t pos_) : std::runtime_error(what), pos(pos_) {}
  std::size_t pos;
};

class ByteReader {
 public:
  ByteReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t pos() const { return pos_; }
  std::size_t left() const { return size_ - pos_; }
  bool done() const { return pos_ == size_; }

  uint8_t u8() { return need(1, "byte"), data_[pos_++]; }
  uint16_t u16() {
    need(2, "u16");
    uint16_t v = static_cast<uint16_t>(data_[pos_] | data_[pos_ + 1] << 8);
    pos_ += 2;
    return v;
  }
  uint32_t u32() {
    need(4, "u32");
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(data_[pos_ + i]) << (8 * i);
    pos_ += 4;
    return v;
  }
  uint64_t varint() {
    const std::size_t start = pos_;
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (pos_ == size_) throw DecodeError("varint runs past the end", start);
      const uint8_t b = data_[pos_++];
      if (shift == 63 && b > 1) throw DecodeError("varint overflows 64 bits", start);
      v |= static_cast<uint64_t>(b & 0x7F) << shift;
      if (!(b & 0x80)) return v;
    }
    throw DecodeError("varint longer than 10 bytes", start);
  }
  int64_t zigzag() {
    const uint64_t v = varint();
    return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1);
  }
  float f32() { return std::bit_cast<float>(u32()); }
  // `n` bytes, checked against what is left before anything is allocated.
  const uint8_t* bytes(uint64_t n, const char* what) {
    if (n > left()) {
      throw DecodeError(std::string(what) + " of " + std::to_string(n) + " bytes runs past the end (" +
                            std::to_string(left()) + " left)",
                        pos_);
    }
    const uint8_t* p = data_ + pos_;
    pos_ += static_cast<std::size_t>(n);
    return p;
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (left() < n) throw DecodeError(std::string(what) + " runs past the end", pos_);
  }
  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace sve::io
