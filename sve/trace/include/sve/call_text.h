// The text form of calls (docs/TRACE.md, "Text form"): one line per call,
//   #123 glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, 0x7f12a0[72 bytes])
// enums by name (tables generated from the Khronos headers), bitfields as
// names joined by |, floats shortest round-trip, pointers as traced address
// with the recorded size, strings quoted, attrib lists as {NAME, value, ...}.
// Used by sve-dump and wherever a tool reports "that call".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "sve/call.h"

namespace sve {

struct TextOptions {
  bool memory = false;        // append a hex dump of each memory block (sve-dump --memory)
  std::size_t memory_limit = 64;  // bytes shown per block with `memory`
};

std::string format_call(const Call& call, const TextOptions& options = {});
std::string format_arg(const Call& call, std::size_t param);

// Name of a GL / EGL enum value ("" when the headers define none).
std::string_view gl_enum_name(uint32_t value);
std::string_view egl_enum_name(uint32_t value);

}  // namespace sve
