// Frame metrics in one pass over the pixels, and the tolerance classes of the
// emDavid-against-simDavid comparison.
//
// The classes come from the differences between the two pipelines
// (docs/rasterizer.md for emDavid, docs/SIMDAVID.md for simDavid), not from
// runs: simDavid samples at exact pixel centres in double, emDavid snaps
// vertices to 2^-subpixel_bits pixel (1/16 shipped), interpolates colour in
// screen space with colour_frac_bits below the 8-bit value, and texture
// coordinates with texcoord_frac_bits. They are deliberately close to the
// conformance suite's classes against llvmpipe (tests/conformance/
// tolerances.cpp), whose snapping (1/256) is nearly exact as simDavid is.
#include "sve/verify/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace sve::verify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const Tolerance kClasses[] = {
    {"exact", kInf, 0, 0.0, "integer-only path (clears, scissor, masks, flat colours on pixel-aligned rectangles)"},
    // A pixel whose centre lies within half a snap step (1/32 px) of an edge
    // can flip: 1 in 16 edge pixels. 2% of a 64x64 frame is twice the flips
    // of a few triangles' ~600 edge pixels; a flip costs a whole colour step.
    {"edges", 20.0, 2, 0.02, "flat colours with arbitrary edges: emDavid snaps vertices to 1/16 px, simDavid does not"},
    {"smooth", 24.0, 3, 0.03,
     "Gouraud colour on affine geometry: 8 fraction bits and a rounded gradient vs double; edges as 'edges'"},
    // Screen-space colour over a far/near depth ratio r is off by up to
    // (sqrt(r)-1)/(sqrt(r)+1) of the colour range (27% for r = 3).
    {"perspective", 18.0, 12, 0.6,
     "colour interpolated in screen space (emDavid) vs perspective-correct (simDavid), depth ratio up to 3"},
    {"textured", 26.0, 4, 0.05,
     "bilinear filtering with 16 fraction bits in s/w, t/w vs double; LOD with 8 fraction bits; plus edges"},
    // The demo scenes mix everything above on whole 640x480 frames: a lit
    // perspective mesh of 33k small triangles has edge pixels everywhere,
    // so the fraction is the perspective class's and the PSNR the lowest.
    {"demo", 18.0, 12, 0.6, "whole demo frames: lit perspective meshes, textures and many small triangles"},
};

double parse_number(const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
    throw std::invalid_argument("tolerance " + key + "=" + text + ": expected a non-negative number");
  return v;
}

}  // namespace

std::span<const Tolerance> tolerance_classes() { return kClasses; }

const Tolerance& default_tolerance() { return kClasses[5]; }

Tolerance parse_tolerance(const std::string& spec) {
  for (const Tolerance& t : kClasses)
    if (t.name == spec) return t;
  if (spec.find('=') == std::string::npos) {
    std::string names;
    for (const Tolerance& t : kClasses) names += (names.empty() ? "" : ", ") + t.name;
    throw std::invalid_argument("unknown tolerance class '" + spec + "' (classes: " + names +
                                "; or psnr=DB,threshold=LSB,fraction=F)");
  }
  Tolerance t = default_tolerance();
  t.name = spec;
  t.why = "given on the command line";
  size_t begin = 0;
  while (begin <= spec.size()) {
    const size_t end = std::min(spec.find(',', begin), spec.size());
    const std::string part = spec.substr(begin, end - begin);
    const size_t eq = part.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("tolerance part '" + part + "': expected KEY=VALUE");
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    if (key == "psnr") {
      t.min_psnr_db = value == "inf" ? kInf : parse_number(key, value);
    } else if (key == "threshold") {
      const double v = parse_number(key, value);
      if (v != std::floor(v) || v > 255) throw std::invalid_argument("tolerance threshold=" + value + ": expected 0..255");
      t.channel_threshold = static_cast<int>(v);
    } else if (key == "fraction") {
      t.max_fraction = parse_number(key, value);
      if (t.max_fraction > 1) throw std::invalid_argument("tolerance fraction=" + value + ": expected 0..1");
    } else {
      throw std::invalid_argument("tolerance key '" + key + "': expected psnr, threshold or fraction");
    }
    begin = end + 1;
  }
  return t;
}

double psnr_from_mse(double mse) { return mse <= 0 ? kInf : 10.0 * std::log10(255.0 * 255.0 / mse); }

FrameMetrics compare(const Image& test, const Image& reference, int channel_threshold) {
  if (test.width != reference.width || test.height != reference.height)
    throw std::invalid_argument("frame sizes differ: " + std::to_string(test.width) + "x" + std::to_string(test.height) +
                                " vs reference " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height));
  FrameMetrics m;
  const size_t n = test.pixels();
  std::array<double, 4> sq{};
  double abs_rgb = 0, sq_float = 0, max_float = 0;
  size_t over1 = 0, over2 = 0, over_t = 0;
  // Scanned in GL order (bottom row first) so first_diff is the pixel a GL
  // programmer finds first; the sums do not depend on the order.
  for (int y = test.height - 1; y >= 0; --y) {
    for (int x = 0; x < test.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(test.width) + static_cast<size_t>(x)) * 4;
      int worst = 0;
      for (int c = 0; c < 4; ++c) {
        const int d = std::abs(int(test.rgba[i + c]) - int(reference.rgba[i + c]));
        sq[c] += double(d) * d;
        m.max_abs_channel[c] = std::max(m.max_abs_channel[c], d);
        worst = std::max(worst, d);
        if (c < 3) abs_rgb += d;
        if (reference.has_float() && c < 3) {
          const double e = std::abs(test.rgba[i + c] - 255.0 * reference.rgba_float[i + c]);
          sq_float += e * e;
          max_float = std::max(max_float, e);
        }
      }
      over1 += worst > 1;
      over2 += worst > 2;
      if (worst > channel_threshold) {
        ++over_t;
        if (!m.first_diff) {
          PixelDiff d{x, y, {}, {}};
          std::copy_n(&test.rgba[i], 4, d.test.begin());
          std::copy_n(&reference.rgba[i], 4, d.reference.begin());
          m.first_diff = d;
        }
      }
    }
  }
  const double count = n ? double(n) : 1.0;
  for (int c = 0; c < 4; ++c) m.psnr_channel[c] = psnr_from_mse(sq[c] / count);
  m.psnr_rgb = psnr_from_mse((sq[0] + sq[1] + sq[2]) / (3 * count));
  m.psnr_rgba = psnr_from_mse((sq[0] + sq[1] + sq[2] + sq[3]) / (4 * count));
  m.max_abs = *std::max_element(m.max_abs_channel.begin(), m.max_abs_channel.end());
  m.mean_abs_rgb = abs_rgb / (3 * count);
  m.frac_over_1 = double(over1) / count;
  m.frac_over_2 = double(over2) / count;
  m.frac_over_threshold = double(over_t) / count;
  if (reference.has_float()) {
    m.psnr_rgb_float = psnr_from_mse(sq_float / (3 * count));
    m.max_abs_float = max_float;
  }
  return m;
}

bool within(const FrameMetrics& m, const Tolerance& t) {
  return m.psnr_rgba >= t.min_psnr_db && m.frac_over_threshold <= t.max_fraction;
}

}  // namespace sve::verify
