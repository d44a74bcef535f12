// glDrawArrays / glDrawElements: primitive assembly to independent triangles,
// the vertex cache that decides which vertices a chunk of triangles still
// needs, and the emission of finished triangles (clipped when their clip
// codes say so) into the output batch the driver takes.
//
// A chunk is up to kChunkTriangles triangles whose vertices all sit in the
// cache at once. A vertex is looked up at slot index & (kCacheSlots - 1);
// a hit is a record made earlier in the same draw. When the slot is held by
// another vertex this chunk still needs, the vertex goes to an untagged
// overflow slot; when those run out the chunk is finished first. Every
// referenced vertex is therefore transformed once per chunk at most, and
// once per draw for meshes whose index order has locality.
#include <GLES/gl.h>

#include <cstring>

#include "context.h"
#include "gles_api/clip.h"
#include "tnl.h"

namespace gles {

namespace {

void emit_vertex(Pipeline& pl, Context& ctx, const ddi::Vertex& v) {
  pl.out[pl.out_count++] = v;
  if (pl.out_count == kOutVertices) flush_vertices(ctx);
}

// Clip-space orientation: the sign of det[x y w] of the three vertices is
// the sign of their window-space area for any w, so facing is known before
// clipping or division (the viewport's y scale is positive, so it keeps the
// sign).
bool is_back_facing(const Context& ctx, const Record& a, const Record& b, const Record& c) {
  const float det = a.clip[0] * (b.clip[1] * c.clip[3] - c.clip[1] * b.clip[3]) -
                    b.clip[0] * (a.clip[1] * c.clip[3] - c.clip[1] * a.clip[3]) +
                    c.clip[0] * (a.clip[1] * b.clip[3] - b.clip[1] * a.clip[3]);
  const bool ccw = det > 0.0f;
  return ctx.polygon.front_face == GL_CCW ? !ccw : ccw;
}

enum ClipAttr : uint32_t { kAttrColor = 0, kAttrFog = 4, kAttrTex = 5, kAttrCount = 9 };

void to_clip_vertex(const Record& r, const float* color, ClipVertex* v) {
  std::memcpy(v->clip, r.clip, sizeof v->clip);
  std::memcpy(v->attr + kAttrColor, color, 4 * sizeof(float));
  v->attr[kAttrFog] = r.win.fog;
  std::memcpy(v->attr + kAttrTex, r.win.tex, 4 * sizeof(float));
}

void emit_clipped(Context& ctx, const Record* rec[3], bool back) {
  Pipeline& pl = *ctx.pipeline;
  ClipVertex in[3], out[kClipMaxVertices];
  for (int i = 0; i < 3; ++i) to_clip_vertex(*rec[i], back ? rec[i]->back_color : rec[i]->win.color, &in[i]);
  const uint32_t planes = (rec[0]->clipmask | rec[1]->clipmask | rec[2]->clipmask) & kClipPlaneMask;
  const uint32_t n = clip_polygon(in, 3, planes, kAttrCount, out);
  ++pl.stats.triangles_clipped;
  if (n < 3) return;
  // Flat shading takes the provoking (last) vertex's colour; the polygon's
  // new vertices would otherwise carry interpolated ones.
  const bool flat = ctx.polygon.shade_model == GL_FLAT;
  const float* provoking = in[2].attr + kAttrColor;
  ddi::Vertex win[kClipMaxVertices];
  const float* s = ctx.derived.vp_scale;
  const float* o = ctx.derived.vp_offset;
  for (uint32_t i = 0; i < n; ++i) {
    const ClipVertex& c = out[i];
    ddi::Vertex& v = win[i];
    const float inv_w = 1.0f / c.clip[3];
    v.x = c.clip[0] * inv_w * s[0] + o[0];
    v.y = c.clip[1] * inv_w * s[1] + o[1];
    v.z = c.clip[2] * inv_w * s[2] + o[2];
    v.inv_w = inv_w;
    std::memcpy(v.color, flat ? provoking : c.attr + kAttrColor, sizeof v.color);
    v.fog = c.attr[kAttrFog];
    std::memcpy(v.tex, c.attr + kAttrTex, sizeof v.tex);
  }
  for (uint32_t i = 1; i + 1 < n; ++i) {
    emit_vertex(pl, ctx, win[0]);
    emit_vertex(pl, ctx, win[i]);
    emit_vertex(pl, ctx, win[i + 1]);
  }
}

void emit_triangles(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  const bool two_side = ctx.lighting.enabled && ctx.lighting.model.two_side;
  for (uint32_t t = 0; t < pl.tri_count; ++t) {
    const Record* rec[3] = {&pl.record[pl.tri[t][0]], &pl.record[pl.tri[t][1]], &pl.record[pl.tri[t][2]]};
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
      emit_clipped(ctx, rec, back);
      continue;
    }
    for (const Record* r : rec) {
      if (!back) {
        emit_vertex(pl, ctx, r->win);
      } else {
        ddi::Vertex v = r->win;
        std::memcpy(v.color, r->back_color, sizeof v.color);
        emit_vertex(pl, ctx, v);
      }
    }
  }
  pl.tri_count = 0;
}

void finish_chunk(Context& ctx) {
  Pipeline& pl = *ctx.pipeline;
  run_stages(ctx);
  emit_triangles(ctx);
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

void add_triangle(Context& ctx, uint32_t a, uint32_t b, uint32_t c) {
  Pipeline& pl = *ctx.pipeline;
  const uint32_t v[3] = {a, b, c};
  uint32_t slot[3];
  for (int i = 0; i < 3; ++i) {
    slot[i] = lookup(pl, v[i]);
    if (slot[i] == kCacheSlots + kOverflowSlots) {
      // The chunk is full of vertices it needs; finish it and start over. A
      // fresh chunk always has room for three.
      finish_chunk(ctx);
      add_triangle(ctx, a, b, c);
      return;
    }
  }
  pl.stats.vertex_references += 3;
  std::memcpy(pl.tri[pl.tri_count++], slot, sizeof slot);
  if (pl.tri_count == kChunkTriangles) finish_chunk(ctx);
}

bool begin_draw(Context& ctx, GLenum mode, GLsizei count) {
  switch (mode) {
    case GL_TRIANGLES:
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: break;
    case GL_POINTS:
    case GL_LINES:
    case GL_LINE_STRIP:
    case GL_LINE_LOOP: return false;  // valid, not rasterised yet by this path
    default: set_error(ctx, GL_INVALID_ENUM); return false;
  }
  if (count < 0) {
    set_error(ctx, GL_INVALID_VALUE);
    return false;
  }
  if (count < 3 || !ctx.surface_bound || !ctx.array.vertex.enabled || !ctx.array.vertex.pointer) return false;
  validate(ctx);
  Pipeline& pl = *ctx.pipeline;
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
    case GL_TRIANGLES:
      for (uint32_t i = 0; i + 2 < count; i += 3) add_triangle(ctx, at(i), at(i + 1), at(i + 2));
      break;
    case GL_TRIANGLE_STRIP:
      // Odd triangles swap their first two vertices to keep the winding; the
      // last vertex stays last, as flat shading's provoking vertex.
      for (uint32_t i = 0; i + 2 < count; ++i) {
        if (i & 1)
          add_triangle(ctx, at(i + 1), at(i), at(i + 2));
        else
          add_triangle(ctx, at(i), at(i + 1), at(i + 2));
      }
      break;
    case GL_TRIANGLE_FAN:
      for (uint32_t i = 1; i + 1 < count; ++i) add_triangle(ctx, at(0), at(i), at(i + 1));
      break;
    default: break;
  }
  finish_chunk(ctx);
}

}  // namespace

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
  gles::assemble(*ctx, mode, static_cast<uint32_t>(count), [base](uint32_t i) { return base + i; });
}

GL_API void GL_APIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  Context* ctx = gles::current_context();
  if (!ctx) return;
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT) {
    gles::set_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  if (!gles::begin_draw(*ctx, mode, count) || !indices) return;
  const auto n = static_cast<uint32_t>(count);
  if (type == GL_UNSIGNED_BYTE) {
    const auto* idx = static_cast<const GLubyte*>(indices);
    gles::assemble(*ctx, mode, n, [idx](uint32_t i) { return static_cast<uint32_t>(idx[i]); });
  } else {
    const auto* idx = static_cast<const GLushort*>(indices);
    gles::assemble(*ctx, mode, n, [idx](uint32_t i) { return static_cast<uint32_t>(idx[i]); });
  }
}

}  // extern "C"
