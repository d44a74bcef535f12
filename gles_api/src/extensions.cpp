// The extension table and glGetString. Every GL extension the stack knows
// is one row here with a "complete" flag; GL_EXTENSIONS lists exactly the
// complete ones, in table order, and nothing else names extensions. An
// owner flips the flag when the extension is implemented and tested; the
// string is built at compile time, so the table costs no initialisation.
#include <GLES/gl.h>

#include <array>
#include <cstddef>

#include "context.h"
#include "setters.h"

namespace gles {

namespace {

struct Extension {
  const char* name;
  bool complete;
};

// Alphabetical; the owner of each is in .coord (state, geom, tex).
constexpr Extension kExtensions[] = {
    {"GL_EXT_read_format_bgra", true},
    {"GL_OES_blend_equation_separate", true},
    {"GL_OES_blend_func_separate", true},
    {"GL_OES_blend_subtract", true},
    {"GL_OES_byte_coordinates", true},
    {"GL_OES_compressed_ETC1_RGB8_texture", true},
    {"GL_OES_compressed_paletted_texture", true},
    {"GL_OES_depth24", true},
    {"GL_OES_draw_texture", true},
    {"GL_OES_element_index_uint", true},
    {"GL_OES_fixed_point", true},
    {"GL_OES_framebuffer_object", true},
    {"GL_OES_matrix_get", true},
    {"GL_OES_matrix_palette", true},
    {"GL_OES_packed_depth_stencil", true},
    {"GL_OES_point_size_array", true},
    {"GL_OES_point_sprite", true},
    {"GL_OES_query_matrix", true},
    {"GL_OES_read_format", true},
    {"GL_OES_single_precision", true},
    {"GL_OES_stencil8", true},
    {"GL_OES_stencil_wrap", true},
    {"GL_OES_texture_cube_map", true},
    {"GL_OES_texture_env_crossbar", true},
};

constexpr size_t name_length(const char* s) {
  size_t n = 0;
  while (s[n]) ++n;
  return n;
}

constexpr size_t extension_string_bytes() {
  size_t n = 1;  // the terminator
  for (const Extension& e : kExtensions)
    if (e.complete) n += name_length(e.name) + 1;  // and a separating space
  return n;
}

// The complete names separated by single spaces.
constexpr auto kExtensionString = [] {
  std::array<char, extension_string_bytes()> s{};
  size_t at = 0;
  for (const Extension& e : kExtensions) {
    if (!e.complete) continue;
    if (at) s[at++] = ' ';
    for (const char* c = e.name; *c; ++c) s[at++] = *c;
  }
  s[at] = '\0';
  return s;
}();

}  // namespace

}  // namespace gles

extern "C" {

GL_API const GLubyte* GL_APIENTRY glGetString(GLenum name) {
  GLES_CONTEXT_OR_RETURN(nullptr);
  const char* s = nullptr;
  switch (name) {
    case GL_VENDOR: s = "emDavid project"; break;
    case GL_RENDERER: s = "emDavid fixed-function rasterizer"; break;
    case GL_VERSION: s = "OpenGL ES-CM 1.1 emDavid"; break;  // the profile prefix the spec requires
    case GL_EXTENSIONS: s = gles::kExtensionString.data(); break;
    default: gles::set_error(*ctx, GL_INVALID_ENUM); return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

}  // extern "C"
