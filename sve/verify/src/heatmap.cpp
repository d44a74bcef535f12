#include "sve/verify/heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sve::verify {
namespace {

void check_sizes(const Image& test, const Image& reference) {
  if (test.width != reference.width || test.height != reference.height)
    throw std::invalid_argument("heat map: frame sizes differ");
}

// "Hot" ramp through black, blue, red, yellow, white: monotonic in
// brightness, so a grey-scale print still orders the errors.
std::array<uint8_t, 3> ramp(double t) {
  struct Stop { double at; double r, g, b; };
  static constexpr Stop kStops[] = {{0.0, 0, 0, 0}, {0.25, 0, 0, 1}, {0.5, 1, 0, 0}, {0.75, 1, 1, 0}, {1.0, 1, 1, 1}};
  t = std::clamp(t, 0.0, 1.0);
  size_t k = 1;
  while (k + 1 < std::size(kStops) && t > kStops[k].at) ++k;
  const Stop& a = kStops[k - 1];
  const Stop& b = kStops[k];
  const double f = (t - a.at) / (b.at - a.at);
  auto mix = [f](double u, double v) { return static_cast<uint8_t>(std::lround(255.0 * (u + (v - u) * f))); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace

Image error_image(const Image& test, const Image& reference) {
  check_sizes(test, reference);
  Image e;
  e.width = test.width;
  e.height = test.height;
  e.rgba.assign(test.rgba.size(), 0);
  e.rgba_float.resize(test.rgba.size());
  for (size_t i = 0; i < test.rgba.size(); ++i) {
    const float ref = reference.has_float() ? reference.rgba_float[i] : float(reference.rgba[i]) / 255.0f;
    e.rgba_float[i] = std::abs(float(test.rgba[i]) / 255.0f - ref);
    e.rgba[i] = static_cast<uint8_t>(std::abs(int(test.rgba[i]) - int(reference.rgba[i])));
  }
  return e;
}

int write_heatmap_png(const std::filesystem::path& path, const Image& test, const Image& reference, int scale_lsb) {
  check_sizes(test, reference);
  scale_lsb = std::max(scale_lsb, 1);
  Image map;
  map.width = test.width;
  map.height = test.height;
  map.rgba.resize(test.rgba.size());
  for (size_t p = 0; p < test.pixels(); ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(test.rgba[p * 4 + c]) - int(reference.rgba[p * 4 + c])));
    const auto rgb = ramp(double(worst) / scale_lsb);
    std::copy(rgb.begin(), rgb.end(), &map.rgba[p * 4]);
    map.rgba[p * 4 + 3] = 255;
  }
  save_png(path, map);
  return scale_lsb;
}

void write_heatmap_exr(const std::filesystem::path& path, const Image& test, const Image& reference) {
  save_exr(path, error_image(test, reference));
}

}  // namespace sve::verify
