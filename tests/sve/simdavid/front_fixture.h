// A simDavid Device with one small current surface and its dispatch table,
// shared by the test_front*.cpp files: the GL front is driven only through
// sve::GlesDispatch, as the replay drives it.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "simdavid/simdavid.h"

namespace simdavid::testing {

class Front : public ::testing::Test {
 protected:
  explicit Front(uint32_t w = 32, uint32_t h = 32, Options options = {})
      : device(small(options)), gl(Device::dispatch()) {
    SurfaceFormat f;
    f.width = w;
    f.height = h;
    surface = device.create_surface(f);
    device.make_current(surface);
  }

  static Options small(Options o) {
    o.memory_bytes = 4 << 20;
    return o;
  }

  // Draws `mode` from xyzw positions (and optional RGBA colours) as client arrays.
  void draw(GLenum mode, const std::vector<float>& xyzw, const std::vector<float>& rgba = {}) {
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glVertexPointer(4, GL_FLOAT, 0, xyzw.data());
    if (!rgba.empty()) {
      gl.glEnableClientState(GL_COLOR_ARRAY);
      gl.glColorPointer(4, GL_FLOAT, 0, rgba.data());
    } else {
      gl.glDisableClientState(GL_COLOR_ARRAY);
    }
    gl.glDrawArrays(mode, 0, static_cast<GLsizei>(xyzw.size() / 4));
  }

  // Lighting on with `light` (white diffuse) at `position`, a white diffuse
  // and black ambient material under a black model ambient: the lit colour
  // is the light's diffuse term alone.
  void diffuse_only(GLenum light, std::array<float, 4> position) {
    const float white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
    gl.glEnable(GL_LIGHTING);
    gl.glEnable(light);
    gl.glLightfv(light, GL_POSITION, position.data());
    gl.glLightfv(light, GL_DIFFUSE, white);
    gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  }

  std::array<uint8_t, 4> pixel(int x, int y) {
    std::array<uint8_t, 4> p{};
    gl.glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
  }

  Device device;
  sve::GlesDispatch gl;
  SurfaceId surface = kNoSurface;
};

}  // namespace simdavid::testing
