// The GLES 1.1 context: every piece of state the application can set, kept in
// group structs with one dirty bit per group (Mesa's _NEW_* scheme), the
// derived state validate() recomputes from dirty groups, and the fixed pools
// the draw path works in (texture objects, the post-T&L vertex cache, the
// output batch). One Context is allocated at eglCreateContext; nothing in it
// is allocated afterwards.
//
// Setters (state.cpp, matrix.cpp, lighting_api.cpp, texture.cpp) validate
// their arguments, return early when nothing changes, mark the group and
// store. validate.cpp turns dirty groups into derived values, the
// ddi::RasterState and the T&L stage list (tnl.cpp); draw.cpp assembles
// primitives and feeds the driver.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstdint>

#include "ddi/device.h"
#include "hw_regs/texture_layout.h"
#include "gles_api/lighting.h"
#include "gles_api/mat4.h"

namespace gles {

inline constexpr uint32_t kTexUnits = ddi::kTexUnits;
inline constexpr uint32_t kModelviewDepth = 16;
inline constexpr uint32_t kProjectionDepth = 4;
inline constexpr uint32_t kTextureDepth = 4;
inline constexpr uint32_t kMaxTextures = 256;  // texture objects including the default (name 0)
inline constexpr uint32_t kMaxTexSize = 1u << hw::emdavid::kMaxTexLog2;
// Geometry limits (points.cpp, lines.cpp, buffers.cpp, palette.cpp). Sizes
// and widths: Mesa's ranges for both aliased and smooth, [1, 255].
inline constexpr float kMinPointSize = 1, kMaxPointSize = 255;
inline constexpr float kMinLineWidth = 1, kMaxLineWidth = 255;
inline constexpr uint32_t kMaxClipPlanes = 8;          // GL_MAX_CLIP_PLANES, as Mesa reports
inline constexpr uint32_t kMaxBuffers = 1024;          // buffer object names including 0 (never an object)
inline constexpr uint32_t kBufferPoolBytes = 16u << 20;  // storage of all buffer objects of a context
inline constexpr uint32_t kMaxPaletteMatrices = 9;     // GL_MAX_PALETTE_MATRICES_OES
inline constexpr uint32_t kMaxVertexUnits = 3;         // GL_MAX_VERTEX_UNITS_OES

// Dirty bits, one per state group. The comment says what validate() derives.
enum NewState : uint32_t {
  kNewModelview = 1u << 0,      // MVP, normal matrix
  kNewProjection = 1u << 1,     // MVP
  kNewTextureMatrix = 1u << 2,  // per-unit "texture matrix is identity" (T&L stage choice)
  kNewViewport = 1u << 3,       // window transform (viewport, depth range)
  kNewLighting = 1u << 4,       // LightingSetup, T&L stages (lights, model, material, enables)
  kNewPolygon = 1u << 5,        // RasterState: shade model, cull, front face
  kNewDepth = 1u << 6,          // RasterState: depth test, func, mask
  kNewStencil = 1u << 7,        // RasterState: stencil
  kNewColor = 1u << 8,          // RasterState: alpha test, blend, logic op, colour mask, dither
  kNewFog = 1u << 9,            // fog coefficients, T&L stages, RasterState fog
  kNewScissor = 1u << 10,       // RasterState: scissor
  kNewTexture = 1u << 11,       // unit enables, bindings, objects, tex env: RasterState, T&L stages
  kNewArray = 1u << 12,         // client arrays, buffer bindings: resolved arrays, T&L fetch choices
  kNewPoint = 1u << 13,         // point size/attenuation: T&L point-size stage choice
  kNewClipPlane = 1u << 14,     // user clip planes: clip-space planes, T&L clip-code choice
  kNewPalette = 1u << 15,       // matrix palette enable and matrices: their normal matrices, T&L stage choice
  kNewFramebuffer = 1u << 16,   // FBO binding/attachments/storage: completeness, the device's render target
  kNewAll = (1u << 17) - 1,
};

inline constexpr uint32_t kNewRasterMask =
    kNewPolygon | kNewDepth | kNewStencil | kNewColor | kNewFog | kNewScissor | kNewTexture;
inline constexpr uint32_t kNewPipelineMask =
    kNewLighting | kNewFog | kNewTexture | kNewArray | kNewTextureMatrix | kNewPoint | kNewClipPlane | kNewPalette;

struct MatrixStack {
  Mat4 stack[kModelviewDepth];
  uint32_t depth = 1;  // entries in use; the top is stack[depth - 1]
  uint32_t max_depth = 1;
  Mat4& top() { return stack[depth - 1]; }
  const Mat4& top() const { return stack[depth - 1]; }
};

struct TransformState {  // kNewModelview / kNewProjection / kNewTextureMatrix
  MatrixStack modelview, projection, texture[kTexUnits];
  GLenum matrix_mode = GL_MODELVIEW;
  bool normalize = false, rescale_normal = false;  // kNewLighting: they select T&L stages
};

struct ViewportState {  // kNewViewport
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;  // set to the surface size at first MakeCurrent
  float near_z = 0, far_z = 1;
};

struct LightingState {  // kNewLighting
  bool enabled = false;
  bool light_enabled[kMaxLights] = {};
  bool color_material = false;
  Light light[kMaxLights];
  Material material;
  LightModel model;
};

struct PolygonState {  // kNewPolygon
  GLenum shade_model = GL_SMOOTH;
  bool cull = false;
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  bool offset_fill = false;  // GL_POLYGON_OFFSET_FILL
  float offset_factor = 0, offset_units = 0;
};

struct DepthState {  // kNewDepth
  bool test = false;
  GLenum func = GL_LESS;
  bool mask = true;
  float clear = 1.0f;
};

struct StencilState {  // kNewStencil
  bool test = false;
  GLenum func = GL_ALWAYS;
  GLint ref = 0;
  // "All ones" of the 8-bit stencil buffer, as Mesa reports them; a mask
  // the application sets is kept as given (the device uses the low byte).
  GLuint value_mask = 0xFF, write_mask = 0xFF;
  GLenum sfail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
  GLint clear = 0;
};

struct ColorBufferState {  // kNewColor
  bool alpha_test = false;
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0;
  bool blend = false;
  // OES_blend_func_separate / OES_blend_equation_separate: glBlendFunc and
  // glBlendEquationOES set both halves.
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_eq_rgb = GL_FUNC_ADD_OES, blend_eq_alpha = GL_FUNC_ADD_OES;
  bool logic_op = false;
  GLenum logic_op_mode = GL_COPY;
  bool mask[4] = {true, true, true, true};
  bool dither = true;
  float clear[4] = {0, 0, 0, 0};
};

struct FogState {  // kNewFog
  bool enabled = false;
  GLenum mode = GL_EXP;
  float density = 1, start = 0, end = 1;
  float color[4] = {0, 0, 0, 0};
};

struct ScissorState {  // kNewScissor
  bool enabled = false;
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;  // set to the surface size at first MakeCurrent
};

struct TexEnv {
  GLenum mode = GL_MODULATE;
  float color[4] = {0, 0, 0, 0};
  GLenum combine_rgb = GL_MODULATE, combine_alpha = GL_MODULATE;
  GLenum src_rgb[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum src_alpha[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum op_rgb[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  GLenum op_alpha[3] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgb_scale = 1, alpha_scale = 1;
};

struct TextureUnit {
  bool enabled = false;       // GL_TEXTURE_2D
  bool enabled_cube = false;  // GL_TEXTURE_CUBE_MAP_OES (takes precedence over 2D)
  // Pool slots (not names) of the bound objects; slot 0 is the default 2D
  // texture, slot kMaxTextures the default cube map.
  uint32_t bound = 0, bound_cube = kMaxTextures;
  TexEnv env;
  // OES_texture_cube_map texgen (texgen.cpp): GL_TEXTURE_GEN_STR_OES and
  // GL_TEXTURE_GEN_MODE_OES, the same mode for s, t and r.
  bool gen_str = false;
  GLenum gen_mode = GL_REFLECTION_MAP_OES;
};

// A texture object: its mip chain (six of them, one per face, for a cube
// map) lives in graphics memory in the layout of hw_regs/texture_layout.h,
// allocated for the full chain of the geometry the first specified level
// implies (texture.cpp).
struct TextureObject {
  bool allocated = false;  // the name is in use (glGenTextures or glBindTexture)
  GLuint name = 0;
  GLenum target = 0;  // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP_OES from the first bind; 0 before
  uint32_t addr = 0, bytes = 0;  // graphics-memory chain(s), bytes == 0: none
  hw::emdavid::TexFormat format = hw::emdavid::TexFormat::RGBA8888;
  uint8_t log2_w = 0, log2_h = 0;
  uint16_t levels_defined[hw::emdavid::kCubeFaces] = {};  // bit per mip level uploaded, per face ([0]: 2D)
  bool compressed = false;  // specified by glCompressedTexImage2D: no sub-image updates (OES_compressed_*)
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
  bool generate_mipmap = false;  // GL_GENERATE_MIPMAP: level-0 changes rebuild the chain
  GLint crop_rect[4] = {0, 0, 0, 0};  // GL_TEXTURE_CROP_RECT_OES (glDrawTex*OES)
};

struct TextureState {  // kNewTexture
  uint32_t active = 0;  // glActiveTexture unit
  TextureUnit unit[kTexUnits];
  // Slot 0: the default 2D texture, kMaxTextures: the default cube map; the
  // others hold named objects (TextureObject::name), found by a scan.
  TextureObject object[kMaxTextures + 1];
  // Rows being converted (texture.h says which path uses which): RGBA8,
  // two of packed texels, and the caller's source (copies, decoded blocks).
  uint32_t row[4][kMaxTexSize];
};

// OES_framebuffer_object (fbo.cpp): objects in fixed pools, names mapped
// to slots by a scan as for textures; slot 0 is "none" (the window surface
// for framebuffers).
inline constexpr uint32_t kMaxFramebuffers = 64;
inline constexpr uint32_t kMaxRenderbuffers = 64;

struct Renderbuffer {
  bool allocated = false;  // the name is in use
  bool bound_once = false;  // an object (glIsRenderbufferOES) once bound, not merely generated
  GLuint name = 0;
  GLenum internal_format = GL_RGBA4_OES;  // what glRenderbufferStorageOES asked for
  GLsizei width = 0, height = 0;
  uint32_t addr = 0, bytes = 0;  // graphics memory; bytes == 0: no storage
};

struct Attachment {
  GLenum type = GL_NONE_OES;  // GL_NONE_OES, GL_TEXTURE or GL_RENDERBUFFER_OES
  uint32_t slot = 0;      // texture or renderbuffer pool slot
  uint32_t face = 0;      // cube-map face of a texture attachment
  GLint level = 0;
};

struct Framebuffer {
  bool allocated = false;
  bool bound_once = false;  // an object (glIsFramebufferOES) once bound, not merely generated
  GLuint name = 0;
  Attachment color, depth, stencil;
};

struct FramebufferState {  // kNewFramebuffer
  uint32_t bound = 0;               // framebuffer slot, 0: the window surface
  uint32_t bound_renderbuffer = 0;  // renderbuffer slot, 0: none
  GLenum status = GL_FRAMEBUFFER_COMPLETE_OES;  // of the bound framebuffer, derived by validate()
  Framebuffer fb[kMaxFramebuffers];
  Renderbuffer rb[kMaxRenderbuffers];
};

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;  // an offset into `buffer` when buffer != 0
  GLuint buffer = 0;              // GL_ARRAY_BUFFER binding when the pointer was set
};

struct ArrayState {  // kNewArray
  ClientArray vertex, normal, color, texcoord[kTexUnits];
  ClientArray point_size{false, 1, GL_FLOAT, 0, nullptr};      // OES_point_size_array
  ClientArray matrix_index{false, 0, GL_UNSIGNED_BYTE, 0, nullptr};  // OES_matrix_palette
  ClientArray weight{false, 0, GL_FLOAT, 0, nullptr};
  uint32_t client_active = 0;
  GLuint array_buffer = 0, element_buffer = 0;  // GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER bindings
};

// Points (kNewPoint; smooth and sprite are read when points are built).
struct PointState {
  float size = 1;
  float min = 0, max = kMaxPointSize;  // GL_POINT_SIZE_MIN/MAX: clamp of the attenuated size
  float attenuation[3] = {1, 0, 0};    // GL_POINT_DISTANCE_ATTENUATION a, b, c
  float fade_threshold = 1;
  bool smooth = false;                 // GL_POINT_SMOOTH
  bool sprite = false;                 // GL_POINT_SPRITE_OES
  bool coord_replace[kTexUnits] = {};  // GL_COORD_REPLACE_OES per texture unit
};

// Lines: read when lines are built, nothing derived, so no dirty bit.
struct LineState {
  float width = 1;
  bool smooth = false;  // GL_LINE_SMOOTH
};

struct ClipPlaneState {  // kNewClipPlane
  bool enabled[kMaxClipPlanes] = {};  // GL_CLIP_PLANEp
  float eye[kMaxClipPlanes][4] = {};  // as specified, times the inverse modelview of that moment
};

// A buffer object: bytes of the context's buffer pool (buffers.cpp).
struct BufferObject {
  bool allocated = false;  // the name is in use (glGenBuffers or glBindBuffer)
  bool bound = false;      // an object since its first glBindBuffer (glIsBuffer, as Mesa)
  uint32_t offset = 0, size = 0;  // pool range; size 0: no storage
  GLenum usage = GL_STATIC_DRAW;
};

struct BufferState {  // glBufferData marks kNewArray (arrays resolve against the storage)
  BufferObject object[kMaxBuffers];
  uint8_t* pool = nullptr;  // kBufferPoolBytes, allocated with the context
  ddi::TextureHeap heap;    // first-fit ranges of the pool (the driver's heap, over pool offsets)
};

// OES_matrix_palette (kNewPalette: the enable and every matrix; validate
// derives their normal matrices). Each matrix is a stack of depth 1, so
// the matrix entry points address it like any other in MATRIX_PALETTE_OES
// mode (push and pop overflow and underflow).
struct PaletteState {
  bool enabled = false;  // GL_MATRIX_PALETTE_OES
  uint32_t current = 0;  // glCurrentPaletteMatrixOES
  MatrixStack matrix[kMaxPaletteMatrices];
};

// Current vertex attributes: not a dirty group (read per draw, never derived).
struct CurrentState {
  float color[4] = {1, 1, 1, 1};
  float normal[3] = {0, 0, 1};
  float texcoord[kTexUnits][4] = {{0, 0, 0, 1}, {0, 0, 0, 1}};
};

// Multisample state: accepted and queryable as the spec requires; no config
// has sample buffers, so it changes no fragment and is not a dirty group.
struct MultisampleState {
  bool multisample = true;  // GL_MULTISAMPLE
  bool alpha_to_coverage = false, alpha_to_one = false, coverage = false;
  float coverage_value = 1;  // clamped to [0, 1]
  bool coverage_invert = false;
};

// glHint targets; the implementation has one quality for each, so a hint
// is stored for glGet and changes nothing else.
struct HintState {
  GLenum perspective_correction = GL_DONT_CARE;
  GLenum point_smooth = GL_DONT_CARE, line_smooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE, generate_mipmap = GL_DONT_CARE;
};

struct PixelStoreState {
  GLint pack_alignment = 4, unpack_alignment = 4;
};

// Derived state, recomputed by validate() from the dirty groups only.
struct Derived {
  Mat4 mvp;
  NormalMatrix normal;
  float vp_scale[3], vp_offset[3];  // window = ndc * scale + offset
  LightingSetup lighting;
  float fog_scale = 0, fog_end = 1;  // LINEAR: f = (end - c) * scale
  bool tex_active[kTexUnits] = {};   // enabled and complete
  bool tex_identity[kTexUnits] = {};
  ddi::RasterState raster;
  // Client arrays with buffer offsets turned into pointers (kNewArray);
  // what T&L fetches from. limit: elements an array may be read at (UINT32_MAX
  // for client memory, whose size GL does not know).
  ArrayState array;
  uint32_t array_limit = UINT32_MAX;  // smallest limit over the enabled buffer-backed arrays
  float clip_plane[kMaxClipPlanes][4] = {};  // enabled user planes in clip space, compacted
  uint32_t clip_plane_count = 0;
  NormalMatrix palette_normal[kMaxPaletteMatrices];  // kNewPalette
};

struct Batch;
struct Pipeline;
using StageFn = void (*)(struct Context&, Batch&);
inline constexpr uint32_t kMaxStages = 8;

struct Context {
  TransformState transform;
  ViewportState viewport;
  LightingState lighting;
  PolygonState polygon;
  DepthState depth;
  StencilState stencil;
  ColorBufferState color;
  FogState fog;
  ScissorState scissor;
  TextureState texture;
  FramebufferState framebuffer;
  ArrayState array;
  PointState point;
  LineState line;
  ClipPlaneState clip_plane;
  BufferState buffer;
  PaletteState palette;
  CurrentState current;
  PixelStoreState pixel_store;
  MultisampleState multisample;
  HintState hint;

  uint32_t new_state = kNewAll;
  Derived derived;
  StageFn stages[kMaxStages] = {};
  uint32_t stage_count = 0;
  const char* stage_names[kMaxStages] = {};

  GLenum error = GL_NO_ERROR;  // the first error since glGetError
  ddi::Device* device = nullptr;  // set by eglMakeCurrent
  ddi::Status device_status = ddi::Status::ok;  // first driver failure of this frame, for eglSwapBuffers
  bool surface_bound = false;     // a default framebuffer with buffers is bound (not surfaceless)
  ddi::RenderTarget window;       // the default framebuffer: the EGL surface's back buffer (eglMakeCurrent, eglSwapBuffers)
  bool viewport_initialized = false;  // GL sizes viewport and scissor at the first surface with buffers
  bool draws_since_finish = false;

  Pipeline* pipeline = nullptr;  // T&L pools (tnl.cpp), allocated with the context
};

// The current context of this thread (eglMakeCurrent), or nullptr.
Context* current_context();
void set_current_context(Context* ctx);

Context* create_context();
void destroy_context(Context* ctx);
// Called by eglMakeCurrent: `window` is the default framebuffer (the
// surface's back buffer, which EGL has bound on the device; no buffers for a
// surfaceless context, which then renders only into framebuffer objects).
void bind_surface(Context& ctx, ddi::Device* device, const ddi::RenderTarget& window);
// The target the device has bound (or none without a device) as a width x
// height colour + depth default framebuffer: for tests that drive a device
// directly.
void bind_surface(Context& ctx, ddi::Device* device, uint32_t width, uint32_t height);
// Sends whatever triangles are batched to the driver (before a swap or read).
void flush_vertices(Context& ctx);

// Records err if no earlier error is pending (GL keeps the first one).
// An enum passed through a float parameter (glFogf, glTexEnvf, ...). Casting
// a negative, huge or NaN float to an unsigned type is undefined, so anything
// that is not a whole number in GLenum's range becomes 0, which no pname
// accepts (the caller then raises GL_INVALID_ENUM).
inline GLenum enum_param(float v) {
  if (!(v >= 0.0f && v <= 65535.0f) || v != static_cast<float>(static_cast<uint32_t>(v))) return 0;
  return static_cast<GLenum>(v);
}

inline void set_error(Context& ctx, GLenum err) {
  if (ctx.error == GL_NO_ERROR) ctx.error = err;
}
// Keeps the first driver failure; later GL calls keep working on state.
void note_device_status(Context& ctx, ddi::Status s);

// A GL colour as the device's RGBA8888 word (R in the low byte), each
// channel clamped to [0, 1] (NaN to 0) and rounded to nearest.
uint32_t rgba8888(const float c[4]);

void validate(Context& ctx);

}  // namespace gles
