// libFuzzer target: input bytes are a trace file. The reader must stop with
// a TraceError (never crash, hang or throw anything else) and must not
// allocate more than the input holds; every call it returns is printed in
// the text form, which must cope with whatever arguments decoded.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sve/call_text.h"
#include "sve/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    auto reader = sve::TraceReader::from_bytes(std::string(reinterpret_cast<const char*>(data), size));
    sve::TextOptions options;
    options.memory = true;
    sve::Call call;
    std::size_t text = 0;
    while (reader.next(call)) text += sve::format_call(call, options).size();
    if (reader.error() && reader.error()->offset > size) __builtin_trap();  // an offset outside the input
    (void)text;
  } catch (const sve::TraceError& e) {
    if (e.offset > size) __builtin_trap();
  }
  return 0;
}
