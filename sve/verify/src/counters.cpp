#include "sve/verify/counters.h"

#include <algorithm>
#include <cmath>

namespace sve::verify {
namespace {

// A trilinear sample fetches 8 texels, the most any fragment fetches.
constexpr uint64_t kMaxTexelsPerFragment = 8;

uint64_t ceil_fraction(double fraction, uint64_t of) { return static_cast<uint64_t>(std::ceil(fraction * double(of))); }

uint64_t difference(uint64_t a, uint64_t b) { return a > b ? a - b : b - a; }

}  // namespace

bool CounterComparison::ok() const {
  return std::all_of(checks.begin(), checks.end(), [](const CounterCheck& c) { return c.ok; });
}

CounterComparison compare_counters(const Counters& emdavid, const Counters& simdavid) {
  CounterComparison out;
  auto value = [](const Counters& c, const char* name) {
    const auto it = c.find(name);
    return it == c.end() ? 0 : it->second;
  };
  // Each vertex a clipper creates adds at most one fan triangle, so the two
  // clippers' triangle counts differ by at most simDavid's clip vertices.
  const uint64_t clip_bound = value(simdavid, "clip_vertices");
  const auto edge = simdavid.find("edge_fragments");
  const bool have_edge = edge != simdavid.end();
  const uint64_t fragment_bound =
      have_edge ? edge->second : ceil_fraction(kCoverageFraction, value(simdavid, "fragments"));
  const std::string coverage_rule =
      have_edge ? "coverage: snapping may flip fragments within 1 px of an edge (simDavid's edge_fragments)"
                : "coverage: snapping may flip edge fragments; simDavid gave no edge_fragments, so 2% of its "
                  "fragments";
  struct Rule {
    const char* name;
    uint64_t allowed;
    bool judged;
    std::string why;
  };
  const Rule rules[] = {
      {"triangles_in", clip_bound, true,
       "clipping: gles_api clips only where its guard band requires, simDavid against all six planes; each "
       "vertex clipping creates adds at most one triangle (simDavid's clip_vertices)"},
      {"triangles_culled", 0, false,
       "not judged: zero area after snapping depends on how many triangles are smaller than the snap step "
       "(most of a 33k-triangle mesh in a 64x64 frame), which simDavid does not count"},
      {"triangles_drawn", 0, false,
       "not judged: emDavid counts triangles that reach span generation (covering a pixel centre after setup), "
       "simDavid every triangle handed to its rasterizer"},
      {"fragments", fragment_bound, true, coverage_rule},
      {"fragments_passed", fragment_bound, true, coverage_rule},
      {"texels", kMaxTexelsPerFragment * fragment_bound, true,
       "8 texels (trilinear) per fragment the coverage bound allows"},
  };
  for (const Rule& r : rules) {
    const bool in_test = emdavid.count(r.name) != 0, in_ref = simdavid.count(r.name) != 0;
    if (!in_test) out.missing.push_back(std::string(r.name) + " (emdavid)");
    if (!in_ref) out.missing.push_back(std::string(r.name) + " (simdavid)");
    if (!in_test || !in_ref) continue;
    CounterCheck c{r.name, emdavid.at(r.name), simdavid.at(r.name), r.allowed, r.judged, true, r.why};
    c.ok = !r.judged || difference(c.test, c.reference) <= c.allowed;
    out.checks.push_back(std::move(c));
  }
  return out;
}

}  // namespace sve::verify
