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
  kNewArray = 1u << 12,         // client arrays: T&L fetch choices
  kNewAll = (1u << 13) - 1,
};

inline constexpr uint32_t kNewRasterMask =
    kNewPolygon | kNewDepth | kNewStencil | kNewColor | kNewFog | kNewScissor | kNewTexture;
inline constexpr uint32_t kNewPipelineMask =
    kNewLighting | kNewFog | kNewTexture | kNewArray | kNewTextureMatrix;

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
  bool enabled = false;  // GL_TEXTURE_2D
  GLuint bound = 0;      // texture object name
  TexEnv env;
};

// A texture object: its mip chain lives in graphics memory in the layout of
// hw_regs/texture_layout.h, allocated for the full chain of the geometry the
// first specified level implies.
struct TextureObject {
  bool allocated = false;  // the name is in use (glGenTextures or glBindTexture)
  uint32_t addr = 0, bytes = 0;  // graphics-memory chain, bytes == 0: none
  hw::emdavid::TexFormat format = hw::emdavid::TexFormat::RGBA8888;
  uint8_t log2_w = 0, log2_h = 0;
  uint16_t levels_defined = 0;  // bit per mip level uploaded
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
};

struct TextureState {  // kNewTexture
  uint32_t active = 0;  // glActiveTexture unit
  TextureUnit unit[kTexUnits];
  TextureObject object[kMaxTextures];
};

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
};

struct ArrayState {  // kNewArray
  ClientArray vertex, normal, color, texcoord[kTexUnits];
  uint32_t client_active = 0;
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
  ArrayState array;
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

void validate(Context& ctx);

}  // namespace gles
