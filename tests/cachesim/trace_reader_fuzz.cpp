// libFuzzer entry point for cachesim's trace readers: any bytes, read as
// each text format and as a binary trace, must give records or a
// TraceError, never a crash; the records that do come out are fed to a
// small cache, so sizes and addresses the parsers accept are safe to
// simulate. The first byte picks the format (the rest is the input).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cachesim/system.h"
#include "cachesim/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace cachesim;
  if (size == 0) return 0;
  static constexpr TraceFormat kFormats[] = {TraceFormat::din, TraceFormat::dinero_din, TraceFormat::dinero_ext,
                                             TraceFormat::binary};
  const TraceFormat format = kFormats[data[0] % 4];
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  Config c;
  c.size = 256;
  c.line = 16;
  c.assoc = 2;
  AnyCache cache(c);
  try {
    auto reader = TraceReader::from_string(std::move(text), format, "fuzz");
    std::vector<Ref> batch(64);
    while (const size_t n = reader->read(batch))
      for (size_t i = 0; i < n; ++i)
        if (batch[i].size <= (1u << 16)) cache.feed(batch[i]);
  } catch (const TraceError&) {
  }
  return 0;
}
