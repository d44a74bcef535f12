// The GL state the shim tracks itself to know what memory a draw reads: the
// client arrays (pointer, layout, enable, the ARRAY_BUFFER they were
// specified with), the buffer bindings and a copy of the element array
// buffers' contents (a draw indexing a buffer object can still read client
// vertex arrays, and its index range is only known from that data). One
// ContextState per EGL context; nothing here allocates while drawing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace sve::tracer {

// The most texture units any real library behind the shim offers (Mesa: 8).
inline constexpr uint32_t kMaxTextureUnits = 8;

struct ClientArray {
  bool enabled = false;
  int32_t size = 4;
  uint32_t type = 0;
  int32_t stride = 0;
  uint64_t pointer = 0;  // traced address, or offset into `buffer`
  uint32_t buffer = 0;   // ARRAY_BUFFER bound at the gl*Pointer call
};

// A range of the traced program's memory.
struct MemoryRange {
  uint64_t address = 0;
  std::size_t bytes = 0;
};

struct IndexBounds {
  uint32_t min = 0;
  uint32_t max = 0;
};

class ContextState {
 public:
  // Slot of a client-array enum (GL_VERTEX_ARRAY, ..., GL_TEXTURE_COORD_ARRAY
  // for the client active texture unit); nullptr for anything else.
  ClientArray* array(uint32_t array_enum);
  void set_pointer(uint32_t array_enum, int32_t size, uint32_t type, int32_t stride, uint64_t pointer);
  void set_enabled(uint32_t array_enum, bool on);
  void client_active_texture(uint32_t unit_enum);
  void bind_buffer(uint32_t target, uint32_t name);
  // Bindings (including those of the arrays) to a deleted name revert to 0.
  void buffers_deleted(std::span<const uint32_t> names);
  // Returns true for the pnames the shim tracks (value in *value).
  bool integer(uint32_t pname, int32_t* value) const;
  void pixel_store(uint32_t pname, int32_t value);

  uint32_t element_array_buffer() const { return element_array_buffer_; }
  uint32_t array_buffer() const { return array_buffer_; }
  bool any_client_array_enabled() const;

  // Calls emit(range) for every enabled client array (not from a buffer
  // object) with the bytes a draw of vertices 0..max_vertex reads: from the
  // array's own pointer (the replay rebinds it by that address) to the end
  // of element max_vertex.
  template <typename Emit>
  void for_each_client_range(uint32_t max_vertex, Emit&& emit) const {
    for (const ClientArray& a : arrays_) {
      if (!a.enabled || a.buffer != 0 || a.pointer == 0) continue;
      emit(MemoryRange{a.pointer, client_bytes(a, max_vertex)});
    }
  }

 private:
  static std::size_t client_bytes(const ClientArray& a, uint32_t max_vertex);
  enum Slot : uint32_t { kVertex, kNormal, kColor, kPointSize, kMatrixIndex, kWeight, kTexCoord0, kSlotCount = kTexCoord0 + kMaxTextureUnits };
  std::array<ClientArray, kSlotCount> arrays_{};
  uint32_t client_unit_ = 0;
  uint32_t array_buffer_ = 0;
  uint32_t element_array_buffer_ = 0;
  int32_t unpack_alignment_ = 4;
  int32_t pack_alignment_ = 4;
};

// Index bytes of GL_UNSIGNED_BYTE / SHORT / INT, 0 for another type.
std::size_t index_bytes(uint32_t type);
// Smallest and largest of `count` indices of `type` at `data` (count > 0).
IndexBounds index_bounds(const void* data, std::size_t count, uint32_t type);

// Copies of the buffer objects' contents, kept only for data specified
// through GL_ELEMENT_ARRAY_BUFFER (a buffer first filled through
// ARRAY_BUFFER and later used for indices is not covered: README.md).
// Buffer names are taken as one share group.
class ElementBuffers {
 public:
  void data(uint32_t name, std::size_t size, const void* bytes);
  void sub_data(uint32_t name, std::size_t offset, std::size_t size, const void* bytes);
  void erase(std::span<const uint32_t> names);
  // The bytes of `name` in [offset, offset+size) or nullptr when unknown.
  const uint8_t* range(uint32_t name, std::size_t offset, std::size_t size) const;

 private:
  std::unordered_map<uint32_t, std::vector<uint8_t>> data_;
};

}  // namespace sve::tracer
