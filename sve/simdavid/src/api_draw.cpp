// Current vertex attributes, client arrays, buffer objects and the commands
// that draw or touch the framebuffer: glDrawArrays/Elements (GLES 1.1
// 2.8-2.9), glDrawTex*OES, glClear, glReadPixels. A draw fetches and
// transforms each vertex of its index range once (fetch.h, front.h), then
// assembles.
#include <algorithm>
#include <cstring>

#include "api.h"
#include "fetch.h"

namespace simdavid::api {

namespace {

const char* mode_name(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return "POINTS";
    case GL_LINES: return "LINES";
    case GL_LINE_LOOP: return "LINE_LOOP";
    case GL_LINE_STRIP: return "LINE_STRIP";
    case GL_TRIANGLES: return "TRIANGLES";
    case GL_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    default: return "TRIANGLE_FAN";
  }
}

bool can_draw(Context& c) { return draw_target(c, true) != nullptr; }

// Runs one draw whose vertices are `index(k)` for k < count.
template <typename Index>
void draw(Context& c, GLenum mode, GLsizei count, Index index) {
  const uint64_t draw_index = c.draw_index++;
  if (!can_draw(c) || !c.arrays.vertex.enabled || count == 0) return;
  uint32_t lo = UINT32_MAX, hi = 0;
  for (GLsizei k = 0; k < count; ++k) {
    const uint32_t i = index(k);
    lo = std::min(lo, i);
    hi = std::max(hi, i);
  }
  Fetch fetch;
  if (!fetch.init(c, hi)) return;
  const RasterState rs = draw_raster_state(c);
  const TnlSetup setup = prepare_tnl(c);
  // A dense index range is transformed once per vertex; a sparse one (few
  // indices far apart) per element. Positions here, the rest of T&L when
  // assembly first draws with a vertex.
  const uint64_t span = static_cast<uint64_t>(hi) - lo + 1;
  const bool dense = span <= 2 * static_cast<uint64_t>(count) + 64;
  const size_t n = dense ? span : static_cast<size_t>(count);
  c.vertex_cache.resize(std::max(c.vertex_cache.size(), n));
  c.order_cache.resize(std::max(c.order_cache.size(), static_cast<size_t>(count)));
  DrawVertices vertices{.v = c.vertex_cache.data(), .fetch = &fetch, .setup = &setup, .first = lo};
  if (!dense) {
    c.element_cache.resize(std::max(c.element_cache.size(), n));
    for (size_t k = 0; k < n; ++k) c.element_cache[k] = index(static_cast<GLsizei>(k));
    vertices.elements = c.element_cache.data();
  }
  VertexInput in;
  for (size_t k = 0; k < n; ++k) {
    fetch.read_position(vertices.element(static_cast<uint32_t>(k)), in);
    transform_position(setup, in, c.vertex_cache[k]);
  }
  for (GLsizei k = 0; k < count; ++k) c.order_cache[k] = dense ? index(k) - lo : static_cast<uint32_t>(k);
  c.counts.vertices += n;
  if (setup.lighting) c.counts.vertices_lit += n;
  if (c.geometry_trace.on())
    c.geometry_trace.begin_draw(draw_index, mode_name(mode),
                                state_words(rs, c.polygon.cull_face, c.polygon.cull, c.polygon.front_face));
  draw_primitives(c, rs, mode, vertices, c.order_cache.data(), static_cast<size_t>(count));
  // Colour material: the material keeps the last colour it tracked (as Mesa).
  if (c.lighting.color_material && fetch.color_on) {
    fetch.read_vertex(c, index(count - 1), in);
    for (Material& m : c.lighting.material) m.ambient = m.diffuse = in.color;
  }
}

bool valid_mode(GLenum mode) { return mode <= GL_TRIANGLE_FAN; }

}  // namespace

// ----- current values

void GL_APIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  Context* c = ctx();
  if (!c) return;
  c->current.color = {r, g, b, a};
  if (c->lighting.color_material)
    for (Material& m : c->lighting.material) m.ambient = m.diffuse = c->current.color;
}
void GL_APIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  glColor4f(r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f);
}
void GL_APIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  if (Context* c = ctx()) c->current.normal = {x, y, z};
}
void GL_APIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  Context* c = ctx();
  if (!c) return;
  if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + kTexUnits) return c->error(GL_INVALID_ENUM);
  c->current.texcoord[target - GL_TEXTURE0] = {s, t, r, q};
}

// ----- array pointers

void GL_APIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  Context* c = ctx();
  if (!c) return;
  if (!is_one_of(type, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT})) return c->error(GL_INVALID_ENUM);
  if (size < 2 || size > 4 || stride < 0) return c->error(GL_INVALID_VALUE);
  set_array_pointer(c->arrays.vertex, size, type, stride, p, c->arrays.array_buffer);
}
void GL_APIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* p) {
  Context* c = ctx();
  if (!c) return;
  if (!is_one_of(type, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT})) return c->error(GL_INVALID_ENUM);
  if (stride < 0) return c->error(GL_INVALID_VALUE);
  set_array_pointer(c->arrays.normal, 3, type, stride, p, c->arrays.array_buffer);
}
void GL_APIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  Context* c = ctx();
  if (!c) return;
  if (!is_one_of(type, {GL_UNSIGNED_BYTE, GL_FIXED, GL_FLOAT})) return c->error(GL_INVALID_ENUM);
  if (size != 4 || stride < 0) return c->error(GL_INVALID_VALUE);
  set_array_pointer(c->arrays.color, size, type, stride, p, c->arrays.array_buffer);
}
void GL_APIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  Context* c = ctx();
  if (!c) return;
  if (!is_one_of(type, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT})) return c->error(GL_INVALID_ENUM);
  if (size < 2 || size > 4 || stride < 0) return c->error(GL_INVALID_VALUE);
  set_array_pointer(c->arrays.texcoord[c->arrays.client_active], size, type, stride, p, c->arrays.array_buffer);
}
void GL_APIENTRY glPointSizePointerOES(GLenum type, GLsizei stride, const void* p) {
  Context* c = ctx();
  if (!c) return;
  if (type != GL_FIXED && type != GL_FLOAT) return c->error(GL_INVALID_ENUM);
  if (stride < 0) return c->error(GL_INVALID_VALUE);
  set_array_pointer(c->arrays.point_size, 1, type, stride, p, c->arrays.array_buffer);
}
void GL_APIENTRY glClientActiveTexture(GLenum unit) {
  Context* c = ctx();
  if (!c) return;
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kTexUnits) return c->error(GL_INVALID_ENUM);
  c->arrays.client_active = static_cast<int>(unit - GL_TEXTURE0);
}
void GL_APIENTRY glGetPointerv(GLenum pname, void** out) {
  Context* c = ctx();
  if (!c) return;
  const ArrayState& a = c->arrays;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *out = const_cast<void*>(a.vertex.pointer); break;
    case GL_NORMAL_ARRAY_POINTER: *out = const_cast<void*>(a.normal.pointer); break;
    case GL_COLOR_ARRAY_POINTER: *out = const_cast<void*>(a.color.pointer); break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *out = const_cast<void*>(a.texcoord[a.client_active].pointer); break;
    case GL_POINT_SIZE_ARRAY_POINTER_OES: *out = const_cast<void*>(a.point_size.pointer); break;
    default: c->error(GL_INVALID_ENUM);
  }
}

// ----- buffer objects (2.9)

void GL_APIENTRY glGenBuffers(GLsizei n, GLuint* names) {
  if (Context* c = ctx()) generate_names(c->buffers, n, names);
}
void GL_APIENTRY glDeleteBuffers(GLsizei n, const GLuint* names) {
  Context* c = ctx();
  if (!c) return;
  if (n < 0) return c->error(GL_INVALID_VALUE);
  ArrayState& a = c->arrays;
  for (GLsizei k = 0; k < n; ++k) {
    const GLuint b = names[k];
    if (b == 0 || !c->buffers.erase(b)) continue;
    // Deleting a bound buffer unbinds it from every binding point (2.9).
    for (GLuint* bind : {&a.array_buffer, &a.element_buffer})
      if (*bind == b) *bind = 0;
    for (ClientArray* arr : {&a.vertex, &a.normal, &a.color, &a.point_size, &a.texcoord[0], &a.texcoord[1]})
      if (arr->buffer == b) arr->buffer = 0;
  }
}
void GL_APIENTRY glBindBuffer(GLenum target, GLuint b) {
  Context* c = ctx();
  if (!c) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return c->error(GL_INVALID_ENUM);
  if (b) c->buffers[b].bound = true;
  (target == GL_ARRAY_BUFFER ? c->arrays.array_buffer : c->arrays.element_buffer) = b;
}
GLboolean GL_APIENTRY glIsBuffer(GLuint b) {
  Context* c = ctx();
  if (!c || b == 0) return GL_FALSE;
  auto it = c->buffers.find(b);
  return it != c->buffers.end() && it->second.bound ? GL_TRUE : GL_FALSE;
}
void GL_APIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  Context* c = ctx();
  if (!c) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return c->error(GL_INVALID_ENUM);
  if (usage != GL_STATIC_DRAW && usage != GL_DYNAMIC_DRAW) return c->error(GL_INVALID_ENUM);
  if (size < 0) return c->error(GL_INVALID_VALUE);
  BufferObject* b = c->bound_buffer(target);
  if (!b) return c->error(GL_INVALID_OPERATION);
  b->usage = usage;
  b->data.assign(static_cast<size_t>(size), 0);
  if (data && size) std::memcpy(b->data.data(), data, static_cast<size_t>(size));
}
void GL_APIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  Context* c = ctx();
  if (!c) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return c->error(GL_INVALID_ENUM);
  BufferObject* b = c->bound_buffer(target);
  if (!b) return c->error(GL_INVALID_OPERATION);
  if (offset < 0 || size < 0 || static_cast<size_t>(offset) + static_cast<size_t>(size) > b->data.size())
    return c->error(GL_INVALID_VALUE);
  if (data && size) std::memcpy(b->data.data() + offset, data, static_cast<size_t>(size));
}
void GL_APIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* out) {
  Context* c = ctx();
  if (!c) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return c->error(GL_INVALID_ENUM);
  BufferObject* b = c->bound_buffer(target);
  if (!b) return c->error(GL_INVALID_OPERATION);
  if (pname == GL_BUFFER_SIZE)
    *out = static_cast<GLint>(b->data.size());
  else if (pname == GL_BUFFER_USAGE)
    *out = static_cast<GLint>(b->usage);
  else
    c->error(GL_INVALID_ENUM);
}

// ----- drawing

void GL_APIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* c = ctx();
  if (!c) return;
  if (!valid_mode(mode)) return c->error(GL_INVALID_ENUM);
  if (first < 0 || count < 0) return c->error(GL_INVALID_VALUE);
  draw(*c, mode, count, [first](GLsizei k) { return static_cast<uint32_t>(first + k); });
}

void GL_APIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  Context* c = ctx();
  if (!c) return;
  if (!valid_mode(mode) || !is_one_of(type, {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT}))
    return c->error(GL_INVALID_ENUM);
  if (count < 0) return c->error(GL_INVALID_VALUE);
  const uint8_t* base = static_cast<const uint8_t*>(indices);
  if (c->arrays.element_buffer) {
    BufferObject* b = c->bound_buffer(GL_ELEMENT_ARRAY_BUFFER);
    const size_t offset = reinterpret_cast<uintptr_t>(indices);
    if (!b || offset + static_cast<size_t>(count) * type_size(type) > b->data.size()) {
      ++c->draw_index;  // out of the buffer: nothing drawn (GL leaves it undefined)
      return;
    }
    base = b->data.data() + offset;
  }
  if (!base) {
    ++c->draw_index;
    return;
  }
  switch (type) {
    case GL_UNSIGNED_BYTE: draw(*c, mode, count, [base](GLsizei k) { return uint32_t{base[k]}; }); break;
    case GL_UNSIGNED_SHORT:
      draw(*c, mode, count, [base](GLsizei k) {
        uint16_t v;
        std::memcpy(&v, base + 2 * k, 2);
        return uint32_t{v};
      });
      break;
    default:
      draw(*c, mode, count, [base](GLsizei k) {
        uint32_t v;
        std::memcpy(&v, base + 4 * static_cast<size_t>(k), 4);
        return v;
      });
  }
}

void GL_APIENTRY glDrawTexfOES(GLfloat x, GLfloat y, GLfloat z, GLfloat w, GLfloat h) {
  Context* c = ctx();
  if (!c) return;
  if (!(w > 0) || !(h > 0)) return c->error(GL_INVALID_VALUE);
  ++c->draw_index;
  if (!can_draw(*c)) return;
  const RasterState rs = draw_raster_state(*c);
  DrawTexRect r;
  r.x = x;
  r.y = y;
  // OES_draw_texture: z in [0, 1] maps to the depth range like a window z.
  r.z = c->viewport.near + clamp01(z) * (c->viewport.far - c->viewport.near);
  r.width = w;
  r.height = h;
  for (int k = 0; k < 4; ++k) r.color[k] = clamp01(c->current.color[k]);
  for (int u = 0; u < kTexUnits; ++u) {
    const TextureObject* t = rs.units[u].enabled ? c->texture_for_unit(u) : nullptr;
    if (!t) continue;
    const LevelInfo& l0 = t->level[0][0];
    if (l0.width == 0 || l0.height == 0) continue;
    const auto& cr = t->crop_rect;
    r.st[u] = {static_cast<double>(cr[0]) / l0.width, static_cast<double>(cr[1]) / l0.height,
               static_cast<double>(cr[0] + cr[2]) / l0.width, static_cast<double>(cr[1] + cr[3]) / l0.height};
  }
  c->raster.draw_tex(rs, r);
}
void GL_APIENTRY glDrawTexfvOES(const GLfloat* v) { glDrawTexfOES(v[0], v[1], v[2], v[3], v[4]); }
void GL_APIENTRY glDrawTexiOES(GLint x, GLint y, GLint z, GLint w, GLint h) {
  glDrawTexfOES(static_cast<GLfloat>(x), static_cast<GLfloat>(y), static_cast<GLfloat>(z), static_cast<GLfloat>(w),
                static_cast<GLfloat>(h));
}
void GL_APIENTRY glDrawTexivOES(const GLint* v) { glDrawTexiOES(v[0], v[1], v[2], v[3], v[4]); }
void GL_APIENTRY glDrawTexsOES(GLshort x, GLshort y, GLshort z, GLshort w, GLshort h) {
  glDrawTexiOES(x, y, z, w, h);
}
void GL_APIENTRY glDrawTexsvOES(const GLshort* v) { glDrawTexiOES(v[0], v[1], v[2], v[3], v[4]); }
void GL_APIENTRY glDrawTexxOES(GLfixed x, GLfixed y, GLfixed z, GLfixed w, GLfixed h) {
  glDrawTexfOES(static_cast<GLfloat>(from_fixed(x)), static_cast<GLfloat>(from_fixed(y)),
                static_cast<GLfloat>(from_fixed(z)), static_cast<GLfloat>(from_fixed(w)),
                static_cast<GLfloat>(from_fixed(h)));
}
void GL_APIENTRY glDrawTexxvOES(const GLfixed* v) { glDrawTexxOES(v[0], v[1], v[2], v[3], v[4]); }

void GL_APIENTRY glClear(GLbitfield mask) {
  Context* c = ctx();
  if (!c) return;
  if (mask & ~static_cast<GLbitfield>(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))
    return c->error(GL_INVALID_VALUE);
  if (!can_draw(*c)) return;
  ClearRequest r = c->clear_values;
  r.color = (mask & GL_COLOR_BUFFER_BIT) != 0;
  r.depth = (mask & GL_DEPTH_BUFFER_BIT) != 0;
  r.stencil = (mask & GL_STENCIL_BUFFER_BIT) != 0;
  c->raster.clear(c->raster_state, r);
}

void GL_APIENTRY glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* out) {
  Context* c = ctx();
  if (!c) return;
  if (w < 0 || h < 0) return c->error(GL_INVALID_VALUE);
  if (!is_one_of(format, {GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA}) ||
      !is_one_of(type, {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4,
                        GL_UNSIGNED_SHORT_5_5_5_1}))
    return c->error(GL_INVALID_ENUM);
  // RGBA / UNSIGNED_BYTE is the one pair, and also the implementation read format.
  if (format != GL_RGBA || type != GL_UNSIGNED_BYTE) return c->error(GL_INVALID_OPERATION);
  if (!draw_target(*c, true) || w == 0 || h == 0) return;
  const size_t row = static_cast<size_t>(w) * 4;
  const size_t a = static_cast<size_t>(c->misc.pack_alignment);
  const size_t pitch = (row + a - 1) / a * a;
  auto* dst = static_cast<uint8_t*>(out);
  if (pitch == row) return c->raster.read_pixels(x, y, w, h, dst);
  std::vector<uint8_t> tmp(row * static_cast<size_t>(h));
  for (GLsizei r = 0; r < h; ++r) std::memcpy(tmp.data() + r * row, dst + r * pitch, row);
  c->raster.read_pixels(x, y, w, h, tmp.data());
  for (GLsizei r = 0; r < h; ++r) std::memcpy(dst + r * pitch, tmp.data() + r * row, row);
}

}  // namespace simdavid::api
