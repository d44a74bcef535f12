// Buffer objects (glGenBuffers ... glGetBufferParameteriv) and the
// resolution of vertex arrays against them.
//
// Firmware style: the storage of every buffer object of a context is one
// pool of kBufferPoolBytes taken at context creation, carved by the driver's
// first-fit heap (ddi::TextureHeap, here over pool offsets). A glBufferData
// that does not fit is GL_OUT_OF_MEMORY and leaves the buffer as it was.
// Names index a table of kMaxBuffers; a name beyond it cannot be created
// (GL_OUT_OF_MEMORY).
//
// An array's pointer is an offset into the buffer bound to GL_ARRAY_BUFFER
// when gl*Pointer was called; validate() turns it into an address once per
// state change (derive_geometry) and records how many elements the storage
// holds, so a draw never reads outside the pool (draw.cpp skips a draw that
// would; GL leaves its result undefined). Deleting a buffer unbinds it
// everywhere in the context; an array that used it is left with no data
// (its offset would otherwise be taken as an address).
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>
#include <new>

#include "context.h"
#include "geometry.h"
#include "setters.h"

namespace gles {

namespace {

// The ClientArrays of a state (the same list in ctx.array and derived.array).
template <typename F>
void for_each_array(ArrayState& s, F f) {
  f(s.vertex);
  f(s.normal);
  f(s.color);
  for (ClientArray& t : s.texcoord) f(t);
  f(s.point_size);
  f(s.matrix_index);
  f(s.weight);
}

uint32_t component_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: return 2;
    default: return 4;
  }
}

GLuint* binding(Context& ctx, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &ctx.array.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx.array.element_buffer;
    default: return nullptr;
  }
}

// The buffer bound to target, or nullptr with the GL error raised.
BufferObject* bound_buffer(Context& ctx, GLenum target) {
  GLuint* b = binding(ctx, target);
  if (!b) {
    set_error(ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  if (*b == 0) {
    set_error(ctx, GL_INVALID_OPERATION);
    return nullptr;
  }
  return &ctx.buffer.object[*b];
}

void free_storage(BufferState& s, BufferObject& o) {
  if (o.size) s.heap.free(o.offset);
  o.offset = o.size = 0;
}

// Resolves one array; returns the number of elements its buffer holds
// (UINT32_MAX for client memory).
uint32_t resolve(const Context& ctx, ClientArray& a) {
  if (a.buffer == 0) return UINT32_MAX;
  const BufferObject& o = ctx.buffer.object[a.buffer];
  const auto offset = reinterpret_cast<uintptr_t>(a.pointer);
  const uint32_t element = component_bytes(a.type) * static_cast<uint32_t>(a.size);
  const uint32_t stride = a.stride ? static_cast<uint32_t>(a.stride) : element;
  if (o.size == 0 || offset >= o.size || o.size - offset < element) {
    a.pointer = nullptr;
    return 0;
  }
  a.pointer = ctx.buffer.pool + o.offset + offset;
  return static_cast<uint32_t>((o.size - offset - element) / stride + 1);
}

}  // namespace

bool init_geometry(Context& ctx) {
  for (MatrixStack& s : ctx.palette.matrix) {
    s.stack[0] = Mat4::identity();
    s.max_depth = 1;
  }
  ctx.buffer.pool = new (std::nothrow) uint8_t[kBufferPoolBytes];
  if (!ctx.buffer.pool) return false;
  return ctx.buffer.heap.init(0, kBufferPoolBytes, ddi::TextureHeap::kMaxBlocks);
}

void release_geometry(Context& ctx) {
  delete[] ctx.buffer.pool;
  ctx.buffer.pool = nullptr;
}

void set_array_pointer(Context& ctx, ClientArray& a, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  const GLuint buffer = ctx.array.array_buffer;
  if (a.size == size && a.type == type && a.stride == stride && a.pointer == pointer && a.buffer == buffer) return;
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
  a.buffer = buffer;
  ctx.new_state |= kNewArray;
}

const void* element_pointer(const Context& ctx, const void* indices, uint64_t bytes) {
  const GLuint b = ctx.array.element_buffer;
  if (b == 0) return indices;
  const BufferObject& o = ctx.buffer.object[b];
  const auto offset = reinterpret_cast<uintptr_t>(indices);
  if (offset > o.size || bytes > o.size - offset) return nullptr;
  return ctx.buffer.pool + o.offset + offset;
}

void derive_geometry(Context& ctx, uint32_t dirty) {
  Derived& d = ctx.derived;
  if (dirty & kNewArray) {
    d.array = ctx.array;
    d.array_limit = UINT32_MAX;
    for_each_array(d.array, [&](ClientArray& a) {
      if (!a.enabled) return;
      const uint32_t n = resolve(ctx, a);
      if (n < d.array_limit) d.array_limit = n;
    });
  }
  if (dirty & (kNewClipPlane | kNewProjection)) derive_clip_planes(ctx);
  if (dirty & kNewPalette)
    for (uint32_t i = 0; i < kMaxPaletteMatrices; ++i) d.palette_normal[i] = normal_matrix(ctx.palette.matrix[i].top());
}

}  // namespace gles

using gles::Context;

extern "C" {

GL_API void GL_APIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::BufferObject* obj = ctx->buffer.object;
  // Names are handed out only when all n fit, so a failure changes nothing.
  GLsizei free_names = 0;
  for (GLuint i = 1; i < gles::kMaxBuffers && free_names < n; ++i) free_names += !obj[i].allocated;
  if (free_names < n) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  GLuint next = 1;
  for (GLsizei k = 0; k < n; ++k) {
    while (obj[next].allocated) ++next;
    obj[next].allocated = true;
    buffers[k] = next;
  }
}

GL_API void GL_APIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  GLES_CONTEXT_OR_RETURN();
  if (n < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    const GLuint id = buffers[k];
    if (id == 0 || id >= gles::kMaxBuffers || !ctx->buffer.object[id].allocated) continue;
    gles::free_storage(ctx->buffer, ctx->buffer.object[id]);
    ctx->buffer.object[id] = gles::BufferObject{};
    gles::ArrayState& s = ctx->array;
    if (s.array_buffer == id) s.array_buffer = 0;
    if (s.element_buffer == id) s.element_buffer = 0;
    gles::for_each_array(s, [id](gles::ClientArray& a) {
      if (a.buffer != id) return;
      a.buffer = 0;
      a.pointer = nullptr;
    });
    ctx->new_state |= gles::kNewArray;
  }
}

GL_API void GL_APIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  GLES_CONTEXT_OR_RETURN();
  GLuint* b = gles::binding(*ctx, target);
  if (!b) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (buffer >= gles::kMaxBuffers) return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  gles::BufferObject& o = ctx->buffer.object[buffer];
  if (buffer != 0) o.allocated = o.bound = true;
  // Arrays capture the binding at gl*Pointer time; only element-array
  // reads (per draw) and later gl*Pointer calls see the new one.
  *b = buffer;
}

GL_API GLboolean GL_APIENTRY glIsBuffer(GLuint buffer) {
  GLES_CONTEXT_OR_RETURN(GL_FALSE);
  return buffer != 0 && buffer < gles::kMaxBuffers && ctx->buffer.object[buffer].bound ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::binding(*ctx, target) || (usage != GL_STATIC_DRAW && usage != GL_DYNAMIC_DRAW))
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (size < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::BufferObject* o = gles::bound_buffer(*ctx, target);
  if (!o) return;
  uint32_t offset = 0;
  if (size > 0) {
    if (static_cast<uint64_t>(size) > gles::kBufferPoolBytes ||
        ctx->buffer.heap.alloc(static_cast<uint32_t>(size), &offset) != ddi::TextureHeap::Result::ok)
      return gles::set_error(*ctx, GL_OUT_OF_MEMORY);
  }
  gles::free_storage(ctx->buffer, *o);
  o->offset = offset;
  o->size = static_cast<uint32_t>(size);
  o->usage = usage;
  if (data && size > 0) std::memcpy(ctx->buffer.pool + offset, data, static_cast<size_t>(size));
  ctx->new_state |= gles::kNewArray;
}

GL_API void GL_APIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::binding(*ctx, target)) return gles::set_error(*ctx, GL_INVALID_ENUM);
  if (offset < 0 || size < 0) return gles::set_error(*ctx, GL_INVALID_VALUE);
  gles::BufferObject* o = gles::bound_buffer(*ctx, target);
  if (!o) return;
  if (static_cast<uint64_t>(offset) + static_cast<uint64_t>(size) > o->size)
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (data && size > 0)
    std::memcpy(ctx->buffer.pool + o->offset + offset, data, static_cast<size_t>(size));
}

GL_API void GL_APIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  GLES_CONTEXT_OR_RETURN();
  if (!gles::binding(*ctx, target) || (pname != GL_BUFFER_SIZE && pname != GL_BUFFER_USAGE))
    return gles::set_error(*ctx, GL_INVALID_ENUM);
  const gles::BufferObject* o = gles::bound_buffer(*ctx, target);
  if (!o) return;
  params[0] = pname == GL_BUFFER_SIZE ? static_cast<GLint>(o->size) : static_cast<GLint>(o->usage);
}

}  // extern "C"
