// The enable caps (Mesa enable.c): one table of every cap glEnable,
// glDisable, glEnableClientState, glDisableClientState and glIsEnabled
// accept, the flag each addresses and the group a change marks. glGet*
// answers the same caps from this table (query.h), so adding a cap is adding
// a row. Caps that change no fragment (multisample with no sample buffers)
// mark no group.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include "context.h"
#include "query.h"
#include "setters.h"

namespace gles {

namespace {

using X = Context&;

template <uint32_t I>
bool* light_enabled(X c) {
  return &c.lighting.light_enabled[I];
}

template <uint32_t I>
bool* clip_plane_enabled(X c) {  // geom
  return &c.clip_plane.enabled[I];
}

constexpr CapRow kCaps[] = {
    // ---- state: lighting, transform, fragment operations, multisample
    {GL_LIGHTING, kNewLighting, false, [](X c) { return &c.lighting.enabled; }},
    {GL_LIGHT0, kNewLighting, false, light_enabled<0>},
    {GL_LIGHT1, kNewLighting, false, light_enabled<1>},
    {GL_LIGHT2, kNewLighting, false, light_enabled<2>},
    {GL_LIGHT3, kNewLighting, false, light_enabled<3>},
    {GL_LIGHT4, kNewLighting, false, light_enabled<4>},
    {GL_LIGHT5, kNewLighting, false, light_enabled<5>},
    {GL_LIGHT6, kNewLighting, false, light_enabled<6>},
    {GL_LIGHT7, kNewLighting, false, light_enabled<7>},
    {GL_COLOR_MATERIAL, kNewLighting, false, [](X c) { return &c.lighting.color_material; }, track_color_material},
    {GL_NORMALIZE, kNewLighting, false, [](X c) { return &c.transform.normalize; }},
    {GL_RESCALE_NORMAL, kNewLighting, false, [](X c) { return &c.transform.rescale_normal; }},
    {GL_FOG, kNewFog, false, [](X c) { return &c.fog.enabled; }},
    {GL_CULL_FACE, kNewPolygon, false, [](X c) { return &c.polygon.cull; }},
    {GL_POLYGON_OFFSET_FILL, kNewPolygon, false, [](X c) { return &c.polygon.offset_fill; }},
    {GL_SCISSOR_TEST, kNewScissor, false, [](X c) { return &c.scissor.enabled; }},
    {GL_ALPHA_TEST, kNewColor, false, [](X c) { return &c.color.alpha_test; }},
    {GL_STENCIL_TEST, kNewStencil, false, [](X c) { return &c.stencil.test; }},
    {GL_DEPTH_TEST, kNewDepth, false, [](X c) { return &c.depth.test; }},
    {GL_BLEND, kNewColor, false, [](X c) { return &c.color.blend; }},
    {GL_DITHER, kNewColor, false, [](X c) { return &c.color.dither; }},
    {GL_COLOR_LOGIC_OP, kNewColor, false, [](X c) { return &c.color.logic_op; }},
    {GL_MULTISAMPLE, 0, false, [](X c) { return &c.multisample.multisample; }},
    {GL_SAMPLE_ALPHA_TO_COVERAGE, 0, false, [](X c) { return &c.multisample.alpha_to_coverage; }},
    {GL_SAMPLE_ALPHA_TO_ONE, 0, false, [](X c) { return &c.multisample.alpha_to_one; }},
    {GL_SAMPLE_COVERAGE, 0, false, [](X c) { return &c.multisample.coverage; }},

    // ---- state: client arrays (the texture-coordinate array of the client-active unit)
    {GL_VERTEX_ARRAY, kNewArray, true, [](X c) { return &c.array.vertex.enabled; }},
    {GL_NORMAL_ARRAY, kNewArray, true, [](X c) { return &c.array.normal.enabled; }},
    {GL_COLOR_ARRAY, kNewArray, true, [](X c) { return &c.array.color.enabled; }},
    {GL_TEXTURE_COORD_ARRAY, kNewArray, true,
     [](X c) { return &c.array.texcoord[c.array.client_active].enabled; }},

    // ---- tex: texture targets of the active unit
    {GL_TEXTURE_2D, kNewTexture, false, [](X c) { return &c.texture.unit[c.texture.active].enabled; }},
    {GL_TEXTURE_CUBE_MAP_OES, kNewTexture, false,
     [](X c) { return &c.texture.unit[c.texture.active].enabled_cube; }},
    {GL_TEXTURE_GEN_STR_OES, kNewTexture, false, [](X c) { return &c.texture.unit[c.texture.active].gen_str; }},

    // ---- geom: points, lines, clip planes, matrix palette
    {GL_POINT_SMOOTH, 0, false, [](X c) { return &c.point.smooth; }},
    {GL_POINT_SPRITE_OES, 0, false, [](X c) { return &c.point.sprite; }},
    {GL_LINE_SMOOTH, 0, false, [](X c) { return &c.line.smooth; }},
    {GL_CLIP_PLANE0, kNewClipPlane, false, clip_plane_enabled<0>},
    {GL_CLIP_PLANE1, kNewClipPlane, false, clip_plane_enabled<1>},
    {GL_CLIP_PLANE2, kNewClipPlane, false, clip_plane_enabled<2>},
    {GL_CLIP_PLANE3, kNewClipPlane, false, clip_plane_enabled<3>},
    {GL_CLIP_PLANE4, kNewClipPlane, false, clip_plane_enabled<4>},
    {GL_CLIP_PLANE5, kNewClipPlane, false, clip_plane_enabled<5>},
    {GL_CLIP_PLANE0 + 6, kNewClipPlane, false, clip_plane_enabled<6>},
    {GL_CLIP_PLANE0 + 7, kNewClipPlane, false, clip_plane_enabled<7>},
    {GL_POINT_SIZE_ARRAY_OES, kNewArray, true, [](X c) { return &c.array.point_size.enabled; }},
    {GL_MATRIX_PALETTE_OES, kNewPalette, false, [](X c) { return &c.palette.enabled; }},
    {GL_MATRIX_INDEX_ARRAY_OES, kNewArray, true, [](X c) { return &c.array.matrix_index.enabled; }},
    {GL_WEIGHT_ARRAY_OES, kNewArray, true, [](X c) { return &c.array.weight.enabled; }},
};

void set_cap(GLenum cap, bool on, bool client) {
  GLES_CONTEXT_OR_RETURN();
  const CapRow* row = find_cap(cap);
  if (!row || row->client != client) return set_error(*ctx, GL_INVALID_ENUM);
  update(*ctx, *row->flag(*ctx), on, row->group);
  if (on && row->on_enable) row->on_enable(*ctx);
}

}  // namespace

CapRows cap_rows() { return {kCaps, sizeof kCaps / sizeof kCaps[0]}; }

const CapRow* find_cap(GLenum cap) {
  for (const CapRow& row : kCaps)
    if (row.cap == cap) return &row;
  return nullptr;
}

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glEnable(GLenum cap) { gles::set_cap(cap, true, false); }
GL_API void GL_APIENTRY glDisable(GLenum cap) { gles::set_cap(cap, false, false); }
GL_API void GL_APIENTRY glEnableClientState(GLenum array) { gles::set_cap(array, true, true); }
GL_API void GL_APIENTRY glDisableClientState(GLenum array) { gles::set_cap(array, false, true); }

GL_API GLboolean GL_APIENTRY glIsEnabled(GLenum cap) {
  GLES_CONTEXT_OR_RETURN(GL_FALSE);
  const gles::CapRow* row = gles::find_cap(cap);
  if (!row) {
    gles::set_error(*ctx, GL_INVALID_ENUM);
    return GL_FALSE;
  }
  return *row->flag(*ctx) ? GL_TRUE : GL_FALSE;
}

}  // extern "C"
