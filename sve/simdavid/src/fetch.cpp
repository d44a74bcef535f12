// Vertex fetch (fetch.h): array resolution and GL 2.8's conversions.
#include "fetch.h"

#include <algorithm>
#include <cstring>

#include "api.h"

namespace simdavid {

namespace {

bool resolve(Context& c, const ClientArray& a, ArraySource& s) {
  s.element = static_cast<size_t>(a.size) * type_size(a.type);
  s.stride = a.stride ? static_cast<size_t>(a.stride) : s.element;
  if (a.buffer == 0) {
    s.base = static_cast<const uint8_t*>(a.pointer);
    return s.base != nullptr;
  }
  auto it = c.buffers.find(a.buffer);
  if (it == c.buffers.end()) return false;
  const size_t offset = reinterpret_cast<uintptr_t>(a.pointer);
  if (offset > it->second.data.size()) return false;
  s.base = it->second.data.data() + offset;
  s.size = it->second.data.size() - offset;
  return true;
}

bool covers(const ArraySource& s, uint32_t hi) {
  return s.size == SIZE_MAX || (static_cast<uint64_t>(hi) * s.stride + s.element <= s.size);
}

// Component k of element i as GL 2.8 converts it: `normalized` maps signed
// integers by (2c + 1) / (2^b - 1) and unsigned ones by c / (2^b - 1).
double component(const ArraySource& s, GLenum type, uint32_t i, int k, bool normalized) {
  const uint8_t* p = s.base + static_cast<size_t>(i) * s.stride + static_cast<size_t>(k) * type_size(type);
  switch (type) {
    case GL_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? (2.0 * v + 1) / 255.0 : v;
    }
    case GL_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case GL_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? (2.0 * v + 1) / 65535.0 : v;
    }
    case GL_FIXED: {
      GLfixed v;
      std::memcpy(&v, p, 4);
      return api::from_fixed(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

bool Fetch::init(Context& c, uint32_t hi) {
  a = &c.arrays;
  if (!resolve(c, a->vertex, position) || !covers(position, hi)) return false;
  auto optional = [&](const ClientArray& arr, ArraySource& src, bool& on) {
    on = arr.enabled;
    return !on || (resolve(c, arr, src) && covers(src, hi));
  };
  if (!optional(a->normal, normal, normal_on) || !optional(a->color, color, color_on) ||
      !optional(a->point_size, point_size, size_on))
    return false;
  for (int u = 0; u < kTexUnits; ++u)
    if (!optional(a->texcoord[u], tex[u], tex_on[u])) return false;
  if (c.transform.palette_enabled && a->matrix_index.enabled && a->weight.enabled) {
    bool on = false;
    if (!optional(a->matrix_index, matrix_index, on) || !optional(a->weight, weight, on)) return false;
    units = std::min(a->matrix_index.size, a->weight.size);
  }
  return true;
}

void Fetch::read_position(uint32_t i, VertexInput& v) const {
  const ClientArray& pa = a->vertex;
  v.position = {0, 0, 0, 1};
  for (int k = 0; k < pa.size; ++k) v.position[k] = component(position, pa.type, i, k, false);
  v.units = units;
  for (int k = 0; k < units; ++k) {
    v.matrix_index[k] = component(matrix_index, a->matrix_index.type, i, k, false);
    v.weight[k] = component(weight, a->weight.type, i, k, false);
  }
}

void Fetch::read_attributes(const Context& c, uint32_t i, VertexInput& v) const {
  if (normal_on)
    for (int k = 0; k < 3; ++k) v.normal[k] = component(normal, a->normal.type, i, k, true);
  else
    v.normal = c.current.normal;
  if (color_on)
    for (int k = 0; k < 4; ++k) v.color[k] = component(color, a->color.type, i, k, true);
  else
    v.color = c.current.color;
  for (int u = 0; u < kTexUnits; ++u) {
    if (tex_on[u]) {
      v.tex[u] = {0, 0, 0, 1};
      for (int k = 0; k < a->texcoord[u].size; ++k) v.tex[u][k] = component(tex[u], a->texcoord[u].type, i, k, false);
    } else {
      v.tex[u] = c.current.texcoord[u];
    }
  }
  v.point_size = size_on ? component(point_size, a->point_size.type, i, 0, false) : c.point.size;
}

}  // namespace simdavid
