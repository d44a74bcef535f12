// The rasterizer-shaped workload (cachesim_workload.h).
#include "cachesim_workload.h"

#include <random>

namespace cachesim_bench {

namespace {

constexpr uint64_t kColorBase = 0x1000'0000, kDepthBase = 0x2000'0000, kTextureBase = 0x3000'0000;
constexpr int kWidth = 640, kHeight = 480, kTexels = 256, kTextures = 8;

}  // namespace

std::vector<cachesim::Ref> raster_workload(uint64_t records, uint64_t seed) {
  using cachesim::Ref;
  using cachesim::RefKind;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> texture(0, kTextures - 1), x0(0, kWidth - 1), y0(0, kHeight - 1), rows(1, 24),
      span(4, 64), percent(0, 99);
  std::uniform_real_distribution<double> coord(0.0, kTexels), step(-1.5, 1.5);
  std::vector<Ref> out;
  out.reserve(records + 64 * 24 * 8);
  while (out.size() < records) {
    // One "triangle": a few rows of spans with one texture and one mapping.
    const uint64_t tex = kTextureBase + static_cast<uint64_t>(texture(rng)) * kTexels * kTexels * 4;
    const int x_start = x0(rng), y_start = y0(rng), n_rows = rows(rng);
    const bool blend = percent(rng) < 20;
    double u0 = coord(rng), v0 = coord(rng);
    const double du = step(rng), dv = step(rng) * 0.25, row_du = step(rng) * 0.25, row_dv = step(rng);
    for (int r = 0; r < n_rows; ++r) {
      const int y = (y_start + r) % kHeight, len = span(rng);
      double u = u0 + r * row_du, v = v0 + r * row_dv;
      for (int i = 0; i < len; ++i, u += du, v += dv) {
        const int x = (x_start + i) % kWidth;
        const uint64_t pixel = static_cast<uint64_t>(y) * kWidth + static_cast<uint64_t>(x);
        out.push_back({kDepthBase + pixel * 4, 4, RefKind::read, 0});
        if (percent(rng) < 25) continue;  // depth test fails
        const auto tu = static_cast<uint64_t>(static_cast<int64_t>(u) & (kTexels - 1));
        const auto tv = static_cast<uint64_t>(static_cast<int64_t>(v) & (kTexels - 1));
        const uint64_t tu1 = (tu + 1) & (kTexels - 1), tv1 = (tv + 1) & (kTexels - 1);
        for (const uint64_t t : {tv * kTexels + tu, tv * kTexels + tu1, tv1 * kTexels + tu, tv1 * kTexels + tu1})
          out.push_back({tex + t * 4, 4, RefKind::read, 0});
        out.push_back({kDepthBase + pixel * 4, 4, RefKind::write, 0});
        if (blend) out.push_back({kColorBase + pixel * 4, 4, RefKind::read, 0});
        out.push_back({kColorBase + pixel * 4, 4, RefKind::write, 0});
      }
    }
  }
  return out;
}

}  // namespace cachesim_bench
