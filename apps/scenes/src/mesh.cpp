// Mesh generators: parametric surfaces sampled on a grid (rings x columns,
// with a duplicated seam column so texture coordinates wrap cleanly) and
// triangulated row by row, which keeps index order local for the vertex
// cache in gles_api.
#include "mesh.h"

#include <GLES/gl.h>

#include <cmath>
#include <stdexcept>

namespace scenes {

namespace {

constexpr float kPi = 3.14159265358979323846f;

void push3(std::vector<float>& v, float x, float y, float z) {
  v.push_back(x);
  v.push_back(y);
  v.push_back(z);
}

void normalize3(float* v) {
  const float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (l > 0) {
    v[0] /= l;
    v[1] /= l;
    v[2] /= l;
  }
}

// Triangles of a (rows + 1) x (cols + 1) vertex grid, counter-clockwise seen
// from the side the normals point to.
void grid_indices(Mesh& m, uint32_t rows, uint32_t cols, uint32_t base = 0) {
  const uint32_t stride = cols + 1;
  if (base + (rows + 1) * stride > 65536) throw std::logic_error("mesh piece exceeds 16-bit indices");
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) {
      const auto a = static_cast<uint16_t>(base + r * stride + c), b = static_cast<uint16_t>(a + 1);
      const auto d = static_cast<uint16_t>(a + stride), e = static_cast<uint16_t>(d + 1);
      m.index.insert(m.index.end(), {a, d, b, b, d, e});
    }
}

}  // namespace

Mesh make_sphere(float radius, uint32_t slices, uint32_t stacks) {
  Mesh m;
  for (uint32_t i = 0; i <= stacks; ++i) {
    const float v = static_cast<float>(i) / stacks, phi = v * kPi;
    for (uint32_t j = 0; j <= slices; ++j) {
      const float u = static_cast<float>(j) / slices, theta = u * 2 * kPi;
      const float n[3] = {std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)};
      push3(m.position, radius * n[0], radius * n[1], radius * n[2]);
      push3(m.normal, n[0], n[1], n[2]);
      m.texcoord.push_back(u);
      m.texcoord.push_back(v);
    }
  }
  grid_indices(m, stacks, slices);
  return m;
}

Mesh make_torus(float major, float minor, uint32_t segments, uint32_t sides) {
  Mesh m;
  for (uint32_t i = 0; i <= segments; ++i) {
    const float u = static_cast<float>(i) / segments, a = u * 2 * kPi;
    for (uint32_t j = 0; j <= sides; ++j) {
      const float v = static_cast<float>(j) / sides, b = v * 2 * kPi;
      const float n[3] = {std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a)};
      push3(m.position, (major + minor * std::cos(b)) * std::cos(a), minor * std::sin(b),
            -(major + minor * std::cos(b)) * std::sin(a));
      push3(m.normal, n[0], n[1], n[2]);
      m.texcoord.push_back(u);
      m.texcoord.push_back(v);
    }
  }
  grid_indices(m, segments, sides);
  return m;
}

Mesh make_cube(float h) {
  Mesh m;
  // Per face: normal, then the two in-plane axes (u, v) with u x v = normal.
  const float faces[6][9] = {{0, 0, 1, 1, 0, 0, 0, 1, 0},  {0, 0, -1, -1, 0, 0, 0, 1, 0},
                             {1, 0, 0, 0, 0, -1, 0, 1, 0}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                             {0, 1, 0, 1, 0, 0, 0, 0, -1}, {0, -1, 0, 1, 0, 0, 0, 0, 1}};
  for (const auto& f : faces) {
    const auto base = static_cast<uint16_t>(m.vertex_count());
    const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corner) {
      push3(m.position, h * (f[0] + c[0] * f[3] + c[1] * f[6]), h * (f[1] + c[0] * f[4] + c[1] * f[7]),
            h * (f[2] + c[0] * f[5] + c[1] * f[8]));
      push3(m.normal, f[0], f[1], f[2]);
      m.texcoord.push_back(0.5f * (c[0] + 1));
      m.texcoord.push_back(0.5f * (c[1] + 1));
    }
    m.index.insert(m.index.end(), {base, static_cast<uint16_t>(base + 1), static_cast<uint16_t>(base + 2), base,
                                   static_cast<uint16_t>(base + 2), static_cast<uint16_t>(base + 3)});
  }
  return m;
}

std::vector<Mesh> make_torus_knot(uint32_t p, uint32_t q, float radius, float tube, uint32_t along,
                                  uint32_t around) {
  // Curve point of the (p, q) knot on a torus of the given radius.
  auto curve = [&](float t, float* out) {
    const float r = radius * (2.0f + std::cos(q * t)) / 3.0f;
    out[0] = r * std::cos(p * t);
    out[1] = radius * std::sin(q * t) / 3.0f;
    out[2] = -r * std::sin(p * t);
  };
  const uint32_t stride = around + 1;
  const uint32_t rows_per_piece = 65536 / stride - 1;
  std::vector<Mesh> pieces;
  for (uint32_t row0 = 0; row0 < along; row0 += rows_per_piece) {
    const uint32_t rows = std::min(rows_per_piece, along - row0);
    Mesh m;
    for (uint32_t i = row0; i <= row0 + rows; ++i) {
      const float t = 2 * kPi * static_cast<float>(i) / along;
      float c0[3], c1[3];
      curve(t, c0);
      curve(t + 1e-3f, c1);
      float tan[3] = {c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]};
      normalize3(tan);
      // A frame around the tangent: the curve's point direction from the
      // origin, made orthogonal to the tangent, and their cross product.
      float nrm[3] = {c0[0], c0[1], c0[2]};
      const float d = nrm[0] * tan[0] + nrm[1] * tan[1] + nrm[2] * tan[2];
      for (int k = 0; k < 3; ++k) nrm[k] -= d * tan[k];
      normalize3(nrm);
      const float bin[3] = {tan[1] * nrm[2] - tan[2] * nrm[1], tan[2] * nrm[0] - tan[0] * nrm[2],
                            tan[0] * nrm[1] - tan[1] * nrm[0]};
      for (uint32_t j = 0; j <= around; ++j) {
        const float a = 2 * kPi * static_cast<float>(j) / around;
        float n[3];
        for (int k = 0; k < 3; ++k) n[k] = std::cos(a) * nrm[k] + std::sin(a) * bin[k];
        push3(m.position, c0[0] + tube * n[0], c0[1] + tube * n[1], c0[2] + tube * n[2]);
        push3(m.normal, n[0], n[1], n[2]);
        m.texcoord.push_back(static_cast<float>(i) / along * 8.0f);
        m.texcoord.push_back(static_cast<float>(j) / around);
      }
    }
    // The frame turns the other way round the tube than make_torus's; the
    // index order follows so front faces point outwards.
    const uint32_t first = static_cast<uint32_t>(m.index.size());
    grid_indices(m, rows, around);
    for (size_t k = first; k + 2 < m.index.size(); k += 3) std::swap(m.index[k + 1], m.index[k + 2]);
    pieces.push_back(std::move(m));
  }
  return pieces;
}

Mesh facet(const Mesh& in) {
  Mesh m;
  for (size_t t = 0; t + 2 < in.index.size(); t += 3) {
    const float* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &in.position[3 * in.index[t + k]];
    const float e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const float e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    float n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    normalize3(n);
    for (int k = 0; k < 3; ++k) {
      const uint16_t src = in.index[t + k];
      push3(m.position, p[k][0], p[k][1], p[k][2]);
      push3(m.normal, n[0], n[1], n[2]);
      m.texcoord.push_back(in.texcoord[2 * src]);
      m.texcoord.push_back(in.texcoord[2 * src + 1]);
      if (m.vertex_count() > 65536) throw std::logic_error("faceted mesh exceeds 16-bit indices");
      m.index.push_back(static_cast<uint16_t>(m.vertex_count() - 1));
    }
  }
  return m;
}

void draw_mesh(const Mesh& m, bool with_texcoords) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, m.position.data());
  glNormalPointer(GL_FLOAT, 0, m.normal.data());
  if (with_texcoords) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, m.texcoord.data());
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index.size()), GL_UNSIGNED_SHORT, m.index.data());
}

}  // namespace scenes
