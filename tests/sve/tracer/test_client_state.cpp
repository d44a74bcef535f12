// The shim's own tracking of the client arrays and buffer bindings: what a
// draw reads is computed from it, so each rule GL applies is checked here.
#include <gtest/gtest.h>

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <array>
#include <vector>

#include "client_state.h"

using sve::tracer::ContextState;
using sve::tracer::ElementBuffers;
using sve::tracer::MemoryRange;

namespace {

std::vector<MemoryRange> ranges(const ContextState& s, uint32_t max_vertex) {
  std::vector<MemoryRange> out;
  s.for_each_client_range(max_vertex, [&](MemoryRange r) { out.push_back(r); });
  return out;
}

TEST(ClientState, ARangeRunsFromThePointerToTheEndOfTheLastVertex) {
  ContextState s;
  s.set_pointer(GL_VERTEX_ARRAY, 3, GL_FLOAT, 0, 0x1000);    // packed: 12 bytes apart
  s.set_pointer(GL_COLOR_ARRAY, 4, GL_UNSIGNED_BYTE, 20, 0x2000);  // strided
  s.set_enabled(GL_VERTEX_ARRAY, true);
  s.set_enabled(GL_COLOR_ARRAY, true);
  const auto r = ranges(s, 5);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].address, 0x1000u);
  EXPECT_EQ(r[0].bytes, 5u * 12 + 12);
  EXPECT_EQ(r[1].address, 0x2000u);
  EXPECT_EQ(r[1].bytes, 5u * 20 + 4);
}

TEST(ClientState, DisabledAndBufferArraysReadNoClientMemory) {
  ContextState s;
  s.bind_buffer(GL_ARRAY_BUFFER, 7);
  s.set_pointer(GL_VERTEX_ARRAY, 3, GL_FLOAT, 0, 0);  // offset 0 into buffer 7
  s.bind_buffer(GL_ARRAY_BUFFER, 0);
  s.set_pointer(GL_NORMAL_ARRAY, 3, GL_FLOAT, 0, 0x3000);
  s.set_enabled(GL_VERTEX_ARRAY, true);
  EXPECT_TRUE(ranges(s, 3).empty());
  EXPECT_FALSE(s.any_client_array_enabled());
}

TEST(ClientState, TextureCoordinateArraysBelongToTheClientActiveUnit) {
  ContextState s;
  s.client_active_texture(GL_TEXTURE1);
  s.set_pointer(GL_TEXTURE_COORD_ARRAY, 2, GL_SHORT, 0, 0x4000);
  s.set_enabled(GL_TEXTURE_COORD_ARRAY, true);
  s.client_active_texture(GL_TEXTURE0);
  EXPECT_FALSE(s.array(GL_TEXTURE_COORD_ARRAY)->enabled);
  const auto r = ranges(s, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].address, 0x4000u);
  EXPECT_EQ(r[0].bytes, 8u);
}

TEST(ClientState, AnInvalidPointerCallKeepsThePreviousLayout) {
  ContextState s;
  s.set_pointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, 0x1000);
  s.set_pointer(GL_VERTEX_ARRAY, 5, GL_FLOAT, 0, 0x9000);    // size 5: GL_INVALID_VALUE
  s.set_pointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, -4, 0x9000);   // negative stride
  EXPECT_EQ(s.array(GL_VERTEX_ARRAY)->pointer, 0x1000u);
  EXPECT_EQ(s.array(GL_VERTEX_ARRAY)->size, 2);
}

TEST(ClientState, DeletingABufferUnbindsItFromTargetsAndArrays) {
  ContextState s;
  s.bind_buffer(GL_ARRAY_BUFFER, 3);
  s.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 4);
  s.set_pointer(GL_COLOR_ARRAY, 4, GL_UNSIGNED_BYTE, 0, 16);
  const std::array<uint32_t, 2> names = {3, 4};
  s.buffers_deleted(names);
  EXPECT_EQ(s.array_buffer(), 0u);
  EXPECT_EQ(s.element_array_buffer(), 0u);
  EXPECT_EQ(s.array(GL_COLOR_ARRAY)->buffer, 0u);
}

TEST(ClientState, UnpackAlignmentTakesOnlyValidValues) {
  ContextState s;
  int32_t v = 0;
  ASSERT_TRUE(s.integer(GL_UNPACK_ALIGNMENT, &v));
  EXPECT_EQ(v, 4);
  s.pixel_store(GL_UNPACK_ALIGNMENT, 1);
  s.pixel_store(GL_UNPACK_ALIGNMENT, 3);  // GL_INVALID_VALUE
  s.integer(GL_UNPACK_ALIGNMENT, &v);
  EXPECT_EQ(v, 1);
  EXPECT_FALSE(s.integer(GL_MAX_TEXTURE_SIZE, &v));  // not tracked: the real library answers
}

TEST(IndexBounds, EveryIndexTypeUnalignedData) {
  const uint8_t bytes[] = {0xEE, 5, 0, 2, 0, 9, 0};  // u16 5, 2, 9 from offset 1
  const auto b16 = sve::tracer::index_bounds(bytes + 1, 3, GL_UNSIGNED_SHORT);
  EXPECT_EQ(b16.min, 2u);
  EXPECT_EQ(b16.max, 9u);
  const auto b8 = sve::tracer::index_bounds(bytes, 3, GL_UNSIGNED_BYTE);
  EXPECT_EQ(b8.min, 0u);
  EXPECT_EQ(b8.max, 0xEEu);
  const uint32_t wide[] = {70000, 3};
  EXPECT_EQ(sve::tracer::index_bounds(wide, 2, GL_UNSIGNED_INT).max, 70000u);
  EXPECT_EQ(sve::tracer::index_bytes(GL_FLOAT), 0u);
}

TEST(ElementBuffers, SubDataUpdatesInsideTheBufferOnly) {
  ElementBuffers e;
  const uint8_t data[] = {1, 2, 3, 4};
  e.data(9, sizeof data, data);
  const uint8_t patch[] = {7, 8};
  e.sub_data(9, 2, 2, patch);
  e.sub_data(9, 3, 2, patch);  // runs past the end: GL_INVALID_VALUE, nothing changes
  const uint8_t* r = e.range(9, 0, 4);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(std::vector<uint8_t>(r, r + 4), (std::vector<uint8_t>{1, 2, 7, 8}));
  EXPECT_EQ(e.range(9, 2, 3), nullptr);
  const std::array<uint32_t, 1> gone = {9};
  e.erase(gone);
  EXPECT_EQ(e.range(9, 0, 1), nullptr);
}

}  // namespace
