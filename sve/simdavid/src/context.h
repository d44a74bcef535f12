// The GL state machine of simDavid: every piece of GLES 1.1 state the
// application sets, in group structs named after the spec's state tables,
// plus the back end it draws with. Per-fragment state lives in the
// RasterState the back end receives (one source of truth: the setters store
// there directly); the sampler parameters live in the texture objects and
// are copied into the units at each draw.
//
// The entry points (api_*.cpp) validate their arguments with GL's error
// semantics (the first error sticks until glGetError), then store; draws go
// through the front pipeline (tnl.cpp, clip.cpp, assembly.cpp).
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "front.h"
#include "geometry_trace.h"
#include "huge_pages.h"
#include "linalg.h"
#include "simdavid/raster.h"
#include "simdavid/simdavid.h"

namespace simdavid {

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxClipPlanes = 6;
// Stack depths as Mesa's, so a trace recorded on Mesa never overflows here.
inline constexpr size_t kModelviewDepth = 32, kProjectionDepth = 32, kTextureDepth = 10;
inline constexpr int kMaxTextureSize = 1 << (kMaxTextureLevels - 1);
inline constexpr double kMinPointSize = 1, kMaxPointSize = 255;  // aliased and smooth, as Mesa
inline constexpr double kMinLineWidth = 1, kMaxLineWidth = 255;
inline constexpr int kMaxRenderbufferSize = 4096;  // the largest surface side (make_surface)

struct MatrixStack {
  std::vector<Mat4> stack{Mat4{}};
  size_t max_depth = 1;
  Mat4& top() { return stack.back(); }
  const Mat4& top() const { return stack.back(); }
};

struct TransformState {
  GLenum matrix_mode = GL_MODELVIEW;
  MatrixStack modelview{{Mat4{}}, kModelviewDepth};
  MatrixStack projection{{Mat4{}}, kProjectionDepth};
  std::array<MatrixStack, kTexUnits> texture{MatrixStack{{Mat4{}}, kTextureDepth},
                                             MatrixStack{{Mat4{}}, kTextureDepth}};
  bool normalize = false, rescale_normal = false;
  std::array<Vec4, kMaxClipPlanes> clip_plane{};  // eye coordinates (transformed at glClipPlane)
  std::array<bool, kMaxClipPlanes> clip_enabled{};
  // OES_matrix_palette: GL_MATRIX_PALETTE_OES, the palette (no stacks: a
  // push in MATRIX_PALETTE_OES mode overflows) and glCurrentPaletteMatrixOES.
  bool palette_enabled = false;
  std::array<MatrixStack, kMaxPaletteMatrices> palette{};
  int current_palette = 0;
};

struct ViewportState {
  int32_t x = 0, y = 0, width = 0, height = 0;
  double near = 0, far = 1;  // glDepthRange, clamped to [0, 1]
};

struct Light {
  Vec4 ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
  Vec4 position{0, 0, 1, 0};          // eye coordinates
  std::array<double, 3> spot_direction{0, 0, -1};  // eye coordinates
  double spot_exponent = 0, spot_cutoff = 180;
  double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
};

struct Material {
  Vec4 ambient{0.2, 0.2, 0.2, 1}, diffuse{0.8, 0.8, 0.8, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
  double shininess = 0;
};

struct LightingState {
  bool enabled = false;
  bool two_side = false;
  bool color_material = false;  // ES 1.1: AMBIENT_AND_DIFFUSE of both faces track the colour
  Vec4 model_ambient{0.2, 0.2, 0.2, 1};
  std::array<Light, kMaxLights> light{};
  std::array<bool, kMaxLights> light_enabled{};
  std::array<Material, 2> material{};  // front, back
  GLenum shade_model = GL_SMOOTH;
};

struct CurrentState {
  Vec4 color{1, 1, 1, 1};
  std::array<double, 3> normal{0, 0, 1};
  std::array<Vec4, kTexUnits> texcoord{Vec4{0, 0, 0, 1}, Vec4{0, 0, 0, 1}};
};

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;  // an offset when buffer != 0
  GLuint buffer = 0;
};

struct ArrayState {
  ClientArray vertex, normal{false, 3}, color, point_size{false, 1};
  std::array<ClientArray, kTexUnits> texcoord{};
  // OES_matrix_palette's arrays, with the extension's initial size 0.
  ClientArray matrix_index{false, 0, GL_UNSIGNED_BYTE}, weight{false, 0, GL_FIXED};
  int client_active = 0;
  GLuint array_buffer = 0, element_buffer = 0;
};

struct BufferObject {
  bool bound = false;  // glIsBuffer: an object once bound, as textures
  std::vector<uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
};

// One level of one face as specified (for GL's consistency rules and
// glTexSubImage2D/glCopyTexSubImage2D checks); texels live in the back end.
struct LevelInfo {
  int width = 0, height = 0;
  GLenum format = 0;  // 0: not specified
};

struct TextureObject {
  TextureId storage = kNoTexture;
  // 0 until first bound (glIsTexture is FALSE for a generated, never bound
  // name, as in Mesa): then GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP_OES.
  GLenum target = 0;
  Filter min_filter = Filter::nearest_mipmap_linear, mag_filter = Filter::linear;
  Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
  bool generate_mipmap = false;
  std::array<GLint, 4> crop_rect{0, 0, 0, 0};  // GL_TEXTURE_CROP_RECT_OES (draw texture)
  std::array<std::array<LevelInfo, kMaxTextureLevels>, 6> level{};
};

struct TextureState {
  int active = 0;
  std::array<bool, kTexUnits> enabled_2d{}, enabled_cube{};
  std::array<GLuint, kTexUnits> bound_2d{}, bound_cube{};
  // Name 0 is the default texture of each target, kept apart from named ones.
  std::map<GLuint, TextureObject> objects;
  TextureObject default_2d, default_cube;
  // OES_texture_cube_map texture coordinate generation, per unit.
  std::array<bool, kTexUnits> texgen_enabled{};
  std::array<GLenum, kTexUnits> texgen_mode{GL_REFLECTION_MAP_OES, GL_REFLECTION_MAP_OES};
};

struct PointState {
  double size = 1;
  double size_min = 0, size_max = kMaxPointSize, fade_threshold = 1;
  std::array<double, 3> attenuation{1, 0, 0};
};

struct PolygonState {
  bool cull = false;
  GLenum cull_face = GL_BACK, front_face = GL_CCW;
  bool offset_fill = false;
  double offset_factor = 0, offset_units = 0;
};

struct HintState {
  GLenum perspective = GL_DONT_CARE, point_smooth = GL_DONT_CARE, line_smooth = GL_DONT_CARE,
         fog = GL_DONT_CARE, generate_mipmap = GL_DONT_CARE;
};

// State the back end does not model but GL must store and report.
struct MiscState {
  GLint pack_alignment = 4, unpack_alignment = 4;
  bool dither = true, multisample = true, sample_alpha_to_coverage = false, sample_alpha_to_one = false,
       sample_coverage = false;
  double sample_coverage_value = 1;
  bool sample_coverage_invert = false;
};

// OES_framebuffer_object (with OES_packed_depth_stencil, OES_depth24,
// OES_stencil8, OES_rgb8_rgba8). A renderbuffer's storage is a back-end
// surface holding only that buffer; a framebuffer object renders through a
// back-end surface on its attachments' memory (a texture level or a
// renderbuffer's buffer), built at the first use after they changed
// (api_fbo.cpp), so every access has the attachment's real address.
struct Renderbuffer {
  bool bound = false;  // glIsRenderbufferOES: an object once bound
  GLenum internal_format = GL_RGBA4_OES;
  BackSurfaceId storage = 0;  // 0: no storage (never specified, or 0x0)
  SurfaceDesc desc;           // of the storage
};

struct Attachment {
  GLenum type = GL_NONE_OES;  // GL_RENDERBUFFER_OES, GL_TEXTURE or GL_NONE_OES
  GLuint name = 0;
  int face = 0;  // cube map face 0..5 (+X, -X, +Y, -Y, +Z, -Z); 0 for 2D
  GLenum texture_target = 0;  // GL_TEXTURE_2D or the cube face's target
};

// The surface a framebuffer object draws through and what it was built
// from; rebuilt when the attachments resolve differently.
struct TargetKey {
  SurfaceDesc desc;
  SurfaceBuffers buffers;
  bool operator==(const TargetKey& o) const {
    const SurfaceDesc& a = desc;
    const SurfaceDesc& b = o.desc;
    return a.width == b.width && a.height == b.height && a.red == b.red && a.green == b.green && a.blue == b.blue &&
           a.alpha == b.alpha && a.depth == b.depth && a.stencil == b.stencil &&
           buffers.color_addr == o.buffers.color_addr &&
           buffers.depth_addr == o.buffers.depth_addr && buffers.color_external == o.buffers.color_external &&
           buffers.depth_external == o.buffers.depth_external;
  }
};

struct Framebuffer {
  bool bound = false;  // glIsFramebufferOES
  Attachment color, depth, stencil;
  BackSurfaceId target = 0;  // 0 until complete and used
  TargetKey key;
};

struct FramebufferState {
  std::map<GLuint, Framebuffer> framebuffers;
  std::map<GLuint, Renderbuffer> renderbuffers;
  GLuint bound = 0;  // 0: the surface made current (the window-system framebuffer)
  GLuint bound_renderbuffer = 0;
};

class Context {
 public:
  explicit Context(const Options& options);
  ~Context();

  // GL error semantics: the first error recorded stays until glGetError.
  void error(GLenum e) {
    if (error_ == GL_NO_ERROR) error_ = e;
  }
  GLenum take_error() {
    const GLenum e = error_;
    error_ = GL_NO_ERROR;
    return e;
  }

  TransformState transform;
  ViewportState viewport;
  LightingState lighting;
  CurrentState current;
  ArrayState arrays;
  TextureState textures;
  PointState point;
  PolygonState polygon;
  HintState hints;
  MiscState misc;
  RasterState raster_state;  // every per-fragment parameter (simdavid/raster.h)
  ClearRequest clear_values;  // glClearColor/Depth/Stencil; the buffer flags are set per glClear
  std::map<GLuint, BufferObject> buffers;
  FramebufferState fbo;

  OpCounts counts;
  Rasterizer raster;
  GeometryTrace geometry_trace;

  // Scratch of the draw path, grown to the largest draw and then reused.
  std::vector<FrontVertex, HugePageAllocator<FrontVertex>> vertex_cache;
  std::vector<uint32_t, HugePageAllocator<uint32_t>> order_cache;  // 3 per triangle: 2.4 MB for 202752
  std::vector<uint32_t> element_cache;  // a sparse draw's array element per vertex slot
  // Per-vertex outcode and progress of the current draw (assembly.cpp).
  std::vector<uint32_t> outcode_cache;
  uint64_t draw_index = 0;   // draws since the device was made (geometry trace, reports)
  uint64_t frame_index = 0;  // swaps since the device was made

  // Surfaces of the Device (id -> back-end surface) and the bound one.
  std::map<SurfaceId, BackSurfaceId> surfaces;
  SurfaceId next_surface = 1, bound_surface = kNoSurface;
  bool viewport_initialised = false;
  // The back-end surface the rasterizer draws into: the bound surface's, a
  // framebuffer object's, or 0. Changed only through bind_back.
  BackSurfaceId back_bound = 0;
  void bind_back(BackSurfaceId id) {
    raster.bind_surface(id);
    back_bound = id;
  }
  // Destroys a back-end surface, unbinding it first when bound.
  void destroy_back(BackSurfaceId id) {
    if (back_bound == id) bind_back(0);
    raster.destroy_surface(id);
  }

  MatrixStack& current_stack();
  TextureObject& bound_texture(GLenum target);  // target: GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP_OES
  const TextureObject* texture_for_unit(int unit) const;  // the object a draw samples on `unit` (or nullptr)
  BufferObject* bound_buffer(GLenum target);    // nullptr if none bound or target invalid

 private:
  GLenum error_ = GL_NO_ERROR;
};

// The device made current last (dispatch()'s functions act on it); nullptr
// when none. Set by Device::make_current.
Context* current_context();
void set_current_context(Context* c);

}  // namespace simdavid
