// Vertex-array scenes: every legal type of every array (BYTE, SHORT, FIXED,
// FLOAT positions; UNSIGNED_BYTE, FIXED, FLOAT colours; normals and texture
// coordinates of each type), strides, buffer objects, DrawElements with
// ubyte, ushort and (OES_element_index_uint) uint indices.
#include <cstdint>
#include <vector>

#include "scene_util.h"

namespace conform {
namespace {

// A 4x4 grid of quads as 5x5 vertices in [-1, 1] stored as T with `scale`
// units per 1.0 (BYTE 100, SHORT 10000, FIXED 65536, FLOAT 1), drawn through
// the modelview that undoes the scale, with per-vertex colours.
template <typename T>
void grid_positions(GLenum type, float scale, int size) {
  std::vector<T> v;
  std::vector<GLubyte> c;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const float x = -0.9f + 0.45f * static_cast<float>(i), y = -0.9f + 0.45f * static_cast<float>(j);
      v.push_back(static_cast<T>(x * scale));
      v.push_back(static_cast<T>(y * scale));
      if (size >= 3) v.push_back(static_cast<T>(0.1f * static_cast<float>(i - j) * scale));
      if (size == 4) v.push_back(static_cast<T>(scale));
      c.insert(c.end(), {static_cast<GLubyte>(60 * i), static_cast<GLubyte>(60 * j), 150, 255});
    }
  std::vector<GLushort> idx;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const auto a = static_cast<GLushort>(j * 5 + i);
      idx.insert(idx.end(), {a, static_cast<GLushort>(a + 1), static_cast<GLushort>(a + 5),
                             static_cast<GLushort>(a + 5), static_cast<GLushort>(a + 1), static_cast<GLushort>(a + 6)});
    }
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glScalef(1 / scale, 1 / scale, 1 / scale);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(size, type, 0, v.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_SHORT, idx.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glLoadIdentity();
}

void vertex_byte(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  grid_positions<GLbyte>(GL_BYTE, 100, 2);
}
void vertex_short(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  grid_positions<GLshort>(GL_SHORT, 10000, 3);
}
void vertex_fixed(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  grid_positions<GLfixed>(GL_FIXED, 65536, 4);
}
void vertex_float4(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  grid_positions<GLfloat>(GL_FLOAT, 1, 4);
}

// Three strips, colours from UNSIGNED_BYTE, FIXED and FLOAT arrays with the
// same values.
void color_types(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  const float rgba[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  GLubyte ub[16];
  GLfixed fx[16];
  for (int i = 0; i < 16; ++i) {
    ub[i] = static_cast<GLubyte>(rgba[i / 4][i % 4] * 255);
    fx[i] = static_cast<GLfixed>(rgba[i / 4][i % 4] * 65536);
  }
  const struct {
    GLenum type;
    const void* data;
  } kinds[] = {{GL_UNSIGNED_BYTE, ub}, {GL_FIXED, fx}, {GL_FLOAT, rgba}};
  glEnableClientState(GL_COLOR_ARRAY);
  for (int k = 0; k < 3; ++k) {
    glColorPointer(4, kinds[k].type, 0, kinds[k].data);
    rect(4, 4.0f + 20.0f * static_cast<float>(k), 60, 20.0f + 20.0f * static_cast<float>(k));
  }
  glDisableClientState(GL_COLOR_ARRAY);
}

// Normals of type BYTE, SHORT, FIXED and FLOAT on four lit quads: the same
// directions, so the four must shade alike.
void normal_types(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const GLfloat pos[] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  const float n[4][3] = {{-0.5f, -0.5f, 0.7f}, {0.5f, -0.5f, 0.7f}, {-0.5f, 0.5f, 0.7f}, {0.6f, 0.6f, 0.5f}};
  GLbyte nb[12];
  GLshort ns[12];
  GLfixed nx[12];
  for (int i = 0; i < 12; ++i) {
    nb[i] = static_cast<GLbyte>(n[i / 3][i % 3] * 127);
    ns[i] = static_cast<GLshort>(n[i / 3][i % 3] * 32767);
    nx[i] = static_cast<GLfixed>(n[i / 3][i % 3] * 65536);
  }
  const struct {
    GLenum type;
    const void* data;
  } kinds[] = {{GL_BYTE, nb}, {GL_SHORT, ns}, {GL_FIXED, nx}, {GL_FLOAT, n}};
  glEnableClientState(GL_NORMAL_ARRAY);
  for (int k = 0; k < 4; ++k) {
    glNormalPointer(kinds[k].type, 0, kinds[k].data);
    const float x = static_cast<float>((k & 1) * 32), y = static_cast<float>((k >> 1) * 32);
    rect(x + 2, y + 2, x + 30, y + 30);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
}

// Texture coordinates of type BYTE, SHORT, FIXED and FLOAT (2, 3 and 4
// components) addressing the same texels of a pattern.
void texcoord_types(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  make_pattern(8);
  glEnable(GL_TEXTURE_2D);
  const GLbyte tb[] = {0, 0, 2, 0, 0, 2, 2, 2};  // repeat twice
  const GLshort ts[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const GLfixed tx[] = {0, 0, 0, 65536, 32768, 0, 0, 65536, 0, 32768, 0, 65536, 32768, 32768, 0, 65536};
  const GLfloat tf[] = {0.25f, 0.25f, 0.75f, 0.25f, 0.25f, 0.75f, 0.75f, 0.75f};
  const struct {
    GLint size;
    GLenum type;
    const void* data;
  } kinds[] = {{2, GL_BYTE, tb}, {3, GL_SHORT, ts}, {4, GL_FIXED, tx}, {2, GL_FLOAT, tf}};
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  for (int k = 0; k < 4; ++k) {
    glTexCoordPointer(kinds[k].size, kinds[k].type, 0, kinds[k].data);
    const float x = static_cast<float>((k & 1) * 32), y = static_cast<float>((k >> 1) * 32);
    rect(x, y, x + 32, y + 32);
  }
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

// One interleaved array (position, colour, texcoord) with a stride.
struct Interleaved {
  GLfloat pos[2];
  GLubyte color[4];
  GLshort st[2];
};

void interleaved_stride(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  make_pattern(4);
  glEnable(GL_TEXTURE_2D);
  const Interleaved v[] = {{{4, 4}, {255, 0, 0, 255}, {0, 0}},
                           {{60, 8}, {0, 255, 0, 255}, {1, 0}},
                           {{8, 58}, {0, 0, 255, 255}, {0, 1}},
                           {{56, 60}, {255, 255, 255, 255}, {1, 1}}};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Interleaved), v[0].pos);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Interleaved), v[0].color);
  glTexCoordPointer(2, GL_SHORT, sizeof(Interleaved), v[0].st);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// The interleaved array again, from a buffer object (offsets as pointers),
// one half of it replaced by BufferSubData; indices from an element buffer.
void buffer_objects(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  Interleaved v[8];
  for (int i = 0; i < 8; ++i) {
    const float x = static_cast<float>(i / 2) * 18 + 4, y = (i & 1) ? 58.0f : 6.0f;
    v[i] = {{x, y}, {static_cast<GLubyte>(i * 32), static_cast<GLubyte>(255 - i * 32), 90, 255}, {0, 0}};
  }
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  Interleaved replaced[2] = {{{40, 6}, {255, 255, 0, 255}, {0, 0}}, {{40, 40}, {255, 255, 0, 255}, {0, 0}}};
  glBufferSubData(GL_ARRAY_BUFFER, 4 * sizeof(Interleaved), sizeof replaced, replaced);
  const GLubyte idx[] = {0, 1, 2, 3, 2, 1, 4, 5, 6, 7, 6, 5};
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Interleaved), reinterpret_cast<const void*>(offsetof(Interleaved, pos)));
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Interleaved),
                 reinterpret_cast<const void*>(offsetof(Interleaved, color)));
  glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  // Deleting a bound-by-pointer buffer keeps nothing drawable; a client
  // array draw afterwards must still work.
  glDeleteBuffers(2, b);
  glDisableClientState(GL_COLOR_ARRAY);
  glColor4f(1, 1, 1, 1);
  const GLfloat tri[] = {50, 50, 62, 50, 62, 62};
  glVertexPointer(2, GL_FLOAT, 0, tri);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// A fan of 12 triangles through DrawElements with indices of type T, in a
// shuffled order that reuses vertices.
template <typename T>
void indexed_fan(const Frame& f, GLenum type) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  GLfloat v[2 * 13];
  GLubyte c[4 * 13];
  v[0] = 32;
  v[1] = 32;
  for (int k = 0; k < 4; ++k) c[k] = 255;
  for (int i = 0; i < 12; ++i) {
    const float a = 0.5235988f * static_cast<float>(i);
    v[2 + 2 * i] = 32 + 29 * std::cos(a);
    v[3 + 2 * i] = 32 + 29 * std::sin(a);
    c[4 + 4 * i] = static_cast<GLubyte>(20 * i);
    c[5 + 4 * i] = static_cast<GLubyte>(240 - 20 * i);
    c[6 + 4 * i] = static_cast<GLubyte>((i & 1) * 255);
    c[7 + 4 * i] = 255;
  }
  std::vector<T> idx;
  for (int k = 0; k < 12; ++k) {
    const int i = (k * 5) % 12;
    idx.insert(idx.end(), {T(0), T(1 + i), T(1 + (i + 1) % 12)});
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(idx.size()), type, idx.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}
void elements_ubyte(const Frame& f) { indexed_fan<GLubyte>(f, GL_UNSIGNED_BYTE); }
void elements_ushort(const Frame& f) { indexed_fan<GLushort>(f, GL_UNSIGNED_SHORT); }
void elements_uint(const Frame& f) { indexed_fan<GLuint>(f, GL_UNSIGNED_INT); }

// Current (non-array) attributes: colour by glColor4ub/x, normal by
// glNormal3f, texture coordinate by glMultiTexCoord4f, for a whole draw.
void current_attributes(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glColor4ub(200, 100, 50, 255);
  rect(4, 4, 30, 30);
  glColor4x(0, 65536, 32768, 65536);
  rect(34, 4, 60, 30);
  make_pattern(4);
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  glMultiTexCoord4f(GL_TEXTURE0, 0.6f, 0.1f, 0, 1);
  rect(4, 34, 30, 60);
  glMultiTexCoord4f(GL_TEXTURE0, 0.3f, 0.4f, 0, 0.5f);  // q = 0.5: (0.6, 0.8)
  rect(34, 34, 60, 60);
}

const Scene kScenes[] = {
    {.name = "vertex_byte", .features = "vertex_types draw_elements", .draw = vertex_byte, .tolerance = &kSmooth},
    {.name = "vertex_short", .features = "vertex_types", .draw = vertex_short, .tolerance = &kSmooth},
    {.name = "vertex_fixed", .features = "vertex_types", .draw = vertex_fixed, .tolerance = &kSmooth},
    {.name = "vertex_float4", .features = "vertex_types", .draw = vertex_float4, .tolerance = &kSmooth},
    {.name = "color_types", .features = "vertex_types", .draw = color_types, .tolerance = &kSmooth},
    {.name = "normal_types", .features = "vertex_types normalize", .draw = normal_types, .tolerance = &kLit},
    {.name = "texcoord_types", .features = "vertex_types", .draw = texcoord_types, .tolerance = &kTexelConvert},
    {.name = "interleaved_stride", .features = "vertex_types", .draw = interleaved_stride,
     .tolerance = &kTexFiltered},
    {.name = "buffer_objects", .features = "buffer_objects draw_elements", .draw = buffer_objects,
     .tolerance = &kSmooth},
    {.name = "elements_ubyte", .features = "draw_elements", .draw = elements_ubyte, .tolerance = &kSmooth},
    {.name = "elements_ushort", .features = "draw_elements", .draw = elements_ushort, .tolerance = &kSmooth},
    {.name = "elements_uint", .features = "oes_element_index_uint draw_elements", .draw = elements_uint,
     .tolerance = &kSmooth, .extension = "GL_OES_element_index_uint"},
    {.name = "current_attributes", .features = "vertex_types", .draw = current_attributes,
     .tolerance = &kTexelConvert},
};

}  // namespace

std::span<const Scene> array_scenes() { return kScenes; }

}  // namespace conform
