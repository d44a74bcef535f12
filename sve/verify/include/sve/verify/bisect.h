// The search for the first draw call after which the test target's colour
// buffer is beyond tolerance of the reference's.
//
// `differs(n)` replays both targets up to the snapshot after draw n and
// compares. Binary search needs the predicate to stay true once it turns
// true, which holds while later draws do not paint exactly over the pixels
// that differ; where they do, the search still returns a draw n with
// differs(n) and !differs(n - 1) (a transition), i.e. a draw that really
// introduces a difference, not necessarily the earliest one.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>

namespace sve::verify {

struct Bisection {
  // The first differing draw, or empty when differs(last) is false (the
  // difference comes from a call after the last draw, e.g. a copy or clear).
  std::optional<uint64_t> draw;
  // differs(first) holds: the frame may already differ before its first
  // draw (its clear, or a previous frame's content).
  bool from_first = false;
  std::map<uint64_t, bool> probes;  // every draw probed and its verdict
};

// Searches draws first..last (inclusive, first <= last).
Bisection bisect_draws(uint64_t first, uint64_t last, const std::function<bool(uint64_t)>& differs);

}  // namespace sve::verify
