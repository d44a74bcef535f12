// How much memory a pointer argument refers to. This is call-specific
// knowledge (glLightfv: by pname; glTexImage2D: from format, type, size and
// the unpack alignment; glDrawElements: count * index size unless an element
// array buffer is bound; gl*Pointer: known only at draw time), kept in one
// table in gen_calls.py; the tracer uses it to record inputs and outputs, the
// replay to size scratch buffers for outputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "sve/call.h"

namespace sve {

// The GL state a size depends on, queried from the live implementation
// (the tracer: the real library behind it; the replay: its target).
class GlState {
 public:
  virtual ~GlState() = default;
  virtual int32_t integer(uint32_t pname) const = 0;  // glGetIntegerv(pname) first value
};

enum class PointerUse : uint8_t {
  Null,          // the pointer is null: nothing to record
  Input,         // the call reads `bytes` bytes
  Output,        // the call writes `bytes` bytes
  BufferOffset,  // an offset into the bound buffer object, not memory
  ClientArray,   // a gl*Pointer array: the range is known only at draw time
};

struct PointerExtent {
  PointerUse use = PointerUse::Null;
  std::size_t bytes = 0;
};

// Extent of pointer parameter `param` of `call` (args decoded). Throws
// std::invalid_argument when `param` is not a pointer parameter.
PointerExtent pointer_extent(const Call& call, std::size_t param, const GlState& state);

// The client array a gl*Pointer call sets (for the tracer's draw-time
// recording): which array, and the layout of one element.
struct ClientArrayCall {
  uint32_t array = 0;       // GL_VERTEX_ARRAY, GL_COLOR_ARRAY, ..., GL_TEXTURE_COORD_ARRAY (unit: client active texture)
  int32_t size = 0;         // components per element
  uint32_t type = 0;        // GL_FLOAT, GL_SHORT, ...
  int32_t stride = 0;       // as given (0 = tightly packed)
  uint64_t pointer = 0;     // traced address, or offset when a buffer is bound
  std::size_t param = 0;    // index of the pointer parameter
};
std::optional<ClientArrayCall> client_array(const Call& call);

// Bytes of one element and the distance between elements of an array.
std::size_t array_element_bytes(int32_t size, uint32_t type);
std::size_t array_stride(const ClientArrayCall& a);

// Bytes glTexImage2D/glReadPixels touch for a w x h image of format/type with
// rows aligned to `alignment` (GL_UNPACK_ALIGNMENT / GL_PACK_ALIGNMENT).
std::size_t image_bytes(int32_t width, int32_t height, uint32_t format, uint32_t type, int32_t alignment);

}  // namespace sve
