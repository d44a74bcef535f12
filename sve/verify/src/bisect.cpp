#include "sve/verify/bisect.h"

#include <stdexcept>

namespace sve::verify {

Bisection bisect_draws(uint64_t first, uint64_t last, const std::function<bool(uint64_t)>& differs) {
  if (first > last) throw std::invalid_argument("bisect_draws: empty draw range");
  Bisection b;
  auto probe = [&](uint64_t n) {
    const auto it = b.probes.find(n);
    if (it != b.probes.end()) return it->second;
    return b.probes[n] = differs(n);
  };
  if (!probe(last)) return b;
  // Invariant: probe(hi) is true; every draw below lo is known (or taken) to be false.
  uint64_t lo = first, hi = last;
  while (lo < hi) {
    const uint64_t mid = lo + (hi - lo) / 2;
    if (probe(mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  b.draw = hi;
  b.from_first = hi == first;
  return b;
}

}  // namespace sve::verify
