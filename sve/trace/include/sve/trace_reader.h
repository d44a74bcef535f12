// Reads a trace (docs/TRACE.md) one Call at a time, chunk by chunk. A chunk
// whose CRC does not match, whose length runs past the end of the file or
// past format::kMaxChunkPayload, or whose records do not decode stops the
// reader: next() returns false and error() names the chunk's byte offset and
// how many calls were returned before it. Every call returned before the
// error is intact (it came from a chunk whose CRC matched), so the prefix
// replays. The reader never allocates more than the file holds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sve/call.h"
#include "sve/trace_format.h"

namespace sve {

struct TraceHeader {
  uint16_t version = 0;
  uint8_t pointer_size = 0;
  uint8_t byte_order = 0;
  std::string producer;
  uint64_t size = 0;  // bytes of the header
};

struct CallCount {
  CallId id{};
  uint64_t count = 0;
};

class TraceReader {
 public:
  // Opens `path` and reads the header. Throws std::system_error when the
  // file cannot be opened and TraceError when the header is bad.
  explicit TraceReader(const std::filesystem::path& path);
  // Reads a trace held in memory (tests, the fuzz target); `name` is what
  // messages call it. A named factory, so a path held in a std::string can
  // never be taken for the trace's bytes.
  static TraceReader from_bytes(std::string bytes, std::string name = "<memory>");
  ~TraceReader();
  TraceReader(TraceReader&&) noexcept;
  TraceReader& operator=(TraceReader&&) noexcept;

  const TraceHeader& header() const;

  // The next call, or false at the end of the trace or at the first error
  // (then error() is set).
  bool next(Call& call);
  const std::optional<TraceError>& error() const;

  uint64_t calls_read() const;  // calls returned so far
  uint64_t offset() const;      // bytes consumed so far (progress)
  uint64_t file_size() const;

  // The Stats chunk's counts, once next() has reached it (written at close;
  // a truncated trace has none).
  const std::optional<std::vector<CallCount>>& stats() const;

 private:
  struct State;
  explicit TraceReader(std::unique_ptr<State> s);
  std::unique_ptr<State> s_;
};

}  // namespace sve
