#include "client_state.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <algorithm>
#include <cstring>

#include "sve/memory_size.h"

namespace sve::tracer {

ClientArray* ContextState::array(uint32_t array_enum) {
  switch (array_enum) {
    case GL_VERTEX_ARRAY: return &arrays_[kVertex];
    case GL_NORMAL_ARRAY: return &arrays_[kNormal];
    case GL_COLOR_ARRAY: return &arrays_[kColor];
    case GL_POINT_SIZE_ARRAY_OES: return &arrays_[kPointSize];
    case GL_MATRIX_INDEX_ARRAY_OES: return &arrays_[kMatrixIndex];
    case GL_WEIGHT_ARRAY_OES: return &arrays_[kWeight];
    case GL_TEXTURE_COORD_ARRAY: return &arrays_[kTexCoord0 + client_unit_];
    default: return nullptr;
  }
}

void ContextState::set_pointer(uint32_t array_enum, int32_t size, uint32_t type, int32_t stride, uint64_t pointer) {
  // A call GL rejects (bad size/type/stride) changes nothing there either;
  // the layout only matters once the array is drawn from, and an invalid
  // one leaves the previous layout in GL, so only valid values are taken.
  ClientArray* a = array(array_enum);
  if (!a || size < 1 || size > 4 || stride < 0 || array_element_bytes(size, type) == 0) return;
  a->size = size;
  a->type = type;
  a->stride = stride;
  a->pointer = pointer;
  a->buffer = array_buffer_;
}

void ContextState::set_enabled(uint32_t array_enum, bool on) {
  if (ClientArray* a = array(array_enum)) a->enabled = on;
}

void ContextState::client_active_texture(uint32_t unit_enum) {
  if (unit_enum >= GL_TEXTURE0 && unit_enum < GL_TEXTURE0 + kMaxTextureUnits) client_unit_ = unit_enum - GL_TEXTURE0;
}

void ContextState::bind_buffer(uint32_t target, uint32_t name) {
  if (target == GL_ARRAY_BUFFER) array_buffer_ = name;
  if (target == GL_ELEMENT_ARRAY_BUFFER) element_array_buffer_ = name;
}

void ContextState::buffers_deleted(std::span<const uint32_t> names) {
  for (uint32_t name : names) {
    if (name == 0) continue;
    if (array_buffer_ == name) array_buffer_ = 0;
    if (element_array_buffer_ == name) element_array_buffer_ = 0;
    for (ClientArray& a : arrays_)
      if (a.buffer == name) a.buffer = 0;
  }
}

bool ContextState::integer(uint32_t pname, int32_t* value) const {
  switch (pname) {
    case GL_UNPACK_ALIGNMENT: *value = unpack_alignment_; return true;
    case GL_PACK_ALIGNMENT: *value = pack_alignment_; return true;
    case GL_ARRAY_BUFFER_BINDING: *value = static_cast<int32_t>(array_buffer_); return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: *value = static_cast<int32_t>(element_array_buffer_); return true;
    default: return false;
  }
}

void ContextState::pixel_store(uint32_t pname, int32_t value) {
  if (value != 1 && value != 2 && value != 4 && value != 8) return;  // GL_INVALID_VALUE: unchanged
  if (pname == GL_UNPACK_ALIGNMENT) unpack_alignment_ = value;
  if (pname == GL_PACK_ALIGNMENT) pack_alignment_ = value;
}

bool ContextState::any_client_array_enabled() const {
  return std::any_of(arrays_.begin(), arrays_.end(), [](const ClientArray& a) { return a.enabled && a.buffer == 0; });
}

std::size_t ContextState::client_bytes(const ClientArray& a, uint32_t max_vertex) {
  const std::size_t element = array_element_bytes(a.size, a.type);
  const std::size_t stride = a.stride ? static_cast<std::size_t>(a.stride) : element;
  return std::size_t{max_vertex} * stride + element;
}

std::size_t index_bytes(uint32_t type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return 1;
    case GL_UNSIGNED_SHORT: return 2;
    case GL_UNSIGNED_INT: return 4;  // OES_element_index_uint
    default: return 0;
  }
}

namespace {

template <typename T>
IndexBounds bounds_of(const void* data, std::size_t count) {
  IndexBounds b{UINT32_MAX, 0};
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (std::size_t i = 0; i < count; ++i) {
    T v;  // the index data need not be aligned
    std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
    b.min = std::min<uint32_t>(b.min, v);
    b.max = std::max<uint32_t>(b.max, v);
  }
  return b;
}

}  // namespace

IndexBounds index_bounds(const void* data, std::size_t count, uint32_t type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return bounds_of<uint8_t>(data, count);
    case GL_UNSIGNED_SHORT: return bounds_of<uint16_t>(data, count);
    default: return bounds_of<uint32_t>(data, count);
  }
}

void ElementBuffers::data(uint32_t name, std::size_t size, const void* bytes) {
  std::vector<uint8_t>& d = data_[name];
  d.assign(size, 0);
  if (bytes) std::memcpy(d.data(), bytes, size);
}

void ElementBuffers::sub_data(uint32_t name, std::size_t offset, std::size_t size, const void* bytes) {
  auto it = data_.find(name);
  if (it == data_.end() || !bytes || offset > it->second.size() || size > it->second.size() - offset) return;
  std::memcpy(it->second.data() + offset, bytes, size);
}

void ElementBuffers::erase(std::span<const uint32_t> names) {
  for (uint32_t name : names) data_.erase(name);
}

const uint8_t* ElementBuffers::range(uint32_t name, std::size_t offset, std::size_t size) const {
  auto it = data_.find(name);
  if (it == data_.end() || offset > it->second.size() || size > it->second.size() - offset) return nullptr;
  return it->second.data() + offset;
}

}  // namespace sve::tracer
