// glGetBooleanv / glGetIntegerv / glGetFloatv / glGetFixedv: look the pname
// up in the query table (query_table.cpp) or among the enable caps
// (enable.cpp), read its values and convert them to the caller's type by
// the rules of GLES 1.1 section 6.1.2. An unknown pname is GL_INVALID_ENUM
// and writes nothing.
#include <GLES/gl.h>

#include <cmath>
#include <cstdint>

#include "context.h"
#include "query.h"
#include "setters.h"

namespace gles {

namespace {

struct Found {
  QueryType type;
  uint32_t count;
};

// Reads pname's values into v; false when pname is not a state query.
bool read_query(Context& ctx, GLenum pname, QueryValue* v, Found* found) {
  const QueryRows q = query_rows();
  for (size_t k = 0; k < q.count; ++k) {
    if (q.rows[k].pname != pname) continue;
    q.rows[k].read(ctx, v);
    *found = {q.rows[k].type, q.rows[k].count};
    return true;
  }
  if (const CapRow* cap = find_cap(pname)) {
    v[0].b = *cap->flag(ctx);
    *found = {QueryType::kBool, 1};
    return true;
  }
  return false;
}

GLboolean to_boolean(QueryType t, QueryValue v) {
  switch (t) {
    case QueryType::kBool: return v.b ? GL_TRUE : GL_FALSE;
    case QueryType::kInt: return v.i != 0 ? GL_TRUE : GL_FALSE;
    default: return v.f != 0.0f ? GL_TRUE : GL_FALSE;
  }
}

GLint to_integer(QueryType t, QueryValue v) {
  switch (t) {
    case QueryType::kBool: return v.b ? 1 : 0;
    case QueryType::kInt: return v.i;
    case QueryType::kFloat: return saturate_int(std::round(static_cast<double>(v.f)));
    case QueryType::kNormalized: return saturate_int(2147483647.0 * static_cast<double>(v.f));
  }
  return 0;
}

GLfloat to_float(QueryType t, QueryValue v) {
  switch (t) {
    case QueryType::kBool: return v.b ? 1.0f : 0.0f;
    case QueryType::kInt: return static_cast<GLfloat>(v.i);
    default: return v.f;
  }
}

// s15.16; beyond its range the value saturates (setters.h).
GLfixed to_fixed(QueryType t, QueryValue v) {
  switch (t) {
    case QueryType::kBool: return v.b ? 0x10000 : 0;
    case QueryType::kInt: return saturate_int(static_cast<double>(v.i) * 65536.0);
    default: return float_to_fixed(v.f);
  }
}

template <typename T, T (*convert)(QueryType, QueryValue)>
void get(GLenum pname, T* params) {
  GLES_CONTEXT_OR_RETURN();
  QueryValue v[kMaxQueryValues];
  Found f{};
  if (!read_query(*ctx, pname, v, &f)) return set_error(*ctx, GL_INVALID_ENUM);
  for (uint32_t k = 0; k < f.count; ++k) params[k] = convert(f.type, v[k]);
}

// glGetPointerv: the client-array pointers (the texture-coordinate array of
// the client-active unit). geom adds its arrays here.
struct PointerRow {
  GLenum pname;
  const void* (*read)(const Context& ctx);
};

constexpr PointerRow kPointers[] = {
    {GL_VERTEX_ARRAY_POINTER, [](const Context& c) { return c.array.vertex.pointer; }},
    {GL_NORMAL_ARRAY_POINTER, [](const Context& c) { return c.array.normal.pointer; }},
    {GL_COLOR_ARRAY_POINTER, [](const Context& c) { return c.array.color.pointer; }},
    {GL_TEXTURE_COORD_ARRAY_POINTER,
     [](const Context& c) { return c.array.texcoord[c.array.client_active].pointer; }},
    {GL_POINT_SIZE_ARRAY_POINTER_OES, [](const Context& c) { return c.array.point_size.pointer; }},
    {GL_MATRIX_INDEX_ARRAY_POINTER_OES, [](const Context& c) { return c.array.matrix_index.pointer; }},
    {GL_WEIGHT_ARRAY_POINTER_OES, [](const Context& c) { return c.array.weight.pointer; }},
};

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  gles::get<GLboolean, gles::to_boolean>(pname, params);
}
GL_API void GL_APIENTRY glGetIntegerv(GLenum pname, GLint* params) { gles::get<GLint, gles::to_integer>(pname, params); }
GL_API void GL_APIENTRY glGetFloatv(GLenum pname, GLfloat* params) { gles::get<GLfloat, gles::to_float>(pname, params); }
GL_API void GL_APIENTRY glGetFixedv(GLenum pname, GLfixed* params) { gles::get<GLfixed, gles::to_fixed>(pname, params); }

GL_API void GL_APIENTRY glGetPointerv(GLenum pname, void** params) {
  GLES_CONTEXT_OR_RETURN();
  for (const gles::PointerRow& row : gles::kPointers)
    if (row.pname == pname) {
      *params = const_cast<void*>(row.read(*ctx));
      return;
    }
  gles::set_error(*ctx, GL_INVALID_ENUM);
}

}  // extern "C"
