// Sample calls for the trace tests: one of every argument kind, with input
// and output memory, surfaces, frame markers and several threads.
#pragma once

#include <string>
#include <vector>

#include "sve/call.h"
#include "sve/trace_writer.h"

namespace sve::test {

// A call sequence that uses every ArgKind as argument or return value.
std::vector<Call> every_kind_calls();

// The trace `calls` make, as bytes (written to a temporary file and read back).
std::string trace_bytes(const std::vector<Call>& calls, WriterOptions options = {});

// All calls a reader yields, and whether it stopped with an error.
struct ReadResult {
  std::vector<Call> calls;
  std::optional<TraceError> error;
};
ReadResult read_all(std::string bytes);

}  // namespace sve::test
