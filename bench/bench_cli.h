// The one reader of counts on the benchmark command lines (--runs, --frames,
// --warmup, ...): a garbage, negative or out-of-range value is refused with
// the option and the text, never read as 0, 1 or 2^32-1.
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace bench {

// Decimal digits only, in [min, max]; prints "PROGRAM: OPTION 'TEXT' ..." and
// returns false otherwise.
inline bool parse_count(const char* program, const char* option, const char* text, uint64_t min, uint64_t max,
                        uint64_t* out) {
  const bool digits = *text >= '0' && *text <= '9';
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(text, &end, 10) : 0;
  if (!digits || *end != '\0' || errno == ERANGE || v < min || v > max) {
    std::fprintf(stderr, "%s: %s '%s' is not a whole number in [%llu, %llu]\n", program, option, text,
                 static_cast<unsigned long long>(min), static_cast<unsigned long long>(max));
    return false;
  }
  *out = v;
  return true;
}

}  // namespace bench
