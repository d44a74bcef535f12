// Drawing helpers the robustness tests share: one interleaved vertex layout
// sent through client arrays, an orthographic identity setup, a small
// checkerboard texture, and pixel comparisons that name what differs.
#pragma once

#include <GLES/gl.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace robust {

struct Vtx {
  float pos[4];
  float color[4];
  float normal[3];
  float tex[4];
};

enum Arrays : uint32_t { kColorArray = 1, kNormalArray = 2, kTexArray = 4 };

inline Vtx vtx(float x, float y, float z = 0, float w = 1) {
  return Vtx{{x, y, z, w}, {1, 1, 1, 1}, {0, 0, 1}, {0, 0, 0, 1}};
}

// Modelview and projection identity, viewport the whole surface, clear.
inline void reset_transform() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

inline void clear_to(float r, float g, float b) {
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// Draws v (independent triangles unless mode says otherwise) with the
// position array and the arrays in `arrays`; client state is left disabled.
inline void draw(const std::vector<Vtx>& v, uint32_t arrays, GLenum mode = GL_TRIANGLES) {
  const auto stride = static_cast<GLsizei>(sizeof(Vtx));
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(4, GL_FLOAT, stride, v[0].pos);
  if (arrays & kColorArray) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, stride, v[0].color);
  }
  if (arrays & kNormalArray) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, stride, v[0].normal);
  }
  if (arrays & kTexArray) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(4, GL_FLOAT, stride, v[0].tex);
  }
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

// A 2x2 black/white checkerboard, NEAREST, bound to unit 0 and enabled.
inline GLuint checker_texture() {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  const uint8_t texels[16] = {255, 255, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 255};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  return name;
}

inline uint32_t rgba(uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) {
  return r | (g << 8) | (b << 16) | (static_cast<uint32_t>(a) << 24);
}

inline size_t count_equal(const std::vector<uint32_t>& px, uint32_t value) {
  size_t n = 0;
  for (uint32_t p : px) n += p == value;
  return n;
}

inline size_t count_differing(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i];
  return n;
}

// Largest per-channel difference between two pixels.
inline int channel_delta(uint32_t a, uint32_t b) {
  int d = 0;
  for (int s = 0; s < 32; s += 8) {
    const int x = static_cast<int>((a >> s) & 0xFF) - static_cast<int>((b >> s) & 0xFF);
    d = x > d ? x : (-x > d ? -x : d);
  }
  return d;
}

}  // namespace robust
