// Extension scenes: OES_draw_texture, OES_framebuffer_object (render to
// texture, depth and packed depth-stencil renderbuffers, mipmap generation
// of a rendered texture) and OES_matrix_palette, which Mesa lacks: its
// Mesa frame is the same skin computed on the CPU in float (the scene's
// `reference`), so it is compared against a float reference, not a peer.
#include <algorithm>
#include <vector>

#include "gl_ext.h"
#include "scene_util.h"

namespace conform {
namespace {

// glDrawTex*OES: the crop rectangle of the bound texture to window
// rectangles, 1:1, scaled by 2, fixed-point and float with a mirrored crop.
// The current colour stays white: llvmpipe's DrawTex ignores a glColor set
// just before it (docs/CONFORMANCE.md, known differences).
void draw_texture(const Frame& f) {
  clear_frame(0.1f, 0.1f, 0.15f);
  if (!ext.glDrawTexiOES || !ext.glDrawTexxOES || !ext.glDrawTexfOES)
    return scene_fail("glDrawTex{i,x,f}OES unavailable");
  make_pattern(16);
  glEnable(GL_TEXTURE_2D);
  const GLint crop[4] = {2, 4, 8, 8};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
  ext.glDrawTexiOES(2, 2, 0, 8, 8);
  ext.glDrawTexiOES(14, 2, 0, 16, 16);
  ext.glDrawTexxOES(34 << 16, 2 << 16, 0, 24 << 16, 24 << 16);
  const GLint flipped[4] = {16, 0, -16, 16};  // negative width mirrors s
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, flipped);
  ext.glDrawTexfOES(2, 30, 0.5f, 32, 32);
  (void)f;
}

// Render a smooth quad into a 32x32 texture through an FBO with a depth
// renderbuffer, then draw the texture in the default framebuffer.
bool make_fbo(GLuint* fbo, GLuint* tex, GLenum depth_format, GLenum filter) {
  ext.glGenFramebuffersOES(1, fbo);
  ext.glBindFramebufferOES(GL_FRAMEBUFFER_OES, *fbo);
  glGenTextures(1, tex);
  glBindTexture(GL_TEXTURE_2D, *tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  ext.glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, *tex, 0);
  if (depth_format) {
    GLuint rb = 0;
    ext.glGenRenderbuffersOES(1, &rb);
    ext.glBindRenderbufferOES(GL_RENDERBUFFER_OES, rb);
    ext.glRenderbufferStorageOES(GL_RENDERBUFFER_OES, depth_format, 32, 32);
    ext.glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, rb);
    if (depth_format == GL_DEPTH24_STENCIL8_OES)
      ext.glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_STENCIL_ATTACHMENT_OES, GL_RENDERBUFFER_OES, rb);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  if (ext.glCheckFramebufferStatusOES(GL_FRAMEBUFFER_OES) != GL_FRAMEBUFFER_COMPLETE_OES) {
    scene_fail("framebuffer incomplete");
    return false;
  }
  return true;
}

bool have_fbo() {
  if (ext.glGenFramebuffersOES && ext.glRenderbufferStorageOES && ext.glCheckFramebufferStatusOES) return true;
  scene_fail("OES_framebuffer_object entry points unavailable");
  return false;
}

void draw_texture_to_frame(const Frame& f, GLuint tex) {
  ext.glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
  ortho_pixels(f);
  clear_frame(0.1f, 0.1f, 0.15f);
  glBindTexture(GL_TEXTURE_2D, tex);
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  rect_tex(0, 0, 64, 64);
}

void fbo_render_to_texture(const Frame& f) {
  if (!have_fbo()) return;
  GLuint fbo = 0, tex = 0;
  if (!make_fbo(&fbo, &tex, GL_DEPTH_COMPONENT16_OES, GL_NEAREST)) return;
  glViewport(0, 0, 32, 32);
  glClearColor(0.5f, 0, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  const GLubyte c[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
  rect_colors(-0.8f, -0.8f, 0.6f, 0.6f, c);
  glColor4f(1, 1, 1, 1);
  rect(-0.2f, -0.2f, 0.9f, 0.9f, 0.5f);  // behind: hidden where they overlap
  glDisable(GL_DEPTH_TEST);
  draw_texture_to_frame(f, tex);
}

// Packed depth-stencil renderbuffer: stencil-masked drawing in the FBO.
void fbo_depth_stencil(const Frame& f) {
  if (!have_fbo()) return;
  GLuint fbo = 0, tex = 0;
  if (!make_fbo(&fbo, &tex, GL_DEPTH24_STENCIL8_OES, GL_NEAREST)) return;
  glViewport(0, 0, 32, 32);
  glClearColor(0, 0, 0, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColor4ub(77, 77, 77, 255);
  rect(-0.5f, -1, 0.5f, 1);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_DEPTH_TEST);
  glColor4ub(255, 204, 0, 255);
  rect(-1, -0.5f, 1, 0.5f, 0.2f);
  glColor4ub(0, 204, 255, 255);
  rect(-1, -0.25f, 1, 0.25f, 0.6f);  // fails the depth test inside the first
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  draw_texture_to_frame(f, tex);
}

// glGenerateMipmapOES on a rendered texture, drawn at exact 1/2 and 1/4.
void fbo_generate_mipmap(const Frame& f) {
  if (!have_fbo() || !ext.glGenerateMipmapOES) return scene_fail("glGenerateMipmapOES unavailable");
  GLuint fbo = 0, tex = 0;
  if (!make_fbo(&fbo, &tex, 0, GL_NEAREST_MIPMAP_NEAREST)) return;
  glViewport(0, 0, 32, 32);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 1, 0, 1);
  rect(-1, -1, 0, 0);
  glColor4f(1, 0, 0, 1);
  rect(0, 0, 0.5f, 0.5f);
  ext.glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
  glBindTexture(GL_TEXTURE_2D, tex);
  ext.glGenerateMipmapOES(GL_TEXTURE_2D);
  ortho_pixels(f);
  clear_frame(0.1f, 0.1f, 0.15f);
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  rect_tex(0, 0, 32, 32);
  rect_tex(32, 0, 48, 16);
  rect_tex(32, 32, 40, 40);
}

// A bent strip skinned by two palette matrices with per-vertex weights.
constexpr int kSkinColumns = 9;

struct SkinVertex {
  GLfloat pos[3];
  GLubyte color[4];
  GLubyte matrix[2];
  GLfloat weight[2];
};

std::vector<SkinVertex> skin_vertices() {
  std::vector<SkinVertex> v;
  for (int i = 0; i < kSkinColumns; ++i)
    for (int j = 0; j < 2; ++j) {
      const float x = -0.9f + 1.8f * static_cast<float>(i) / (kSkinColumns - 1);
      const float w1 = static_cast<float>(i) / (kSkinColumns - 1);
      v.push_back({{x, j ? 0.15f : -0.15f, 0},
                   {static_cast<GLubyte>(255 * w1), static_cast<GLubyte>(255 - 255 * w1), static_cast<GLubyte>(j * 255), 255},
                   {0, 1},
                   {1 - w1, w1}});
    }
  return v;
}

void skin_bones(GLfloat (*out)[16]) {
  // Bone 0: identity; bone 1: rotated 50 degrees about z around x = 0.
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glGetFloatv(GL_MODELVIEW_MATRIX, out[0]);
  glRotatef(50, 0, 0, 1);
  glTranslatef(0.1f, 0.1f, 0);
  glGetFloatv(GL_MODELVIEW_MATRIX, out[1]);
  glPopMatrix();
}

void skin_setup(const Frame& f) {
  clear_frame(0.1f, 0.1f, 0.15f);
  glViewport(0, 0, f.width, f.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void matrix_palette(const Frame& f) {
  skin_setup(f);
  if (!ext.glCurrentPaletteMatrixOES || !ext.glLoadPaletteFromModelViewMatrixOES || !ext.glMatrixIndexPointerOES ||
      !ext.glWeightPointerOES)
    return scene_fail("OES_matrix_palette entry points unavailable");
  GLfloat bones[2][16];
  skin_bones(bones);
  glEnable(GL_MATRIX_PALETTE_OES);
  glMatrixMode(GL_MATRIX_PALETTE_OES);
  for (GLuint b = 0; b < 2; ++b) {
    ext.glCurrentPaletteMatrixOES(b);
    glLoadMatrixf(bones[b]);
  }
  const std::vector<SkinVertex> v = skin_vertices();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_MATRIX_INDEX_ARRAY_OES);
  glEnableClientState(GL_WEIGHT_ARRAY_OES);
  glVertexPointer(3, GL_FLOAT, sizeof(SkinVertex), v[0].pos);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(SkinVertex), v[0].color);
  ext.glMatrixIndexPointerOES(2, GL_UNSIGNED_BYTE, sizeof(SkinVertex), v[0].matrix);
  ext.glWeightPointerOES(2, GL_FLOAT, sizeof(SkinVertex), v[0].weight);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(v.size()));
  glDisableClientState(GL_WEIGHT_ARRAY_OES);
  glDisableClientState(GL_MATRIX_INDEX_ARRAY_OES);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// The float reference of matrix_palette: v' = sum_i w_i * (M_i v), by the CPU.
void matrix_palette_reference(const Frame& f) {
  skin_setup(f);
  GLfloat bones[2][16];
  skin_bones(bones);
  std::vector<SkinVertex> v = skin_vertices();
  for (SkinVertex& s : v) {
    GLfloat out[3] = {0, 0, 0};
    for (int b = 0; b < 2; ++b) {
      const GLfloat* m = bones[s.matrix[b]];
      for (int r = 0; r < 3; ++r)
        out[r] += s.weight[b] * (m[r] * s.pos[0] + m[4 + r] * s.pos[1] + m[8 + r] * s.pos[2] + m[12 + r]);
    }
    std::copy(out, out + 3, s.pos);
  }
  draw_colored(GL_TRIANGLE_STRIP, 3, v[0].pos, v[0].color, static_cast<int>(v.size()), sizeof(SkinVertex));
}

const Scene kScenes[] = {
    {.name = "draw_texture", .features = "oes_draw_texture", .draw = draw_texture, .tolerance = &kTexelConvert,
     .extension = "GL_OES_draw_texture"},
    {.name = "fbo_render_to_texture", .features = "oes_fbo depth", .draw = fbo_render_to_texture,
     .tolerance = &kSmooth, .extension = "GL_OES_framebuffer_object"},
    {.name = "fbo_packed_depth_stencil", .features = "oes_fbo oes_packed_depth_stencil stencil",
     .draw = fbo_depth_stencil, .tolerance = &kExact, .extension = "GL_OES_packed_depth_stencil"},
    {.name = "fbo_generate_mipmap", .features = "oes_fbo generate_mipmap", .draw = fbo_generate_mipmap,
     .tolerance = &kTexelConvert, .extension = "GL_OES_framebuffer_object"},
    {.name = "matrix_palette", .features = "oes_matrix_palette", .draw = matrix_palette, .tolerance = &kSkinned,
     .extension = "GL_OES_matrix_palette", .reference = matrix_palette_reference},
};

}  // namespace

std::span<const Scene> extension_scenes() { return kScenes; }

}  // namespace conform
