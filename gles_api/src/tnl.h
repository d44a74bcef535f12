// Transform and lighting on the CPU, float, as an ordered table of stages
// (Mesa tnl/t_pipeline.c in shape): position, lighting or colour, fog, one
// texture-coordinate stage per active unit, projection. validate() asks each
// stage whether the state uses it and which template specialisation fits
// (two-sided lighting, colour material, identity texture matrix, ...), once
// per state change; a draw then runs the chosen functions over batches of
// vertices, so no stage that the state leaves off costs anything and there is
// no per-vertex indirect call.
//
// Results go into a vertex cache of post-T&L records indexed by vertex number
// (draw.cpp decides which vertices a chunk of triangles needs): glDrawElements
// transforms each referenced vertex once however many triangles share it.
#pragma once

#include <cstdint>

#include "context.h"
#include "ddi/device.h"

namespace gles {

inline constexpr uint32_t kCacheSlots = 4096;  // power of two: slot = index & (kCacheSlots - 1)
inline constexpr uint32_t kOverflowSlots = 64;  // untagged slots for indices whose slot is taken
inline constexpr uint32_t kChunkPrimitives = 1024;
inline constexpr uint32_t kBatchMax = 3 * kChunkPrimitives;
inline constexpr uint32_t kOutVertices = 3 * 256;

// A post-T&L vertex. win is complete only when clipmask == 0; clipped
// triangles are rebuilt from clip and the attributes in win.
struct Record {
  ddi::Vertex win;
  float clip[4];
  float back_color[4];  // two-sided lighting only
  float point_size;     // derived size (attenuated, clamped) when the point-size stage runs
  uint32_t clipmask;
};

// Vertices of one chunk that still need T&L, and the per-vertex values that
// pass between stages without being part of a record.
struct Batch {
  uint32_t count = 0;
  uint32_t index[kBatchMax];
  uint32_t slot[kBatchMax];
  float eye[kBatchMax][4];
  float normal[kBatchMax][3];  // eye-space normals when the palette stage made them
};

struct TnlStats {
  uint64_t vertices_transformed = 0;
  uint64_t vertex_references = 0;
  uint64_t triangles_clipped = 0;
  uint64_t triangles_rejected = 0;  // outside the frustum or non-finite
  uint64_t triangles_culled = 0;    // facing the culled side (never sent to the device)
  uint64_t points = 0, lines = 0;   // drawn (after clipping), before expansion to triangles
};

struct Pipeline {
  Record record[kCacheSlots + kOverflowSlots];
  // Which vertex a slot holds and when it was made and last used; one
  // struct so a lookup touches one cache line.
  struct SlotTag {
    uint32_t vertex, draw, chunk;
  };
  SlotTag tag[kCacheSlots];
  uint32_t draw_id = 0, chunk_id = 0;
  uint32_t overflow_used = 0;
  Batch batch;
  // Primitives of the chunk as record slots: prim_vertices (1 points, 2
  // lines, 3 triangles) of each row are used; one mode per draw.
  uint32_t prim[kChunkPrimitives][3];
  uint32_t prim_count = 0;
  uint32_t prim_vertices = 3;
  StageFn point_size_stage = nullptr;  // chosen by build_stages, run for point draws
  ddi::Vertex out[kOutVertices];
  uint32_t out_count = 0;
  TnlStats stats;
};

// Picks the stage functions for the current state (validate() calls it when
// a group in kNewPipelineMask is dirty).
void build_stages(Context& ctx);
// Runs the chosen stages over ctx.pipeline->batch (and the point-size stage
// when the draw is of points).
void run_stages(Context& ctx);

// Perspective divide and viewport transform of a clip-space position.
void clip_to_window(const Context& ctx, const float clip[4], ddi::Vertex* v);

// Reads element `index` of a client array as four floats; missing components
// keep the values already in out (GL's defaults: 0, 0, 0, 1).
void fetch_attribute(const ClientArray& a, uint32_t index, bool normalized, float out[4]);

}  // namespace gles
