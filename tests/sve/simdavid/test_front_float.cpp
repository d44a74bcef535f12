// Options::float_colour: the same GL calls on a Device with and without the
// float colour buffer give the same rgba8 frames, counts, geometry trace and
// memory traces; only Frame::rgba_float differs (empty without it).
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simdavid/simdavid.h"

namespace simdavid::testing {
namespace {

constexpr uint32_t kSize = 24;

struct Rendered {
  std::vector<Frame> frames;
  std::vector<OpCounts> counts;  // per frame
  std::string geometry, color_din, depth_din, texture_din;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fan over the viewport at depth z (NDC) with one colour per vertex.
void fan(const sve::GlesDispatch& gl, float z, const std::vector<float>& rgba) {
  const std::vector<float> xyzw = {-1, -1, z, 1, 0.9f, -1, z, 1, 1, 0.8f, z, 1, -0.7f, 1, z, 1};
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glVertexPointer(4, GL_FLOAT, 0, xyzw.data());
  gl.glEnableClientState(GL_COLOR_ARRAY);
  gl.glColorPointer(4, GL_FLOAT, 0, rgba.data());
  gl.glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
}

// Two frames: a clear, translucent Gouraud fans blended over it (GL_BLEND:
// the float buffer blends against its own destination), a logic op and a
// colour mask; then a blended draw into a texture through a framebuffer
// object (its float buffer seeded from the texels) sampled on the window.
Rendered render(const SurfaceFormat& format, bool float_colour) {
  const std::string base = ::testing::TempDir() + "front_float_" + std::to_string(format.red) +
                           std::to_string(format.green) + std::to_string(format.blue) +
                           std::to_string(format.alpha) + (float_colour ? "_on" : "_off");
  Options o;
  o.memory_bytes = 4 << 20;
  o.float_colour = float_colour;
  o.geometry_trace_path = base + ".geometry.txt";
  o.memory_trace_path = base;
  Rendered run;
  {
    Device device(o);
    const sve::GlesDispatch gl = Device::dispatch();
    device.make_current(device.create_surface(format));
    const auto frame = [&] {
      run.frames.push_back(device.swap());
      run.counts.push_back(device.counts());
      device.reset_counts();
    };
    gl.glClearColor(0.3f, 0.55f, 0.7f, 0.45f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glEnable(GL_BLEND);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.glEnable(GL_DEPTH_TEST);
    fan(gl, 0.2f, {1, 0, 0, 0.37f, 0, 1, 0, 0.61f, 0, 0, 1, 0.29f, 1, 1, 0, 0.5f});
    fan(gl, -0.1f, {0.2f, 0.4f, 0.9f, 0.33f, 0.7f, 0.1f, 0.3f, 0.71f, 0.5f, 0.5f, 0.5f, 0.4f, 0, 0.8f, 0.2f, 0.6f});
    gl.glEnable(GL_COLOR_LOGIC_OP);
    gl.glLogicOp(GL_XOR);
    fan(gl, -0.5f, {0.8f, 0.2f, 0.6f, 1, 0.8f, 0.2f, 0.6f, 1, 0.1f, 0.9f, 0.4f, 1, 0.1f, 0.9f, 0.4f, 1});
    gl.glDisable(GL_COLOR_LOGIC_OP);
    gl.glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    fan(gl, -0.6f,
        {0.9f, 0.9f, 0.1f, 0.45f, 0.9f, 0.9f, 0.1f, 0.45f, 0.2f, 0.3f, 0.8f, 0.55f, 0.2f, 0.3f, 0.8f, 0.55f});
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    frame();

    GLuint tex = 0, fbo = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    const std::vector<uint8_t> texels(8 * 8 * 4, 0x5a);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.glGenFramebuffersOES(1, &fbo);
    gl.glBindFramebufferOES(GL_FRAMEBUFFER_OES, fbo);
    gl.glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, tex, 0);
    gl.glViewport(0, 0, 8, 8);
    gl.glDisable(GL_DEPTH_TEST);
    fan(gl, 0, {1, 0.5f, 0.25f, 0.41f, 0.3f, 0.6f, 0.9f, 0.52f, 0.1f, 0.2f, 0.3f, 0.63f, 0.9f, 0.8f, 0.7f, 0.34f});
    gl.glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
    gl.glViewport(0, 0, static_cast<GLsizei>(format.width), static_cast<GLsizei>(format.height));
    gl.glEnable(GL_TEXTURE_2D);
    const std::vector<float> st = {0, 0, 1, 0, 1, 1, 0, 1};
    gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.glTexCoordPointer(2, GL_FLOAT, 0, st.data());
    fan(gl, 0, {1, 1, 1, 0.8f, 1, 1, 1, 0.6f, 1, 1, 1, 0.7f, 1, 1, 1, 0.9f});
    EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    frame();
  }  // the traces are flushed and closed
  run.geometry = slurp(base + ".geometry.txt");
  run.color_din = slurp(base + ".color.din");
  run.depth_din = slurp(base + ".depth.din");
  run.texture_din = slurp(base + ".texture.din");
  return run;
}

TEST(FloatColour, OffLeavesFramesCountsAndTracesBitForBitAndRgbaFloatEmpty) {
  for (const auto& bits : {std::array<uint8_t, 4>{8, 8, 8, 8}, std::array<uint8_t, 4>{5, 6, 5, 0}}) {
    SurfaceFormat f;
    f.width = f.height = kSize;
    f.red = bits[0];
    f.green = bits[1];
    f.blue = bits[2];
    f.alpha = bits[3];
    const std::string name = std::to_string(bits[0]) + std::to_string(bits[1]) + std::to_string(bits[2]);
    const Rendered on = render(f, true), off = render(f, false);
    ASSERT_EQ(on.frames.size(), 2u);
    ASSERT_EQ(off.frames.size(), 2u);
    for (size_t i = 0; i < on.frames.size(); ++i) {
      EXPECT_EQ(on.frames[i].rgba8, off.frames[i].rgba8) << name << " frame " << i;
      EXPECT_EQ(on.frames[i].rgba_float.size(), size_t{kSize} * kSize * 4) << name;
      EXPECT_TRUE(off.frames[i].rgba_float.empty()) << name;
      for (const CountField& c : count_fields())
        EXPECT_EQ(on.counts[i].*c.member, off.counts[i].*c.member) << name << " frame " << i << " " << c.name;
    }
    EXPECT_GT(on.counts[0].blends, 0u);
    EXPECT_GT(on.counts[1].texels, 0u);
    EXPECT_FALSE(on.geometry.empty());
    EXPECT_FALSE(on.color_din.empty());
    EXPECT_EQ(on.geometry, off.geometry) << name;
    EXPECT_EQ(on.color_din, off.color_din) << name;
    EXPECT_EQ(on.depth_din, off.depth_din) << name;
    EXPECT_EQ(on.texture_din, off.texture_din) << name;
  }
}

}  // namespace
}  // namespace simdavid::testing
