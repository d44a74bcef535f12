// The T&L stages and their selection; see tnl.h for the strategy.
#include "tnl.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gles_api/clip.h"
#include "texgen.h"

namespace gles {

namespace {

inline float read_component(const uint8_t* p, GLenum type, bool normalized) {
  switch (type) {
    case GL_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case GL_FIXED: {
      int32_t x;
      std::memcpy(&x, p, 4);
      return static_cast<float>(x) * (1.0f / 65536.0f);
    }
    case GL_SHORT: {
      int16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? (2.0f * s + 1.0f) / 65535.0f : static_cast<float>(s);
    }
    case GL_BYTE: {
      const auto b = static_cast<int8_t>(*p);
      return normalized ? (2.0f * b + 1.0f) / 255.0f : static_cast<float>(b);
    }
    case GL_UNSIGNED_BYTE: return normalized ? *p / 255.0f : static_cast<float>(*p);
    default: return 0.0f;
  }
}

inline uint32_t type_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: return 2;
    default: return 4;
  }
}

}  // namespace

void fetch_attribute(const ClientArray& a, uint32_t index, bool normalized, float out[4]) {
  const uint32_t tb = type_bytes(a.type);
  const uint32_t stride = a.stride ? static_cast<uint32_t>(a.stride) : tb * static_cast<uint32_t>(a.size);
  const auto* p = static_cast<const uint8_t*>(a.pointer) + static_cast<size_t>(index) * stride;
  if (a.type == GL_FLOAT) {  // the common case, without the per-component switch
    std::memcpy(out, p, 4u * static_cast<uint32_t>(a.size));
    return;
  }
  for (GLint c = 0; c < a.size; ++c) out[c] = read_component(p + c * tb, a.type, normalized);
}

namespace {

template <bool kEye, bool kUserClip>
void stage_position(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const Mat4& mvp = ctx.derived.mvp;
  const Mat4& mv = ctx.transform.modelview.top();
  const ClientArray& va = ctx.derived.array.vertex;
  UserClipPlanes user;
  if constexpr (kUserClip) user = {ctx.derived.clip_plane, ctx.derived.clip_plane_count};
  for (uint32_t i = 0; i < b.count; ++i) {
    float obj[4] = {0, 0, 0, 1};
    fetch_attribute(va, b.index[i], false, obj);
    Record& r = pl.record[b.slot[i]];
    transform4(mvp, obj, r.clip);
    r.clipmask = clip_code(r.clip, user);
    if constexpr (kEye) transform4(mv, obj, b.eye[i]);
  }
}

inline void eye_point(const float e[4], float out[3]) {
  const float inv = e[3] != 0.0f && e[3] != 1.0f ? 1.0f / e[3] : 1.0f;
  for (int c = 0; c < 3; ++c) out[c] = e[c] * inv;
}

// A vertex with a non-finite attribute (colour, normal, texture coordinate)
// is dropped with its primitives, as one with a non-finite position is: a
// clamp would turn the NaN into a colour nobody asked for.
template <int N>
inline bool finite(const float* v) {
  for (int c = 0; c < N; ++c)
    if (!std::isfinite(v[c])) return false;
  return true;
}

inline void times_normal_matrix(const NormalMatrix& nm, const float n[3], float out[3]) {
  for (int r = 0; r < 3; ++r) out[r] = nm.n[r][0] * n[0] + nm.n[r][1] * n[1] + nm.n[r][2] * n[2];
}

// OES_matrix_palette in place of the position stage: eye = sum over the
// vertex units of weight * palette[index] * vertex, clip = projection * eye;
// with lighting, the eye normal is the same blend of each matrix's inverse
// transpose times the normal, left in b.normal for the lighting stage. The
// units are the weight array's size (the index array gives as many
// indices); a vertex naming a matrix beyond the palette has no defined
// position and is dropped like a non-finite one.
template <bool kNormals, bool kUserClip>
void stage_palette(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const Mat4& proj = ctx.transform.projection.top();
  const ArrayState& arr = ctx.derived.array;
  const uint32_t units = arr.weight.enabled && arr.matrix_index.enabled
                             ? static_cast<uint32_t>(std::min(arr.weight.size, arr.matrix_index.size))
                             : 0;
  UserClipPlanes user;
  if constexpr (kUserClip) user = {ctx.derived.clip_plane, ctx.derived.clip_plane_count};
  for (uint32_t i = 0; i < b.count; ++i) {
    float obj[4] = {0, 0, 0, 1}, weight[4] = {0, 0, 0, 0}, index[4] = {0, 0, 0, 0};
    fetch_attribute(arr.vertex, b.index[i], false, obj);
    if (units) {
      fetch_attribute(arr.weight, b.index[i], false, weight);
      fetch_attribute(arr.matrix_index, b.index[i], false, index);
    }
    float n_obj[4] = {ctx.current.normal[0], ctx.current.normal[1], ctx.current.normal[2], 0};
    if constexpr (kNormals)
      if (arr.normal.enabled) fetch_attribute(arr.normal, b.index[i], true, n_obj);
    float* eye = b.eye[i];
    eye[0] = eye[1] = eye[2] = eye[3] = 0.0f;
    float* n = b.normal[i];
    n[0] = n[1] = n[2] = 0.0f;
    bool valid = true;
    for (uint32_t u = 0; u < units; ++u) {
      const auto m = static_cast<uint32_t>(index[u]);
      if (m >= kMaxPaletteMatrices) {
        valid = false;
        break;
      }
      float e[4], nn[3];
      transform4(ctx.palette.matrix[m].top(), obj, e);
      for (int c = 0; c < 4; ++c) eye[c] += weight[u] * e[c];
      if constexpr (kNormals) {
        times_normal_matrix(ctx.derived.palette_normal[m], n_obj, nn);
        for (int c = 0; c < 3; ++c) n[c] += weight[u] * nn[c];
      }
    }
    Record& r = pl.record[b.slot[i]];
    transform4(proj, eye, r.clip);
    r.clipmask = valid ? clip_code(r.clip, user) : kClipNonFinite;
  }
}

template <bool kTwoSide, bool kColorMaterial, bool kNormalize, bool kPalette>
void stage_lighting(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const NormalMatrix& nm = ctx.derived.normal;
  const LightingSetup& setup = ctx.derived.lighting;
  const ClientArray& na = ctx.derived.array.normal;
  const ClientArray& ca = ctx.derived.array.color;
  const bool normal_array = na.enabled, color_array = ca.enabled;
  float n_eye_const[3];
  const float* cur = ctx.current.normal;
  times_normal_matrix(nm, cur, n_eye_const);
  for (uint32_t i = 0; i < b.count; ++i) {
    Record& rec = pl.record[b.slot[i]];
    float n[3];
    if constexpr (kPalette) {
      std::memcpy(n, b.normal[i], sizeof n);  // skinned by stage_palette
    } else if (normal_array) {
      float obj[4] = {0, 0, 1, 0};
      fetch_attribute(na, b.index[i], true, obj);
      times_normal_matrix(nm, obj, n);
    } else {
      n[0] = n_eye_const[0];
      n[1] = n_eye_const[1];
      n[2] = n_eye_const[2];
    }
    if constexpr (kNormalize) {
      const float l2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      // A zero (or overflowing) normal stays as it is, never NaN.
      if (l2 > 0.0f && std::isfinite(l2)) {
        const float inv = 1.0f / std::sqrt(l2);
        n[0] *= inv;
        n[1] *= inv;
        n[2] *= inv;
      }
    }
    float cm[4] = {0, 0, 0, 1};
    if constexpr (kColorMaterial) {
      if (color_array)
        fetch_attribute(ca, b.index[i], true, cm);
      else
        std::memcpy(cm, ctx.current.color, sizeof cm);
    }
    if (!finite<3>(n) || !finite<4>(cm)) rec.clipmask |= kClipNonFinite;
    float eye[3];
    eye_point(b.eye[i], eye);
    shade(setup, eye, n, cm, rec.win.color);
    if constexpr (kTwoSide) {
      const float back_n[3] = {-n[0], -n[1], -n[2]};
      shade(setup, eye, back_n, cm, rec.back_color);
    }
  }
}

template <bool kArray>
void stage_color(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  float cur[4];
  for (int c = 0; c < 4; ++c) cur[c] = clamp_unit(ctx.current.color[c]);
  const uint32_t cur_mask = finite<4>(ctx.current.color) ? 0 : kClipNonFinite;
  for (uint32_t i = 0; i < b.count; ++i) {
    Record& r = pl.record[b.slot[i]];
    float* out = r.win.color;
    if constexpr (kArray) {
      float c4[4] = {0, 0, 0, 1};
      fetch_attribute(ctx.derived.array.color, b.index[i], true, c4);
      if (!finite<4>(c4)) r.clipmask |= kClipNonFinite;
      for (int c = 0; c < 4; ++c) out[c] = clamp_unit(c4[c]);
    } else {
      std::memcpy(out, cur, sizeof cur);
      r.clipmask |= cur_mask;
    }
  }
}

// Fog factor from the eye-space distance, approximated by |z_eye| as the
// spec allows (and as fixed-function hardware did).
template <GLenum kMode>
void stage_fog(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const FogState& fog = ctx.fog;
  for (uint32_t i = 0; i < b.count; ++i) {
    float eye[3];
    eye_point(b.eye[i], eye);
    const float c = std::fabs(eye[2]);
    float f;
    if constexpr (kMode == GL_LINEAR)
      f = (ctx.derived.fog_end - c) * ctx.derived.fog_scale;
    else if constexpr (kMode == GL_EXP)
      f = std::exp(-fog.density * c);
    else {
      const float dc = fog.density * c;
      f = std::exp(-dc * dc);
    }
    pl.record[b.slot[i]].win.fog = clamp_unit(f);
  }
}

template <uint32_t kUnit, bool kIdentity>
void stage_texcoord(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const ClientArray& ta = ctx.derived.array.texcoord[kUnit];
  const Mat4& tm = ctx.transform.texture[kUnit].top();
  for (uint32_t i = 0; i < b.count; ++i) {
    float t[4];
    std::memcpy(t, ctx.current.texcoord[kUnit], sizeof t);
    if (ta.enabled) {
      t[2] = 0;
      t[3] = 1;
      fetch_attribute(ta, b.index[i], false, t);
    }
    if constexpr (!kIdentity) {
      float o[4];
      transform4(tm, t, o);
      std::memcpy(t, o, sizeof t);
    }
    // (s, t, r, q) as the matrix leaves them: the device divides by q per
    // pixel (projective texturing), so nothing is divided here.
    Record& r = pl.record[b.slot[i]];
    std::memcpy(r.win.tex[kUnit], t, sizeof t);
    if (!finite<4>(t)) r.clipmask |= kClipNonFinite;
  }
}

// The derived point size (GL ES 1.1 section 3.3): the size or the size
// array's value, times sqrt(1 / (a + b d + c d^2)) with d the eye distance
// taken as |z_eye| (as Mesa's fixed-function program does; the spec allows
// an approximation), clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX]. The
// implementation range is applied when the point is built (points.cpp).
template <bool kArray, bool kAttenuate>
void stage_point_size(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  const PointState& ps = ctx.point;
  const float* att = ps.attenuation;
  for (uint32_t i = 0; i < b.count; ++i) {
    float size[4] = {ps.size, 0, 0, 1};
    if constexpr (kArray) fetch_attribute(ctx.derived.array.point_size, b.index[i], false, size);
    float s = size[0];
    if constexpr (kAttenuate) {
      float eye[3];
      eye_point(b.eye[i], eye);
      const float d = std::fabs(eye[2]);
      const float q = att[0] + att[1] * d + att[2] * d * d;
      // q <= 0 has no square root; such a point keeps the largest size.
      s = q > 0.0f ? s / std::sqrt(q) : ps.max;
    }
    pl.record[b.slot[i]].point_size = std::fmin(std::fmax(s, ps.min), ps.max);
  }
}

void stage_project(Context& ctx, Batch& b) {
  Pipeline& pl = *ctx.pipeline;
  for (uint32_t i = 0; i < b.count; ++i) {
    Record& r = pl.record[b.slot[i]];
    if (r.clipmask != 0) continue;  // clipped later, from r.clip
    clip_to_window(ctx, r.clip, &r.win);
  }
}

template <int kTwoSide, int kColorMaterial, int kNormalize, int kPalette>
constexpr StageFn L = stage_lighting<kTwoSide != 0, kColorMaterial != 0, kNormalize != 0, kPalette != 0>;
// [two_side][color_material][normalize][palette]
constexpr StageFn kLightingFns[2][2][2][2] = {
    {{{L<0, 0, 0, 0>, L<0, 0, 0, 1>}, {L<0, 0, 1, 0>, L<0, 0, 1, 1>}},
     {{L<0, 1, 0, 0>, L<0, 1, 0, 1>}, {L<0, 1, 1, 0>, L<0, 1, 1, 1>}}},
    {{{L<1, 0, 0, 0>, L<1, 0, 0, 1>}, {L<1, 0, 1, 0>, L<1, 0, 1, 1>}},
     {{L<1, 1, 0, 0>, L<1, 1, 0, 1>}, {L<1, 1, 1, 0>, L<1, 1, 1, 1>}}},
};
constexpr StageFn kTexcoordFns[kTexUnits][2] = {
    {stage_texcoord<0, false>, stage_texcoord<0, true>},
    {stage_texcoord<1, false>, stage_texcoord<1, true>},
};

// The stage table, in pipeline order. select() returns the specialisation
// the state needs, or nullptr when the stage is off.
struct StageDesc {
  const char* name;
  StageFn (*select)(const Context&);
};

bool attenuates_points(const Context& ctx) {
  return ctx.point.attenuation[1] != 0.0f || ctx.point.attenuation[2] != 0.0f;
}

bool needs_eye(const Context& ctx) {
  return ctx.lighting.enabled || ctx.fog.enabled || attenuates_points(ctx) || texgen_on(ctx);
}

constexpr StageFn kPositionFns[2][2] = {
    {stage_position<false, false>, stage_position<false, true>},
    {stage_position<true, false>, stage_position<true, true>},
};
constexpr StageFn kPaletteFns[2][2] = {
    {stage_palette<false, false>, stage_palette<false, true>},
    {stage_palette<true, false>, stage_palette<true, true>},
};
constexpr StageFn kPointSizeFns[2][2] = {
    {stage_point_size<false, false>, stage_point_size<false, true>},
    {stage_point_size<true, false>, stage_point_size<true, true>},
};

constexpr StageDesc kStages[] = {
    {"position",
     [](const Context& c) -> StageFn {
       const bool user_clip = c.derived.clip_plane_count > 0;
       if (c.palette.enabled) return kPaletteFns[c.lighting.enabled][user_clip];
       return kPositionFns[needs_eye(c)][user_clip];
     }},
    {"lighting",
     [](const Context& c) -> StageFn {
       if (!c.lighting.enabled) return nullptr;
       const bool normalize = c.transform.normalize || c.derived.normal.degenerate;
       return kLightingFns[c.lighting.model.two_side][c.lighting.color_material][normalize][c.palette.enabled];
     }},
    {"color",
     [](const Context& c) -> StageFn {
       if (c.lighting.enabled) return nullptr;
       return c.array.color.enabled ? stage_color<true> : stage_color<false>;
     }},
    {"fog",
     [](const Context& c) -> StageFn {
       if (!c.fog.enabled) return nullptr;
       if (c.fog.mode == GL_LINEAR) return stage_fog<GL_LINEAR>;
       return c.fog.mode == GL_EXP ? stage_fog<GL_EXP> : stage_fog<GL_EXP2>;
     }},
    {"texcoord0",
     [](const Context& c) -> StageFn {
       if (!c.derived.tex_active[0]) return nullptr;
       if (const StageFn gen = texgen_stage(c, 0)) return gen;  // OES_texture_cube_map texgen (texgen.cpp)
       return kTexcoordFns[0][c.derived.tex_identity[0]];
     }},
    {"texcoord1",
     [](const Context& c) -> StageFn {
       if (!c.derived.tex_active[1]) return nullptr;
       if (const StageFn gen = texgen_stage(c, 1)) return gen;  // OES_texture_cube_map texgen (texgen.cpp)
       return kTexcoordFns[1][c.derived.tex_identity[1]];
     }},
    {"project", [](const Context&) -> StageFn { return stage_project; }},
};
static_assert(sizeof kStages / sizeof kStages[0] <= kMaxStages);

}  // namespace

void clip_to_window(const Context& ctx, const float clip[4], ddi::Vertex* v) {
  const float* s = ctx.derived.vp_scale;
  const float* o = ctx.derived.vp_offset;
  const float inv_w = 1.0f / clip[3];
  v->x = clip[0] * inv_w * s[0] + o[0];
  v->y = clip[1] * inv_w * s[1] + o[1];
  v->z = clip[2] * inv_w * s[2] + o[2];
  v->inv_w = inv_w;
}

void build_stages(Context& ctx) {
  // Points only: run by run_stages when the draw is of points.
  ctx.pipeline->point_size_stage =
      kPointSizeFns[ctx.derived.array.point_size.enabled][attenuates_points(ctx)];
  ctx.stage_count = 0;
  for (const StageDesc& s : kStages) {
    const StageFn fn = s.select(ctx);
    if (!fn) continue;
    ctx.stage_names[ctx.stage_count] = s.name;
    ctx.stages[ctx.stage_count++] = fn;
  }
}

void run_stages(Context& ctx) {
  Batch& b = ctx.pipeline->batch;
  if (b.count == 0) return;
  for (uint32_t i = 0; i < ctx.stage_count; ++i) ctx.stages[i](ctx, b);
  if (ctx.pipeline->prim_vertices == 1) ctx.pipeline->point_size_stage(ctx, b);
  ctx.pipeline->stats.vertices_transformed += b.count;
  b.count = 0;
}

}  // namespace gles
