// The one way a setter stores state: compare, return early when unchanged,
// store, mark the group (STYLE.md item 4). Validation happens before.
#pragma once

#include <cstdint>
#include <cstring>

#include "context.h"

namespace gles {

template <typename T>
inline void update(Context& ctx, T& field, const T& value, uint32_t group) {
  if (field == value) return;
  field = value;
  ctx.new_state |= group;
}

template <typename T, size_t N>
inline void update_array(Context& ctx, T (&field)[N], const T* value, uint32_t group) {
  if (std::memcmp(field, value, sizeof field) == 0) return;
  std::memcpy(field, value, sizeof field);
  ctx.new_state |= group;
}

inline bool is_compare_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

// GLfixed (s15.16) to float for the x entry points: the one rounding is the
// int-to-float conversion (exact up to |x| < 2^24, i.e. 256.0); the scale by
// 2^-16 is exact.
inline float fixed_to_float(GLfixed x) { return static_cast<float>(x) * (1.0f / 65536.0f); }
inline void fixed_to_float(const GLfixed* x, float* out, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) out[i] = fixed_to_float(x[i]);
}
// A double into GLint's range, truncated: NaN is 0, beyond the range the
// nearest end.
inline GLint saturate_int(double d) {
  if (!(d == d)) return 0;
  if (d >= 2147483647.0) return INT32_MAX;
  if (d <= -2147483648.0) return INT32_MIN;
  return static_cast<GLint>(d);
}
// Float to GLfixed for the getters: truncated toward zero as Mesa's
// FLOAT_TO_FIXED does (0.1 -> 6553), and saturated, the spec's intent for
// GLfixed overflow.
inline GLfixed float_to_fixed(float f) { return saturate_int(static_cast<double>(f) * 65536.0); }

// With COLOR_MATERIAL on, the material's ambient and diffuse follow the
// current colour (lighting_api.cpp); glColor and the enable call it.
void track_color_material(Context& ctx);

// Current context, or nullptr: GL calls without one are ignored.
#define GLES_CONTEXT_OR_RETURN(...)            \
  gles::Context* ctx = gles::current_context(); \
  if (!ctx) return __VA_ARGS__

}  // namespace gles
