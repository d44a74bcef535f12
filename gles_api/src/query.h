// The state query table: one row per glGet pname says how many values it has,
// how they convert between the four Get types (GLES 1.1 section 6.1.2) and
// where they live (a reader that copies them out of the context). glGetBooleanv,
// glGetIntegerv, glGetFloatv and glGetFixedv (get.cpp) all go through the rows
// in query_table.cpp and through the enable caps of enable.cpp, so a pname is
// queryable in every type as soon as its row exists, and a cap is queryable by
// glGet* and glIsEnabled as soon as glEnable accepts it.
#pragma once

#include <GLES/gl.h>

#include <cstddef>
#include <cstdint>

#include "context.h"

namespace gles {

// How a row's values are stored and converted.
enum class QueryType : uint8_t {
  kBool,   // .b; integer 0/1, float 0/1, fixed 0/1.0
  kInt,    // .i: counts, names, enums, masks; float exact, fixed value << 16 saturated
  kFloat,  // .f: GetIntegerv rounds to nearest (half away from zero), saturated
  // .f in [-1, 1]: colours, normals, depth range and clear value, alpha
  // reference. GetIntegerv maps them linearly, 1.0 -> 2^31 - 1 (truncating,
  // saturated), as the spec's table 2.7 and Mesa's FLOAT_TO_INT do.
  kNormalized,
};

union QueryValue {
  bool b;
  GLint i;
  float f;
};

inline constexpr uint32_t kMaxQueryValues = 16;  // a matrix

// Fills count values (the row's type decides which member) from the context.
using QueryRead = void (*)(const Context& ctx, QueryValue* out);

struct QueryRow {
  GLenum pname;
  QueryType type;
  uint8_t count;
  QueryRead read;
};

// The rows of query_table.cpp, in no particular order (a test checks that
// no pname appears twice, here or among the caps).
struct QueryRows {
  const QueryRow* rows;
  size_t count;
};
QueryRows query_rows();

// An enable cap (enable.cpp): the flag it addresses and the group its change
// marks. Client caps (GL_VERTEX_ARRAY, ...) are set by glEnableClientState,
// queried by glIsEnabled and glGet*, and refused by glEnable.
struct CapRow {
  GLenum cap;
  uint32_t group;
  bool client;
  bool* (*flag)(Context& ctx);
  void (*on_enable)(Context& ctx) = nullptr;  // state the enable itself changes
};
struct CapRows {
  const CapRow* rows;
  size_t count;
};
CapRows cap_rows();
const CapRow* find_cap(GLenum cap);

}  // namespace gles
