// sve-dump: a trace as text (docs/TRACE.md, "Text form"), one call per line.
// On a damaged trace it prints the intact prefix, then the error (byte
// offset, last good call) on stderr, and exits 1.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include "sve/call_text.h"
#include "sve/trace_reader.h"

namespace {

struct Range {
  uint64_t first = 0;
  uint64_t last = UINT64_MAX;  // inclusive
};

Range parse_range(const std::string& text) {
  // A:B (inclusive, either side may be empty) or a single index N.
  Range r;
  const auto colon = text.find(':');
  auto number = [&](const std::string& s, uint64_t fallback) -> uint64_t {
    if (s.empty()) return fallback;
    // stoull alone would take "-1" as 2^64-1 and skip leading blanks.
    if (s.find_first_not_of("0123456789") != std::string::npos) throw std::invalid_argument(s);
    std::size_t used = 0;
    const unsigned long long v = std::stoull(s, &used);
    return v;
  };
  try {
    if (colon == std::string::npos) {
      r.first = r.last = number(text, 0);
    } else {
      r.first = number(text.substr(0, colon), 0);
      r.last = number(text.substr(colon + 1), UINT64_MAX);
    }
  } catch (const std::exception&) {
    throw CLI::ValidationError("--calls", "'" + text + "' is not A:B, A:, :B or N (call indices)");
  }
  if (r.first > r.last) throw CLI::ValidationError("--calls", "'" + text + "': A is after B");
  return r;
}

void print_stats(const std::vector<sve::CallCount>& counts, const char* source) {
  uint64_t total = 0;
  for (const auto& c : counts) total += c.count;
  std::vector<sve::CallCount> sorted = counts;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.count != b.count ? a.count > b.count : sve::call_info(a.id).name < sve::call_info(b.id).name;
  });
  std::printf("# per-call occurrences (%s): %llu calls, %zu functions\n", source,
              static_cast<unsigned long long>(total), sorted.size());
  std::printf("%-42s %12s %8s\n", "function", "count", "%");
  for (const auto& c : sorted) {
    std::printf("%-42.*s %12llu %7.3f%%\n", static_cast<int>(sve::call_info(c.id).name.size()),
                sve::call_info(c.id).name.data(), static_cast<unsigned long long>(c.count),
                total ? 100.0 * static_cast<double>(c.count) / static_cast<double>(total) : 0.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sve-dump: print an SVE trace as text, one call per line (docs/TRACE.md)"};
  std::string path;
  std::string calls;
  bool stats = false;
  bool memory = false;
  std::size_t memory_limit = 64;
  app.add_option("TRACE", path, "trace file written by the SVE tracer")->required();
  app.add_option("--calls", calls, "only calls A..B (inclusive call indices: A:B, A:, :B or N)");
  app.add_flag("--stats", stats, "print the per-call occurrence table (count, % of calls) instead of the calls");
  app.add_flag("--memory", memory, "hex-dump the memory blocks recorded with each call");
  app.add_option("--memory-bytes", memory_limit, "bytes shown per memory block with --memory")->default_val(64);
  CLI11_PARSE(app, argc, argv);

  Range range;
  try {
    if (!calls.empty()) range = parse_range(calls);
  } catch (const CLI::Error& e) {
    return app.exit(e);
  }
  try {
    sve::TraceReader reader(path);
    const sve::TraceHeader& h = reader.header();
    if (!stats) {
      std::printf("# %s: SVE trace version %u, producer \"%s\", %u-byte pointers\n", path.c_str(), h.version,
                  h.producer.c_str(), h.pointer_size);
    }
    sve::TextOptions options;
    options.memory = memory;
    options.memory_limit = memory_limit;
    std::map<sve::CallId, uint64_t> counted;  // for --stats when the trace has no Stats chunk
    sve::Call call;
    while (reader.next(call)) {
      if (stats) {
        ++counted[call.id];
        continue;
      }
      if (call.index < range.first) continue;
      if (call.index > range.last) break;
      std::puts(sve::format_call(call, options).c_str());
    }
    if (stats) {
      if (reader.stats() && !reader.error()) {
        print_stats(*reader.stats(), "Stats chunk");
      } else {
        std::vector<sve::CallCount> v;
        for (auto [id, n] : counted) v.push_back({id, n});
        print_stats(v, "counted: the trace has no Stats chunk (not closed, or damaged)");
      }
    }
    std::fflush(stdout);
    if (reader.error()) {
      std::fprintf(stderr, "sve-dump: %s\n", reader.error()->what());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "sve-dump: %s\n", e.what());
    return 1;
  }
  return 0;
}
