// Context construction and the lookups every entry point shares.
#include "context.h"

namespace simdavid {

namespace {
thread_local Context* g_current = nullptr;
}  // namespace

Context* current_context() { return g_current; }
void set_current_context(Context* c) { g_current = c; }

Context::Context(const Options& options)
    : raster(options.memory_bytes, options.memory_trace_path, &counts, options.float_colour),
      geometry_trace(options.geometry_trace_path) {
  lighting.light[0].diffuse = {1, 1, 1, 1};
  lighting.light[0].specular = {1, 1, 1, 1};
  textures.default_2d.target = GL_TEXTURE_2D;
  textures.default_cube.target = GL_TEXTURE_CUBE_MAP_OES;
}

Context::~Context() = default;

MatrixStack& Context::current_stack() {
  switch (transform.matrix_mode) {
    case GL_PROJECTION: return transform.projection;
    case GL_TEXTURE: return transform.texture[textures.active];
    case GL_MATRIX_PALETTE_OES: return transform.palette[transform.current_palette];
    default: return transform.modelview;
  }
}

TextureObject& Context::bound_texture(GLenum target) {
  const int u = textures.active;
  const bool cube = target == GL_TEXTURE_CUBE_MAP_OES;
  const GLuint name = cube ? textures.bound_cube[u] : textures.bound_2d[u];
  if (name == 0) return cube ? textures.default_cube : textures.default_2d;
  return textures.objects[name];
}

const TextureObject* Context::texture_for_unit(int unit) const {
  // GL 3.8.15: a cube map enabled on a unit takes precedence over 2D.
  const bool cube = textures.enabled_cube[unit];
  if (!cube && !textures.enabled_2d[unit]) return nullptr;
  const GLuint n = cube ? textures.bound_cube[unit] : textures.bound_2d[unit];
  if (n == 0) return cube ? &textures.default_cube : &textures.default_2d;
  auto it = textures.objects.find(n);
  return it == textures.objects.end() ? nullptr : &it->second;
}

BufferObject* Context::bound_buffer(GLenum target) {
  GLuint name = 0;
  if (target == GL_ARRAY_BUFFER)
    name = arrays.array_buffer;
  else if (target == GL_ELEMENT_ARRAY_BUFFER)
    name = arrays.element_buffer;
  if (name == 0) return nullptr;
  auto it = buffers.find(name);
  return it == buffers.end() ? nullptr : &it->second;
}

}  // namespace simdavid
