#include "scene_util.h"

#include <cmath>
#include <vector>

namespace conform {

void clear_frame(float r, float g, float b) {
  glClearColor(r, g, b, 1);
  glClearDepthf(1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void ortho_pixels(const Frame& f) {
  glViewport(0, 0, f.width, f.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(0, static_cast<float>(f.width), 0, static_cast<float>(f.height), -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void perspective(const Frame& f, float fovy_degrees, float z_near, float z_far) {
  glViewport(0, 0, f.width, f.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const float top = z_near * std::tan(fovy_degrees * 3.14159265f / 360.0f);
  const float right = top * static_cast<float>(f.width) / static_cast<float>(f.height);
  glFrustumf(-right, right, -top, top, z_near, z_far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void draw_positions(GLenum mode, int size, const GLfloat* positions, int count) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(size, GL_FLOAT, 0, positions);
  glDrawArrays(mode, 0, count);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void rect(float x0, float y0, float x1, float y1, float z) {
  const GLfloat v[] = {x0, y0, z, x1, y0, z, x0, y1, z, x1, y1, z};
  draw_positions(GL_TRIANGLE_STRIP, 3, v, 4);
}

void rect_tex(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
  const GLfloat st[] = {s0, t0, s1, t0, s0, t1, s1, t1};
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, st);
  rect(x0, y0, x1, y1);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

void rect_colors(float x0, float y0, float x1, float y1, const GLubyte (&c)[4][4]) {
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  rect(x0, y0, x1, y1);
  glDisableClientState(GL_COLOR_ARRAY);
}

void draw_colored(GLenum mode, int size, const void* positions, const void* colors, int count, GLsizei stride) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(size, GL_FLOAT, stride, positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, stride, colors);
  glDrawArrays(mode, 0, count);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void draw_sphere(int slices, int stacks, bool normal_as_str) {
  std::vector<GLfloat> pos, st;
  std::vector<GLushort> idx;
  for (int j = 0; j <= stacks; ++j) {
    const float phi = 3.14159265f * static_cast<float>(j) / static_cast<float>(stacks);
    for (int i = 0; i <= slices; ++i) {
      const float theta = 2.0f * 3.14159265f * static_cast<float>(i) / static_cast<float>(slices);
      pos.insert(pos.end(), {std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta)});
      st.insert(st.end(), {static_cast<float>(i) / static_cast<float>(slices),
                           static_cast<float>(j) / static_cast<float>(stacks)});
    }
  }
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const auto a = static_cast<GLushort>(j * (slices + 1) + i);
      const auto b = static_cast<GLushort>(a + slices + 1);
      idx.insert(idx.end(), {a, static_cast<GLushort>(a + 1), b, b, static_cast<GLushort>(a + 1),
                             static_cast<GLushort>(b + 1)});
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos.data());
  glNormalPointer(GL_FLOAT, 0, pos.data());  // unit sphere: normal = position
  if (normal_as_str)
    glTexCoordPointer(3, GL_FLOAT, 0, pos.data());
  else
    glTexCoordPointer(2, GL_FLOAT, 0, st.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_SHORT, idx.data());
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

GLuint make_texture(int width, int height, GLenum format, GLenum type, const void* data) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), width, height, 0, format, type, data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

GLuint make_checker(int size, int cells, const GLubyte (&a)[4], const GLubyte (&b)[4]) {
  std::vector<GLubyte> texels(static_cast<size_t>(size * size * 4));
  const int cell = size / cells;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const GLubyte* c = ((x / cell + y / cell) & 1) ? b : a;
      for (int k = 0; k < 4; ++k) texels[static_cast<size_t>((y * size + x) * 4 + k)] = c[k];
    }
  return make_texture(size, size, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
}

void fill_pattern(int width, int height, uint8_t* rgba) {
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      uint8_t* p = rgba + (y * width + x) * 4;
      p[0] = static_cast<uint8_t>(255 * x / (width > 1 ? width - 1 : 1));
      p[1] = static_cast<uint8_t>(255 * y / (height > 1 ? height - 1 : 1));
      p[2] = static_cast<uint8_t>(((x ^ y) & 1) ? 255 : 40);
      p[3] = static_cast<uint8_t>(255 - 127 * ((x + y) & 1));
    }
}

GLuint make_pattern(int size) {
  std::vector<uint8_t> texels(static_cast<size_t>(size * size * 4));
  fill_pattern(size, size, texels.data());
  return make_texture(size, size, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
}

}  // namespace conform
