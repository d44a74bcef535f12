// Vertex fetch (GLES 1.1 2.8): a draw's enabled client arrays or buffer
// objects resolved once, then any element's attributes read and converted
// to double as GL 2.8 says. Two halves, so T&L can run in two stages
// (front.h): the position (and the matrix palette units it needs), and
// everything else.
#pragma once

#include <GLES/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "context.h"
#include "front.h"

namespace simdavid {

// Bytes of one component of `type` (GL_BYTE ... GL_FLOAT, GL_FIXED).
inline size_t type_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    default: return 4;  // GL_FIXED, GL_FLOAT
  }
}

// Where an array's bytes are: client memory, or its buffer object's data
// (then `pointer` is an offset). size: bytes addressable from base (SIZE_MAX
// for client memory, which GL cannot check).
struct ArraySource {
  const uint8_t* base = nullptr;
  size_t size = SIZE_MAX;
  size_t stride = 0;
  size_t element = 0;
};

// The arrays of one draw, resolved once.
struct Fetch {
  ArraySource position, normal, color, point_size, matrix_index, weight;
  std::array<ArraySource, kTexUnits> tex;
  const ArrayState* a = nullptr;
  bool normal_on = false, color_on = false, size_on = false;
  std::array<bool, kTexUnits> tex_on{};
  // OES_matrix_palette: the vertex units are the weight array's size (the
  // index array names as many matrices); 0 unless the palette is on and
  // both arrays are enabled.
  int units = 0;

  // False when an enabled array has no data for element `hi`.
  bool init(Context& c, uint32_t hi);
  // Element i's position and palette units.
  void read_position(uint32_t i, VertexInput& v) const;
  // Element i's normal, colour, texture coordinates and point size (the
  // current values for disabled arrays).
  void read_attributes(const Context& c, uint32_t i, VertexInput& v) const;
  void read_vertex(const Context& c, uint32_t i, VertexInput& v) const {
    read_position(i, v);
    read_attributes(c, i, v);
  }
};

}  // namespace simdavid
