// The vertex-array, buffer-object and clip-plane state (buffers.cpp,
// clip_planes.cpp) as the rest of gles_api uses it: storing an array
// pointer, finding the indices of glDrawElements, and deriving what T&L
// reads (arrays resolved against their buffers, clip planes in clip space).
#pragma once

#include <cstdint>

#include "context.h"

namespace gles {

// Stores a gl*Pointer call (arguments already validated) with the
// GL_ARRAY_BUFFER binding of this moment, as GL specifies.
void set_array_pointer(Context& ctx, ClientArray& a, GLint size, GLenum type, GLsizei stride, const void* pointer);

// The indices of a glDrawElements call: `indices` itself, or an offset into
// the bound GL_ELEMENT_ARRAY_BUFFER when `bytes` of it lie inside the
// buffer's storage; nullptr when there is nothing to read.
const void* element_pointer(const Context& ctx, const void* indices, uint64_t bytes);

// validate(): arrays resolved against their buffers (kNewArray) and the user
// clip planes in clip space (kNewClipPlane, kNewProjection).
void derive_geometry(Context& ctx, uint32_t dirty);
void derive_clip_planes(Context& ctx);  // clip_planes.cpp

// Context creation and destruction: the buffer pool, the palette's
// identity matrices.
bool init_geometry(Context& ctx);
void release_geometry(Context& ctx);

}  // namespace gles
