// A Rasterizer on one small surface, and helpers to draw and read single
// pixels, shared by the test_back*.cpp files.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "simdavid/counts.h"
#include "simdavid/raster.h"

namespace simdavid::testing {

inline Vertex vertex(double x, double y, double z = 0.5, std::array<double, 4> color = {1, 1, 1, 1}) {
  Vertex v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.color = color;
  return v;
}

class Back : public ::testing::Test {
 protected:
  explicit Back(SurfaceDesc desc = make_desc(16, 16), std::string din = "")
      : raster(1 << 20, din, &counts), desc_(desc) {
    surface = raster.create_surface(desc_);
    raster.bind_surface(surface);
  }
  static SurfaceDesc make_desc(uint32_t w, uint32_t h) {
    SurfaceDesc d;
    d.width = w;
    d.height = h;
    return d;
  }
  std::vector<uint8_t> frame() const {
    std::vector<uint8_t> out(size_t{desc_.width} * desc_.height * 4);
    raster.read_pixels(0, 0, static_cast<int32_t>(desc_.width), static_cast<int32_t>(desc_.height), out.data());
    return out;
  }
  std::array<uint8_t, 4> pixel(int x, int y) const {
    std::array<uint8_t, 4> p{};
    raster.read_pixels(x, y, 1, 1, p.data());
    return p;
  }
  std::array<float, 4> pixel_float(int x, int y) const {
    std::array<float, 4> p{};
    raster.read_pixels_float(x, y, 1, 1, p.data());
    return p;
  }
  void clear_color(std::array<double, 4> c) {
    ClearRequest r;
    r.color = true;
    r.depth = true;
    r.stencil = true;
    r.color_value = c;
    raster.clear(RasterState{}, r);
  }
  // A window-aligned rectangle through the whole pipeline.
  void rect(const RasterState& state, double x, double y, double w, double h, std::array<double, 4> color,
            double z = 0.5) {
    DrawTexRect r;
    r.x = x;
    r.y = y;
    r.width = w;
    r.height = h;
    r.z = z;
    r.color = color;
    raster.draw_tex(state, r);
  }
  OpCounts counts;
  Rasterizer raster;
  BackSurfaceId surface = 0;

 private:
  SurfaceDesc desc_;
};

}  // namespace simdavid::testing
