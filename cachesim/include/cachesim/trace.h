// Memory-reference traces: Dinero IV's din text formats and cachesim's own
// binary format, read in batches and written back (docs/CACHESIM.md
// "Trace formats" is the reference for both).
//
// din ("d"): `label address [size]` per line, hexadecimal fields with an
// optional 0x; labels 0 read, 1 write, 2 instruction fetch, 3 misc (handled
// as a read), 4 copy-back, 5 invalidate. Without a size (and always in
// Dinero's strict mode, which ignores everything after the address) the
// address is rounded down to 4 bytes and the size is 4, as Dinero IV does.
// Extended din ("D"): `r|w|i|m|c|v address size`, both hexadecimal.
// Binary (".cst", version 1): a 16-byte header then 12-byte records; see
// kBinaryMagic below.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "cachesim/config.h"

namespace cachesim {

// Dinero IV's access types; the first four are demand accesses (AccessType).
enum class RefKind : uint8_t { read = 0, write = 1, ifetch = 2, misc = 3, copy_back = 4, invalidate = 5 };
inline constexpr int kRefKinds = 6;

inline bool is_demand(RefKind k) { return static_cast<uint8_t>(k) < kAccessTypes; }
inline AccessType access_type(RefKind k) { return static_cast<AccessType>(k); }

struct Ref {
  uint64_t addr = 0;
  uint32_t size = 4;       // bytes; 0 for copy-back / invalidate means the whole cache
  RefKind kind = RefKind::read;
  uint8_t stream = 0;      // binary traces: which stream (cache) the record belongs to, 0 = untagged
  friend bool operator==(const Ref&, const Ref&) = default;
};

enum class TraceFormat : uint8_t {
  din,         // `label address [size]`
  dinero_din,  // Dinero IV -informat d: `label address`, rest of the line ignored
  dinero_ext,  // Dinero IV -informat D: `r|w|i|m|c|v address size`
  binary,      // cachesim binary, version 1
};

// A trace that cannot be read. what() names the file and the line number
// (text) or byte offset (binary) and quotes the offending text.
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Binary format, version 1, all integers little-endian:
//   header: 8 bytes magic, u16 version (1), u16 record size (12), u32 flags (0)
//   record: u64 address, u16 size, u8 kind (RefKind), u8 stream
inline constexpr std::array<char, 8> kBinaryMagic = {'C', 'S', 'I', 'M', 'T', 'R', 'C', '\n'};
inline constexpr uint16_t kBinaryVersion = 1;
inline constexpr size_t kBinaryHeaderBytes = 16;
inline constexpr size_t kBinaryRecordBytes = 12;

class TraceReader {
 public:
  // `path` "-" reads standard input. The format is detected from the first
  // bytes (binary magic, else din) unless given.
  static std::unique_ptr<TraceReader> open(const std::string& path);
  static std::unique_ptr<TraceReader> open(const std::string& path, TraceFormat format);
  // Parses records held in memory (tests); `name` stands for the file in errors.
  static std::unique_ptr<TraceReader> from_string(std::string text, TraceFormat format, std::string name = "<string>");

  virtual ~TraceReader() = default;
  // Fills `out` from the front; returns how many records were read, 0 at the
  // end of the trace. Throws TraceError.
  virtual size_t read(std::span<Ref> out) = 0;
  TraceFormat format() const { return format_; }

 protected:
  explicit TraceReader(TraceFormat format) : format_(format) {}

 private:
  TraceFormat format_;
};

// Reads a whole trace (tests and small tools).
std::vector<Ref> read_all(TraceReader& reader);

// Writes records in one format to a file, atomically: into PATH.tmp.<pid>,
// renamed over PATH by commit(); a writer destroyed before commit() removes
// its temporary file. "-" writes to standard output (no rename).
class TraceWriter {
 public:
  TraceWriter(const std::string& path, TraceFormat format);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Throws TraceError for a record the format cannot hold (e.g. a size above
  // 65535 in binary, a stream tag in din).
  void write(std::span<const Ref> refs);
  void commit();

 private:
  std::string path_, temp_;
  TraceFormat format_;
  std::FILE* file_ = nullptr;
  uint64_t written_ = 0;
  std::vector<char> buffer_;
};

std::string_view name(TraceFormat f);  // "din", "dinero-d", "dinero-D", "binary"

}  // namespace cachesim
