// Coverage and interpolation: watertightness of shared edges, agreement with
// an exact coverage reference on stiff triangles, culling, shading and
// perspective-correct interpolation.
#include <gtest/gtest.h>

#include <random>

#include "model_harness.h"

namespace emdavid::test {
namespace {

// Exact coverage reference, written independently of the model: vertices as
// the s15.16 words of the VB, snapped to `sp` subpixel bits, pixel centres at
// .5, edge functions in __int128, bottom-left rule in y-up window coordinates.
struct Ref {
  __int128 x[3], y[3];
  bool ok = false;
  Ref(const V* v, uint32_t sp) {
    for (int i = 0; i < 3; ++i) {
      const int64_t sx = static_cast<int32_t>(fix16(v[i].x)), sy = static_cast<int32_t>(fix16(v[i].y));
      // round to the grid of 2^-sp, then express in 2^-(sp+1) units
      x[i] = ((sx + ((1ll << (16 - sp)) >> 1)) >> (16 - sp)) * 2;
      y[i] = ((sy + ((1ll << (16 - sp)) >> 1)) >> (16 - sp)) * 2;
    }
    const __int128 area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    ok = area != 0;
    if (area < 0) std::swap(x[1], x[2]), std::swap(y[1], y[2]);
  }
  bool covers(int32_t i, int32_t j, uint32_t sp) const {
    if (!ok) return false;
    const __int128 px = (__int128{i} * 2 + 1) << sp, py = (__int128{j} * 2 + 1) << sp;
    for (int k = 0; k < 3; ++k) {
      const int n = (k + 1) % 3;
      const __int128 dx = x[n] - x[k], dy = y[n] - y[k];
      const __int128 e = dx * (py - y[k]) - dy * (px - x[k]);
      const bool bottom_left = dy < 0 || (dy == 0 && dx > 0);
      if (e < 0 || (e == 0 && !bottom_left)) return false;
    }
    return true;
  }
};

// Additive blending of 1/255 red per triangle: R counts the triangles that
// covered the pixel.
void count_coverage_state(Harness& h) {
  h.state({{e::BLEND::kOffset, e::BLEND::ENABLE.put(1) | e::BLEND::SRC_RGB.put(e::BlendFactor::ONE) |
                                   e::BLEND::DST_RGB.put(e::BlendFactor::ONE) |
                                   e::BLEND::SRC_ALPHA.put(e::BlendFactor::ONE) |
                                   e::BLEND::DST_ALPHA.put(e::BlendFactor::ONE)}});
}
constexpr uint32_t kOneRed = rgba(1, 0, 0, 0);

void watertight_mesh(uint32_t width, uint32_t height, uint32_t sp, uint32_t cells_x, uint32_t cells_y) {
  Params p;
  p.formats.subpixel_bits = sp;
  Harness h(8u << 20, p);
  h.target(width, height);
  count_coverage_state(h);
  std::mt19937 rng(sp * 1000 + width);
  // Small enough that every quad stays convex, so the two triangles never fold.
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::vector<V> grid((cells_x + 1) * (cells_y + 1));
  for (uint32_t j = 0; j <= cells_y; ++j)
    for (uint32_t i = 0; i <= cells_x; ++i) {
      const double cw = double(width) / cells_x, ch = double(height) / cells_y;
      const bool border_x = i == 0 || i == cells_x, border_y = j == 0 || j == cells_y;
      V& v = grid[j * (cells_x + 1) + i];
      v.x = i * cw + (border_x ? 0 : jitter(rng) * cw);
      v.y = j * ch + (border_y ? 0 : jitter(rng) * ch);
      v.color = kOneRed;
    }
  std::vector<V> tris;
  for (uint32_t j = 0; j < cells_y; ++j)
    for (uint32_t i = 0; i < cells_x; ++i) {
      const V& a = grid[j * (cells_x + 1) + i];
      const V& b = grid[j * (cells_x + 1) + i + 1];
      const V& c = grid[(j + 1) * (cells_x + 1) + i];
      const V& d = grid[(j + 1) * (cells_x + 1) + i + 1];
      // Alternate diagonals and windings so both orientations meet on edges.
      if ((i + j) % 2) {
        tris.insert(tris.end(), {a, b, d});
        tris.insert(tris.end(), {a, c, d});  // clockwise
      } else {
        tris.insert(tris.end(), {a, b, c});
        tris.insert(tris.end(), {b, d, c});
      }
    }
  ASSERT_GE(tris.size() / 3, 10000u);
  h.draw(e::vb::kAttrColor, tris);
  ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
  uint64_t wrong = 0;
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      if (h.pixel(x, y) != kOneRed) ++wrong;
  EXPECT_EQ(wrong, 0u) << "pixels not covered exactly once";
  EXPECT_EQ(h.counter(e::Counter::FRAGMENTS_PASSED), uint64_t{width} * height);
}

TEST(Raster, JitteredMeshOf10kTrianglesCoversEveryPixelExactlyOnce) { watertight_mesh(640, 480, 4, 72, 72); }
TEST(Raster, JitteredMeshIsWatertightAt800x600With8SubpixelBits) { watertight_mesh(800, 600, 8, 72, 72); }
TEST(Raster, JitteredMeshIsWatertightWithoutSubpixelBits) { watertight_mesh(320, 240, 0, 72, 72); }

// Draws each triangle alone and compares every pixel of a window around it
// with the exact reference.
void expect_matches_reference(Harness& h, uint32_t width, uint32_t height, uint32_t sp, const std::vector<V>& tris) {
  for (size_t t = 0; t < tris.size(); t += 3) {
    h.command(e::COMMAND::CLEAR_COLOR.put(1));
    h.draw(e::vb::kAttrColor, {tris[t], tris[t + 1], tris[t + 2]});
    ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
    const Ref ref(&tris[t], sp);
    uint64_t mismatches = 0;
    for (uint32_t y = 0; y < height; ++y)
      for (uint32_t x = 0; x < width; ++x) {
        const bool drawn = h.pixel(x, y) != 0;
        if (drawn != ref.covers(static_cast<int32_t>(x), static_cast<int32_t>(y), sp)) ++mismatches;
      }
    EXPECT_EQ(mismatches, 0u) << "triangle " << t / 3 << ": (" << tris[t].x << "," << tris[t].y << ") ("
                              << tris[t + 1].x << "," << tris[t + 1].y << ") (" << tris[t + 2].x << ","
                              << tris[t + 2].y << ")";
  }
}

V at(double x, double y) { return V{x, y, 0.5, rgba(9, 9, 9, 9)}; }

// The rule the reference encodes, stated as pixels: an axis-aligned quad
// whose edges run through pixel centres gets its bottom row and left column
// but not its top row or right column, as llvmpipe draws it.
TEST(Raster, EdgesThroughPixelCentresBelongToTheBottomAndLeftSide) {
  Harness h;
  h.target(32, 32);
  h.command(e::COMMAND::CLEAR_COLOR.put(1));
  h.draw(e::vb::kAttrColor, {at(5.5, 9.5), at(15.5, 9.5), at(15.5, 11.5), at(5.5, 9.5), at(15.5, 11.5), at(5.5, 11.5)});
  ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 32; ++x) {
      const bool inside = x >= 5 && x < 15 && y >= 9 && y < 11;
      EXPECT_EQ(h.pixel(x, y) != 0, inside) << x << "," << y;
    }
}

TEST(Raster, StiffTrianglesMatchTheExactCoverageReference) {
  for (uint32_t sp : {0u, 4u, 8u}) {
    Params p;
    p.formats.subpixel_bits = sp;
    Harness h(4u << 20, p);
    const uint32_t w = 96, hgt = 64;
    h.target(w, hgt);
    std::vector<V> tris = {
        // slivers
        at(0.3, 0.2), at(95.7, 0.9), at(95.9, 1.1), at(3.1, 1.0), at(90.2, 60.3), at(3.2, 1.4),
        // sub-pixel triangles, one on a pixel centre
        at(10.4, 10.4), at(10.6, 10.4), at(10.5, 10.6), at(20.1, 20.1), at(20.3, 20.1), at(20.2, 20.2),
        // vertices far outside the screen (±32767 px)
        at(-32767, -32767), at(32767, -100), at(40, 32767), at(-32767, 30), at(32767, 31.5), at(32767, 33),
        at(48.5, 32.5), at(-32767.9, 32767.9), at(32767.9, 32767.9),
        // edges exactly through pixel centres (fill rule)
        at(10.5, 10.5), at(20.5, 10.5), at(10.5, 20.5), at(20.5, 10.5), at(20.5, 20.5), at(10.5, 20.5),
    };
    std::mt19937 rng(sp + 1);
    std::uniform_real_distribution<double> near(-20, 116), far(-32767, 32767);
    for (int i = 0; i < 90; ++i) tris.push_back(i % 9 == 0 ? at(far(rng), far(rng)) : at(near(rng), near(rng) * 0.66));
    expect_matches_reference(h, w, hgt, sp, tris);
    EXPECT_TRUE(h.guards_intact());
  }
}

TEST(Raster, LargeTargetWith8SubpixelBitsMatchesReferenceAt2048) {
  Params p;
  p.formats.subpixel_bits = 8;
  Harness h(20u << 20, p);
  h.target(2048, 2048);
  // A long sliver and a big triangle with far-away vertices, checked over the
  // whole 2048x2048 target.
  expect_matches_reference(h, 2048, 2048, 8,
                           {at(0.25, 0.125), at(2047.9, 2047.3), at(2047.5, 2047.9), at(-30000.3, 1000.7),
                            at(31000.1, -29000.2), at(1024.5, 32000.5)});
}

TEST(Raster, CullingDiscardsTheSelectedFacesAndCountsThem) {
  struct Case {
    uint32_t raster;
    bool ccw_drawn, cw_drawn;
  };
  const uint32_t cull = e::RASTER::CULL_ENABLE.put(1);
  const Case cases[] = {
      {0, true, true},
      {cull | e::RASTER::CULL_FACE.put(e::CullFace::BACK), true, false},
      {cull | e::RASTER::CULL_FACE.put(e::CullFace::FRONT), false, true},
      {cull | e::RASTER::CULL_FACE.put(e::CullFace::FRONT_AND_BACK), false, false},
      {cull | e::RASTER::CULL_FACE.put(e::CullFace::BACK) | e::RASTER::FRONT_CW.put(1), false, true},
  };
  for (const Case& c : cases) {
    Harness h;
    h.target(16, 8);
    h.state({{e::RASTER::kOffset, c.raster}});
    // CCW on the left half, CW on the right half.
    h.draw(e::vb::kAttrColor, {at(0, 0), at(8, 0), at(0, 8), at(8, 0), at(8, 8), at(16, 0)});
    EXPECT_EQ(h.pixel(1, 1) != 0, c.ccw_drawn) << std::hex << c.raster;
    EXPECT_EQ(h.pixel(10, 1) != 0, c.cw_drawn) << std::hex << c.raster;
    EXPECT_EQ(h.counter(e::Counter::TRIANGLES_CULLED), 2u - c.ccw_drawn - c.cw_drawn);
    EXPECT_EQ(h.counter(e::Counter::TRIANGLES_DRAWN), 0u + c.ccw_drawn + c.cw_drawn);
  }
}

TEST(Raster, ZeroAreaTrianglesAreDroppedAsCulled) {
  Harness h;
  h.target(16, 16);
  h.draw(e::vb::kAttrColor, {at(1, 1), at(9, 9), at(5, 5), at(2, 2), at(2, 2), at(2, 2)});
  EXPECT_EQ(h.counter(e::Counter::TRIANGLES_CULLED), 2u);
  EXPECT_EQ(h.counter(e::Counter::FRAGMENTS), 0u);
}

TEST(Raster, FlatShadingUsesTheLastVertexAndGouraudInterpolates) {
  const V a{0, 0, 0, rgba(255, 0, 0, 255)}, b{64, 0, 0, rgba(0, 255, 0, 255)}, c{0, 64, 0, rgba(0, 0, 255, 255)};
  Harness h;
  h.target(64, 64);
  h.state({{e::RASTER::kOffset, 0}});
  h.draw(e::vb::kAttrColor, {a, b, c});
  EXPECT_EQ(h.pixel(1, 1), rgba(0, 0, 255, 255));
  EXPECT_EQ(h.pixel(40, 10), rgba(0, 0, 255, 255));
  h.state({{e::RASTER::kOffset, e::RASTER::SHADE_GOURAUD.put(1)}});
  h.draw(e::vb::kAttrColor, {a, b, c});
  // Barycentric weights at the pixel centre (x+.5, y+.5) of a right triangle.
  for (auto [x, y] : {std::pair{1u, 1u}, {40u, 10u}, {20u, 30u}, {5u, 57u}}) {
    const double wb = (x + 0.5) / 64, wc = (y + 0.5) / 64, wa = 1 - wb - wc;
    const uint32_t px = h.pixel(x, y);
    EXPECT_NEAR(px & 0xFF, wa * 255, 1.0) << x << "," << y;
    EXPECT_NEAR((px >> 8) & 0xFF, wb * 255, 1.0) << x << "," << y;
    EXPECT_NEAR((px >> 16) & 0xFF, wc * 255, 1.0) << x << "," << y;
  }
}

// Perspective: a quad (two triangles) in 3D seen at an angle, with one
// texture coordinate s. The interpolated s (read back through an A8 texture
// of 256 texels whose alpha is the texel index, so the texel chosen reveals
// s) must match the analytic perspective-correct value.
TEST(Raster, PerspectiveCorrectTexcoordMatchesAnalyticValue) {
  Harness h;
  h.target(256, 16);
  const uint32_t tex = h.free_base();
  for (uint32_t i = 0; i < 256; ++i) h.gmem()[tex + i] = static_cast<uint8_t>(i);
  const uint32_t ctrl = e::TEX_CTRL::ENABLE.put(1) | e::TEX_CTRL::FORMAT.put(e::TexFormat::A8) |
                        e::TEX_CTRL::WRAP_S.put(e::TexWrap::CLAMP_TO_EDGE) |
                        e::TEX_CTRL::WRAP_T.put(e::TexWrap::CLAMP_TO_EDGE) |
                        e::TEX_CTRL::MIN_FILTER.put(e::TexMinFilter::NEAREST) |
                        e::TEX_CTRL::MAG_FILTER.put(e::TexMagFilter::NEAREST) | e::TEX_CTRL::LEVELS.put(1);
  h.state({{e::TEX_CTRL::offset(0), ctrl},
           {e::TEX_SIZE::offset(0), e::TEX_SIZE::LOG2_W.put(8)},
           {e::TEX_BASE::offset(0), tex},
           {e::TEX_ENV::offset(0), e::TEX_ENV::MODE.put(e::TexEnvMode::REPLACE)}});
  // Left edge at w = 1, right edge at w = 4 (q = 1/w = 1 and 0.25).
  const double ql = 1.0, qr = 0.25;
  V l0{0, 0, 0}, l1{0, 16, 0}, r0{256, 0, 0}, r1{256, 16, 0};
  l0.q = l1.q = ql, r0.q = r1.q = qr;
  l0.s0 = l1.s0 = 0.0, r0.s0 = r1.s0 = 1.0;
  const uint32_t attrs = e::vb::kAttrQ | e::vb::kAttrTex0;
  h.draw(attrs, {l0, r0, l1, r0, r1, l1});
  ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
  double worst = 0;
  for (uint32_t x = 0; x < 256; ++x) {
    const double u = (x + 0.5) / 256.0;                       // screen-space fraction
    const double s = (u * qr) / ((1 - u) * ql + u * qr);      // perspective-correct
    const double texel = std::floor(s * 256.0);
    const double got = h.pixel(x, 8) >> 24;
    // Exact except where s lies within the fixed-point bound of a texel edge.
    const double bound = 256.0 * std::ldexp(1.0, -static_cast<int>(FixedFormats{}.texcoord_frac_bits - 2));
    if (std::abs(s * 256.0 - std::round(s * 256.0)) > bound) {
      EXPECT_EQ(got, texel) << "x " << x << " s " << s;
    }
    worst = std::max(worst, std::abs(got - s * 256.0));
  }
  EXPECT_LT(worst, 1.0);
}

TEST(Raster, HugeTextureCoordinatesStayFiniteAndInsideTheTriangle) {
  Harness h;
  h.target(64, 64);
  const uint32_t tex = h.free_base();
  for (uint32_t i = 0; i < 64 * 64 * 4 * 2; ++i) h.gmem()[tex + i] = static_cast<uint8_t>(i * 7 + 1) | 1;
  h.state({{e::TEX_CTRL::offset(0), e::TEX_CTRL::ENABLE.put(1) |
                                        e::TEX_CTRL::MIN_FILTER.put(e::TexMinFilter::LINEAR_MIPMAP_LINEAR) |
                                        e::TEX_CTRL::LEVELS.put(7)},
           {e::TEX_SIZE::offset(0), e::TEX_SIZE::LOG2_W.put(6) | e::TEX_SIZE::LOG2_H.put(6)},
           {e::TEX_BASE::offset(0), tex},
           {e::TEX_ENV::offset(0), e::TEX_ENV::MODE.put(e::TexEnvMode::REPLACE)}});
  V a{2, 2, 0}, b{60, 2, 0}, c{2, 60, 0};
  a.s0 = -1e4, a.t0 = 1e4, b.s0 = 1e4, b.t0 = -1e4, c.s0 = 0.5, c.t0 = 1e4;
  a.q = 1.0, b.q = 0.001, c.q = 0.5;
  h.draw(e::vb::kAttrQ | e::vb::kAttrTex0, {a, b, c});
  ASSERT_EQ(h.error_code(), e::ErrorCode::NONE);
  const Ref ref(std::vector<V>{a, b, c}.data(), FixedFormats{}.subpixel_bits);
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x)
      EXPECT_EQ(h.pixel(x, y) != 0, ref.covers(static_cast<int32_t>(x), static_cast<int32_t>(y), 4)) << x << "," << y;
  EXPECT_TRUE(h.guards_intact());
}

}  // namespace
}  // namespace emdavid::test
