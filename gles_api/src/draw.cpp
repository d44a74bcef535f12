// glDrawArrays / glDrawElements: primitive assembly of every GL mode into
// points, segments and triangles, the vertex cache that decides which
// vertices a chunk of primitives still needs, and the emission of finished
// primitives (clipped when their clip codes say so) into the output batch the
// driver takes. Triangles go out as they are (with culling and polygon
// offset); points and segments become triangles in points.cpp / lines.cpp.
//
// A chunk is up to kChunkPrimitives primitives of one kind whose vertices
// all sit in the cache at once. A vertex is looked up at slot index &
// (kCacheSlots - 1); a hit is a record made earlier in the same draw. When
// the slot is held by another vertex this chunk still needs, the vertex goes
// to an untagged overflow slot; when those run out the chunk is finished
// first. Every referenced vertex is therefore transformed once per chunk at
// most, and once per draw for meshes whose index order has locality.
//
// Provoking vertex (flat shading): the last vertex of each primitive, as GL
// specifies for every mode; assembly keeps it last.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <cstring>

#include "context.h"
#include "fbo.h"
#include "geometry.h"
#include "gles_api/clip.h"
#include "primitives.h"
#include "tnl.h"

namespace gles {

namespace {

// Clip-space orientation: the sign of det[x y w] of the three vertices is
// the sign of their window-space area for any w, so facing is known before
// clipping or division (the viewport's y scale is positive, so it keeps the
// sign).
// In double: products of three clip coordinates near 1e30 overflow a float.
bool is_back_facing(const Context& ctx, const Record& a, const Record& b, const Record& c) {
  const double ax = a.clip[0], ay = a.clip[1], aw = a.clip[3];
  const double bx = b.clip[0], by = b.clip[1], bw = b.clip[3];
  const double cx = c.clip[0], cy = c.clip[1], cw = c.clip[3];
  const double det = ax * (by * cw - cy * bw) - bx * (ay * cw - cy * aw) + cx * (ay * bw - by * aw);
  const bool ccw = det > 0.0f;
  return ctx.polygon.front_face == GL_CCW ? !ccw : ccw;
}

// Layout of ClipVertex::attr: colour, fog, then every unit's coordinates.
constexpr uint32_t kAttrColor = 0, kAttrFog = 4, kAttrTex = 5;
constexpr uint32_t kTexFloats = sizeof(ddi::Vertex::tex) / sizeof(float);
constexpr uint32_t kAttrCount = kAttrTex + kTexFloats;
static_assert(kAttrCount <= kClipAttrs);

void to_clip_vertex(const Record& r, const float* color, ClipVertex* v) {
  std::memcpy(v->clip, r.clip, sizeof v->clip);
  std::memcpy(v->attr + kAttrColor, color, 4 * sizeof(float));
  v->attr[kAttrFog] = r.win.fog;
  std::memcpy(v->attr + kAttrTex, r.win.tex, sizeof r.win.tex);
}

void from_clip_vertex(const Context& ctx, const ClipVertex& c, ddi::Vertex* v) {
  clip_to_window(ctx, c.clip, v);
  std::memcpy(v->color, c.attr + kAttrColor, sizeof v->color);
  v->fog = c.attr[kAttrFog];
  std::memcpy(v->tex, c.attr + kAttrTex, sizeof v->tex);
}

UserClipPlanes user_planes(const Context& ctx) { return {ctx.derived.clip_plane, ctx.derived.clip_plane_count}; }

// GL_POLYGON_OFFSET_FILL: z += factor * DZ + units * r, DZ the larger of
// |dz/dx| and |dz/dy| over the polygon (its plane through three of its
// window vertices) and r the depth buffer's resolvable step. r is Mesa's:
// two steps of a 24-bit buffer (gallium's units * mrd * 2). The result stays
// in the depth range [0, 1], as fragments' depths do.
void apply_polygon_offset(const Context& ctx, ddi::Vertex* v, uint32_t n) {
  constexpr float kUnit = 2.0f / 16777215.0f;
  const float e1x = v[1].x - v[0].x, e1y = v[1].y - v[0].y, e1z = v[1].z - v[0].z;
  const float e2x = v[2].x - v[0].x, e2y = v[2].y - v[0].y, e2z = v[2].z - v[0].z;
  const float area = e1x * e2y - e2x * e1y;
  float dz = 0.0f;
  if (area != 0.0f) {
    const float dzdx = (e1z * e2y - e2z * e1y) / area, dzdy = (e2z * e1x - e1z * e2x) / area;
    dz = std::fmax(std::fabs(dzdx), std::fabs(dzdy));
  }
  const float offset = ctx.polygon.offset_factor * dz + ctx.polygon.offset_units * kUnit;
  if (!std::isfinite(offset)) return;
  for (uint32_t i = 0; i < n; ++i) v[i].z = std::fmin(std::fmax(v[i].z + offset, 0.0f), 1.0f);
}

// Sends a convex window-space polygon as a fan.
void emit_polygon(Context& ctx, ddi::Vertex* win, uint32_t n) {
  if (ctx.polygon.offset_fill) apply_polygon_offset(ctx, win, n);
  for (uint32_t i = 1; i + 1 < n; ++i) emit_triangle(ctx, win[0], win[i], win[i + 1]);
}

// back_colors: the back face of a two-sided lit triangle.
void emit_clipped_triangle(Context& ctx, const Record* rec[3], bool back_colors) {
  Pipeline& pl = *ctx.pipeline;
  ClipVertex in[3], out[kClipMaxVertices];
  for (int i = 0; i < 3; ++i)
    to_clip_vertex(*rec[i], back_colors ? rec[i]->back_color : rec[i]->win.color, &in[i]);
  const uint32_t planes = (rec[0]->clipmask | rec[1]->clipmask | rec[2]->clipmask) & kClipPlaneMask;
  const uint32_t n = clip_polygon(in, 3, planes, user_planes(ctx), kAttrCount, out);
  ++pl.stats.triangles_clipped;
  if (n < 3) return;
  // Flat shading takes the provoking (last) vertex's colour; the polygon's
  // new vertices would otherwise carry interpolated ones.
  const bool flat = ctx.polygon.shade_model == GL_FLAT;
  const float* provoking = in[2].attr + kAttrColor;
  ddi::Vertex win[kClipMaxVertices];
  for (uint32_t i = 0; i < n; ++i) {
    from_clip_vertex(ctx, out[i], &win[i]);
    if (flat) std::memcpy(win[i].color, provoking, sizeof win[i].color);
  }
  emit_polygon(ctx, win, n);
}

void emit_triangles(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  const bool two_side = ctx.lighting.enabled && ctx.lighting.model.two_side;
  for (uint32_t t = 0; t < pl.prim_count; ++t) {
    const Record* rec[3] = {&pl.record[pl.prim[t][0]], &pl.record[pl.prim[t][1]], &pl.record[pl.prim[t][2]]};
    const uint32_t m0 = rec[0]->clipmask, m1 = rec[1]->clipmask, m2 = rec[2]->clipmask;
    if (((m0 | m1 | m2) & kClipNonFinite) || (m0 & m1 & m2)) {
      ++pl.stats.triangles_rejected;
      continue;
    }
    const bool need_facing = two_side || ctx.polygon.cull;
    const bool back = need_facing && is_back_facing(ctx, *rec[0], *rec[1], *rec[2]);
    // Culling here rather than only in the device's cull stage: a culled
    // triangle then costs neither packing, bus bytes nor device setup cycles
    // (half of a closed mesh). The device keeps its own stage for direct users.
    if (ctx.polygon.cull && (ctx.polygon.cull_face == GL_FRONT_AND_BACK ||
                             (ctx.polygon.cull_face == GL_BACK) == back)) {
      ++pl.stats.triangles_culled;
      continue;
    }
    if ((m0 | m1 | m2) != 0) {
      emit_clipped_triangle(ctx, rec, two_side && back);
      continue;
    }
    ddi::Vertex win[3] = {rec[0]->win, rec[1]->win, rec[2]->win};
    // Back colours exist only under two-sided lighting; culling alone also
    // asks for the facing.
    if (two_side && back)
      for (int i = 0; i < 3; ++i) std::memcpy(win[i].color, rec[i]->back_color, sizeof win[i].color);
    if (ctx.polygon.offset_fill) {
      emit_polygon(ctx, win, 3);
    } else {
      emit_triangle(ctx, win[0], win[1], win[2]);
    }
  }
}

// Points are clipped by their centre (GL ES 1.1 section 2.11: a point whose
// vertex lies outside a plane is discarded), against the frustum and the
// user planes; what survives is built whole and the scissor (or the target's
// edge) trims it, as in llvmpipe.
void emit_points(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  for (uint32_t p = 0; p < pl.prim_count; ++p) {
    const Record& r = pl.record[pl.prim[p][0]];
    if (r.clipmask != 0) {
      ++pl.stats.triangles_rejected;
      continue;
    }
    ++pl.stats.points;
    emit_point(ctx, r.win, r.point_size);
  }
}

// A segment with an end outside a plane is cut there, its attributes
// interpolated in clip space (as for triangles); flat shading gives both
// ends the provoking (second) vertex's colour.
void emit_lines(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  const bool flat = ctx.polygon.shade_model == GL_FLAT;
  for (uint32_t l = 0; l < pl.prim_count; ++l) {
    const Record& a = pl.record[pl.prim[l][0]];
    const Record& b = pl.record[pl.prim[l][1]];
    if (((a.clipmask | b.clipmask) & kClipNonFinite) || (a.clipmask & b.clipmask)) {
      ++pl.stats.triangles_rejected;
      continue;
    }
    // A record's window position exists only when it is inside (tnl.cpp
    // projects only those); clip_segment cuts exactly the ends that are not.
    ddi::Vertex wa = a.win, wb = b.win;
    if ((a.clipmask | b.clipmask) != 0) {
      SegmentCut cut;
      const uint32_t planes = (a.clipmask | b.clipmask) & kClipPlaneMask;
      if (!clip_segment(a.clip, b.clip, planes, user_planes(ctx), &cut)) {
        ++pl.stats.triangles_rejected;
        continue;
      }
      const Record* end[2] = {&a, &b};
      ddi::Vertex* win[2] = {&wa, &wb};
      for (int e = 0; e < 2; ++e) {
        if (cut.plane[e] == kClipAllPlanes) continue;
        ClipVertex from, to, v;
        to_clip_vertex(*end[e], end[e]->win.color, &from);
        to_clip_vertex(*end[1 - e], end[1 - e]->win.color, &to);
        segment_end(from.clip, to.clip, cut, e, v.clip);
        const auto t = static_cast<float>(cut.t[e]);
        for (uint32_t c = 0; c < kAttrCount; ++c) v.attr[c] = from.attr[c] + t * (to.attr[c] - from.attr[c]);
        from_clip_vertex(ctx, v, win[e]);
      }
    }
    if (flat) {
      std::memcpy(wa.color, b.win.color, sizeof wa.color);
      std::memcpy(wb.color, b.win.color, sizeof wb.color);
    }
    ++pl.stats.lines;
    emit_line(ctx, wa, wb);
  }
}

void finish_chunk(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  run_stages(ctx);
  switch (pl.prim_vertices) {
    case 1: emit_points(ctx); break;
    case 2: emit_lines(ctx); break;
    default: emit_triangles(ctx); break;
  }
  pl.prim_count = 0;
  pl.overflow_used = 0;
  if (++pl.chunk_id == 0) {  // wrapped: no stale stamp may look current
    for (Pipeline::SlotTag& t : pl.tag) t.chunk = 0;
    pl.chunk_id = 1;
  }
}

// Cache slot holding vertex v for the current chunk, queuing it for T&L when
// it is not there yet; kCacheSlots + kOverflowSlots when the chunk is full.
inline uint32_t lookup(Pipeline& pl, uint32_t v) {
  Pipeline::SlotTag& tag = pl.tag[v & (kCacheSlots - 1)];
  const bool this_draw = tag.draw == pl.draw_id;
  if (this_draw && tag.vertex == v) {
    tag.chunk = pl.chunk_id;
    return static_cast<uint32_t>(&tag - pl.tag);
  }
  uint32_t s = static_cast<uint32_t>(&tag - pl.tag);
  if (this_draw && tag.chunk == pl.chunk_id) {
    if (pl.overflow_used == kOverflowSlots) return kCacheSlots + kOverflowSlots;
    s = kCacheSlots + pl.overflow_used++;
  } else {
    tag = {v, pl.draw_id, pl.chunk_id};
  }
  Batch& b = pl.batch;
  b.index[b.count] = v;
  b.slot[b.count] = s;
  ++b.count;
  return s;
}

// Adds a primitive of the draw's kind (pl.prim_vertices of v[] are used).
void add_primitive(Context& ctx, uint32_t a, uint32_t b, uint32_t c) {
  Pipeline& pl = *ctx.pipeline;
  const uint32_t v[3] = {a, b, c};
  uint32_t slot[3] = {0, 0, 0};
  for (uint32_t i = 0; i < pl.prim_vertices; ++i) {
    slot[i] = lookup(pl, v[i]);
    if (slot[i] == kCacheSlots + kOverflowSlots) {
      // The chunk is full of vertices it needs; finish it and start over. A
      // fresh chunk always has room for three.
      finish_chunk(ctx);
      add_primitive(ctx, a, b, c);
      return;
    }
  }
  pl.stats.vertex_references += pl.prim_vertices;
  std::memcpy(pl.prim[pl.prim_count++], slot, sizeof slot);
  if (pl.prim_count == kChunkPrimitives) finish_chunk(ctx);
}

// Vertices per primitive of a mode, 0 for an invalid mode.
uint32_t primitive_vertices(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES:
    case GL_LINE_STRIP:
    case GL_LINE_LOOP: return 2;
    case GL_TRIANGLES:
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: return 3;
    default: return 0;
  }
}

bool begin_draw(Context& ctx, GLenum mode, GLsizei count) {
  const uint32_t verts = primitive_vertices(mode);
  if (verts == 0) {
    set_error(ctx, GL_INVALID_ENUM);
    return false;
  }
  if (count < 0) {
    set_error(ctx, GL_INVALID_VALUE);
    return false;
  }
  if (!framebuffer_ready(ctx)) {
    set_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION_OES);
    return false;
  }
  if (static_cast<uint32_t>(count) < verts || !has_draw_target(ctx) || !ctx.array.vertex.enabled) return false;
  validate(ctx);
  if (!ctx.derived.array.vertex.pointer) return false;
  Pipeline& pl = *ctx.pipeline;
  pl.prim_vertices = verts;
  if (++pl.draw_id == 0) {
    for (Pipeline::SlotTag& t : pl.tag) t.draw = 0;
    pl.draw_id = 1;
  }
  ctx.draws_since_finish = true;
  return true;
}

template <typename IndexAt>
void assemble(Context& ctx, GLenum mode, uint32_t count, IndexAt at) {
  switch (mode) {
    case GL_POINTS:
      for (uint32_t i = 0; i < count; ++i) add_primitive(ctx, at(i), 0, 0);
      break;
    case GL_LINES:
      for (uint32_t i = 0; i + 1 < count; i += 2) add_primitive(ctx, at(i), at(i + 1), 0);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (uint32_t i = 0; i + 1 < count; ++i) add_primitive(ctx, at(i), at(i + 1), 0);
      if (mode == GL_LINE_LOOP) add_primitive(ctx, at(count - 1), at(0), 0);
      break;
    case GL_TRIANGLES:
      for (uint32_t i = 0; i + 2 < count; i += 3) add_primitive(ctx, at(i), at(i + 1), at(i + 2));
      break;
    case GL_TRIANGLE_STRIP:
      // Odd triangles swap their first two vertices to keep the winding; the
      // last vertex stays last, as flat shading's provoking vertex.
      for (uint32_t i = 0; i + 2 < count; ++i) {
        if (i & 1)
          add_primitive(ctx, at(i + 1), at(i), at(i + 2));
        else
          add_primitive(ctx, at(i), at(i + 1), at(i + 2));
      }
      break;
    case GL_TRIANGLE_FAN:
      for (uint32_t i = 1; i + 1 < count; ++i) add_primitive(ctx, at(0), at(i), at(i + 1));
      break;
    default: break;
  }
  finish_chunk(ctx);
}

template <typename Index>
void draw_indexed(Context& ctx, GLenum mode, uint32_t count, const Index* idx) {
  // Buffer-backed arrays are read only at indices their storage holds; a
  // draw that would read past one is not drawn (GL leaves the result
  // undefined; reading outside the pool is never an option).
  if (ctx.derived.array_limit != UINT32_MAX) {
    for (uint32_t i = 0; i < count; ++i)
      if (idx[i] >= ctx.derived.array_limit) return;
  }
  assemble(ctx, mode, count, [idx](uint32_t i) { return static_cast<uint32_t>(idx[i]); });
}

}  // namespace

void lerp_attributes(const ddi::Vertex& a, const ddi::Vertex& b, float t, ddi::Vertex* out) {
  auto lerp = [t](float x, float y) { return x + t * (y - x); };
  out->z = std::fmin(std::fmax(lerp(a.z, b.z), 0.0f), 1.0f);
  for (int c = 0; c < 4; ++c) out->color[c] = std::fmin(std::fmax(lerp(a.color[c], b.color[c]), 0.0f), 1.0f);
  out->fog = std::fmin(std::fmax(lerp(a.fog, b.fog), 0.0f), 1.0f);
  const float q = lerp(a.inv_w, b.inv_w);
  // Extrapolating 1/w past an end can only reach 0 for a line whose ends'
  // w differ enormously; the end's own value is then the better guess.
  out->inv_w = q > 0.0f ? q : (t < 0.5f ? a.inv_w : b.inv_w);
  const float* ta = &a.tex[0][0];
  const float* tb = &b.tex[0][0];
  float* to = &out->tex[0][0];
  for (uint32_t c = 0; c < kTexFloats; ++c) to[c] = lerp(ta[c] * a.inv_w, tb[c] * b.inv_w) / out->inv_w;
}

void flush_vertices(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  if (pl.out_count == 0) return;
  if (ctx.device) note_device_status(ctx, ctx.device->draw_triangles(pl.out, pl.out_count));
  pl.out_count = 0;
}

}  // namespace gles

using gles::Context;

extern "C" {

GL_API void GL_APIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* ctx = gles::current_context();
  if (!ctx) return;
  if (first < 0) {
    gles::set_error(*ctx, GL_INVALID_VALUE);
    return;
  }
  if (!gles::begin_draw(*ctx, mode, count)) return;
  const auto base = static_cast<uint32_t>(first);
  const auto n = static_cast<uint32_t>(count);
  const uint32_t limit = ctx->derived.array_limit;
  if (limit != UINT32_MAX && (base >= limit || n > limit - base)) return;  // see draw_indexed
  gles::assemble(*ctx, mode, n, [base](uint32_t i) { return base + i; });
}

GL_API void GL_APIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  Context* ctx = gles::current_context();
  if (!ctx) return;
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
    gles::set_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  if (!gles::begin_draw(*ctx, mode, count)) return;
  const auto n = static_cast<uint32_t>(count);
  const auto bytes = static_cast<uint64_t>(n) * (type == GL_UNSIGNED_BYTE ? 1u : type == GL_UNSIGNED_SHORT ? 2u : 4u);
  const void* idx = gles::element_pointer(*ctx, indices, bytes);
  if (!idx) return;
  if (type == GL_UNSIGNED_BYTE)
    gles::draw_indexed(*ctx, mode, n, static_cast<const GLubyte*>(idx));
  else if (type == GL_UNSIGNED_SHORT)
    gles::draw_indexed(*ctx, mode, n, static_cast<const GLushort*>(idx));
  else
    gles::draw_indexed(*ctx, mode, n, static_cast<const GLuint*>(idx));
}

}  // extern "C"
