// The rows of the glGet* query table (query.h): every pname of the GLES 1.1
// state tables (spec section 6.2) and of the extensions, except the enable
// caps, which enable.cpp's table answers. Adding a query is adding a row in
// its area's section; the type column decides all four conversions.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>

#include "compressed.h"
#include "context.h"
#include "fbo.h"
#include "pixels.h"
#include "query.h"

namespace gles {

namespace {

using C = const Context&;
using V = QueryValue*;
constexpr QueryType kBool = QueryType::kBool;
constexpr QueryType kInt = QueryType::kInt;
constexpr QueryType kFloat = QueryType::kFloat;
constexpr QueryType kNorm = QueryType::kNormalized;

void floats(V v, const float* f, uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) v[k].f = f[k];
}

void box(V v, GLint x, GLint y, GLsizei w, GLsizei h) {
  v[0].i = x;
  v[1].i = y;
  v[2].i = w;
  v[3].i = h;
}

// OES_matrix_get: the IEEE bits of each element, as integers.
void float_bits(V v, const Mat4& m) {
  for (uint32_t k = 0; k < 16; ++k) std::memcpy(&v[k].i, &m.m[k], sizeof(GLint));
}

// Unsigned state as a GLint; beyond its range it saturates, as Mesa reports
// a stencil mask of ~0 as 2^31 - 1.
GLint as_int(uint32_t u) { return u > INT32_MAX ? INT32_MAX : static_cast<GLint>(u); }

const MatrixStack& texture_stack(C c) { return c.transform.texture[c.texture.active]; }
const ClientArray& texcoord_array(C c) { return c.array.texcoord[c.array.client_active]; }

constexpr QueryRow kRows[] = {
    // ---- state: current values and client arrays (spec table 6.5-6.7)
    {GL_CURRENT_COLOR, kNorm, 4, [](C c, V v) { floats(v, c.current.color, 4); }},
    {GL_CURRENT_NORMAL, kNorm, 3, [](C c, V v) { floats(v, c.current.normal, 3); }},
    {GL_CURRENT_TEXTURE_COORDS, kFloat, 4, [](C c, V v) { floats(v, c.current.texcoord[c.texture.active], 4); }},
    {GL_CLIENT_ACTIVE_TEXTURE, kInt, 1, [](C c, V v) { v[0].i = as_int(GL_TEXTURE0 + c.array.client_active); }},
    {GL_VERTEX_ARRAY_SIZE, kInt, 1, [](C c, V v) { v[0].i = c.array.vertex.size; }},
    {GL_VERTEX_ARRAY_TYPE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.vertex.type); }},
    {GL_VERTEX_ARRAY_STRIDE, kInt, 1, [](C c, V v) { v[0].i = c.array.vertex.stride; }},
    {GL_NORMAL_ARRAY_TYPE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.normal.type); }},
    {GL_NORMAL_ARRAY_STRIDE, kInt, 1, [](C c, V v) { v[0].i = c.array.normal.stride; }},
    {GL_COLOR_ARRAY_SIZE, kInt, 1, [](C c, V v) { v[0].i = c.array.color.size; }},
    {GL_COLOR_ARRAY_TYPE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.color.type); }},
    {GL_COLOR_ARRAY_STRIDE, kInt, 1, [](C c, V v) { v[0].i = c.array.color.stride; }},
    {GL_TEXTURE_COORD_ARRAY_SIZE, kInt, 1, [](C c, V v) { v[0].i = texcoord_array(c).size; }},
    {GL_TEXTURE_COORD_ARRAY_TYPE, kInt, 1, [](C c, V v) { v[0].i = as_int(texcoord_array(c).type); }},
    {GL_TEXTURE_COORD_ARRAY_STRIDE, kInt, 1, [](C c, V v) { v[0].i = texcoord_array(c).stride; }},

    // ---- state: transformation (table 6.8)
    {GL_MODELVIEW_MATRIX, kFloat, 16, [](C c, V v) { floats(v, c.transform.modelview.top().m, 16); }},
    {GL_PROJECTION_MATRIX, kFloat, 16, [](C c, V v) { floats(v, c.transform.projection.top().m, 16); }},
    {GL_TEXTURE_MATRIX, kFloat, 16, [](C c, V v) { floats(v, texture_stack(c).top().m, 16); }},
    {GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, kInt, 16,
     [](C c, V v) { float_bits(v, c.transform.modelview.top()); }},
    {GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES, kInt, 16,
     [](C c, V v) { float_bits(v, c.transform.projection.top()); }},
    {GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES, kInt, 16, [](C c, V v) { float_bits(v, texture_stack(c).top()); }},
    {GL_MODELVIEW_STACK_DEPTH, kInt, 1, [](C c, V v) { v[0].i = as_int(c.transform.modelview.depth); }},
    {GL_PROJECTION_STACK_DEPTH, kInt, 1, [](C c, V v) { v[0].i = as_int(c.transform.projection.depth); }},
    {GL_TEXTURE_STACK_DEPTH, kInt, 1, [](C c, V v) { v[0].i = as_int(texture_stack(c).depth); }},
    {GL_MATRIX_MODE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.transform.matrix_mode); }},
    {GL_VIEWPORT, kInt, 4,
     [](C c, V v) { box(v, c.viewport.x, c.viewport.y, c.viewport.width, c.viewport.height); }},
    {GL_DEPTH_RANGE, kNorm, 2,
     [](C c, V v) {
       v[0].f = c.viewport.near_z;
       v[1].f = c.viewport.far_z;
     }},

    // ---- state: colouring and lighting (tables 6.9-6.11)
    {GL_FOG_COLOR, kNorm, 4, [](C c, V v) { floats(v, c.fog.color, 4); }},
    {GL_FOG_DENSITY, kFloat, 1, [](C c, V v) { v[0].f = c.fog.density; }},
    {GL_FOG_START, kFloat, 1, [](C c, V v) { v[0].f = c.fog.start; }},
    {GL_FOG_END, kFloat, 1, [](C c, V v) { v[0].f = c.fog.end; }},
    {GL_FOG_MODE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.fog.mode); }},
    {GL_SHADE_MODEL, kInt, 1, [](C c, V v) { v[0].i = as_int(c.polygon.shade_model); }},
    {GL_LIGHT_MODEL_AMBIENT, kNorm, 4, [](C c, V v) { floats(v, c.lighting.model.ambient, 4); }},
    {GL_LIGHT_MODEL_TWO_SIDE, kBool, 1, [](C c, V v) { v[0].b = c.lighting.model.two_side; }},

    // ---- state: polygons and multisample (tables 6.12, 6.13)
    {GL_CULL_FACE_MODE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.polygon.cull_face); }},
    {GL_FRONT_FACE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.polygon.front_face); }},
    {GL_POLYGON_OFFSET_FACTOR, kFloat, 1, [](C c, V v) { v[0].f = c.polygon.offset_factor; }},
    {GL_POLYGON_OFFSET_UNITS, kFloat, 1, [](C c, V v) { v[0].f = c.polygon.offset_units; }},
    {GL_SAMPLE_COVERAGE_VALUE, kFloat, 1, [](C c, V v) { v[0].f = c.multisample.coverage_value; }},
    {GL_SAMPLE_COVERAGE_INVERT, kBool, 1, [](C c, V v) { v[0].b = c.multisample.coverage_invert; }},

    // ---- state: per-fragment operations and framebuffer control (tables 6.16-6.18)
    {GL_SCISSOR_BOX, kInt, 4, [](C c, V v) { box(v, c.scissor.x, c.scissor.y, c.scissor.width, c.scissor.height); }},
    {GL_ALPHA_TEST_FUNC, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.alpha_func); }},
    {GL_ALPHA_TEST_REF, kNorm, 1, [](C c, V v) { v[0].f = c.color.alpha_ref; }},
    {GL_STENCIL_FUNC, kInt, 1, [](C c, V v) { v[0].i = as_int(c.stencil.func); }},
    {GL_STENCIL_VALUE_MASK, kInt, 1, [](C c, V v) { v[0].i = as_int(c.stencil.value_mask); }},
    {GL_STENCIL_REF, kInt, 1,
     [](C c, V v) {
       // GL clamps the reference to [0, 2^s - 1] for the bound stencil buffer.
       const GLint max = (1 << framebuffer_bits(c).stencil) - 1;
       v[0].i = c.stencil.ref < 0 ? 0 : (c.stencil.ref > max ? max : c.stencil.ref);
     }},
    {GL_STENCIL_FAIL, kInt, 1, [](C c, V v) { v[0].i = as_int(c.stencil.sfail); }},
    {GL_STENCIL_PASS_DEPTH_FAIL, kInt, 1, [](C c, V v) { v[0].i = as_int(c.stencil.zfail); }},
    {GL_STENCIL_PASS_DEPTH_PASS, kInt, 1, [](C c, V v) { v[0].i = as_int(c.stencil.zpass); }},
    {GL_DEPTH_FUNC, kInt, 1, [](C c, V v) { v[0].i = as_int(c.depth.func); }},
    {GL_BLEND_SRC, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_src_rgb); }},
    {GL_BLEND_DST, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_dst_rgb); }},
    {GL_BLEND_SRC_RGB_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_src_rgb); }},
    {GL_BLEND_DST_RGB_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_dst_rgb); }},
    {GL_BLEND_SRC_ALPHA_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_src_alpha); }},
    {GL_BLEND_DST_ALPHA_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_dst_alpha); }},
    {GL_BLEND_EQUATION_RGB_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_eq_rgb); }},  // = BLEND_EQUATION_OES
    {GL_BLEND_EQUATION_ALPHA_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.blend_eq_alpha); }},
    {GL_LOGIC_OP_MODE, kInt, 1, [](C c, V v) { v[0].i = as_int(c.color.logic_op_mode); }},
    {GL_COLOR_WRITEMASK, kBool, 4,
     [](C c, V v) {
       for (uint32_t k = 0; k < 4; ++k) v[k].b = c.color.mask[k];
     }},
    {GL_DEPTH_WRITEMASK, kBool, 1, [](C c, V v) { v[0].b = c.depth.mask; }},
    {GL_STENCIL_WRITEMASK, kInt, 1, [](C c, V v) { v[0].i = as_int(c.stencil.write_mask); }},
    {GL_COLOR_CLEAR_VALUE, kNorm, 4, [](C c, V v) { floats(v, c.color.clear, 4); }},
    {GL_DEPTH_CLEAR_VALUE, kNorm, 1, [](C c, V v) { v[0].f = c.depth.clear; }},
    {GL_STENCIL_CLEAR_VALUE, kInt, 1, [](C c, V v) { v[0].i = c.stencil.clear; }},

    // ---- state: hints (table 6.19)
    {GL_PERSPECTIVE_CORRECTION_HINT, kInt, 1, [](C c, V v) { v[0].i = as_int(c.hint.perspective_correction); }},
    {GL_POINT_SMOOTH_HINT, kInt, 1, [](C c, V v) { v[0].i = as_int(c.hint.point_smooth); }},
    {GL_LINE_SMOOTH_HINT, kInt, 1, [](C c, V v) { v[0].i = as_int(c.hint.line_smooth); }},
    {GL_FOG_HINT, kInt, 1, [](C c, V v) { v[0].i = as_int(c.hint.fog); }},
    {GL_GENERATE_MIPMAP_HINT, kInt, 1, [](C c, V v) { v[0].i = as_int(c.hint.generate_mipmap); }},

    // ---- state: implementation limits and the bound surface (tables 6.20-6.22)
    {GL_MAX_LIGHTS, kInt, 1, [](C, V v) { v[0].i = as_int(kMaxLights); }},
    {GL_MAX_MODELVIEW_STACK_DEPTH, kInt, 1, [](C, V v) { v[0].i = as_int(kModelviewDepth); }},
    {GL_MAX_PROJECTION_STACK_DEPTH, kInt, 1, [](C, V v) { v[0].i = as_int(kProjectionDepth); }},
    {GL_MAX_TEXTURE_STACK_DEPTH, kInt, 1, [](C, V v) { v[0].i = as_int(kTextureDepth); }},
    {GL_MAX_VIEWPORT_DIMS, kInt, 2,  // the render target's limit, not the texture's (both 2048 today)
     [](C, V v) { v[0].i = v[1].i = as_int(hw::emdavid::kMaxTargetSide); }},
    {GL_SUBPIXEL_BITS, kInt, 1, [](C, V v) { v[0].i = as_int(hw::emdavid::kSubpixelBits); }},
    {GL_MAX_TEXTURE_UNITS, kInt, 1, [](C, V v) { v[0].i = as_int(kTexUnits); }},
    {GL_SAMPLE_BUFFERS, kInt, 1, [](C, V v) { v[0].i = 0; }},  // no multisample config
    {GL_SAMPLES, kInt, 1, [](C, V v) { v[0].i = 0; }},
    {GL_RED_BITS, kInt, 1, [](C c, V v) { v[0].i = framebuffer_bits(c).r; }},
    {GL_GREEN_BITS, kInt, 1, [](C c, V v) { v[0].i = framebuffer_bits(c).g; }},
    {GL_BLUE_BITS, kInt, 1, [](C c, V v) { v[0].i = framebuffer_bits(c).b; }},
    {GL_ALPHA_BITS, kInt, 1, [](C c, V v) { v[0].i = framebuffer_bits(c).a; }},
    {GL_DEPTH_BITS, kInt, 1, [](C c, V v) { v[0].i = framebuffer_bits(c).depth; }},
    {GL_STENCIL_BITS, kInt, 1, [](C c, V v) { v[0].i = framebuffer_bits(c).stencil; }},

    // ---- tex: textures, pixel store, read format
    {GL_ACTIVE_TEXTURE, kInt, 1, [](C c, V v) { v[0].i = as_int(GL_TEXTURE0 + c.texture.active); }},
    {GL_TEXTURE_BINDING_2D, kInt, 1,
     [](C c, V v) { v[0].i = as_int(c.texture.object[c.texture.unit[c.texture.active].bound].name); }},
    {GL_MAX_TEXTURE_SIZE, kInt, 1, [](C, V v) { v[0].i = as_int(kMaxTexSize); }},
    {GL_TEXTURE_BINDING_CUBE_MAP_OES, kInt, 1,
     [](C c, V v) { v[0].i = as_int(c.texture.object[c.texture.unit[c.texture.active].bound_cube].name); }},
    {GL_MAX_CUBE_MAP_TEXTURE_SIZE_OES, kInt, 1, [](C, V v) { v[0].i = as_int(kMaxTexSize); }},
    {GL_UNPACK_ALIGNMENT, kInt, 1, [](C c, V v) { v[0].i = c.pixel_store.unpack_alignment; }},
    {GL_PACK_ALIGNMENT, kInt, 1, [](C c, V v) { v[0].i = c.pixel_store.pack_alignment; }},
    {GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, kInt, 1,
     [](C c, V v) { v[0].i = as_int(implementation_read_format(c).format); }},
    {GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, kInt, 1,
     [](C c, V v) { v[0].i = as_int(implementation_read_format(c).type); }},
    {GL_NUM_COMPRESSED_TEXTURE_FORMATS, kInt, 1, [](C, V v) { v[0].i = as_int(kCompressedFormatCount); }},
    {GL_COMPRESSED_TEXTURE_FORMATS, kInt, kCompressedFormatCount,
     [](C, V v) {
       GLint f[kCompressedFormatCount];
       compressed_formats(f);
       for (uint32_t k = 0; k < kCompressedFormatCount; ++k) v[k].i = f[k];
     }},
    {GL_FRAMEBUFFER_BINDING_OES, kInt, 1,
     [](C c, V v) { v[0].i = as_int(c.framebuffer.fb[c.framebuffer.bound].name); }},
    {GL_RENDERBUFFER_BINDING_OES, kInt, 1,
     [](C c, V v) { v[0].i = as_int(c.framebuffer.rb[c.framebuffer.bound_renderbuffer].name); }},
    {GL_MAX_RENDERBUFFER_SIZE_OES, kInt, 1, [](C, V v) { v[0].i = as_int(hw::emdavid::kMaxTargetSide); }},

    // ---- geom: points, lines, clip planes, buffers, matrix palette
    {GL_POINT_SIZE, kFloat, 1, [](C c, V v) { v[0].f = c.point.size; }},
    {GL_POINT_SIZE_MIN, kFloat, 1, [](C c, V v) { v[0].f = c.point.min; }},
    {GL_POINT_SIZE_MAX, kFloat, 1, [](C c, V v) { v[0].f = c.point.max; }},
    {GL_POINT_FADE_THRESHOLD_SIZE, kFloat, 1, [](C c, V v) { v[0].f = c.point.fade_threshold; }},
    {GL_POINT_DISTANCE_ATTENUATION, kFloat, 3, [](C c, V v) { floats(v, c.point.attenuation, 3); }},
    {GL_ALIASED_POINT_SIZE_RANGE, kFloat, 2, [](C, V v) { v[0].f = kMinPointSize, v[1].f = kMaxPointSize; }},
    {GL_SMOOTH_POINT_SIZE_RANGE, kFloat, 2, [](C, V v) { v[0].f = kMinPointSize, v[1].f = kMaxPointSize; }},
    {GL_LINE_WIDTH, kFloat, 1, [](C c, V v) { v[0].f = c.line.width; }},
    {GL_ALIASED_LINE_WIDTH_RANGE, kFloat, 2, [](C, V v) { v[0].f = kMinLineWidth, v[1].f = kMaxLineWidth; }},
    {GL_SMOOTH_LINE_WIDTH_RANGE, kFloat, 2, [](C, V v) { v[0].f = kMinLineWidth, v[1].f = kMaxLineWidth; }},
    {GL_MAX_CLIP_PLANES, kInt, 1, [](C, V v) { v[0].i = as_int(kMaxClipPlanes); }},
    {GL_ARRAY_BUFFER_BINDING, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.array_buffer); }},
    {GL_ELEMENT_ARRAY_BUFFER_BINDING, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.element_buffer); }},
    {GL_VERTEX_ARRAY_BUFFER_BINDING, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.vertex.buffer); }},
    {GL_NORMAL_ARRAY_BUFFER_BINDING, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.normal.buffer); }},
    {GL_COLOR_ARRAY_BUFFER_BINDING, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.color.buffer); }},
    {GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, kInt, 1, [](C c, V v) { v[0].i = as_int(texcoord_array(c).buffer); }},
    {GL_POINT_SIZE_ARRAY_TYPE_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.point_size.type); }},
    {GL_POINT_SIZE_ARRAY_STRIDE_OES, kInt, 1, [](C c, V v) { v[0].i = c.array.point_size.stride; }},
    {GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.point_size.buffer); }},
    {GL_MAX_PALETTE_MATRICES_OES, kInt, 1, [](C, V v) { v[0].i = as_int(kMaxPaletteMatrices); }},
    {GL_MAX_VERTEX_UNITS_OES, kInt, 1, [](C, V v) { v[0].i = as_int(kMaxVertexUnits); }},
    {GL_CURRENT_PALETTE_MATRIX_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.palette.current); }},
    {GL_MATRIX_INDEX_ARRAY_SIZE_OES, kInt, 1, [](C c, V v) { v[0].i = c.array.matrix_index.size; }},
    {GL_MATRIX_INDEX_ARRAY_TYPE_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.matrix_index.type); }},
    {GL_MATRIX_INDEX_ARRAY_STRIDE_OES, kInt, 1, [](C c, V v) { v[0].i = c.array.matrix_index.stride; }},
    {GL_MATRIX_INDEX_ARRAY_BUFFER_BINDING_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.matrix_index.buffer); }},
    {GL_WEIGHT_ARRAY_SIZE_OES, kInt, 1, [](C c, V v) { v[0].i = c.array.weight.size; }},
    {GL_WEIGHT_ARRAY_TYPE_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.weight.type); }},
    {GL_WEIGHT_ARRAY_STRIDE_OES, kInt, 1, [](C c, V v) { v[0].i = c.array.weight.stride; }},
    {GL_WEIGHT_ARRAY_BUFFER_BINDING_OES, kInt, 1, [](C c, V v) { v[0].i = as_int(c.array.weight.buffer); }},

    // ---- abi: EGL-dependent state
};

}  // namespace

QueryRows query_rows() { return {kRows, sizeof kRows / sizeof kRows[0]}; }

}  // namespace gles
