// Validation and description of a cache configuration (config.h).
#include "cachesim/config.h"

#include <bit>
#include <string>

namespace cachesim {

namespace {

// Above this the tag arrays alone would take gigabytes; slots are 32-bit.
constexpr uint64_t kMaxLines = uint64_t{1} << 28;

std::string bytes_text(uint64_t n) {
  if (n >= (1u << 20) && n % (1u << 20) == 0) return std::to_string(n >> 20) + " MiB";
  if (n >= (1u << 10) && n % (1u << 10) == 0) return std::to_string(n >> 10) + " KiB";
  return std::to_string(n) + " B";
}

}  // namespace

std::string Config::check() const {
  if (line < 2 || !std::has_single_bit(line))
    return "line size " + std::to_string(line) + " is not a power of two >= 2";
  if (size < line || size % line != 0)
    return "cache size " + std::to_string(size) + " is not a multiple of the line size " + std::to_string(line);
  if (lines() > kMaxLines)
    return "cache size " + std::to_string(size) + " holds " + std::to_string(lines()) + " lines, more than " +
           std::to_string(kMaxLines);
  if (lines() % ways() != 0 || !std::has_single_bit(sets()))
    return "associativity " + std::to_string(assoc) + " does not divide " + std::to_string(lines()) +
           " lines into a power-of-two number of sets";
  return {};
}

std::string Config::describe() const {
  if (!enabled) return "no cache (every access goes to memory)";
  std::string s = bytes_text(size) + ", " + bytes_text(line) + " lines, ";
  if (ways() == 1)
    s += "direct mapped";
  else if (fully_associative())
    s += "fully associative";
  else
    s += std::to_string(ways()) + "-way, " + std::to_string(sets()) + " sets";
  s += ", ";
  s += replacement == Replacement::lru ? "LRU" : replacement == Replacement::fifo ? "FIFO" : "random";
  if (replacement == Replacement::random) s += " (seed " + std::to_string(seed) + ")";
  s += write_back ? ", write-back" : ", write-through";
  s += write_allocate == WriteAllocate::always  ? ", write-allocate"
       : write_allocate == WriteAllocate::never ? ", no-write-allocate"
                                                : ", write-allocate without fetch";
  return s;
}

std::string_view name(AccessType t) {
  switch (t) {
    case AccessType::read: return "read";
    case AccessType::write: return "write";
    case AccessType::ifetch: return "ifetch";
    case AccessType::misc: return "misc";
  }
  return "?";
}

std::string_view name(Replacement r) {
  switch (r) {
    case Replacement::lru: return "lru";
    case Replacement::fifo: return "fifo";
    case Replacement::random: return "random";
  }
  return "?";
}

std::string_view name(WriteAllocate w) {
  switch (w) {
    case WriteAllocate::always: return "always";
    case WriteAllocate::never: return "never";
    case WriteAllocate::nofetch: return "nofetch";
  }
  return "?";
}

}  // namespace cachesim
