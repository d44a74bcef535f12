// The one way a setter stores state: compare, return early when unchanged,
// store, mark the group (STYLE.md item 4). Validation happens before.
#pragma once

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

// Current context, or nullptr: GL calls without one are ignored.
#define GLES_CONTEXT_OR_RETURN(...)            \
  gles::Context* ctx = gles::current_context(); \
  if (!ctx) return __VA_ARGS__

}  // namespace gles
