// Coverage and interpolation of the simDavid rasterizer against exact,
// independently computed answers: pixel sets and areas, the bottom-left
// fill rule, watertight shared edges, slivers and sub-pixel triangles,
// perspective-correct attributes, lines, points and their smooth coverage.
#include <cmath>
#include <random>

#include "back_fixture.h"
#include "edge_distance.h"

namespace simdavid::testing {
namespace {

// Counts hits per pixel in the red channel: additive blending of 1/255.
RasterState counting_state() {
  RasterState s;
  s.blend.enabled = true;
  s.blend.src_rgb = s.blend.dst_rgb = s.blend.src_alpha = s.blend.dst_alpha = BlendFactor::one;
  return s;
}
constexpr std::array<double, 4> kOneHit{1.0 / 255, 0, 0, 0};

class Raster : public Back {
 protected:
  // Sum of the float red channel: with counting_state() and a white source
  // whose alpha is its coverage, the covered area.
  double red_sum() const {
    double sum = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) sum += pixel_float(x, y)[0];
    return sum;
  }
};

TEST_F(Raster, RightTriangleCoversTheCentresStrictlyInsideItsHypotenuse) {
  clear_color({0, 0, 0, 0});
  raster.triangle(counting_state(), vertex(0, 0, 0.5, kOneHit), vertex(8, 0, 0.5, kOneHit), vertex(0, 8, 0.5, kOneHit));
  // Centres (i + 1/2, j + 1/2) with i + j < 7; those with i + j == 7 lie on
  // the hypotenuse, a right (upper) edge that does not own them.
  int covered = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const int hits = pixel(i, j)[0];
      EXPECT_EQ(hits, i + j < 7 ? 1 : 0) << i << "," << j;
      covered += hits;
    }
  EXPECT_EQ(covered, 28);
  EXPECT_EQ(counts.fragments, 28u);
}

TEST_F(Raster, CentresOnLeftAndBottomEdgesBelongToTheQuadAsInLlvmpipe) {
  clear_color({0, 0, 0, 0});
  // x 2.5..5.5, y 9.5..11.5: every boundary passes through centres.
  const Vertex a = vertex(2.5, 9.5, 0.5, kOneHit), b = vertex(5.5, 9.5, 0.5, kOneHit);
  const Vertex c = vertex(5.5, 11.5, 0.5, kOneHit), d = vertex(2.5, 11.5, 0.5, kOneHit);
  raster.triangle(counting_state(), a, b, c);
  raster.triangle(counting_state(), a, c, d);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i)
      EXPECT_EQ(pixel(i, j)[0], (i >= 2 && i <= 4 && j >= 9 && j <= 10) ? 1 : 0) << i << "," << j;
}

TEST_F(Raster, ClockwiseAndCounterClockwiseGiveTheSamePixels) {
  clear_color({0, 0, 0, 0});
  raster.triangle(counting_state(), vertex(1.2, 0.7, 0.5, kOneHit), vertex(13.1, 4.4, 0.5, kOneHit),
                  vertex(5.5, 14.5, 0.5, kOneHit));
  const auto ccw = frame();
  clear_color({0, 0, 0, 0});
  raster.triangle(counting_state(), vertex(1.2, 0.7, 0.5, kOneHit), vertex(5.5, 14.5, 0.5, kOneHit),
                  vertex(13.1, 4.4, 0.5, kOneHit));
  EXPECT_EQ(frame(), ccw);
}

// A jittered grid of triangles (many shared edges through centres, random
// slopes) covers every pixel of the rectangle exactly once.
class Watertight : public Back {
 protected:
  Watertight() : Back(make_desc(64, 64)) {}
};

TEST_F(Watertight, JitteredMeshCoversEveryPixelExactlyOnce) {
  clear_color({0, 0, 0, 0});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> jitter(-1.9, 1.9);
  constexpr int kN = 9;
  constexpr double kStep = 7;
  std::array<std::array<Vertex, kN>, kN> grid;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const bool border = i == 0 || j == 0 || i == kN - 1 || j == kN - 1;
      // Some interior vertices sit exactly on centres or pixel corners.
      const double jx = border ? 0 : ((i + j) % 3 == 0 ? 0.5 : jitter(rng));
      const double jy = border ? 0 : ((i + j) % 3 == 0 ? 0.5 : jitter(rng));
      grid[j][i] = vertex(4 + i * kStep + jx, 4 + j * kStep + jy, 0.5, kOneHit);
    }
  for (int j = 0; j + 1 < kN; ++j)
    for (int i = 0; i + 1 < kN; ++i) {
      const Vertex &a = grid[j][i], &b = grid[j][i + 1], &c = grid[j + 1][i + 1], &d = grid[j + 1][i];
      raster.triangle(counting_state(), a, b, c);
      raster.triangle(counting_state(), a, c, d);
    }
  // The outer boundary is the axis-aligned square 4..60: centres 4.5..59.5.
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      ASSERT_EQ(pixel(x, y)[0], (x >= 4 && x < 60 && y >= 4 && y < 60) ? 1 : 0) << x << "," << y;
  EXPECT_EQ(counts.fragments, 56u * 56u);
}

// An independent point-in-triangle test in long double for random
// triangles, slivers and sub-pixel triangles (centres within 1e-9 of an
// edge, where only the tie rule decides, are skipped).
TEST_F(Watertight, RandomTrianglesSliversAndSubpixelTrianglesCoverExactlyTheInteriorCentres) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-4, 68), small(-0.8, 0.8);
  for (int n = 0; n < 300; ++n) {
    std::array<Vertex, 3> v;
    const int kind = n % 3;  // 0 random, 1 sliver, 2 sub-pixel
    const double bx = pos(rng), by = pos(rng);
    for (int k = 0; k < 3; ++k) {
      if (kind == 0) {
        v[k] = vertex(pos(rng), pos(rng), 0.5, kOneHit);
      } else if (kind == 1) {
        v[k] = vertex(bx + (k == 1 ? 50 : 0) + small(rng) * 0.1, by + k * 0.3 + small(rng) * 0.1, 0.5, kOneHit);
      } else {
        v[k] = vertex(bx + small(rng), by + small(rng), 0.5, kOneHit);
      }
    }
    clear_color({0, 0, 0, 0});
    const uint64_t before = counts.fragments;
    raster.triangle(counting_state(), v[0], v[1], v[2]);
    uint64_t expected = 0;
    bool ambiguous = false;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const long double px = x + 0.5L, py = y + 0.5L;
        long double e[3];
        for (int k = 0; k < 3; ++k) {
          const Vertex &a = v[k], &b = v[(k + 1) % 3];
          e[k] = (static_cast<long double>(b.x) - a.x) * (py - a.y) - (static_cast<long double>(b.y) - a.y) * (px - a.x);
        }
        const bool near = std::fabs(e[0]) < 1e-9L || std::fabs(e[1]) < 1e-9L || std::fabs(e[2]) < 1e-9L;
        const bool in = (e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0);
        if (near) {
          ambiguous = true;
          continue;
        }
        expected += in;
        ASSERT_EQ(pixel(x, y)[0], in ? 1 : 0) << "triangle " << n << " pixel " << x << "," << y;
      }
    if (!ambiguous) {
      EXPECT_EQ(counts.fragments - before, expected) << "triangle " << n;
    }
  }
}

TEST_F(Raster, ZeroAreaTrianglesAreDroppedAndCounted) {
  raster.triangle(RasterState{}, vertex(1, 1), vertex(5, 5), vertex(9, 9));
  raster.triangle(RasterState{}, vertex(1, 1), vertex(1, 1), vertex(9, 3));
  EXPECT_EQ(counts.triangles_zero_area, 2u);
  EXPECT_EQ(counts.fragments, 0u);
}

TEST_F(Raster, ScissorLimitsFragmentsAndTheirCount) {
  RasterState s;
  s.scissor_test = true;
  s.scissor_x = 2;
  s.scissor_y = 3;
  s.scissor_width = 4;
  s.scissor_height = 5;
  raster.triangle(s, vertex(-10, -10), vertex(40, -10), vertex(-10, 40));
  EXPECT_EQ(counts.fragments, 20u);
  EXPECT_EQ(pixel(2, 3)[0], 255);
  EXPECT_EQ(pixel(1, 3)[0], 0);
  EXPECT_EQ(pixel(6, 3)[0], 0);
}

TEST_F(Raster, EdgeFragmentsAreThoseWithinOnePixelOfAnEdge) {
  // Axis-aligned 10x10 square from two triangles: per triangle, centres
  // within 1 px of one of its three edges (the diagonal included).
  raster.triangle(RasterState{}, vertex(3, 3), vertex(13, 3), vertex(13, 13));
  uint64_t expected = 0;
  for (int y = 3; y < 13; ++y)
    for (int x = 3; x < 13; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      if (!(py - 3 < px - 3 || (py == px))) continue;  // below the diagonal (ties go to the lower triangle)
      const double d_diag = std::fabs(px - py) / std::sqrt(2.0);
      if (py - 3 < 1 || 13 - px < 1 || d_diag < 1) ++expected;
    }
  EXPECT_EQ(counts.edge_fragments, expected);
  EXPECT_GT(counts.fragments, counts.edge_fragments);
}

// within_a_pixel decides most points from squares; it must agree with the
// rule's own computation everywhere, above all at a distance of one pixel,
// where |e| * (1 / length) rounds either way (49 * (1 / 49) < 1, 3 * (1 / 3)
// is not).
TEST(EdgeDistance, WithinAPixelAgreesWithTheSquareRootRuleAtAndNearOnePixel) {
  const auto rule = [](double e, double dx, double dy) { return std::fabs(e) * (1 / std::sqrt(dx * dx + dy * dy)) < 1; };
  EXPECT_TRUE(within_a_pixel(49, 0, 49));
  EXPECT_FALSE(within_a_pixel(3, 0, 3));
  for (int l = 1; l <= 4096; ++l)
    for (const double e : {double(l), -double(l), std::nextafter(double(l), 0.0), std::nextafter(double(l), 1e9)})
      for (const auto& [dx, dy] : {std::pair{0.0, double(l)}, std::pair{double(l), 0.0}, std::pair{-double(l), 0.0}})
        ASSERT_EQ(within_a_pixel(e, dx, dy), rule(e, dx, dy)) << "e " << e << " edge " << dx << ", " << dy;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-700, 700), offset(-40, 40);
  for (int i = 0; i < 200000; ++i) {
    const double dx = coord(rng), dy = coord(rng), length = std::sqrt(dx * dx + dy * dy);
    const double e = (i % 2 ? length : -length) * (1 + std::ldexp(offset(rng), -52));  // within ~40 ulp of a pixel
    ASSERT_EQ(within_a_pixel(e, dx, dy), rule(e, dx, dy)) << "e " << e << " edge " << dx << ", " << dy;
    const double far = length * (0.5 + offset(rng) / 40);  // anywhere from 0 to 1.5 px
    ASSERT_EQ(within_a_pixel(far, dx, dy), rule(far, dx, dy)) << "e " << far << " edge " << dx << ", " << dy;
  }
  // Outside the guarded range the rule itself decides.
  for (const double dx : {0x1p-470, 0x1p460, 0.0})
    for (const double e : {0.0, dx, 2 * dx, 0x1p-1000, 1e300})
      EXPECT_EQ(within_a_pixel(e, dx, 0), rule(e, dx, 0)) << "e " << e << " edge " << dx;
}

TEST_F(Raster, ColourIsPerspectiveCorrect) {
  // Screen-space barycentrics b at a centre, then GL 3.5.1's
  // sum(b_i c_i / w_i) / sum(b_i / w_i).
  Vertex v[3] = {vertex(1, 1, 0.5, {1, 0, 0, 1}), vertex(15, 2, 0.5, {0, 1, 0, 1}), vertex(4, 15, 0.5, {0, 0, 1, 1})};
  const double w[3] = {1, 4, 10};
  for (int k = 0; k < 3; ++k) v[k].inv_w = 1 / w[k];
  raster.triangle(RasterState{}, v[0], v[1], v[2]);
  for (auto [x, y] : {std::pair{5, 5}, {9, 4}, {5, 10}, {3, 3}}) {
    const double px = x + 0.5, py = y + 0.5;
    const auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
      return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    };
    const double total = area(v[0].x, v[0].y, v[1].x, v[1].y, v[2].x, v[2].y);
    const double b[3] = {area(px, py, v[1].x, v[1].y, v[2].x, v[2].y) / total,
                         area(v[0].x, v[0].y, px, py, v[2].x, v[2].y) / total,
                         area(v[0].x, v[0].y, v[1].x, v[1].y, px, py) / total};
    const double den = b[0] / w[0] + b[1] / w[1] + b[2] / w[2];
    const auto got = pixel_float(x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], (b[c] / w[c]) / den, 1e-6) << x << "," << y << " channel " << c;
  }
}

TEST_F(Raster, FlatShadingTakesTheThirdVertexColour) {
  RasterState s;
  s.flat_shading = true;
  raster.triangle(s, vertex(0, 0, 0.5, {1, 0, 0, 1}), vertex(16, 0, 0.5, {0, 1, 0, 1}), vertex(0, 16, 0.5, {0, 0, 1, 1}));
  EXPECT_EQ(pixel(2, 2), (std::array<uint8_t, 4>{0, 0, 255, 255}));
}

TEST_F(Raster, XMajorLineLightsOneFragmentPerColumnUpToItsEnd) {
  raster.line(RasterState{}, vertex(1.5, 2.3), vertex(9.5, 5.4));
  // Columns 1..8, in each the row of the line at the column's centre; the
  // end sits in pixel 9's diamond, which is therefore not drawn.
  EXPECT_EQ(counts.fragments, 8u);
  for (int i = 1; i <= 8; ++i) {
    const double y = 2.3 + (i + 0.5 - 1.5) * (5.4 - 2.3) / 8;
    EXPECT_EQ(pixel(i, static_cast<int>(std::floor(y)))[0], 255) << i;
  }
  EXPECT_EQ(pixel(9, 5)[0], 0);
}

TEST_F(Raster, LineEndsFollowTheDiamondExitRule) {
  // Starts inside pixel 3's diamond, past its centre: the segment exits the
  // diamond, so 3 is drawn; ends inside pixel 8's diamond: 8 is not.
  raster.line(RasterState{}, vertex(3.7, 2.5), vertex(8.2, 2.5));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(pixel(i, 2)[0], (i >= 3 && i <= 7) ? 255 : 0) << i;
  clear_color({0, 0, 0, 0});
  // Off the centre line: starts outside 3's diamond and moves away from it;
  // ends past 8's centre, outside its diamond, which it crossed: 4..8.
  raster.line(RasterState{}, vertex(3.7, 2.1), vertex(8.9, 2.1));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(pixel(i, 2)[0], (i >= 4 && i <= 8) ? 255 : 0) << i;
}

TEST_F(Raster, LinesOnPixelBoundariesGoBelowAndLeft) {
  raster.line(RasterState{}, vertex(2.5, 5), vertex(6.5, 5));
  EXPECT_EQ(pixel(3, 4)[0], 255);
  EXPECT_EQ(pixel(3, 5)[0], 0);
  raster.line(RasterState{}, vertex(10, 8.5), vertex(10, 12.5));
  EXPECT_EQ(pixel(9, 9)[0], 255);
  EXPECT_EQ(pixel(10, 9)[0], 0);
  EXPECT_EQ(counts.fragments, 8u);
}

TEST_F(Raster, WideLineIsARunOfWidthPixelsAcrossTheMinorAxis) {
  RasterState s;
  s.line_width = 3;
  raster.line(s, vertex(2.5, 7.5), vertex(12.5, 7.5));
  EXPECT_EQ(counts.fragments, 30u);
  EXPECT_EQ(pixel(5, 6)[0], 255);
  EXPECT_EQ(pixel(5, 8)[0], 255);
  EXPECT_EQ(pixel(5, 9)[0], 0);
}

TEST_F(Raster, SmoothLineCoverageSumsToItsArea) {
  RasterState s = counting_state();
  s.line_smooth = true;
  s.line_width = 2;
  s.blend.src_rgb = BlendFactor::src_alpha;
  clear_color({0, 0, 0, 0});
  raster.line(s, vertex(3.3, 4.1), vertex(12.7, 10.9));
  const double length = std::hypot(12.7 - 3.3, 10.9 - 4.1);
  EXPECT_NEAR(red_sum(), length * 2, 1e-4);
}

TEST_F(Raster, AliasedPointsAreSquaresOfTheRoundedSize) {
  Vertex v = vertex(5.3, 5.8);
  v.point_size = 3.4;  // rounds to 3, odd: centred on pixel (5, 5)
  raster.point(RasterState{}, v);
  EXPECT_EQ(counts.fragments, 9u);
  EXPECT_EQ(pixel(4, 4)[0], 255);
  EXPECT_EQ(pixel(6, 6)[0], 255);
  EXPECT_EQ(pixel(7, 6)[0], 0);
  v = vertex(10.4, 10.6);
  v.point_size = 2;  // even: centred on the nearest corner (10, 11)
  raster.point(RasterState{}, v);
  EXPECT_EQ(counts.fragments, 13u);
  EXPECT_EQ(pixel(9, 10)[0], 255);
  EXPECT_EQ(pixel(10, 11)[0], 255);
  EXPECT_EQ(pixel(11, 11)[0], 0);
}

TEST_F(Raster, SmoothPointCoverageIsTheExactDiscArea) {
  RasterState s = counting_state();
  s.point_smooth = true;
  s.blend.src_rgb = BlendFactor::src_alpha;
  clear_color({0, 0, 0, 0});
  Vertex v = vertex(7.3, 8.1, 0.5, {1, 0, 0, 1});
  v.point_size = 5;
  raster.point(s, v);
  EXPECT_NEAR(red_sum(), M_PI * 2.5 * 2.5, 1e-5);
  // A pixel wholly inside is fully covered.
  EXPECT_FLOAT_EQ(pixel_float(7, 8)[0], 1.0f);
}

TEST_F(Raster, PointSpriteCoordinatesSpanTheSquare) {
  // A 4x4 texture whose texels encode their column in red (64 * i).
  const TextureId tex = raster.texture_create();
  std::vector<uint8_t> texels(4 * 4 * 4, 255);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) texels[(j * 4 + i) * 4] = static_cast<uint8_t>(64 * i);
  raster.texture_image(tex, 0, 0, 4, 4, BaseFormat::rgba, texels.data());
  RasterState s;
  s.point_sprite = true;
  s.units[0].enabled = true;
  s.units[0].texture = tex;
  s.units[0].min_filter = s.units[0].mag_filter = Filter::nearest;
  s.units[0].coord_replace = true;
  s.units[0].env.mode = EnvMode::replace;
  Vertex v = vertex(8, 8);
  v.point_size = 4;  // pixels 6..9: s = 1/8, 3/8, 5/8, 7/8 -> texel columns 0..3
  raster.point(s, v);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(pixel(6 + i, 7)[0], 64 * i) << i;
}

}  // namespace
}  // namespace simdavid::testing
