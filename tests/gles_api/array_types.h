// The same small integers stored as each signed type a position or texture
// coordinate array may use (BYTE, SHORT, FIXED, FLOAT), for tests that draw
// one array in every type and expect the same decoded values.
#pragma once

#include <GLES/gl.h>

#include <cstdint>

namespace array_types {

inline constexpr uint32_t kCount = 12;  // three vertices of four components
inline constexpr GLenum kTypes[4] = {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT};
inline constexpr GLsizei kBytes[4] = {1, 2, 4, 4};

struct Copies {
  GLbyte b[kCount];
  GLshort s[kCount];
  GLfixed x[kCount];
  float f[kCount];
  explicit Copies(const GLbyte (&v)[kCount]) {
    for (uint32_t i = 0; i < kCount; ++i) {
      b[i] = v[i];
      s[i] = v[i];
      x[i] = v[i] * 65536;
      f[i] = v[i];
    }
  }
  const void* data(int type_index) const {
    const void* d[4] = {b, s, x, f};
    return d[type_index];
  }
};

}  // namespace array_types
