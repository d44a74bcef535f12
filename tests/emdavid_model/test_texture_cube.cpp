// Cube maps in the sampler: the major-axis face selection and face (s, t)
// against OES_texture_cube_map's table (written here as data, independently
// of cube_coord's branches), at face centres, edges and corners, ties, and
// magnitudes that need the 32-bit cut; the decoded six-face layout; the
// validation of a cube state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "hw_regs/emdavid_regs.h"
#include "hw_regs/texture_layout.h"
#include "texture.h"

namespace emdavid {
namespace {

using hw::emdavid::CubeFace;
using hw::emdavid::ErrorCode;
using hw::emdavid::TexFormat;

constexpr uint32_t kF = 16;
constexpr int64_t kOne = int64_t{1} << kF;

// The extension's table: for each face, which axis (0 = x, 1 = y, 2 = z)
// and sign give sc and tc; ma is the face's own axis.
struct Row {
  CubeFace face;
  int ma_axis, ma_sign;
  int sc_axis, sc_sign, tc_axis, tc_sign;
};
constexpr Row kTable[6] = {
    {CubeFace::POSITIVE_X, 0, +1, 2, -1, 1, -1}, {CubeFace::NEGATIVE_X, 0, -1, 2, +1, 1, -1},
    {CubeFace::POSITIVE_Y, 1, +1, 0, +1, 2, +1}, {CubeFace::NEGATIVE_Y, 1, -1, 0, +1, 2, -1},
    {CubeFace::POSITIVE_Z, 2, +1, 0, +1, 1, -1}, {CubeFace::NEGATIVE_Z, 2, -1, 0, -1, 1, -1},
};

// Face (s, t) from the table in double, for a direction whose major axis is
// unambiguous.
void expect_table(const int64_t r[3]) {
  int ma_axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::llabs(r[a]) > std::llabs(r[ma_axis])) ma_axis = a;
  const Row* row = nullptr;
  for (const Row& w : kTable)
    if (w.ma_axis == ma_axis && (r[ma_axis] >= 0) == (w.ma_sign > 0)) row = &w;
  ASSERT_NE(row, nullptr);
  const double ma = std::fabs(static_cast<double>(r[ma_axis]));
  const double s = (row->sc_sign * static_cast<double>(r[row->sc_axis]) / ma + 1) / 2;
  const double t = (row->tc_sign * static_cast<double>(r[row->tc_axis]) / ma + 1) / 2;
  const CubeCoord c = cube_coord(r[0], r[1], r[2], kF);
  EXPECT_EQ(c.face, row->face) << r[0] << "," << r[1] << "," << r[2];
  EXPECT_NEAR(static_cast<double>(c.s), s * kOne, 1.0) << r[0] << "," << r[1] << "," << r[2];
  EXPECT_NEAR(static_cast<double>(c.t), t * kOne, 1.0) << r[0] << "," << r[1] << "," << r[2];
}

TEST(CubeFaces, FaceCentresAndOffAxisDirectionsFollowTheTable) {
  const int64_t m = 5 * kOne;
  for (int axis = 0; axis < 3; ++axis)
    for (const int sign : {+1, -1}) {
      int64_t r[3] = {0, 0, 0};
      r[axis] = sign * m;
      const CubeCoord c = cube_coord(r[0], r[1], r[2], kF);
      EXPECT_EQ(c.s, kOne / 2);
      EXPECT_EQ(c.t, kOne / 2);
      expect_table(r);
      // Minor components of every sign, up to just inside the edges.
      for (const int64_t a : {-m + 1, -m / 3, int64_t{7}, m / 2, m - 1})
        for (const int64_t b : {-m + 1, -m / 5, m / 4, m - 1}) {
          int64_t d[3];
          d[axis] = sign * m;
          d[(axis + 1) % 3] = a;
          d[(axis + 2) % 3] = b;
          expect_table(d);
        }
    }
}

TEST(CubeFaces, EdgesAndCornersMapToTheFaceBorderAndTiesGoToXThenY) {
  // +X face, on its edge towards +Z: |x| == |z| ties to x; sc = -rz = -1 -> s = 0.
  CubeCoord c = cube_coord(kOne, 0, kOne, kF);
  EXPECT_EQ(c.face, CubeFace::POSITIVE_X);
  EXPECT_EQ(c.s, 0);
  EXPECT_EQ(c.t, kOne / 2);
  // The corner (+1, +1, +1): x wins, sc = -1, tc = -1 -> (0, 0).
  c = cube_coord(kOne, kOne, kOne, kF);
  EXPECT_EQ(c.face, CubeFace::POSITIVE_X);
  EXPECT_EQ(c.s, 0);
  EXPECT_EQ(c.t, 0);
  // The corner (-1, -1, -1): -X, sc = +rz = -1 -> 0, tc = -ry = +1 -> 1.0.
  c = cube_coord(-kOne, -kOne, -kOne, kF);
  EXPECT_EQ(c.face, CubeFace::NEGATIVE_X);
  EXPECT_EQ(c.s, 0);
  EXPECT_EQ(c.t, kOne);
  // y == z ties to y: +Y with tc = +rz = 1 -> t = 1.0.
  c = cube_coord(0, kOne, kOne, kF);
  EXPECT_EQ(c.face, CubeFace::POSITIVE_Y);
  EXPECT_EQ(c.s, kOne / 2);
  EXPECT_EQ(c.t, kOne);
  // One unit past the tie the other face wins.
  c = cube_coord(kOne, 0, kOne + 1, kF);
  EXPECT_EQ(c.face, CubeFace::POSITIVE_Z);
  EXPECT_EQ(c.s, kOne - 1);  // sc / |ma| = 65536 / 65537, one ulp inside the border
  c = cube_coord(0, -kOne - 1, -kOne, kF);
  EXPECT_EQ(c.face, CubeFace::NEGATIVE_Y);
  // The zero direction reads the centre of +X rather than dividing by 0.
  c = cube_coord(0, 0, 0, kF);
  EXPECT_EQ(c.face, CubeFace::POSITIVE_X);
  EXPECT_EQ(c.s, kOne / 2);
  EXPECT_EQ(c.t, kOne / 2);
}

TEST(CubeFaces, HugeComponentsAreCutTo32BitsWithoutOverflow) {
  const int64_t big = int64_t{1} << 60;
  const int64_t r[3] = {big, big / 2, -big / 4};  // +X: s = (1/4 + 1) / 2, t = (-1/2 + 1) / 2
  const CubeCoord c = cube_coord(r[0], r[1], r[2], kF);
  EXPECT_EQ(c.face, CubeFace::POSITIVE_X);
  EXPECT_EQ(c.s, kOne * 5 / 8);
  EXPECT_EQ(c.t, kOne / 4);
  expect_table(r);
  const CubeCoord n = cube_coord(-(int64_t{1} << 62), 3, -5, 24);
  EXPECT_EQ(n.face, CubeFace::NEGATIVE_X);
  EXPECT_EQ(n.s, int64_t{1} << 23);
}

TEST(CubeFaces, DecodeLaysOutSixFullChainsAndForcesClampToEdge) {
  namespace c = hw::emdavid::TEX_CTRL;
  namespace z = hw::emdavid::TEX_SIZE;
  const uint32_t ctrl = c::ENABLE.put(1) | c::CUBE.put(1) | c::FORMAT.put(TexFormat::RGB565) |
                        c::WRAP_S.put(hw::emdavid::TexWrap::REPEAT) | c::LEVELS.put(4);
  const TextureState ts = TextureState::decode(ctrl, z::LOG2_W.put(3) | z::LOG2_H.put(3), 0x1000);
  EXPECT_TRUE(ts.cube);
  EXPECT_EQ(ts.wrap_s, hw::emdavid::TexWrap::CLAMP_TO_EDGE);
  EXPECT_EQ(ts.wrap_t, hw::emdavid::TexWrap::CLAMP_TO_EDGE);
  // 8x8, 4x4, 2x2, 1x1 of 2 bytes: 128 + 32 + 16 (8 rounded up) + 16 = 192 bytes per face.
  EXPECT_EQ(ts.face_bytes, 192u);
  EXPECT_EQ(hw::emdavid::face_offset(TexFormat::RGB565, 3, 4, 5), 5u * 192u);
  EXPECT_EQ(hw::emdavid::cube_texture_bytes(TexFormat::RGB565, 3, 4), 6u * 192u);
  EXPECT_EQ(validate_texture(ts, 0x1000 + 6 * 192), ErrorCode::NONE);
  EXPECT_EQ(validate_texture(ts, 0x1000 + 6 * 192 - 1), ErrorCode::TEX_ADDRESS_RANGE) << "all six faces must fit";
  const TextureState wide = TextureState::decode(ctrl, z::LOG2_W.put(3) | z::LOG2_H.put(2), 0x1000);
  EXPECT_EQ(validate_texture(wide, 1u << 20), ErrorCode::BAD_TEX_CONFIG) << "cube faces are square";

  // Each face's texels come from its own chain.
  struct Sink {
    std::vector<uint32_t> addrs;
    void texel(uint32_t a, uint32_t) { addrs.push_back(a); }
  } sink;
  std::vector<uint8_t> gmem(0x2000, 0);
  for (uint32_t f = 0; f < 6; ++f) sample_face(ts, gmem.data(), f, 0, 0, kF, 0, sink);
  ASSERT_EQ(sink.addrs.size(), 6u);
  for (uint32_t f = 0; f < 6; ++f) EXPECT_EQ(sink.addrs[f], 0x1000 + f * 192) << f;
}

}  // namespace
}  // namespace emdavid
