// The deferred T&L of assembly (DeferredAttributes, raster.h): an unclipped
// triangle's vertices are lit only when the rasteriser finds a fragment.
// With the geometry trace on, every drawn triangle's vertices are lit first
// (the trace records their attributes): rendering the same fine, lit,
// textured and fogged mesh both ways gives the same frames, counts and
// memory traces bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simdavid/simdavid.h"

namespace simdavid::testing {
namespace {

constexpr uint32_t kSize = 24;
constexpr int kGrid = 48;  // vertices per side: most triangles cover no pixel centre

struct Rendered {
  Frame frame;
  OpCounts counts;
  std::string color_din, depth_din, texture_din;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Rendered render(bool geometry_trace) {
  const std::string base = ::testing::TempDir() + (geometry_trace ? "front_eager" : "front_deferred");
  Options o;
  o.memory_bytes = 4 << 20;
  o.memory_trace_path = base;
  if (geometry_trace) o.geometry_trace_path = base + ".geometry.txt";
  Rendered run;
  {
    Device device(o);
    const sve::GlesDispatch gl = Device::dispatch();
    SurfaceFormat f;
    f.width = f.height = kSize;
    device.make_current(device.create_surface(f));
    std::vector<float> xyz, normals, st;
    for (int j = 0; j < kGrid; ++j)
      for (int i = 0; i < kGrid; ++i) {
        const float x = -1.2f + 2.4f * i / (kGrid - 1), y = -1.2f + 2.4f * j / (kGrid - 1);
        const float z = 0.3f * std::sin(3 * x) * std::cos(2 * y);
        const float n[3] = {-0.9f * std::cos(3 * x) * std::cos(2 * y), 0.6f * std::sin(3 * x) * std::sin(2 * y), 1};
        xyz.insert(xyz.end(), {x, y, z});
        normals.insert(normals.end(), {n[0], n[1], n[2]});
        st.insert(st.end(), {1.5f * i / (kGrid - 1), 1.5f * j / (kGrid - 1)});
      }
    std::vector<uint16_t> indices;
    for (int j = 0; j + 1 < kGrid; ++j)
      for (int i = 0; i + 1 < kGrid; ++i) {
        const auto v = static_cast<uint16_t>(j * kGrid + i);
        indices.insert(indices.end(), {v, static_cast<uint16_t>(v + 1), static_cast<uint16_t>(v + kGrid),
                                       static_cast<uint16_t>(v + 1), static_cast<uint16_t>(v + kGrid + 1),
                                       static_cast<uint16_t>(v + kGrid)});
      }
    gl.glClearColor(0.1f, 0.2f, 0.3f, 1);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glEnable(GL_CULL_FACE);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glFrustumf(-0.6f, 0.6f, -0.6f, 0.6f, 1, 10);
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glTranslatef(0, 0, -2.2f);
    gl.glRotatef(35, 1, 0.4f, 0);
    gl.glEnable(GL_LIGHTING);
    gl.glEnable(GL_NORMALIZE);
    gl.glEnable(GL_LIGHT0);
    gl.glEnable(GL_LIGHT1);
    const float key[4] = {0.3f, 0.5f, 1, 0}, spot_at[4] = {0.5f, 1.5f, 0.5f, 1}, down[3] = {-0.2f, -1, -0.3f};
    const float warm[4] = {0.9f, 0.6f, 0.3f, 1}, white[4] = {1, 1, 1, 1};
    gl.glLightfv(GL_LIGHT0, GL_POSITION, key);
    gl.glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    gl.glLightfv(GL_LIGHT1, GL_POSITION, spot_at);
    gl.glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    gl.glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, down);
    gl.glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40);
    gl.glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 6);
    gl.glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    std::vector<uint8_t> texels(8 * 8 * 4);
    for (size_t k = 0; k < texels.size(); ++k) texels[k] = static_cast<uint8_t>(k * 37 + 11);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.glEnable(GL_TEXTURE_2D);
    gl.glEnable(GL_FOG);
    gl.glFogf(GL_FOG_MODE, GL_LINEAR);
    gl.glFogf(GL_FOG_START, 1.5f);
    gl.glFogf(GL_FOG_END, 3.5f);
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glVertexPointer(3, GL_FLOAT, 0, xyz.data());
    gl.glEnableClientState(GL_NORMAL_ARRAY);
    gl.glNormalPointer(GL_FLOAT, 0, normals.data());
    gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.glTexCoordPointer(2, GL_FLOAT, 0, st.data());
    gl.glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_SHORT, indices.data());
    EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    run.counts = device.counts();
    run.frame = device.swap();
  }  // the traces are flushed and closed
  run.color_din = slurp(base + ".color.din");
  run.depth_din = slurp(base + ".depth.din");
  run.texture_din = slurp(base + ".texture.din");
  return run;
}

TEST(DeferredShading, LightingOnlyTrianglesWithFragmentsChangesNoBitOfFramesCountsOrTraces) {
  const Rendered eager = render(true), deferred = render(false);
  EXPECT_EQ(eager.frame.rgba8, deferred.frame.rgba8);
  EXPECT_EQ(eager.frame.rgba_float, deferred.frame.rgba_float);
  for (const CountField& c : count_fields())
    EXPECT_EQ(eager.counts.*c.member, deferred.counts.*c.member) << c.name;
  // The mesh is what the test needs: drawn triangles with and without a
  // pixel centre, lit, textured.
  EXPECT_GT(eager.counts.triangles_no_centre, eager.counts.triangles_drawn / 4);
  EXPECT_GT(eager.counts.fragments, 0u);
  EXPECT_GT(eager.counts.texels, 0u);
  EXPECT_FALSE(eager.color_din.empty());
  EXPECT_EQ(eager.color_din, deferred.color_din);
  EXPECT_EQ(eager.depth_din, deferred.depth_din);
  EXPECT_EQ(eager.texture_din, deferred.texture_din);
}

}  // namespace
}  // namespace simdavid::testing
