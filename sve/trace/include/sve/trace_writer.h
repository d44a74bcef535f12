// Writes a trace (docs/TRACE.md). Records are buffered into a Records chunk
// that is written out when it reaches the chunk size, at every frame marker
// and at close, so a crash loses at most the open chunk (the current frame).
// Everything recorded for one call (its input memory, the call, its outputs,
// surfaces and frame marker) goes into the same chunk. One writer per
// process; write() may be called from several threads (it takes a lock).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sve/call.h"
#include "sve/trace_format.h"

namespace sve {

// Memory recorded without copying it into a Call first (client arrays at
// draw time, texture images): the bytes must stay valid during write().
struct MemoryRef {
  uint64_t address = 0;
  std::span<const uint8_t> bytes;
};

struct WriterOptions {
  uint32_t chunk_bytes = format::kDefaultChunkBytes;  // close a Records chunk at this size
};

class TraceWriter {
 public:
  // Creates (truncates) `path` and writes the header and the call-name table.
  // Throws std::system_error when the file cannot be created.
  TraceWriter(const std::filesystem::path& path, std::string_view producer, WriterOptions options = {});
  ~TraceWriter();  // close(); errors are swallowed here, call close() to see them
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Appends `call` (its index is assigned: the number of calls written so
  // far) with call.memory, then `inputs`, before it and call.outputs,
  // `outputs`, call.surfaces and call.frame after it. Throws
  // std::length_error when the call's records exceed format::kMaxChunkPayload,
  // std::system_error on a write error.
  void write(const Call& call, std::span<const MemoryRef> inputs = {}, std::span<const MemoryRef> outputs = {});

  void flush();  // write the open chunk out and flush the file
  void close();  // flush, write the Stats chunk, close; later writes throw std::logic_error

  uint64_t calls_written() const;
  // Calls written so far per CallId (index = static_cast<size_t>(id)): what
  // close() stores in the Stats chunk.
  std::vector<uint64_t> counts() const;

 private:
  void write_chunk_locked(format::ChunkType type, const std::vector<uint8_t>& payload);
  void flush_locked();

  mutable std::mutex mutex_;
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  WriterOptions options_;
  std::vector<uint8_t> chunk_;    // the open Records chunk's payload
  std::vector<uint8_t> scratch_;  // a call's records on their way to a chunk of their own
  std::vector<uint64_t> counts_;  // per CallId
  uint64_t calls_ = 0;
};

}  // namespace sve
