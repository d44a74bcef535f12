// Aliased lines as the pieces T&L sends (lines.cpp): whatever lattice
// parallelograms a line becomes, the pixels they cover under the device's
// fill rule are exactly those of llvmpipe's parallelogram, evaluated pixel
// by pixel; and a straight staircase is one piece, not one quad per step.
#include <GLES/gl.h>

#include <cstdint>
#include <random>
#include <set>
#include <string>

#include "gl_fixture.h"
#include "lines.h"
#include "mesa_pixels.h"
#include "raster_ref.h"

namespace {

using raster_ref::Pixel;

constexpr int kSide = 32;  // mesa_pixels::use_case_window()

class LinePieceTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    mesa_pixels::use_case_window();
    glEnableClientState(GL_VERTEX_ARRAY);
  }
  // Draws one aliased line and returns the pixels of the triangles it became.
  std::set<Pixel> draw(float ax, float ay, float bx, float by, float width) {
    ctx().pipeline->out_count = 0;
    glLineWidth(width);
    const float xy[] = {ax, ay, bx, by};
    glVertexPointer(2, GL_FLOAT, 0, xy);
    glDrawArrays(GL_LINES, 0, 2);
    return raster_ref::covered(out(), out_count(), kSide);
  }
  static std::set<Pixel> llvmpipe(float ax, float ay, float bx, float by, float width) {
    std::set<Pixel> px;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x)
        if (gles::llvmpipe_line_covers(ax, ay, bx, by, width, x, y)) px.insert({x, y});
    return px;
  }
};

TEST_F(LinePieceTest, PiecesCoverExactlyLlvmpipesPixelsForRandomLines) {
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<float> pos(1.0f, 31.0f);
  // Ends on llvmpipe's 1/256 grid, on pixel centres and corners, and
  // anywhere, so ties of the diamond-exit rule and of the fill rule occur.
  auto end = [&](int kind) {
    const float v = pos(rng);
    switch (kind) {
      case 0: return std::round(v * 256) / 256;
      case 1: return std::floor(v) + 0.5f;
      case 2: return std::round(v);
      default: return v;
    }
  };
  for (int i = 0; i < 1000; ++i) {
    const int kind = i % 4;
    const float ax = end(kind), ay = end(kind), bx = end(kind), by = end(kind);
    const float width = static_cast<float>(1 + i % 5);
    const std::set<Pixel> want = llvmpipe(ax, ay, bx, by, width);
    ASSERT_EQ(draw(ax, ay, bx, by, width), want)
        << "line " << i << " from (" << ax << ", " << ay << ") to (" << bx << ", " << by << ") width " << width;
  }
}

TEST_F(LinePieceTest, StraightStaircasesAreOnePiece) {
  struct Case {
    float ax, ay, bx, by;
    uint32_t quads;
  };
  // 45 degrees both ways and in both directions, slope 1/2 from pixel
  // centres, slope 2 (y-major) from pixel edges. Slope 2 from pixel centres
  // puts every other row's run on a fill-rule tie in a phase no lattice edge
  // through a pixel corner has: that line takes seven pieces.
  const Case cases[] = {{2.5f, 2.5f, 29.5f, 29.5f, 1}, {29.5f, 2.5f, 2.5f, 29.5f, 1},
                        {29.5f, 29.5f, 2.5f, 2.5f, 1}, {2.5f, 4.5f, 28.5f, 17.5f, 1},
                        {4.0f, 2.5f, 17.0f, 28.5f, 1}, {4.5f, 2.5f, 17.5f, 28.5f, 7}};
  for (const Case& c : cases) {
    EXPECT_EQ(draw(c.ax, c.ay, c.bx, c.by, 1), llvmpipe(c.ax, c.ay, c.bx, c.by, 1));
    EXPECT_EQ(out_count(), 6 * c.quads) << "from (" << c.ax << ", " << c.ay << ") to (" << c.bx << ", " << c.by << ")";
  }
}

}  // namespace
