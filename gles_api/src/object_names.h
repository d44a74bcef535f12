// GL object names mapped to the slots of a fixed pool (textures,
// framebuffers, renderbuffers): names are any GLuint the application picks
// or glGen* hands out, slots are found by a scan (pools are small), slot 0
// is never a named object. An object type T has `bool allocated` and
// `GLuint name`; `count` is how many slots may hold named objects.
#pragma once

#include <GLES/gl.h>

#include <cstdint>

#include "context.h"

namespace gles {

// Slot of a named object (name != 0), or 0 when no object has that name.
template <typename T>
uint32_t find_slot(const T* pool, uint32_t count, GLuint name) {
  for (uint32_t i = 1; i < count; ++i)
    if (pool[i].allocated && pool[i].name == name) return i;
  return 0;
}

// The slot a new object takes, or 0 when the pool is full.
template <typename T>
uint32_t free_slot(const T* pool, uint32_t count) {
  for (uint32_t i = 1; i < count; ++i)
    if (!pool[i].allocated) return i;
  return 0;
}

// Makes slot the fresh object `name`.
template <typename T>
void create_object(T* pool, uint32_t slot, GLuint name) {
  pool[slot] = T{};
  pool[slot].allocated = true;
  pool[slot].name = name;
}

// glGen*: the lowest unused names (as Mesa hands them out), each with its
// object; GL_INVALID_VALUE for n < 0, GL_OUT_OF_MEMORY (nothing generated)
// when fewer than n slots are free.
template <typename T>
void gen_names(Context& ctx, T* pool, uint32_t count, GLsizei n, GLuint* names) {
  if (n < 0) return set_error(ctx, GL_INVALID_VALUE);
  uint32_t free_count = 0;
  for (uint32_t i = 1; i < count; ++i) free_count += pool[i].allocated ? 0 : 1;
  if (static_cast<uint32_t>(n) > free_count) return set_error(ctx, GL_OUT_OF_MEMORY);
  GLuint name = 1;
  for (GLsizei k = 0; k < n; ++k) {
    while (find_slot(pool, count, name)) ++name;
    create_object(pool, free_slot(pool, count), name);
    names[k] = name;
  }
}

// glBind*: the slot of `name`, creating the object for an unused name; 0
// for name 0; UINT32_MAX when the pool is full (GL_OUT_OF_MEMORY).
template <typename T>
uint32_t bind_slot(T* pool, uint32_t count, GLuint name) {
  if (name == 0) return 0;
  if (const uint32_t slot = find_slot(pool, count, name)) return slot;
  const uint32_t slot = free_slot(pool, count);
  if (!slot) return UINT32_MAX;
  create_object(pool, slot, name);
  return slot;
}

}  // namespace gles
