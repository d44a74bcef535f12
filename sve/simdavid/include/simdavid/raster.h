// The back half of simDavid: what the front (T&L, clipping, assembly) hands
// to rasterization, texturing, per-fragment operations and graphics memory.
// The front calls Rasterizer once per primitive that survived clipping and
// culling, with window-space vertices (a triangle's attributes possibly
// deferred until it has a fragment: DeferredAttributes) and the complete
// per-fragment state;
// the back never looks at GL state of its own, so the state vector a draw
// used is exactly the RasterState it was given.
//
// Everything is double (float where GL stores float). Sampling is at pixel
// centres (x + 1/2, y + 1/2) of GL window coordinates (y up), with the
// bottom-left fill rule llvmpipe uses (docs/SIMDAVID.md, "Coverage").
// Enumerations carry the GL enum values, so the front converts a validated
// GLenum with a static_cast.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace simdavid {

struct OpCounts;

inline constexpr int kTexUnits = 2;
inline constexpr int kMaxTextureLevels = 12;  // 2048x2048

// One vertex in window coordinates, as GL 2.11 / 2.12 leave it: x, y in
// pixels, z after the depth range, inv_w = 1 / w_clip (> 0 after clipping).
// Colours are the ones chosen for the face (two-sided lighting resolved by
// the front) and clamped to [0, 1]; tex holds (s, t, r, q) straight from the
// texture matrix, undivided: the back divides per fragment (perspective
// correct and projective). fog is the fog coordinate (eye distance, GL 3.8);
// the factor is computed per fragment. point_size is the derived size
// (attenuated and clamped by the front), used by points only.
struct Vertex {
  double x = 0, y = 0, z = 0, inv_w = 1;
  std::array<double, 4> color{1, 1, 1, 1};
  std::array<std::array<double, 4>, kTexUnits> tex{{{0, 0, 0, 1}, {0, 0, 0, 1}}};
  double fog = 0;
  double point_size = 1;
};

enum class Compare : GLenum {
  never = GL_NEVER, less = GL_LESS, equal = GL_EQUAL, lequal = GL_LEQUAL,
  greater = GL_GREATER, notequal = GL_NOTEQUAL, gequal = GL_GEQUAL, always = GL_ALWAYS,
};
enum class StencilOp : GLenum {
  keep = GL_KEEP, zero = GL_ZERO, replace = GL_REPLACE, incr = GL_INCR, decr = GL_DECR, invert = GL_INVERT,
  incr_wrap = GL_INCR_WRAP_OES, decr_wrap = GL_DECR_WRAP_OES,
};
enum class BlendFactor : GLenum {
  zero = GL_ZERO, one = GL_ONE, src_color = GL_SRC_COLOR, one_minus_src_color = GL_ONE_MINUS_SRC_COLOR,
  dst_color = GL_DST_COLOR, one_minus_dst_color = GL_ONE_MINUS_DST_COLOR, src_alpha = GL_SRC_ALPHA,
  one_minus_src_alpha = GL_ONE_MINUS_SRC_ALPHA, dst_alpha = GL_DST_ALPHA,
  one_minus_dst_alpha = GL_ONE_MINUS_DST_ALPHA, src_alpha_saturate = GL_SRC_ALPHA_SATURATE,
};
enum class BlendEquation : GLenum {
  add = GL_FUNC_ADD_OES, subtract = GL_FUNC_SUBTRACT_OES, reverse_subtract = GL_FUNC_REVERSE_SUBTRACT_OES,
};
enum class LogicOp : GLenum {
  clear = GL_CLEAR, and_ = GL_AND, and_reverse = GL_AND_REVERSE, copy = GL_COPY,
  and_inverted = GL_AND_INVERTED, noop = GL_NOOP, xor_ = GL_XOR, or_ = GL_OR, nor = GL_NOR,
  equiv = GL_EQUIV, invert = GL_INVERT, or_reverse = GL_OR_REVERSE, copy_inverted = GL_COPY_INVERTED,
  or_inverted = GL_OR_INVERTED, nand = GL_NAND, set = GL_SET,
};
enum class FogMode : GLenum { linear = GL_LINEAR, exp = GL_EXP, exp2 = GL_EXP2 };
enum class Filter : GLenum {
  nearest = GL_NEAREST, linear = GL_LINEAR,
  nearest_mipmap_nearest = GL_NEAREST_MIPMAP_NEAREST, linear_mipmap_nearest = GL_LINEAR_MIPMAP_NEAREST,
  nearest_mipmap_linear = GL_NEAREST_MIPMAP_LINEAR, linear_mipmap_linear = GL_LINEAR_MIPMAP_LINEAR,
};
enum class Wrap : GLenum { repeat = GL_REPEAT, clamp_to_edge = GL_CLAMP_TO_EDGE, mirrored_repeat = GL_MIRRORED_REPEAT_OES };
enum class EnvMode : GLenum {
  modulate = GL_MODULATE, decal = GL_DECAL, blend = GL_BLEND, replace = GL_REPLACE, add = GL_ADD,
  combine = GL_COMBINE,
};
enum class CombineFunc : GLenum {
  replace = GL_REPLACE, modulate = GL_MODULATE, add = GL_ADD, add_signed = GL_ADD_SIGNED,
  interpolate = GL_INTERPOLATE, subtract = GL_SUBTRACT, dot3_rgb = GL_DOT3_RGB, dot3_rgba = GL_DOT3_RGBA,
};
// texture0/texture1: OES_texture_env_crossbar, the texel of that unit.
enum class CombineSource : GLenum {
  texture = GL_TEXTURE, constant = GL_CONSTANT, primary_color = GL_PRIMARY_COLOR, previous = GL_PREVIOUS,
  texture0 = GL_TEXTURE0, texture1 = GL_TEXTURE1,
};
enum class CombineOperand : GLenum {
  src_color = GL_SRC_COLOR, one_minus_src_color = GL_ONE_MINUS_SRC_COLOR,
  src_alpha = GL_SRC_ALPHA, one_minus_src_alpha = GL_ONE_MINUS_SRC_ALPHA,
};
// The base internal format of a texture (GL 3.7.1): which of R, G, B, A
// the texture environment sees (table 3.15/3.16). Texels are stored RGBA8
// with the missing components filled as GL's conversion to RGBA does.
enum class BaseFormat : GLenum {
  alpha = GL_ALPHA, luminance = GL_LUMINANCE, luminance_alpha = GL_LUMINANCE_ALPHA, rgb = GL_RGB, rgba = GL_RGBA,
};

// GL_TEXTURE_ENV of one unit (GL 3.7.12, ES 1.1 table 3.17-3.20).
struct TexEnv {
  EnvMode mode = EnvMode::modulate;
  std::array<double, 4> color{0, 0, 0, 0};  // GL_TEXTURE_ENV_COLOR, clamped
  CombineFunc combine_rgb = CombineFunc::modulate;
  CombineFunc combine_alpha = CombineFunc::modulate;  // no dot3 for alpha
  std::array<CombineSource, 3> src_rgb{CombineSource::texture, CombineSource::previous, CombineSource::constant};
  std::array<CombineSource, 3> src_alpha{CombineSource::texture, CombineSource::previous, CombineSource::constant};
  std::array<CombineOperand, 3> operand_rgb{CombineOperand::src_color, CombineOperand::src_color,
                                            CombineOperand::src_alpha};
  std::array<CombineOperand, 3> operand_alpha{CombineOperand::src_alpha, CombineOperand::src_alpha,
                                              CombineOperand::src_alpha};
  double rgb_scale = 1, alpha_scale = 1;  // 1, 2 or 4
};

using TextureId = uint32_t;  // texture storage of the Rasterizer; 0 = none
inline constexpr TextureId kNoTexture = 0;

// One texture unit as a draw sees it. The sampler parameters are the bound
// object's (GL keeps them per texture object; the front copies them here).
// A unit whose texture is incomplete for its min filter (Rasterizer::texture_complete)
// is disabled, as GL 3.8.10 says.
struct TextureUnit {
  bool enabled = false;  // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP_OES enabled on the unit
  TextureId texture = kNoTexture;
  Filter min_filter = Filter::nearest_mipmap_linear;
  Filter mag_filter = Filter::linear;
  Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
  TexEnv env;
  bool coord_replace = false;  // GL_COORD_REPLACE_OES: point sprites take (s, t) from the point
};

struct StencilState {
  bool enabled = false;
  Compare func = Compare::always;
  int32_t ref = 0;
  uint32_t value_mask = ~0u, write_mask = ~0u;
  StencilOp fail = StencilOp::keep, zfail = StencilOp::keep, zpass = StencilOp::keep;
};

struct BlendState {
  bool enabled = false;
  BlendFactor src_rgb = BlendFactor::one, dst_rgb = BlendFactor::zero;
  BlendFactor src_alpha = BlendFactor::one, dst_alpha = BlendFactor::zero;
  BlendEquation equation_rgb = BlendEquation::add, equation_alpha = BlendEquation::add;
};

struct FogState {
  bool enabled = false;
  FogMode mode = FogMode::exp;
  double density = 1, start = 0, end = 1;
  std::array<double, 4> color{0, 0, 0, 0};
};

// Every per-fragment parameter of a draw.
struct RasterState {
  std::array<TextureUnit, kTexUnits> units;
  FogState fog;
  bool alpha_test = false;
  Compare alpha_func = Compare::always;
  double alpha_ref = 0;  // clamped to [0, 1]
  StencilState stencil;
  bool depth_test = false;
  Compare depth_func = Compare::less;
  bool depth_write = true;  // glDepthMask
  BlendState blend;
  bool logic_op = false;  // GL_COLOR_LOGIC_OP; replaces blending
  LogicOp logic_op_mode = LogicOp::copy;
  std::array<bool, 4> color_write{true, true, true, true};  // glColorMask
  bool scissor_test = false;
  int32_t scissor_x = 0, scissor_y = 0, scissor_width = 0, scissor_height = 0;
  // Flat shading: a triangle takes its colour from vertex 2, a line from
  // vertex 1 (the front passes the provoking vertex's colour there).
  bool flat_shading = false;
  bool point_smooth = false, line_smooth = false;
  bool point_sprite = false;  // GL_POINT_SPRITE_OES
  double line_width = 1;      // clamped by the front to the supported range
  // Multisample is not modelled; GL_SAMPLE_* enables are ignored.
};

// Colour/depth/stencil buffers the fragments go to, in graphics memory.
struct SurfaceDesc {
  uint32_t width = 0, height = 0;
  uint8_t red = 8, green = 8, blue = 8, alpha = 8;  // colour bits (8888, 565, 4444, 5551; 0 = no colour buffer)
  uint8_t depth = 24, stencil = 8;                  // depth 0/16/24/32, stencil 0/8, together <= 32 bits
};

struct ClearRequest {
  bool color = false, depth = false, stencil = false;
  std::array<double, 4> color_value{0, 0, 0, 0};  // clamped to [0, 1]
  double depth_value = 1;                          // clamped to [0, 1]
  int32_t stencil_value = 0;
};

// glDrawTexOES (OES_draw_texture): a window-aligned rectangle at (x, y, z)
// of width x height pixels, with per unit the crop rectangle mapped to
// texture coordinates (s0, t0) at the lower-left and (s1, t1) at the
// upper-right corner; colour and fog are the current ones.
struct DrawTexRect {
  double x = 0, y = 0, z = 0, width = 0, height = 0;
  std::array<double, 4> color{1, 1, 1, 1};
  double fog = 0;
  std::array<std::array<double, 4>, kTexUnits> st{};  // s0, t0, s1, t1 per unit
};

using BackSurfaceId = uint32_t;

// Buffers of a surface that live elsewhere in graphics memory: a framebuffer
// object's attachments (OES_framebuffer_object), a texture level (its RGBA8
// texels are RGBA8888 colour words) or the buffer of a surface used as a
// renderbuffer. An external buffer is neither allocated nor released by the
// surface; the caller keeps it alive while the surface exists.
struct SurfaceBuffers {
  bool color_external = false, depth_external = false;
  uint32_t color_addr = 0, depth_addr = 0;
};

// The rest of a front's T&L for the triangle being rasterised, handed to
// Rasterizer::triangle with window positions only: complete() is called
// before the rasteriser reads any other field of its vertices, and only if
// the triangle covers a pixel centre, so the vertices of fragment-less
// triangles (in a fine mesh, a third of the lit ones) need not be lit.
class DeferredAttributes {
 public:
  // Fills in the colour, texture coordinates, fog and point size of the
  // three vertices (the front's own storage the Vertex references name).
  virtual void complete() = 0;

 protected:
  ~DeferredAttributes() = default;
};

// The back end: owns graphics memory, textures and surfaces; draws into the
// bound surface. Not thread-safe (one per Device).
class Rasterizer {
 public:
  // memory_bytes: size of the linear graphics memory. din_path: base name of
  // the memory-access traces ("" = none): <din_path>.texture.din,
  // <din_path>.color.din and <din_path>.depth.din (docs/SIMDAVID.md).
  // Counts go to *counts (the back fields of OpCounts), which must outlive this.
  // float_colour: every surface keeps a float colour buffer beside its words
  // (read_pixels_float); false: none, and every other result is the same.
  Rasterizer(uint64_t memory_bytes, const std::string& din_path, OpCounts* counts, bool float_colour = true);
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  // Throws std::invalid_argument for bad sizes/bits and std::bad_alloc
  // (std::length_error) when graphics memory is full.
  BackSurfaceId create_surface(const SurfaceDesc& desc);
  // A surface on external buffers (SurfaceBuffers); the others are allocated.
  // Its float colour buffer starts as the colour of the words in memory.
  // Throws std::invalid_argument when an external buffer does not fit in memory.
  BackSurfaceId create_surface(const SurfaceDesc& desc, const SurfaceBuffers& buffers);
  void destroy_surface(BackSurfaceId id);
  void bind_surface(BackSurfaceId id);  // 0: none (everything is dropped)
  const SurfaceDesc* surface() const;   // the bound one, or nullptr

  // deferred: null when the vertices are complete.
  void triangle(const RasterState& state, const Vertex& v0, const Vertex& v1, const Vertex& v2,
                DeferredAttributes* deferred = nullptr);
  void line(const RasterState& state, const Vertex& v0, const Vertex& v1);
  void point(const RasterState& state, const Vertex& v);
  void draw_tex(const RasterState& state, const DrawTexRect& rect);
  // Honours the scissor and the colour/depth/stencil write masks of state.
  void clear(const RasterState& state, const ClearRequest& request);

  // GL_RGBA / GL_UNSIGNED_BYTE of the bound surface's colour buffer, rows
  // bottom-up, pixels outside the surface left untouched in out. The float
  // variant reads the unrounded colour (4 floats per pixel); it throws
  // std::logic_error when the bound surface has no float colour buffer
  // (has_float_colour(): the Rasterizer was made without float_colour).
  void read_pixels(int32_t x, int32_t y, int32_t width, int32_t height, uint8_t* out) const;
  void read_pixels_float(int32_t x, int32_t y, int32_t width, int32_t height, float* out) const;
  bool has_float_colour() const;  // of the bound surface; false without one

  // Texture storage in graphics memory: every level of every face as RGBA8
  // texels (4 bytes, rows bottom-up) at its own address. face: 0 for 2D,
  // 0..5 (+X, -X, +Y, -Y, +Z, -Z) for a cube map (a texture becomes a cube
  // map when a face > 0 is specified). rgba: width*height*4 bytes, or null
  // (zero texels). A 0x0 image removes the level. Throw std::invalid_argument
  // for an unknown id, face, level or size.
  TextureId texture_create();
  void texture_destroy(TextureId id);
  void texture_image(TextureId id, int face, int level, int width, int height, BaseFormat format,
                     const uint8_t* rgba);
  void texture_sub_image(TextureId id, int face, int level, int x, int y, int width, int height,
                         const uint8_t* rgba);
  // Box-filters level 0 of each face down to 1x1 (GL_GENERATE_MIPMAP, glGenerateMipmapOES).
  void texture_generate_mipmap(TextureId id);
  // Complete in GL's sense (3.8.10) for this min filter: level 0 exists and,
  // for a mipmap filter, every level down to 1x1 with halved sizes and one
  // format; a cube map needs six equal square faces.
  bool texture_complete(TextureId id, Filter min_filter) const;
  bool texture_is_cube(TextureId id) const;

  // Graphics-memory addresses (0 if absent), for reports and tests.
  uint32_t texture_level_address(TextureId id, int face, int level) const;
  uint32_t color_address(BackSurfaceId id) const;
  uint32_t depth_address(BackSurfaceId id) const;
  // Flushes the memory traces (also done on destruction).
  void flush_traces();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simdavid
