// 4x4 matrix arithmetic of the fixed-function transform path: the matrix
// stacks, the products T&L needs (MVP, normal matrix) and the constructors
// glTranslate/Rotate/Scale/Frustum/Ortho multiply by. Column-major like GL
// (m[col * 4 + row]) so glLoadMatrixf is a copy. Header-only and free of
// allocation: it runs on the target inside the firmware library.
#pragma once

#include <cmath>
#include <cstdint>

namespace gles {

struct Mat4 {
  float m[16];

  static constexpr Mat4 identity() {
    return Mat4{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
  }
  constexpr float at(int row, int col) const { return m[col * 4 + row]; }
  constexpr float& at(int row, int col) { return m[col * 4 + row]; }
  bool is_identity() const {
    const Mat4 id = identity();
    for (int i = 0; i < 16; ++i)
      if (m[i] != id.m[i]) return false;
    return true;
  }
  bool operator==(const Mat4& o) const {
    for (int i = 0; i < 16; ++i)
      if (m[i] != o.m[i]) return false;
    return true;
  }
};

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr)
      r.at(rr, c) = a.at(rr, 0) * b.at(0, c) + a.at(rr, 1) * b.at(1, c) + a.at(rr, 2) * b.at(2, c) +
                    a.at(rr, 3) * b.at(3, c);
  return r;
}

// out = m * (x, y, z, w)
inline void transform4(const Mat4& m, const float in[4], float out[4]) {
  const float x = in[0], y = in[1], z = in[2], w = in[3];
  for (int r = 0; r < 4; ++r) out[r] = m.m[r] * x + m.m[4 + r] * y + m.m[8 + r] * z + m.m[12 + r] * w;
}

// Upper-left 3x3 applied to a direction.
inline void transform_dir(const Mat4& m, const float in[3], float out[3]) {
  const float x = in[0], y = in[1], z = in[2];
  for (int r = 0; r < 3; ++r) out[r] = m.m[r] * x + m.m[4 + r] * y + m.m[8 + r] * z;
}

inline Mat4 translate_matrix(float x, float y, float z) {
  Mat4 r = Mat4::identity();
  r.at(0, 3) = x;
  r.at(1, 3) = y;
  r.at(2, 3) = z;
  return r;
}

inline Mat4 scale_matrix(float x, float y, float z) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = x;
  r.at(1, 1) = y;
  r.at(2, 2) = z;
  return r;
}

// glRotatef: angle in degrees about (x, y, z); a zero axis gives identity
// rather than the NaNs normalising it would produce.
inline Mat4 rotate_matrix(float degrees, float x, float y, float z) {
  const float len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0.0f) || !std::isfinite(len)) return Mat4::identity();
  x /= len;
  y /= len;
  z /= len;
  const float a = degrees * 3.14159265358979323846f / 180.0f;
  const float c = std::cos(a), s = std::sin(a), t = 1.0f - c;
  Mat4 r = Mat4::identity();
  // The diagonal as a^2 + (1 - a^2) c (= a^2 t + c): exactly 1 on the axis
  // of an axis-aligned rotation, where (1 - c) + c need not round to 1, as
  // Mesa's axis-aligned rotations are (glRotate(90, 0, 0, 1) then
  // glGetFixedv must give 2.0 for a scale of 2, not 1.99999).
  r.at(0, 0) = x * x + (1.0f - x * x) * c;
  r.at(0, 1) = x * y * t - z * s;
  r.at(0, 2) = x * z * t + y * s;
  r.at(1, 0) = y * x * t + z * s;
  r.at(1, 1) = y * y + (1.0f - y * y) * c;
  r.at(1, 2) = y * z * t - x * s;
  r.at(2, 0) = z * x * t - y * s;
  r.at(2, 1) = z * y * t + x * s;
  r.at(2, 2) = z * z + (1.0f - z * z) * c;
  return r;
}

// The callers validate l != r, b != t, n != f (and n, f > 0 for a frustum).
inline Mat4 frustum_matrix(float l, float r, float b, float t, float n, float f) {
  Mat4 m{};
  m.at(0, 0) = 2 * n / (r - l);
  m.at(0, 2) = (r + l) / (r - l);
  m.at(1, 1) = 2 * n / (t - b);
  m.at(1, 2) = (t + b) / (t - b);
  m.at(2, 2) = -(f + n) / (f - n);
  m.at(2, 3) = -2 * f * n / (f - n);
  m.at(3, 2) = -1;
  return m;
}

inline Mat4 ortho_matrix(float l, float r, float b, float t, float n, float f) {
  Mat4 m = Mat4::identity();
  m.at(0, 0) = 2 / (r - l);
  m.at(0, 3) = -(r + l) / (r - l);
  m.at(1, 1) = 2 / (t - b);
  m.at(1, 3) = -(t + b) / (t - b);
  m.at(2, 2) = -2 / (f - n);
  m.at(2, 3) = -(f + n) / (f - n);
  return m;
}

// The normal matrix: inverse transpose of the modelview's upper 3x3, row-major
// n[row][col]: the cofactor matrix divided by the determinant, as GL
// defines it, whenever that quotient is finite (a near-singular modelview
// then scales normals hugely and lighting saturates, as in Mesa). When it is
// not (the determinant is 0 or the quotient overflows float), or when the
// caller normalises the result anyway (NORMALIZE), only the direction is
// kept: the cofactors are divided by their largest entry (with the sign of
// the determinant, so a mirroring transform still flips normals), which
// cannot overflow when normalised; *degenerate then tells the caller to
// normalise. A rank <= 1 matrix has no normal direction left: the result is
// zero and lighting sees a zero normal (ambient + emission).
struct NormalMatrix {
  float n[3][3];
  bool degenerate;
};

inline NormalMatrix normal_matrix(const Mat4& mv, bool normalized = false) {
  float a[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r][c] = mv.at(r, c);
  float cof[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      cof[r][c] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
    }
  const float det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
  float cof_max = 0.0f;
  bool inverse_finite = std::isfinite(det) && det != 0.0f;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      cof_max = std::fmax(cof_max, std::fabs(cof[r][c]));
      inverse_finite = inverse_finite && std::isfinite(cof[r][c] / det);
    }
  NormalMatrix out{};
  out.degenerate = !inverse_finite;
  float div = det;
  if (normalized || !inverse_finite) {
    const float direction = std::isfinite(cof_max) ? cof_max : 0.0f;
    div = det < 0.0f ? -direction : direction;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.n[r][c] = div != 0.0f ? cof[r][c] / div : 0.0f;
  return out;
}

// GL_RESCALE_NORMAL (spec 2.11.3): f = 1 / |third row of M^-1|, the length
// the matrix gives the object normal (0, 0, 1), folded into the matrix so a
// normal of unit length stays unit length under a uniform scale without a
// per-vertex square root. Left alone when f is not finite (degenerate).
inline void rescale_normal_matrix(NormalMatrix& nm) {
  const float len = std::sqrt(nm.n[0][2] * nm.n[0][2] + nm.n[1][2] * nm.n[1][2] + nm.n[2][2] * nm.n[2][2]);
  if (!(len > 0.0f) || !std::isfinite(len)) return;
  const float f = 1.0f / len;
  for (auto& row : nm.n)
    for (float& v : row) v *= f;
}

}  // namespace gles
