// The Draco assets every scene draws (apps/assets/*.drc, listed with the
// generator's counts in quantisation.txt): each decodes with the apps' one
// decoder into meshes the scenes can use (unit normals, indices in range,
// triangles wound with their normals, <= 65536 vertices a piece), has the
// size the generator reported, the lit mesh's torus knot keeps its 100k
// vertices across its pieces, the embedded bytes are the files', and damaged
// or oversized input is refused naming the asset.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "assets.h"
#include "embedded_assets.h"

namespace {

struct Reported {
  std::string name;
  uint32_t vertices = 0, triangles = 0;
};

// apps/assets/quantisation.txt: one line per asset the generator encoded.
std::vector<Reported> generator_report() {
  std::vector<Reported> out;
  std::ifstream f(EMDAVID_ASSET_DIR "/quantisation.txt");
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Reported r;
    in >> r.name >> r.vertices >> r.triangles;
    out.push_back(r);
  }
  return out;
}

std::vector<uint8_t> file_bytes(const std::string& name) {
  std::ifstream f(EMDAVID_ASSET_DIR "/" + name + ".drc", std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Indices in range, unit normals, texcoords for every vertex or none, and
// (returned) the number of triangles wound against their vertex normals.
uint32_t check_piece(const scenes::Mesh& m, const std::string& what) {
  EXPECT_LE(m.vertex_count(), 65536u) << what;
  EXPECT_EQ(m.normal.size(), m.position.size()) << what;
  EXPECT_TRUE(m.texcoord.empty() || m.texcoord.size() == size_t{2} * m.vertex_count()) << what;
  EXPECT_EQ(m.index.size() % 3, 0u) << what;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    const float* n = &m.normal[3 * v];
    EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0f, 1e-5f) << what << " vertex " << v;
  }
  uint32_t disagree = 0;
  for (size_t i = 0; i + 2 < m.index.size(); i += 3) {
    const uint16_t* t = &m.index[i];
    for (int k = 0; k < 3; ++k)
      if (t[k] >= m.vertex_count()) {
        ADD_FAILURE() << what << " triangle " << i / 3 << " index " << t[k] << " of " << m.vertex_count();
        return disagree;
      }
    const float* a = &m.position[3 * t[0]];
    const float* b = &m.position[3 * t[1]];
    const float* c = &m.position[3 * t[2]];
    const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const float face[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    float dot = 0;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) dot += face[j] * m.normal[3 * t[k] + j];
    disagree += dot < 0;
  }
  return disagree;
}

class Asset : public ::testing::TestWithParam<Reported> {};

TEST_P(Asset, DecodesToUsableMeshesOfTheGeneratedSize) {
  const Reported& r = GetParam();
  const std::vector<uint8_t> bytes = file_bytes(r.name);
  ASSERT_FALSE(bytes.empty()) << "no " << r.name << ".drc beside quantisation.txt";
  const std::vector<scenes::Mesh> pieces = scenes::decode_pieces({r.name, bytes});
  ASSERT_FALSE(pieces.empty());
  size_t vertices = 0, triangles = 0;
  uint32_t disagree = 0;
  for (const scenes::Mesh& m : pieces) {
    disagree += check_piece(m, r.name);
    vertices += m.vertex_count();
    triangles += m.index.size() / 3;
  }
  EXPECT_EQ(triangles, r.triangles) << r.name;
  if (pieces.size() == 1)
    EXPECT_EQ(vertices, r.vertices) << r.name;
  else  // pieces repeat the vertices where they meet
    EXPECT_GT(vertices, r.vertices) << r.name;
  // Quantisation can tip a sliver triangle; a mis-wound patch would be
  // hundreds.
  EXPECT_LE(disagree, triangles / 200) << r.name << ": triangles wound against their normals";
}

INSTANTIATE_TEST_SUITE_P(Assets, Asset, ::testing::ValuesIn(generator_report()),
                         [](const ::testing::TestParamInfo<Reported>& i) { return i.param.name; });

TEST(Assets, EveryDemoAssetIsInTheGeneratorsReport) {
  std::set<std::string> names;
  for (const Reported& r : generator_report()) names.insert(r.name);
  for (const scenes::Asset* a : {&scenes::asset::flat_cube, &scenes::asset::flat_sphere, &scenes::asset::flat_torus,
                                 &scenes::asset::gouraud_sphere, &scenes::asset::gouraud_torus,
                                 &scenes::asset::textured_cube, &scenes::asset::torus_knot, &scenes::asset::teapot,
                                 &scenes::asset::terrain, &scenes::asset::aircraft, &scenes::asset::skydome,
                                 &scenes::asset::torus, &scenes::asset::sphere}) {
    EXPECT_TRUE(names.count(std::string(a->name))) << a->name;
    const std::vector<uint8_t> file = file_bytes(std::string(a->name));
    EXPECT_TRUE(std::equal(a->drc.begin(), a->drc.end(), file.begin(), file.end()))
        << a->name << ": the embedded bytes are not apps/assets/" << a->name << ".drc";
  }
}

TEST(Assets, TheLitMeshIsA100kVertexKnotInPiecesFor16BitIndices) {
  const std::vector<scenes::Mesh> pieces = scenes::decode_pieces(scenes::asset::torus_knot);
  EXPECT_GE(pieces.size(), 2u);
  std::set<std::array<float, 3>> positions;  // pieces repeat the vertices where they meet
  size_t triangles = 0;
  for (const scenes::Mesh& m : pieces) {
    EXPECT_LE(m.vertex_count(), 65536u);
    EXPECT_TRUE(m.texcoord.empty());  // lit_mesh draws without
    for (uint32_t v = 0; v < m.vertex_count(); ++v)
      positions.insert({m.position[3 * v], m.position[3 * v + 1], m.position[3 * v + 2]});
    triangles += m.index.size() / 3;
  }
  EXPECT_GE(positions.size(), 100000u);
  EXPECT_EQ(triangles, 202752u);
}

TEST(Assets, TheTeapotHasTheUtahTeapotsProportions) {
  const scenes::Mesh m = scenes::decode_mesh(scenes::asset::teapot);
  float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.position[3 * v + k]);
      hi[k] = std::max(hi[k], m.position[3 * v + k]);
    }
  // Newell's teapot: 3.15 high (y up here), spout tip near x = 3.43, handle at -3.
  EXPECT_NEAR(hi[1] - lo[1], 3.15f, 0.01f);
  EXPECT_NEAR(hi[0], 3.43f, 0.01f);
  EXPECT_NEAR(lo[0], -3.0f, 0.01f);
  EXPECT_NEAR(hi[2], 2.0f, 0.01f);
}

std::string error_of(const scenes::Asset& a, bool one_mesh) {
  try {
    if (one_mesh)
      scenes::decode_mesh(a);
    else
      scenes::decode_pieces(a);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Assets, ADamagedFileIsRefusedNamingIt) {
  const std::span<const uint8_t> good = scenes::asset::torus.drc;
  const std::string e = error_of({"torus (truncated)", good.first(good.size() / 3)}, false);
  EXPECT_NE(e.find("torus (truncated)"), std::string::npos) << "a truncated Draco file decoded: '" << e << "'";
}

TEST(Assets, AMeshThatNeedsPiecesIsRefusedWhereOneIsDrawn) {
  const std::string e = error_of(scenes::asset::torus_knot, true);
  EXPECT_NE(e.find("torus_knot"), std::string::npos) << "'" << e << "'";
  EXPECT_NE(e.find("pieces"), std::string::npos) << "'" << e << "'";
}

}  // namespace
