// Per-fragment scenes: fog, alpha test, stencil (functions, operations,
// wrap), depth (functions, mask), blending (every factor, subtract,
// separate), dither, logic op, sample coverage, read-back formats, hints.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "gl_ext.h"
#include "scene_util.h"

namespace conform {
namespace {

// A floor receding from z = -1 to z = -12 under fog of `mode`.
void fog_scene(const Frame& f, GLint mode) {
  clear_frame(0.1f, 0.1f, 0.1f);
  perspective(f, 60, 0.5f, 20);
  glEnable(GL_FOG);
  glFogf(GL_FOG_MODE, static_cast<GLfloat>(mode));
  const GLfloat fog_color[] = {0.7f, 0.75f, 0.8f, 1};
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogf(GL_FOG_START, 2);
  glFogf(GL_FOG_END, 11);
  glFogf(GL_FOG_DENSITY, mode == GL_EXP ? 0.2f : 0.12f);
  glTranslatef(0, -1, 0);
  glRotatef(-90, 1, 0, 0);
  // The floor in 1x1 tiles: the spec lets fog be computed per vertex, and
  // ours is (Mesa's per fragment), so the tiles keep the per-vertex
  // approximation close; a colour checker shows where each tile lands.
  for (int j = 1; j < 12; ++j)
    for (int i = -3; i < 3; ++i) {
      const GLubyte v = ((i + j) & 1) ? 230 : 90;
      glColor4ub(v, static_cast<GLubyte>(255 - v), 120, 255);
      rect(static_cast<float>(i), static_cast<float>(j), static_cast<float>(i + 1), static_cast<float>(j + 1));
    }
  glLoadIdentity();
  glColor4f(1, 0.5f, 0, 1);
  glTranslatef(0.4f, 0.3f, -3);
  rect(-0.3f, -0.3f, 0.3f, 0.3f);
}
void fog_linear(const Frame& f) { fog_scene(f, GL_LINEAR); }
void fog_exp(const Frame& f) { fog_scene(f, GL_EXP); }
void fog_exp2(const Frame& f) { fog_scene(f, GL_EXP2); }

// Columns of constant alpha (x * 17) under each of the 8 alpha functions,
// one per row. The reference 0.5 lies between two byte values, so the
// comparison has no rounding tie; EQUAL compares with 136/255 exactly.
void alpha_test(const Frame& f) {
  clear_frame(0, 0, 77.0f / 255);
  ortho_pixels(f);
  glEnable(GL_ALPHA_TEST);
  const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  for (int i = 0; i < 8; ++i) {
    glAlphaFunc(funcs[i], i == 2 ? 136.0f / 255.0f : 0.5f);
    // Pixel-aligned columns of constant alpha, so the test sees exact bytes.
    for (int x = 0; x < 16; ++x) {
      glColor4ub(255, static_cast<GLubyte>(x * 16), 0, static_cast<GLubyte>(x * 17));
      rect(static_cast<float>(x * 4), static_cast<float>(i * 8), static_cast<float>(x * 4 + 4),
           static_cast<float>(i * 8 + 7));
    }
  }
}

// Stencil operations: overlapping rectangles with each stencil op, then the
// stencil value visualised by EQUAL tests for values 0..5.
void stencil_ops(const Frame& f, bool wrap) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_STENCIL_TEST);
  glClearStencil(wrap ? 0 : 2);
  glClear(GL_STENCIL_BUFFER_BIT);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 4, 0xff);
  const GLenum ops[] = {static_cast<GLenum>(wrap ? GL_INCR_WRAP_OES : GL_INCR),
                        static_cast<GLenum>(wrap ? GL_DECR_WRAP_OES : GL_DECR), GL_REPLACE, GL_INVERT, GL_ZERO,
                        GL_KEEP};
  for (int i = 0; i < 6; ++i) {
    glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
    const float x = static_cast<float>(i * 10);
    rect(x, 0, x + 10, 64);
    rect(x, 16, x + 10, 48);  // twice where they overlap
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  const GLuint values[] = {0, 1, 2, 3, 4, 0xfb, 0xfc, 0xfd, 0xfe, 0xff};
  for (int k = 0; k < 10; ++k) {
    glStencilFunc(GL_EQUAL, static_cast<GLint>(values[k]), 0xff);
    glColor4ub(static_cast<GLubyte>(25 * k), static_cast<GLubyte>(255 - 25 * k), static_cast<GLubyte>(k * 97), 255);
    rect(0, 0, 64, 64);
  }
}
void stencil_operations(const Frame& f) { stencil_ops(f, false); }
void stencil_wrap(const Frame& f) { stencil_ops(f, true); }

// The 8 stencil functions with a reference and value mask against a ramp of
// stencil values written by REPLACE; also the write mask.
void stencil_funcs(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  for (int x = 0; x < 8; ++x) {
    glStencilFunc(GL_ALWAYS, x * 3, 0xff);
    glStencilMask(x == 7 ? 0x0f : 0xff);  // column 7 writes only the low bits of 21
    rect(static_cast<float>(x * 8), 0, static_cast<float>(x * 8 + 8), 64);
  }
  glStencilMask(0xff);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  for (int i = 0; i < 8; ++i) {
    glStencilFunc(funcs[i], 9, i == 6 ? 0x0c : 0xff);
    glColor4ub(static_cast<GLubyte>(30 * i), 200, static_cast<GLubyte>(255 - 30 * i), 255);
    rect(0, static_cast<float>(i * 8), 64, static_cast<float>(i * 8 + 7));
  }
}

// The 8 depth functions: a reference quad at depth 0.5, then per row a
// quad whose depth steps across 0.5 (pixel-aligned columns of constant z).
void depth_funcs(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor4ub(77, 77, 77, 255);
  rect(0, 0, 64, 64, 0);  // window z 0.5
  const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  glDepthMask(GL_FALSE);
  for (int i = 0; i < 8; ++i) {
    glDepthFunc(funcs[i]);
    for (int x = 0; x < 3; ++x) {
      glColor4ub(static_cast<GLubyte>(80 * x + 60), static_cast<GLubyte>(30 * i), 200, 255);
      rect(static_cast<float>(x * 21), static_cast<float>(i * 8), static_cast<float>(x * 21 + 21),
           static_cast<float>(i * 8 + 7), 0.5f - 0.5f * static_cast<float>(x));
    }
  }
}

// Depth writes off for one quad, on for another, on intersecting quads.
void depth_mask(const Frame& f) {
  clear_frame(0, 0, 0);
  perspective(f, 50, 1, 10);
  glEnable(GL_DEPTH_TEST);
  glTranslatef(0, 0, -3);
  glPushMatrix();
  glRotatef(40, 0, 1, 0);
  glDepthMask(GL_FALSE);
  glColor4f(1, 0, 0, 1);
  rect(-1, -1, 1, 0.2f);
  glDepthMask(GL_TRUE);
  glColor4f(0, 1, 0, 1);
  rect(-1, -0.2f, 1, 1);
  glPopMatrix();
  glRotatef(-40, 0, 1, 0);
  glColor4f(0, 0.4f, 1, 1);
  rect(-1, -1, 1, 1);
}

// A grid of every source factor (rows) by every destination factor
// (columns) over a two-colour background.
void blend_factors(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  const GLubyte bg[4][4] = {{40, 200, 120, 80}, {220, 60, 20, 200}, {90, 90, 250, 160}, {250, 250, 250, 255}};
  rect_colors(0, 0, 64, 64, bg);
  glEnable(GL_BLEND);
  const GLenum src[] = {GL_ZERO, GL_ONE, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA,
                        GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};
  const GLenum dst[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                        GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA};
  glColor4ub(200, 120, 60, 150);
  for (int s = 0; s < 9; ++s)
    for (int d = 0; d < 8; ++d) {
      glBlendFunc(src[s], dst[d]);
      rect(static_cast<float>(d * 8), static_cast<float>(s * 7), static_cast<float>(d * 8 + 7),
           static_cast<float>(s * 7 + 6));
    }
}

// OES_blend_subtract: ADD, SUBTRACT and REVERSE_SUBTRACT columns.
void blend_subtract(const Frame& f) {
  clear_frame(0.5f, 0.4f, 0.3f);
  ortho_pixels(f);
  if (!ext.glBlendEquationOES) return scene_fail("glBlendEquationOES unavailable");
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  const GLenum eqs[] = {GL_FUNC_ADD_OES, GL_FUNC_SUBTRACT_OES, GL_FUNC_REVERSE_SUBTRACT_OES};
  const GLubyte c[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 128}, {0, 0, 255, 255}, {128, 128, 128, 0}};
  for (int i = 0; i < 3; ++i) {
    ext.glBlendEquationOES(eqs[i]);
    rect_colors(static_cast<float>(i * 21), 0, static_cast<float>(i * 21 + 20), 64, c);
  }
}

// OES_blend_func_separate and OES_blend_equation_separate: RGB and alpha
// blended differently (the alpha lands in the RGBA8888 frame).
void blend_separate(const Frame& f) {
  clear_frame(0.2f, 0.4f, 0.6f);
  glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  ortho_pixels(f);
  if (!ext.glBlendFuncSeparateOES || !ext.glBlendEquationSeparateOES)
    return scene_fail("glBlendFuncSeparateOES/glBlendEquationSeparateOES unavailable");
  glEnable(GL_BLEND);
  glColor4f(0.9f, 0.5f, 0.1f, 0.75f);
  ext.glBlendFuncSeparateOES(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  rect(0, 0, 32, 32);
  ext.glBlendFuncSeparateOES(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  rect(32, 0, 64, 32);
  ext.glBlendFuncSeparateOES(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  ext.glBlendEquationSeparateOES(GL_FUNC_REVERSE_SUBTRACT_OES, GL_FUNC_ADD_OES);
  rect(0, 32, 32, 64);
  ext.glBlendEquationSeparateOES(GL_FUNC_ADD_OES, GL_FUNC_SUBTRACT_OES);
  rect(32, 32, 64, 64);
}

// The 16 logic ops over a background of 4 byte patterns.
void logic_ops(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  for (int i = 0; i < 4; ++i) {
    glColor4ub(static_cast<GLubyte>(0x0f << i), static_cast<GLubyte>(0xa5 ^ (i * 0x33)), static_cast<GLubyte>(i * 70),
               255);
    rect(0, static_cast<float>(i * 16), 64, static_cast<float>(i * 16 + 16));
  }
  glEnable(GL_COLOR_LOGIC_OP);
  const GLenum ops[] = {GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP, GL_XOR, GL_OR,
                        GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE, GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET};
  glColor4ub(0x3c, 0xf0, 0x55, 0xff);
  for (int i = 0; i < 16; ++i) {
    glLogicOp(ops[i]);
    rect(static_cast<float>(i * 4), 0, static_cast<float>(i * 4 + 3), 64);
  }
}

// Dither on in RGB565 (llvmpipe does not dither: see the tolerance).
void dither_rgb565(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_DITHER);
  const GLubyte c[4][4] = {{0, 0, 0, 255}, {255, 0, 64, 255}, {0, 255, 128, 255}, {255, 255, 255, 255}};
  rect_colors(0, 0, 64, 64, c);
}

// Sample coverage and alpha-to-coverage on a single-sample config: enabled
// and set, they change nothing (spec 4.1.3: only with SAMPLE_BUFFERS 1).
void sample_coverage(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_SAMPLE_COVERAGE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glSampleCoverage(0.25f, GL_TRUE);
  glColor4ub(204, 102, 51, 77);
  rect(8, 8, 56, 56);
  glSampleCoveragex(1 << 15, GL_FALSE);
  glColor4ub(51, 229, 51, 255);
  rect(24, 24, 40, 40);
}

// Hints are accepted and change nothing in the picture (both stacks ignore
// them for these primitives).
void hints(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  for (GLenum h : {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_FOG_HINT,
                   GL_GENERATE_MIPMAP_HINT})
    glHint(h, GL_NICEST);
  glColor4ub(51, 153, 255, 255);
  rect(8, 8, 56, 40);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
  glColor4ub(255, 153, 51, 255);
  rect(8, 40, 56, 56);
  glFlush();
  glFinish();
}

// ReadPixels with the implementation's read format and type (OES_read_format),
// converted back to RGBA8: the picture must be the same as the RGBA read.
void read_scene(const Frame& f) {
  clear_frame(0.1f, 0.2f, 0.3f);
  ortho_pixels(f);
  const GLubyte c[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  rect_colors(4, 4, 60, 60, c);
}

bool read_implementation_format(const Frame& f, Image* img) {
  GLint format = 0, type = 0;
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &format);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &type);
  const size_t n = static_cast<size_t>(f.width * f.height);
  std::vector<uint8_t> raw(n * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, f.width, f.height, static_cast<GLenum>(format), static_cast<GLenum>(type), raw.data());
  if (glGetError() != GL_NO_ERROR) return false;
  img->width = f.width;
  img->height = f.height;
  img->rgba.assign(n * 4, 255);
  for (size_t i = 0; i < n; ++i) {
    uint8_t* o = &img->rgba[i * 4];
    if (type == GL_UNSIGNED_SHORT_5_6_5) {
      const unsigned v = raw[i * 2] | raw[i * 2 + 1] << 8;
      o[0] = static_cast<uint8_t>((v >> 11) * 255 / 31);
      o[1] = static_cast<uint8_t>(((v >> 5) & 63) * 255 / 63);
      o[2] = static_cast<uint8_t>((v & 31) * 255 / 31);
    } else if (type == GL_UNSIGNED_BYTE && format == GL_RGB) {
      std::copy(&raw[i * 3], &raw[i * 3 + 3], o);
    } else if (type == GL_UNSIGNED_BYTE && format == GL_BGRA_EXT) {
      o[0] = raw[i * 4 + 2];
      o[1] = raw[i * 4 + 1];
      o[2] = raw[i * 4 + 0];
      o[3] = raw[i * 4 + 3];
    } else if (type == GL_UNSIGNED_BYTE && format == GL_RGBA) {
      std::copy(&raw[i * 4], &raw[i * 4 + 4], o);
    } else {
      std::fprintf(stderr, "conform: read format 0x%04x/0x%04x not handled\n", format, type);
      return false;
    }
  }
  return true;
}

// RGBA/UNSIGNED_BYTE with PACK_ALIGNMENT 8 of a 61-pixel-wide region (rows
// padded) and a sub-rectangle read, re-assembled into the frame.
bool read_packed_rows(const Frame& f, Image* img) {
  img->width = f.width;
  img->height = f.height;
  img->rgba.assign(static_cast<size_t>(f.width * f.height * 4), 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  const int w = f.width - 3, stride = (w * 4 + 7) / 8 * 8;
  std::vector<uint8_t> raw(static_cast<size_t>(stride * f.height), 0xee);
  glReadPixels(1, 0, w, f.height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  for (int y = 0; y < f.height; ++y)
    std::copy(&raw[static_cast<size_t>(y * stride)], &raw[static_cast<size_t>(y * stride + w * 4)],
              &img->rgba[static_cast<size_t>((y * f.width + 1) * 4)]);
  return glGetError() == GL_NO_ERROR;
}

const Scene kScenes[] = {
    {.name = "fog_linear", .features = "fog", .draw = fog_linear, .tolerance = &kFog},
    {.name = "fog_exp", .features = "fog", .draw = fog_exp, .tolerance = &kFog},
    {.name = "fog_exp2", .features = "fog", .draw = fog_exp2, .tolerance = &kFog},
    {.name = "alpha_test", .features = "alpha_test", .draw = alpha_test, .tolerance = &kExact},
    {.name = "stencil_operations", .features = "stencil", .draw = stencil_operations, .tolerance = &kExact},
    {.name = "stencil_wrap", .features = "oes_stencil_wrap stencil", .draw = stencil_wrap, .tolerance = &kExact,
     .extension = "GL_OES_stencil_wrap"},
    {.name = "stencil_funcs", .features = "stencil", .draw = stencil_funcs, .tolerance = &kExact},
    {.name = "depth_funcs", .features = "depth", .draw = depth_funcs, .tolerance = &kExact},
    {.name = "depth_mask", .features = "depth", .draw = depth_mask},
    {.name = "blend_factors", .features = "blend", .draw = blend_factors, .tolerance = &kSmooth},
    {.name = "blend_subtract", .features = "oes_blend_subtract blend", .draw = blend_subtract,
     .tolerance = &kSmooth, .extension = "GL_OES_blend_subtract"},
    {.name = "blend_separate", .features = "oes_blend_separate blend", .draw = blend_separate,
     .tolerance = &kSmooth, .extension = "GL_OES_blend_func_separate"},
    {.name = "logic_ops", .features = "logic_op", .draw = logic_ops, .tolerance = &kExact},
    {.name = "dither_rgb565", .features = "dither configs", .draw = dither_rgb565, .tolerance = &kDither,
     .config = Config::kRgb565},
    {.name = "sample_coverage", .features = "sample_coverage", .draw = sample_coverage, .tolerance = &kExact},
    {.name = "hints", .features = "hints", .draw = hints, .tolerance = &kExact},
    {.name = "read_implementation_format", .features = "read_pixels oes_read_format", .draw = read_scene,
     .tolerance = &kSmooth, .read = read_implementation_format},
    {.name = "read_implementation_format_565", .features = "read_pixels oes_read_format configs",
     .draw = read_scene, .tolerance = &kSmooth, .config = Config::kRgb565, .read = read_implementation_format},
    {.name = "read_pack_alignment", .features = "read_pixels", .draw = read_scene, .tolerance = &kSmooth,
     .read = read_packed_rows},
};

}  // namespace

std::span<const Scene> fragment_scenes() { return kScenes; }

}  // namespace conform
