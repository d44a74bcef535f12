// What a `cachesim run` (or a Dinero IV command line) asks for, and the
// parsers that build it: the native cache specification
// `NAME:size=32k,line=32,assoc=4,...` and Dinero IV's -l1-u* flags. Both
// produce the same RunOptions, so a Dinero user and a native user who ask
// for the same cache get the same Config (tests/cachesim checks it).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cachesim/system.h"
#include "cachesim/trace.h"

namespace cachesim::tool {

struct Input {
  std::string path;   // "-" = standard input
  std::string cache;  // bound cache (routing rule 1), empty = routed by tag and address
  friend bool operator==(const Input&, const Input&) = default;
};

struct RunOptions {
  std::vector<CacheSpec> caches;
  std::vector<Input> inputs;
  std::optional<TraceFormat> format;  // empty: detected per input
  uint64_t skipcount = 0;             // records skipped at the start (Dinero -skipcount)
  uint64_t maxcount = 0;              // stop after this many records, 0 = all (Dinero -maxcount)
  uint64_t flushcount = 0;            // copy back and invalidate every N records, 0 = never
  bool dinero = false;                // came from a Dinero IV command line: Dinero's report
  std::vector<std::string> dinero_summary;  // Dinero's "Summary of options" lines
};

// "32k", "8M", "1g", "4096": Dinero's scaled unsigned integers (k = 1024).
uint64_t parse_scaled(std::string_view text, std::string_view what);

// NAME:key=value,... (keys in docs/CACHESIM.md; NAME: may be omitted, the
// name is then "cache"). Throws std::invalid_argument naming the key.
CacheSpec parse_cache_spec(std::string_view text);

// NAME=PATH binds PATH to cache NAME when NAME is one of `caches`; anything
// else is a plain path.
Input parse_input(std::string_view text, const std::vector<CacheSpec>& caches);

// True when argv (without the program name) is a Dinero IV command line.
bool is_dinero_command_line(std::span<const std::string> args);
// Dinero IV's flags for one level-1 unified cache; the trace comes from
// standard input. Throws std::invalid_argument for an unknown or
// unsupported flag, naming it.
RunOptions parse_dinero_command_line(std::span<const std::string> args);
// The flags that parse_dinero_command_line accepts, for --help.
std::string dinero_help();

}  // namespace cachesim::tool
