// The record loop of `cachesim run` (run.h).
#include "run.h"

#include <chrono>
#include <stdexcept>
#include <vector>

namespace cachesim::tool {

System run(const RunOptions& options, std::ostream* progress) {
  System system(options.caches);
  std::vector<Ref> batch(size_t{1} << 14);
  uint64_t seen = 0, fed = 0, next_flush = options.flushcount;
  constexpr uint64_t kProgressEvery = uint64_t{1} << 25;
  uint64_t next_progress = kProgressEvery;
  const auto start = std::chrono::steady_clock::now();
  for (const Input& in : options.inputs) {
    const int bound = in.cache.empty() ? -1 : system.find(in.cache);
    if (!in.cache.empty() && bound < 0) throw std::invalid_argument(in.path + ": bound to unknown cache '" + in.cache + "'");
    const auto reader = options.format ? TraceReader::open(in.path, *options.format) : TraceReader::open(in.path);
    while (const size_t n = reader->read(batch)) {
      for (size_t i = 0; i < n; ++i) {
        if (seen++ < options.skipcount) continue;
        if (options.maxcount != 0 && fed == options.maxcount) break;
        system.feed(batch[i], bound);
        ++fed;
        if (fed == next_flush) {
          system.flush();
          next_flush += options.flushcount;
        }
      }
      if (options.maxcount != 0 && fed == options.maxcount) break;
      if (progress != nullptr && seen >= next_progress) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        *progress << "cachesim: " << seen << " records (" << static_cast<uint64_t>(seen / s) << " records/s)\n";
        next_progress += kProgressEvery;
      }
    }
    if (options.maxcount != 0 && fed == options.maxcount) break;
  }
  system.finish();
  return system;
}

}  // namespace cachesim::tool
