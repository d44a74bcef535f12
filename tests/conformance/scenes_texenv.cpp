// Texture environment scenes: the five classic modes on each base format,
// COMBINE (every RGB and alpha function, operands, sources, scales), DOT3,
// two units, the crossbar and cube-map environment mapping with texgen.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "gl_ext.h"
#include "scene_util.h"

namespace conform {
namespace {

const GLubyte kCorners[4][4] = {{255, 40, 40, 255}, {40, 255, 40, 128}, {40, 40, 255, 200}, {255, 255, 255, 0}};

// A textured quad with the corner colours, texture coordinates on both
// units (unit 1 sees the texture twice).
void quad_tex_colors(float x0, float y0, float x1, float y1) {
  const GLfloat st0[] = {0, 0, 1, 0, 0, 1, 1, 1};
  const GLfloat st1[] = {0, 0, 2, 0, 0, 2, 2, 2};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, kCorners);
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, st1);
  glClientActiveTexture(GL_TEXTURE0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, st0);
  rect(x0, y0, x1, y1);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glDisableClientState(GL_COLOR_ARRAY);
}

// An 8x8 texture of `format` from the test pattern (RGBA, RGB, LA, L, A).
void pattern_texture(GLenum format) {
  std::vector<uint8_t> rgba(8 * 8 * 4), out;
  fill_pattern(8, 8, rgba.data());
  for (size_t i = 0; i < 64; ++i) {
    const uint8_t* p = &rgba[i * 4];
    if (format == GL_RGBA) out.insert(out.end(), p, p + 4);
    if (format == GL_RGB) out.insert(out.end(), p, p + 3);
    if (format == GL_LUMINANCE_ALPHA) out.insert(out.end(), {p[0], p[3]});
    if (format == GL_LUMINANCE) out.push_back(p[1]);
    if (format == GL_ALPHA) out.push_back(p[3]);
  }
  make_texture(8, 8, format, GL_UNSIGNED_BYTE, out.data());
}

// The five classic modes as columns, for one base format; the env colour
// (used by BLEND) is set so that it shows.
void env_modes(const Frame& f, GLenum format) {
  clear_frame(0.3f, 0.3f, 0.3f);
  ortho_pixels(f);
  pattern_texture(format);
  glEnable(GL_TEXTURE_2D);
  const GLfloat env_color[] = {0.2f, 0.6f, 0.9f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  const GLenum modes[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  for (int i = 0; i < 5; ++i) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(modes[i]));
    // 8 pixels for the 8 texels of a row: every pixel centre is a texel centre.
    quad_tex_colors(static_cast<float>(i * 12), 0, static_cast<float>(i * 12 + 8), 64);
  }
}
void env_rgba(const Frame& f) { env_modes(f, GL_RGBA); }
void env_rgb(const Frame& f) { env_modes(f, GL_RGB); }
void env_luminance_alpha(const Frame& f) { env_modes(f, GL_LUMINANCE_ALPHA); }
void env_luminance(const Frame& f) { env_modes(f, GL_LUMINANCE); }
void env_alpha(const Frame& f) { env_modes(f, GL_ALPHA); }

void combine(GLenum rgb, GLenum alpha) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(rgb));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(alpha));
}

void sources(GLenum s0, GLenum s1, GLenum s2) {
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, static_cast<GLint>(s0));
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, static_cast<GLint>(s1));
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_RGB, static_cast<GLint>(s2));
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA, static_cast<GLint>(s0));
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, static_cast<GLint>(s1));
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_ALPHA, static_cast<GLint>(s2));
}

// Every COMBINE_RGB function (with the matching alpha function where one
// exists) as a column: texture, primary colour and constant as sources.
void combine_functions(const Frame& f) {
  clear_frame(0.3f, 0.3f, 0.3f);
  ortho_pixels(f);
  pattern_texture(GL_RGBA);
  glEnable(GL_TEXTURE_2D);
  const GLfloat constant[] = {0.5f, 0.25f, 0.75f, 0.6f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  const GLenum fns[][2] = {{GL_REPLACE, GL_REPLACE}, {GL_MODULATE, GL_MODULATE}, {GL_ADD, GL_ADD},
                           {GL_ADD_SIGNED, GL_ADD_SIGNED}, {GL_INTERPOLATE, GL_INTERPOLATE},
                           {GL_SUBTRACT, GL_SUBTRACT}};
  for (int i = 0; i < 6; ++i) {
    combine(fns[i][0], fns[i][1]);
    sources(GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    quad_tex_colors(static_cast<float>(i * 10), 0, static_cast<float>(i * 10 + 8), 64);
  }
}

// Operands (ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA) and the
// RGB_SCALE / ALPHA_SCALE of 2 and 4, with the results clamped.
void combine_operands_scale(const Frame& f) {
  clear_frame(0.3f, 0.3f, 0.3f);
  ortho_pixels(f);
  pattern_texture(GL_RGBA);
  glEnable(GL_TEXTURE_2D);
  combine(GL_MODULATE, GL_MODULATE);
  sources(GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
  const GLenum ops[][2] = {{GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA}, {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
                           {GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA}, {GL_SRC_COLOR, GL_SRC_ALPHA}};
  const float scales[] = {1, 2, 4, 2};
  for (int i = 0; i < 4; ++i) {
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, static_cast<GLint>(ops[i][0]));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, static_cast<GLint>(i == 3 ? GL_ONE_MINUS_SRC_COLOR : GL_SRC_COLOR));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, static_cast<GLint>(ops[i][1]));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, static_cast<GLint>(i == 3 ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA));
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scales[i]);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scales[3 - i]);
    quad_tex_colors(static_cast<float>(i * 16), 0, static_cast<float>(i * 16 + 8), 64);
  }
}

// DOT3_RGB and DOT3_RGBA of a normal-map texture with the primary colour as
// the light vector (both biased by 0.5 as the spec has it).
void combine_dot3(const Frame& f) {
  clear_frame(0.3f, 0.3f, 0.3f);
  ortho_pixels(f);
  std::vector<GLubyte> normals;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const float nx = (static_cast<float>(x) - 3.5f) / 5, ny = (static_cast<float>(y) - 3.5f) / 5;
      const float nz = std::sqrt(std::max(0.0f, 1 - nx * nx - ny * ny));
      normals.insert(normals.end(), {static_cast<GLubyte>((nx * 0.5f + 0.5f) * 255),
                                     static_cast<GLubyte>((ny * 0.5f + 0.5f) * 255),
                                     static_cast<GLubyte>((nz * 0.5f + 0.5f) * 255), 200});
    }
  make_texture(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, normals.data());
  glEnable(GL_TEXTURE_2D);
  combine(GL_DOT3_RGB, GL_REPLACE);
  sources(GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
  glColor4f(0.7f, 0.8f, 0.9f, 1);
  rect_tex(0, 0, 32, 64);
  combine(GL_DOT3_RGBA, GL_REPLACE);
  glColor4f(0.5f, 0.5f, 1.0f, 1);
  rect_tex(32, 0, 64, 64);
}

// Two units: MODULATE of two textures with their own coordinates, then
// unit 1 COMBINE INTERPOLATE between PREVIOUS and its texture by the
// constant alpha, then unit 1 ADD on an RGB texture.
void multitexture(const Frame& f, int variant) {
  clear_frame(0.3f, 0.3f, 0.3f);
  ortho_pixels(f);
  glActiveTexture(GL_TEXTURE0);
  pattern_texture(GL_RGBA);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  const GLubyte a[4] = {255, 255, 255, 255}, b[4] = {255, 160, 0, 100};
  make_checker(8, 2, a, b);
  glEnable(GL_TEXTURE_2D);
  if (variant == 0) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  } else {
    const GLfloat constant[] = {0, 0, 0, 0.3f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    combine(GL_INTERPOLATE, GL_MODULATE);
    sources(GL_PREVIOUS, GL_TEXTURE, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  }
  glActiveTexture(GL_TEXTURE0);
  quad_tex_colors(0, 0, 64, 64);
}
void multitex_modulate(const Frame& f) { multitexture(f, 0); }
void multitex_interpolate(const Frame& f) { multitexture(f, 1); }

// OES_texture_env_crossbar: unit 0 combines TEXTURE1 (the other unit's
// texture) with its own.
void crossbar(const Frame& f) {
  clear_frame(0.3f, 0.3f, 0.3f);
  ortho_pixels(f);
  glActiveTexture(GL_TEXTURE1);
  const GLubyte a[4] = {255, 255, 255, 255}, b[4] = {0, 100, 255, 255};
  make_checker(8, 2, a, b);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE0);
  pattern_texture(GL_RGBA);
  glEnable(GL_TEXTURE_2D);
  combine(GL_MODULATE, GL_REPLACE);
  sources(GL_TEXTURE1, GL_TEXTURE0, GL_PRIMARY_COLOR);
  quad_tex_colors(0, 0, 64, 64);
}

// A cube map whose faces have distinct colours with a gradient, on a
// sphere with REFLECTION_MAP or NORMAL_MAP texgen (environment mapping),
// or (mode 0) with the eye-space normal given as explicit (s, t, r).
void cube_map(const Frame& f, GLint mode) {
  clear_frame(0, 0, 0);
  if (mode && !ext.glTexGeniOES) return scene_fail("glTexGeniOES unavailable");
  perspective(f, 40, 1, 10);
  glTranslatef(0, 0, -3.2f);
  glRotatef(25, 1, 1, 0);
  glEnable(GL_DEPTH_TEST);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP_OES, t);
  const GLubyte face_colors[6][3] = {{255, 0, 0}, {0, 255, 255}, {0, 255, 0}, {255, 0, 255}, {0, 0, 255}, {255, 255, 0}};
  for (int face = 0; face < 6; ++face) {
    std::vector<GLubyte> texels;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
        texels.insert(texels.end(), {static_cast<GLubyte>(face_colors[face][0] * (4 + x) / 12),
                                     static_cast<GLubyte>(face_colors[face][1] * (4 + y) / 12),
                                     static_cast<GLubyte>(face_colors[face][2] * (12 - x) / 12), 255});
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES + static_cast<GLenum>(face), 0, GL_RGBA, 8, 8, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, texels.data());
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_CUBE_MAP_OES);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  if (mode) {
    ext.glTexGeniOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, mode);
    glEnable(GL_TEXTURE_GEN_STR_OES);
    draw_sphere(32, 20);
    return;
  }
  // The texture matrix takes the object normal (= position on the unit
  // sphere, sent as s, t, r) to eye space, as NORMAL_MAP would.
  GLfloat modelview[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, modelview);
  modelview[12] = modelview[13] = modelview[14] = 0;
  glMatrixMode(GL_TEXTURE);
  glLoadMatrixf(modelview);
  glMatrixMode(GL_MODELVIEW);
  draw_sphere(32, 20, true);
}
void cube_explicit(const Frame& f) { cube_map(f, 0); }
void cube_reflection(const Frame& f) { cube_map(f, GL_REFLECTION_MAP_OES); }
void cube_normal(const Frame& f) { cube_map(f, GL_NORMAL_MAP_OES); }

const Scene kScenes[] = {
    {.name = "env_modes_rgba", .features = "tex_env", .draw = env_rgba, .tolerance = &kSmooth},
    {.name = "env_modes_rgb", .features = "tex_env", .draw = env_rgb, .tolerance = &kSmooth},
    {.name = "env_modes_luminance_alpha", .features = "tex_env", .draw = env_luminance_alpha,
     .tolerance = &kSmooth},
    {.name = "env_modes_luminance", .features = "tex_env", .draw = env_luminance, .tolerance = &kSmooth},
    {.name = "env_modes_alpha", .features = "tex_env", .draw = env_alpha, .tolerance = &kSmooth},
    {.name = "combine_functions", .features = "tex_combine", .draw = combine_functions, .tolerance = &kSmooth},
    {.name = "combine_operands_scale", .features = "tex_combine", .draw = combine_operands_scale,
     .tolerance = &kSmooth},
    {.name = "combine_dot3", .features = "tex_combine", .draw = combine_dot3, .tolerance = &kSmooth},
    {.name = "multitex_modulate", .features = "multitexture tex_env", .draw = multitex_modulate,
     .tolerance = &kSmooth},
    {.name = "multitex_interpolate", .features = "multitexture tex_combine", .draw = multitex_interpolate,
     .tolerance = &kSmooth},
    {.name = "env_crossbar", .features = "oes_crossbar multitexture tex_combine", .draw = crossbar,
     .tolerance = &kSmooth, .extension = "GL_OES_texture_env_crossbar"},
    {.name = "cube_map_reflection", .features = "oes_cube_map", .draw = cube_reflection,
     .tolerance = &kTexFiltered, .extension = "GL_OES_texture_cube_map"},
    {.name = "cube_map_normal", .features = "oes_cube_map", .draw = cube_normal, .tolerance = &kTexFiltered,
     .extension = "GL_OES_texture_cube_map"},
    {.name = "cube_map_explicit_str", .features = "oes_cube_map", .draw = cube_explicit,
     .tolerance = &kTexFiltered, .extension = "GL_OES_texture_cube_map"},
};

}  // namespace

std::span<const Scene> texenv_scenes() { return kScenes; }

}  // namespace conform
