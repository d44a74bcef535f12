// Encoding and decoding of the records inside a Records chunk, and of the
// CallNames and Stats chunk payloads (docs/TRACE.md, "Records").
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "byte_io.h"
#include "sve/call.h"
#include "sve/trace_writer.h"

namespace sve::codec {

// Appends the records of one call: inputs (call.memory, then `inputs`), the
// call, outputs (call.outputs, then `outputs`), surfaces, frame marker.
void encode_call(std::vector<uint8_t>& out, const Call& call, std::span<const MemoryRef> inputs,
                 std::span<const MemoryRef> outputs);

// Byte buffers of memory blocks the reader's caller is done with, reused
// for the next blocks: large client arrays would otherwise cost a fresh
// allocation (and its page faults) per draw.
using BufferPool = std::vector<std::vector<uint8_t>>;

// Decodes a Records payload into calls (appended to `out`), numbering them
// from `first_index`; `ids` maps the trace's call ids to this build's.
// Throws io::DecodeError at the first malformed record.
void decode_records(std::span<const uint8_t> payload, const std::vector<CallId>& ids, uint64_t first_index,
                    std::deque<Call>& out, BufferPool& pool);

std::vector<uint8_t> encode_call_names();
// The trace's id -> this build's CallId; throws io::DecodeError for a name
// this build does not know.
std::vector<CallId> decode_call_names(std::span<const uint8_t> payload);

std::vector<uint8_t> encode_stats(const std::vector<uint64_t>& counts);
std::vector<std::pair<CallId, uint64_t>> decode_stats(std::span<const uint8_t> payload, const std::vector<CallId>& ids);

}  // namespace sve::codec
