// Scenes of clears, masks, scissor, shading, matrix stacks, viewport and
// depth range: the integer-exact base the other scenes build on.
#include "scene_util.h"

namespace conform {
namespace {

const GLubyte kQuadColors[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};

void clear_color(const Frame&) {
  glClearColor(64.0f / 255, 128.0f / 255, 192.0f / 255, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void scissor_clear(const Frame&) {
  clear_frame(0, 0, 0);
  glEnable(GL_SCISSOR_TEST);
  glScissor(8, 12, 30, 20);
  glClearColor(1, 128.0f / 255, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(40, 40, 100, 100);  // partly outside the surface
  glClearColor(0, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

void scissor_draw(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 5, 37, 41);
  glColor4f(1, 1, 0, 1);
  rect(0, 0, static_cast<float>(f.width), static_cast<float>(f.height));
}

void color_mask(const Frame& f) {
  glClearColor(128.0f / 255, 128.0f / 255, 128.0f / 255, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glClearColor(1, 1, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  ortho_pixels(f);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glColor4ub(0, 255, 255, 64);
  rect(16, 16, 48, 48);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColor4f(0, 0, 0, 1);
  rect(0, 0, 8, 8);
}

void flat_rects(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  for (int i = 0; i < 8; ++i) {
    glColor4ub(static_cast<GLubyte>(32 * i), static_cast<GLubyte>(255 - 32 * i), static_cast<GLubyte>(97 * i), 255);
    const float x = static_cast<float>(i * 8);
    rect(x, x / 2, x + 8, x / 2 + 24);
  }
}

void flat_triangles(const Frame& f) {
  clear_frame(0.1f, 0.1f, 0.1f);
  ortho_pixels(f);
  const GLfloat v[] = {3.3f, 4.1f, 60.2f, 9.7f, 20.5f, 58.9f, 40.1f, 62.f, 62.5f, 30.3f, 47.7f, 44.2f};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColor4f(0.9f, 0.3f, 0.1f, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glColor4f(0.2f, 0.8f, 0.4f, 1);
  glDrawArrays(GL_TRIANGLES, 3, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void smooth_quad(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glShadeModel(GL_SMOOTH);
  rect_colors(4, 4, static_cast<float>(f.width - 4), static_cast<float>(f.height - 4), kQuadColors);
}

void shade_flat(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glShadeModel(GL_FLAT);  // the provoking vertex is the last of each triangle
  const GLfloat v[] = {4, 4, 4, 60, 30, 4, 30, 60, 60, 4, 60, 60};
  const GLubyte c[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
  draw_colored(GL_TRIANGLE_STRIP, 2, v, c, 6);
}

void smooth_rgb565(const Frame& f) { smooth_quad(f); }

void clear_rgb565(const Frame& f) {
  clear_color(f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(16, 16, 32, 32);
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

// Four viewports, each a quadrant, with the same NDC-filling quad coloured
// differently: viewport offsets and sizes must map NDC corners to pixel corners.
void viewports(const Frame& f) {
  clear_frame(0, 0, 0);
  const int hw = f.width / 2, hh = f.height / 2;
  const GLubyte colors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
  for (int q = 0; q < 4; ++q) {
    glViewport((q & 1) * hw, (q >> 1) * hh, hw, hh);
    glColor4ub(colors[q][0], colors[q][1], colors[q][2], 255);
    rect(-1, -1, q == 3 ? 0.0f : 1.0f, 1);
  }
}

// Two overlapping quads at the same z but different depth ranges: the one
// mapped nearer must win wherever they overlap (LESS).
void depth_range(const Frame& f) {
  glClearColor(0, 0, 0, 1);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(0, 0, f.width, f.height);
  glEnable(GL_DEPTH_TEST);
  glDepthRangef(0.5f, 1.0f);
  glColor4f(1, 0, 0, 1);
  rect(-0.75f, -0.75f, 0.5f, 0.5f, 0.2f);
  glDepthRangef(0.0f, 0.5f);
  glColor4f(0, 0, 1, 1);
  rect(-0.5f, -0.5f, 0.75f, 0.75f, 0.6f);
  glDepthRangef(0.0f, 1.0f);
  glColor4f(0, 1, 0, 1);
  rect(-1.0f, -1.0f, -0.25f, -0.25f, 0.35f);  // between the two mapped depths
}

// A 16-deep modelview stack of rotations and translations, popped back level
// by level with a triangle drawn at every level.
void modelview_stack(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glScalef(0.9f, 0.9f, 1);
  const GLfloat tri[] = {0, 0, 0.3f, 0, 0, 0.15f};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, tri);
  for (int i = 0; i < 15; ++i) {
    glPushMatrix();
    glRotatef(24.0f, 0, 0, 1);
    glTranslatef(0.05f, 0.02f, 0);
  }
  for (int i = 0; i < 16; ++i) {
    glColor4ub(static_cast<GLubyte>(16 * i), static_cast<GLubyte>(255 - 16 * i), 128, 255);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (i < 15) glPopMatrix();
  }
  glDisableClientState(GL_VERTEX_ARRAY);
}

// The projection stack: a perspective pushed over an ortho one; the quad
// drawn under each must land where that projection puts it.
void projection_stack(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(-2, 2, -2, 2, -1, 1);
  glPushMatrix();
  glLoadIdentity();
  glFrustumf(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(50, 1, 0, 0);
  glColor4f(0.2f, 0.6f, 1, 1);
  rect(-1, -1, 1, 1);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor4f(1, 0.5f, 0, 1);
  rect(-1.8f, -1.8f, -1.0f, -1.0f);
}

// The fixed-point matrix entry points: the same picture as a float set-up.
void transform_fixed(const Frame& f) {
  clear_frame(0, 0, 0);
  glViewport(0, 0, f.width, f.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumx(-65536, 65536, -65536, 65536, 65536, 10 * 65536);
  glMatrixMode(GL_MODELVIEW);
  const GLfixed translate[16] = {65536, 0, 0, 0, 0, 65536, 0, 0, 0, 0, 65536, 0, 0, 0, -4 * 65536, 65536};
  glLoadMatrixx(translate);
  glRotatex(30 * 65536, 0, 0, 65536);
  glScalex(3 * 65536 / 2, 65536, 65536);
  glTranslatex(-16384, 0, 0);
  const GLfixed shear[16] = {65536, 0, 0, 0, 16384, 65536, 0, 0, 0, 0, 65536, 0, 0, 0, 0, 65536};
  glMultMatrixx(shear);
  glColor4x(65536, 32768, 0, 65536);
  rect(-1, -1, 1, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthox(-4 * 65536, 4 * 65536, -4 * 65536, 4 * 65536, -65536, 65536);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor4x(0, 65536, 65536, 65536);
  rect(2, 2, 3.5f, 3.5f);
}

// Gouraud colours on a plane receding in perspective (depth ratio 3).
void perspective_colors(const Frame& f) {
  clear_frame(0, 0, 0);
  perspective(f, 60, 1, 10);
  glTranslatef(0, -0.5f, -2.5f);
  glRotatef(-60, 1, 0, 0);
  rect_colors(-1, -1.5f, 1, 1.5f, kQuadColors);
}

// The texture matrix transforms texture coordinates (rotation and scale of
// a checkerboard), and its stack pushes and pops.
void texture_matrix(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  const GLubyte a[4] = {255, 255, 255, 255}, b[4] = {200, 30, 30, 255};
  make_checker(16, 4, a, b);
  glEnable(GL_TEXTURE_2D);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(30, 0, 0, 1);
  glScalef(2, 2, 1);
  glMatrixMode(GL_MODELVIEW);
  rect_tex(2, 2, 40, 40);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  rect_tex(40, 40, 62, 62);
}

void clear_depth_stencil(const Frame& f) {
  glClearColor(0, 0, 0, 1);
  glClearDepthf(0.5f);
  glClearStencil(0x5a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  ortho_pixels(f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Ortho maps z to -z: eye z 0.25 -> window 0.375 (passes), -0.25 -> 0.625 (fails).
  glColor4f(0, 1, 0, 1);
  rect(0, 0, 32, 64, 0.25f);
  glColor4f(1, 0, 0, 1);
  rect(32, 0, 64, 64, -0.25f);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0x5a, 0xff);
  glColor4f(0, 0, 1, 1);
  rect(0, 48, 64, 64);
  glStencilFunc(GL_NOTEQUAL, 0x5a, 0xff);
  glColor4f(1, 1, 1, 1);
  rect(0, 0, 64, 16);
}

const Scene kScenes[] = {
    {.name = "clear_color", .features = "clear configs", .draw = clear_color, .tolerance = &kExact},
    {.name = "clear_rgb565", .features = "clear scissor configs", .draw = clear_rgb565, .tolerance = &kExact,
     .config = Config::kRgb565},
    {.name = "clear_depth_stencil", .features = "clear depth stencil", .draw = clear_depth_stencil,
     .tolerance = &kExact},
    {.name = "scissor_clear", .features = "scissor clear", .draw = scissor_clear, .tolerance = &kExact},
    {.name = "scissor_draw", .features = "scissor", .draw = scissor_draw, .tolerance = &kExact},
    {.name = "color_mask", .features = "color_mask clear", .draw = color_mask, .tolerance = &kExact,
     .config = Config::kRgba8888},
    {.name = "flat_rects", .features = "shade_model", .draw = flat_rects, .tolerance = &kExact},
    {.name = "flat_triangles", .features = "shade_model prim_modes", .draw = flat_triangles},
    {.name = "smooth_quad", .features = "shade_model", .draw = smooth_quad, .tolerance = &kSmooth},
    {.name = "smooth_rgb565", .features = "shade_model configs", .draw = smooth_rgb565, .tolerance = &kSmooth,
     .config = Config::kRgb565Z24S8},
    {.name = "shade_flat_provoking", .features = "shade_model", .draw = shade_flat},
    {.name = "viewports", .features = "viewport", .draw = viewports, .tolerance = &kExact},
    {.name = "depth_range", .features = "viewport depth", .draw = depth_range, .tolerance = &kExact},
    {.name = "modelview_stack", .features = "matrix_stack transform", .draw = modelview_stack},
    {.name = "projection_stack", .features = "matrix_stack transform", .draw = projection_stack},
    {.name = "transform_fixed", .features = "transform", .draw = transform_fixed},
    {.name = "perspective_colors", .features = "transform shade_model", .draw = perspective_colors,
     .tolerance = &kPerspective},
    {.name = "texture_matrix", .features = "matrix_stack tex_params", .draw = texture_matrix},
};

}  // namespace

std::span<const Scene> transform_scenes() { return kScenes; }

}  // namespace conform
