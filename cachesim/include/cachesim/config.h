// Configuration of one simulated cache: geometry and policies, with the
// vocabulary Dinero IV uses (block = line, demand fetch = one line access).
// This header is the one description of a cache's parameters; the CLI's
// option tables, the reports and the emdavid_model adapter all map onto it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace cachesim {

// Demand access types, numbered as Dinero IV's din labels 0..3 (and its
// statistics columns: "Misc" counts label 3, which is handled like a read).
enum class AccessType : uint8_t { read = 0, write = 1, ifetch = 2, misc = 3 };
inline constexpr int kAccessTypes = 4;

enum class Replacement : uint8_t { lru, fifo, random };

// Write allocation on a write miss (Dinero -lN-Twalloc a|n|f).
enum class WriteAllocate : uint8_t {
  always,   // fetch the line (unless the write covers it entirely) and write into it
  never,    // the write goes to memory, the cache is not changed
  nofetch,  // allocate only when the write covers whole lines, so that no fetch is needed
};

struct Config {
  uint64_t size = 32 * 1024;  // capacity in bytes: line * ways * sets, sets a power of two
  uint32_t line = 32;         // line (block) size in bytes, a power of two >= 2
  uint32_t assoc = 1;         // ways per set; 0 or >= size / line means fully associative
  Replacement replacement = Replacement::lru;
  uint64_t seed = 1;          // random replacement: same seed, same victims
  bool write_back = true;     // false: write-through (every write also goes to memory)
  WriteAllocate write_allocate = WriteAllocate::always;
  bool enabled = true;        // false: no cache, every access goes to memory as it is

  uint64_t lines() const { return size / line; }
  uint32_t ways() const {
    return assoc == 0 || assoc >= lines() ? static_cast<uint32_t>(lines()) : assoc;
  }
  uint64_t sets() const { return lines() / ways(); }
  bool fully_associative() const { return sets() == 1; }

  // Empty when the cache can be simulated; otherwise names the offending
  // parameter and its value. A disabled cache is checked too, so that
  // enabling it later cannot fail.
  std::string check() const;
  // One line, e.g. "32 KiB, 32 B lines, fully associative, LRU, write-back, write-allocate".
  std::string describe() const;

  friend bool operator==(const Config&, const Config&) = default;
};

std::string_view name(AccessType t);      // "read", "write", "ifetch", "misc"
std::string_view name(Replacement r);     // "lru", "fifo", "random"
std::string_view name(WriteAllocate w);   // "always", "never", "nofetch"

}  // namespace cachesim
