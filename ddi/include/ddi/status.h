// Driver status codes and the context kept with the last failure. Target-side
// code reports errors as return values; the message is formatted into a fixed
// buffer at the point of failure, with the register values that explain it, so
// the caller can act on it without a debugger.
#pragma once

#include <cstdint>

namespace ddi {

enum class Status : int32_t {
  ok = 0,
  bus_error,         // the link reported an unmapped/misaligned/out-of-range access
  timeout,           // the device did not answer within the configured time
  device_error,      // the device stopped with STATUS.ERROR set
  invalid_argument,  // the caller passed something the device cannot take
  out_of_memory,     // a fixed pool (VBs, graphics-memory heap) is exhausted
  link_down,         // the transport to the board is gone
  unsupported,       // the board lacks the device or the register-map version
};

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::bus_error: return "bus error";
    case Status::timeout: return "timeout";
    case Status::device_error: return "device error";
    case Status::invalid_argument: return "invalid argument";
    case Status::out_of_memory: return "out of memory";
    case Status::link_down: return "link down";
    case Status::unsupported: return "unsupported";
  }
  return "?";
}

struct ErrorContext {
  Status status = Status::ok;
  // Register snapshot taken when the failure was detected.
  uint32_t status_reg = 0;
  uint32_t int_status = 0;
  uint32_t error_info = 0;
  char message[320] = {};
};

}  // namespace ddi
