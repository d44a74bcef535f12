// The scenes' procedural meshes: front faces point the way the normals do
// (back-face culling would otherwise remove the visible side), normals are
// unit length, indices stay in range, and the lit mesh is as big as the
// performance target says.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh.h"

namespace {

// Fraction of triangles whose counter-clockwise normal agrees with the
// vertex normals at their corners.
double outward_fraction(const scenes::Mesh& m) {
  size_t good = 0, total = 0;
  for (size_t t = 0; t + 2 < m.index.size(); t += 3) {
    const float* p[3];
    const float* n[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = &m.position[3 * m.index[t + k]];
      n[k] = &m.normal[3 * m.index[t + k]];
    }
    const float e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const float e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const float c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const float area2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (area2 < 1e-10f) continue;  // (near-)degenerate pole triangles have no facing
    const float avg[3] = {n[0][0] + n[1][0] + n[2][0], n[0][1] + n[1][1] + n[2][1], n[0][2] + n[1][2] + n[2][2]};
    ++total;
    good += c[0] * avg[0] + c[1] * avg[1] + c[2] * avg[2] > 0;
  }
  return total ? static_cast<double>(good) / total : 0.0;
}

void expect_well_formed(const scenes::Mesh& m, const char* what) {
  ASSERT_EQ(m.position.size(), m.normal.size()) << what;
  ASSERT_EQ(m.texcoord.size() / 2, m.vertex_count()) << what;
  ASSERT_EQ(m.index.size() % 3, 0u) << what;
  for (uint16_t i : m.index) ASSERT_LT(i, m.vertex_count()) << what;
  for (size_t v = 0; v < m.normal.size(); v += 3) {
    const float l = std::sqrt(m.normal[v] * m.normal[v] + m.normal[v + 1] * m.normal[v + 1] +
                              m.normal[v + 2] * m.normal[v + 2]);
    ASSERT_NEAR(l, 1.0f, 1e-4f) << what << " normal " << v / 3;
  }
  EXPECT_EQ(outward_fraction(m), 1.0) << what;
}

TEST(Meshes, SphereTorusCubeAreWellFormedAndFaceOutward) {
  expect_well_formed(scenes::make_sphere(1, 16, 8), "sphere");
  expect_well_formed(scenes::make_torus(1, 0.3f, 24, 12), "torus");
  expect_well_formed(scenes::make_cube(0.5f), "cube");
  expect_well_formed(scenes::facet(scenes::make_torus(1, 0.3f, 8, 6)), "faceted torus");
}

TEST(Meshes, TorusKnotPiecesFaceOutwardAndFit16BitIndices) {
  const auto pieces = scenes::make_torus_knot(2, 3, 1.6f, 0.22f, 300, 20);
  ASSERT_FALSE(pieces.empty());
  for (const auto& p : pieces) expect_well_formed(p, "torus knot piece");
}

TEST(Meshes, LitMeshHasAtLeast100kDistinctVertices) {
  const auto pieces = scenes::make_torus_knot(2, 3, 1.6f, 0.22f, 1024, 99);
  size_t vertices = 0;
  for (const auto& p : pieces) {
    EXPECT_LE(p.vertex_count(), 65536u);
    vertices += p.vertex_count();
  }
  // Pieces repeat the ring where they meet (one per piece) and each ring its seam vertex.
  const size_t distinct = vertices - pieces.size() * 100 - 1024;
  EXPECT_GE(distinct, 100000u);
}

}  // namespace
