#include "sve/trace_writer.h"

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

#include "byte_io.h"
#include "record_codec.h"
#include "wire/crc32.h"

namespace sve {

namespace {
[[noreturn]] void throw_io(const std::filesystem::path& path, const char* what) {
  throw std::system_error(errno, std::generic_category(), "trace " + path.string() + ": " + what);
}
}  // namespace

TraceWriter::TraceWriter(const std::filesystem::path& path, std::string_view producer, WriterOptions options)
    : path_(path), options_(options), counts_(kCallCount, 0) {
  // The header's producer field has a 16-bit length.
  if (producer.size() > UINT16_MAX)
    throw std::invalid_argument("trace " + path.string() + ": producer text of " + std::to_string(producer.size()) +
                                " bytes does not fit the header (at most 65535)");
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw_io(path_, "cannot create");
  std::vector<uint8_t> h(std::begin(format::kMagic), std::end(format::kMagic));
  io::put_u16(h, format::kVersion);
  io::put_u8(h, sizeof(void*));
  io::put_u8(h, format::kLittleEndian);
  io::put_u16(h, static_cast<uint16_t>(producer.size()));
  io::put_bytes(h, producer.data(), producer.size());
  io::put_u32(h, wire::crc32(h.data(), h.size()));
  try {
    if (std::fwrite(h.data(), 1, h.size(), file_) != h.size()) throw_io(path_, "cannot write the header");
    write_chunk_locked(format::ChunkType::CallNames, codec::encode_call_names());
    if (std::fflush(file_) != 0) throw_io(path_, "cannot write");
  } catch (...) {
    std::fclose(file_);  // no destructor runs for a constructor that throws
    throw;
  }
}

TraceWriter::~TraceWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() reports the error to callers that ask.
  }
}

void TraceWriter::write(const Call& call, std::span<const MemoryRef> inputs, std::span<const MemoryRef> outputs) {
  std::lock_guard lock(mutex_);
  if (!file_) throw std::logic_error("trace " + path_.string() + ": write after close");
  // Encoded straight into the open chunk; moved to a chunk of its own when
  // it would take the open one past the maximum.
  const std::size_t start = chunk_.size();
  codec::encode_call(chunk_, call, inputs, outputs);
  const std::size_t bytes = chunk_.size() - start;
  if (bytes > format::kMaxChunkPayload) {
    chunk_.resize(start);
    throw std::length_error("trace " + path_.string() + ": call " + std::string(call_info(call.id).name) + " records " +
                            std::to_string(bytes) + " bytes, more than a chunk holds (" +
                            std::to_string(format::kMaxChunkPayload) + ")");
  }
  if (chunk_.size() > format::kMaxChunkPayload) {
    scratch_.assign(chunk_.begin() + static_cast<std::ptrdiff_t>(start), chunk_.end());
    chunk_.resize(start);
    flush_locked();
    chunk_.swap(scratch_);
  }
  ++counts_[static_cast<std::size_t>(call.id)];
  ++calls_;
  // A frame ends a chunk, so a crash loses at most the frame being recorded.
  if (chunk_.size() >= options_.chunk_bytes || call.frame) flush_locked();
}

void TraceWriter::flush() {
  std::lock_guard lock(mutex_);
  if (file_) flush_locked();
}

void TraceWriter::close() {
  std::lock_guard lock(mutex_);
  if (!file_) return;
  flush_locked();
  write_chunk_locked(format::ChunkType::Stats, codec::encode_stats(counts_));
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) throw_io(path_, "cannot close");
}

uint64_t TraceWriter::calls_written() const {
  std::lock_guard lock(mutex_);
  return calls_;
}

std::vector<uint64_t> TraceWriter::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

void TraceWriter::flush_locked() {
  if (!chunk_.empty()) {
    write_chunk_locked(format::ChunkType::Records, chunk_);
    chunk_.clear();
  }
  if (std::fflush(file_) != 0) throw_io(path_, "cannot write");
}

void TraceWriter::write_chunk_locked(format::ChunkType type, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> head;
  io::put_u32(head, static_cast<uint32_t>(type));
  io::put_u32(head, static_cast<uint32_t>(payload.size()));
  const uint32_t crc = wire::crc32(payload.data(), payload.size(), wire::crc32(head.data(), head.size()));
  std::vector<uint8_t> tail;
  io::put_u32(tail, crc);
  if (std::fwrite(head.data(), 1, head.size(), file_) != head.size() ||
      std::fwrite(payload.data(), 1, payload.size(), file_) != payload.size() ||
      std::fwrite(tail.data(), 1, tail.size(), file_) != tail.size()) {
    throw_io(path_, "cannot write a chunk");
  }
}

}  // namespace sve
