// Scenes of primitive assembly and rasterization: every primitive mode,
// culling and front face, polygon offset, user clip planes and frustum
// clipping, points (size, attenuation, fade, smooth, sprites, size array)
// and lines (width, smooth, strips, loops).
#include "gl_ext.h"
#include "scene_util.h"

namespace conform {
namespace {

// A ring of n vertices around (cx, cy) with a colour ramp, for the fan,
// strip, loop and point modes.
void draw_ring(GLenum mode, float cx, float cy, float r, int n, bool with_centre) {
  GLfloat v[2 * 34];
  GLubyte c[4 * 34];
  int k = 0;
  if (with_centre) {
    v[0] = cx;
    v[1] = cy;
    c[0] = c[1] = c[2] = c[3] = 255;
    k = 1;
  }
  for (int i = 0; i < n && k < 34; ++i, ++k) {
    const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n) + 0.3f;
    v[2 * k] = cx + r * std::cos(a);
    v[2 * k + 1] = cy + r * std::sin(a);
    c[4 * k] = static_cast<GLubyte>(255 * i / n);
    c[4 * k + 1] = static_cast<GLubyte>(255 - 255 * i / n);
    c[4 * k + 2] = static_cast<GLubyte>((97 * i) & 255);
    c[4 * k + 3] = 255;
  }
  draw_colored(mode, 2, v, c, k);
}

void triangle_modes(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  draw_ring(GL_TRIANGLE_FAN, 16, 16, 14, 7, true);
  draw_ring(GL_TRIANGLE_STRIP, 48, 16, 14, 8, false);
  draw_ring(GL_TRIANGLES, 16, 48, 14, 9, false);
  const GLfloat strip[] = {34, 34, 36, 62, 46, 36, 50, 60, 62, 33, 63, 58};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, strip);
  glColor4f(0.8f, 0.8f, 0.2f, 1);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void line_modes(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  draw_ring(GL_LINES, 16, 16, 13, 10, false);
  draw_ring(GL_LINE_STRIP, 48, 16, 13, 9, false);
  draw_ring(GL_LINE_LOOP, 16, 48, 13, 7, false);
  draw_ring(GL_POINTS, 48, 48, 13, 12, true);
}

void lines_width(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  for (int i = 0; i < 6; ++i) {
    glLineWidth(static_cast<float>(i + 1));
    const float y = 5.5f + 9.0f * static_cast<float>(i);
    const GLfloat v[] = {4, y, 30, y + 3, 40.5f + static_cast<float>(i) * 3, 60, 44 + static_cast<float>(i) * 3, 4};
    glColor4ub(255, static_cast<GLubyte>(40 * i), 80, 255);
    draw_positions(GL_LINES, 2, v, 4);
  }
}

void lines_smooth(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(2.5f);
  draw_ring(GL_LINE_LOOP, 32, 32, 26, 9, false);
  glLineWidth(1);
  draw_ring(GL_LINE_STRIP, 32, 32, 12, 6, false);
}

void points_size(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  for (int i = 0; i < 8; ++i) {
    glPointSize(static_cast<float>(i + 1));
    glColor4ub(static_cast<GLubyte>(255 - 25 * i), static_cast<GLubyte>(30 * i), 200, 255);
    const GLfloat v[] = {6.0f + 7.0f * static_cast<float>(i), 10, 6.5f + 7.0f * static_cast<float>(i), 30.5f,
                         5.3f + 7.0f * static_cast<float>(i), 50.7f};
    draw_positions(GL_POINTS, 2, v, 3);
  }
}

// Points at increasing eye distance: size = size * sqrt(1 / (a + b d + c d^2)),
// clamped to [min, max]. The first row clamps at max, the last at min.
void points_attenuation(const Frame& f) {
  clear_frame(0, 0, 0);
  perspective(f, 60, 1, 50);
  const GLfloat atten[] = {0.0f, 0.0f, 0.02f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
  glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
  glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
  glPointSize(12);
  GLfloat v[3 * 24];
  for (int i = 0; i < 24; ++i) {
    const float z = -2.0f - 1.5f * static_cast<float>(i);
    v[3 * i] = (static_cast<float>(i % 6) - 2.5f) * 0.12f * -z;
    v[3 * i + 1] = (static_cast<float>(i / 6) - 1.5f) * 0.15f * -z;
    v[3 * i + 2] = z;
  }
  glColor4f(1, 0.8f, 0.3f, 1);
  draw_positions(GL_POINTS, 3, v, 24);
}

// A fade threshold above the point sizes: the spec fades (threshold size,
// alpha scaled by (size / threshold)^2) only with multisampling, so on
// these single-sample configs every point keeps its size and alpha.
void points_fade(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 8.0f);
  for (int i = 0; i < 8; ++i) {
    glPointSize(static_cast<float>(i + 1));
    glColor4f(1, 1, 1, 1);
    const GLfloat v[] = {6.0f + 7.0f * static_cast<float>(i), 32};
    draw_positions(GL_POINTS, 2, v, 1);
  }
}

void points_smooth(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (int i = 0; i < 4; ++i) {
    glPointSize(3.0f + 4.0f * static_cast<float>(i));
    glColor4ub(255, static_cast<GLubyte>(60 * i), 100, 255);
    const GLfloat v[] = {9.0f + 15.0f * static_cast<float>(i), 20.3f, 9.5f + 15.0f * static_cast<float>(i), 46};
    draw_positions(GL_POINTS, 2, v, 2);
  }
}

// OES_point_sprite: the whole texture across each point with COORD_REPLACE,
// and a single texel without it.
void point_sprites(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  make_pattern(8);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_POINT_SPRITE_OES);
  glTexEnvi(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, GL_TRUE);
  glPointSize(16);
  const GLfloat v[] = {12, 12, 36, 14, 20, 40, 52, 48};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glDrawArrays(GL_POINTS, 0, 3);
  glTexEnvi(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, GL_FALSE);
  glMultiTexCoord4f(GL_TEXTURE0, 0.3f, 0.6f, 0, 1);
  glDrawArrays(GL_POINTS, 3, 1);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// OES_point_size_array: a size per vertex from a float array.
void point_size_array(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  const GLfloat v[] = {8, 8, 24, 12, 40, 20, 56, 30, 14, 44, 34, 50, 52, 54};
  const GLfloat sizes[] = {1, 2, 4, 6, 8, 10, 12};
  glColor4f(0.3f, 1, 0.6f, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glPointSizePointerOES(GL_FLOAT, 0, sizes);
  glDrawArrays(GL_POINTS, 0, 7);
  glDisableClientState(GL_POINT_SIZE_ARRAY_OES);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Four triangles of both windings; each scene culls a different set.
void draw_windings() {
  const GLfloat ccw[] = {4, 4, 28, 4, 16, 28, 36, 36, 60, 36, 48, 60};
  const GLfloat cw[] = {36, 4, 48, 28, 60, 4, 4, 36, 16, 60, 28, 36};
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor4f(0, 1, 0, 1);
  glVertexPointer(2, GL_FLOAT, 0, ccw);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glColor4f(1, 0, 1, 1);
  glVertexPointer(2, GL_FLOAT, 0, cw);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void cull_back(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_CULL_FACE);
  draw_windings();
}

void cull_front_cw(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CW);
  glCullFace(GL_FRONT);
  draw_windings();
}

void cull_front_and_back(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);
  draw_windings();
  glDisable(GL_CULL_FACE);
  glColor4f(1, 1, 0, 1);
  rect(0, 0, 8, 8);
}

// Coplanar quads drawn twice with identical vertices (GL's invariance rule
// makes their depths equal): without offset the second fails LESS, with a
// negative offset it wins.
void polygon_offset(const Frame& f) {
  clear_frame(0, 0, 0);
  perspective(f, 50, 1, 10);
  glEnable(GL_DEPTH_TEST);
  glTranslatef(0, 0, -3);
  glRotatef(-55, 1, 0, 0);
  glColor4f(0.2f, 0.3f, 1, 1);
  rect(-1.2f, -1.2f, 0, 1.2f);
  rect(0, -1.2f, 1.2f, 1.2f);
  glColor4f(1, 0.3f, 0.2f, 1);
  rect(-1.2f, -1.2f, 0, 1.2f);  // same depths: LESS fails everywhere
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  glColor4f(0.2f, 1, 0.3f, 1);
  rect(0, -1.2f, 1.2f, 1.2f);
}

// One user clip plane, given under a rotated modelview (planes are stored
// in eye space at specification time), cutting a smooth sphere.
void clip_plane(const Frame& f) {
  clear_frame(0, 0, 0);
  perspective(f, 45, 1, 10);
  glTranslatef(0, 0, -4);
  glPushMatrix();
  glRotatef(30, 0, 0, 1);
  const GLfloat eq[] = {1, 0.2f, 0, 0.1f};
  glClipPlanef(GL_CLIP_PLANE0, eq);
  glPopMatrix();
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_DEPTH_TEST);
  glColor4f(0.9f, 0.6f, 0.2f, 1);
  glRotatef(20, 1, 0, 0);
  draw_sphere(20, 12);
}

void clip_plane_fixed(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  const GLfixed eq[] = {-65536, 65536, 0, 8 << 16};  // keeps y - x + 8 >= 0
  glClipPlanex(GL_CLIP_PLANE0, eq);
  glEnable(GL_CLIP_PLANE0);
  const GLubyte c[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
  rect_colors(2, 2, 62, 62, c);
}

// Triangles crossing the near plane (some vertices behind the eye, w < 0):
// clipping must keep the visible part and drop nothing else. Flat shaded,
// so the picture is the clipped geometry alone (and the provoking colour on
// the vertices clipping made), not the colour interpolation that a depth
// ratio this large would make differ.
void near_plane_clip(const Frame& f) {
  clear_frame(0, 0, 0);
  perspective(f, 70, 0.5f, 20);
  glShadeModel(GL_FLAT);
  const GLfloat v[] = {-2, -1, -6, 2, -1, -6, 0, -1, 3,  // floor triangle through the eye plane
                       -1, 0.5f, -0.2f, 1, 0.2f, -0.2f, 0, 1.5f, -8};
  const GLubyte c[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255,
                       255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
  draw_colored(GL_TRIANGLES, 3, v, c, 6);
}

// Huge coordinates (far outside the viewport, 1e6 pixels) clipped to the
// frustum: the visible part of each triangle must be exact.
void guard_band(const Frame& f) {
  clear_frame(0, 0, 0);
  ortho_pixels(f);
  const GLfloat v[] = {-1e6f, -1e6f, 1e6f, 8, 32, 1e6f, 60, -1e5f, 62, 62, -3e5f, 40};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColor4f(0.5f, 0.8f, 1, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glColor4f(1, 0.4f, 0.4f, 1);
  glDrawArrays(GL_TRIANGLES, 3, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
}

const Scene kScenes[] = {
    {.name = "triangle_modes", .features = "prim_modes shade_model", .draw = triangle_modes, .tolerance = &kSmooth},
    {.name = "line_and_point_modes", .features = "prim_modes lines points", .draw = line_modes,
     .tolerance = &kSmooth},
    {.name = "lines_width", .features = "lines", .draw = lines_width},
    {.name = "lines_smooth", .features = "line_smooth lines blend", .draw = lines_smooth,
     .tolerance = &kAntialiased},
    {.name = "points_size", .features = "points", .draw = points_size},
    {.name = "points_attenuation", .features = "points", .draw = points_attenuation},
    {.name = "points_fade", .features = "points blend", .draw = points_fade},
    {.name = "points_smooth", .features = "point_smooth points blend", .draw = points_smooth,
     .tolerance = &kAntialiased},
    {.name = "point_sprites", .features = "oes_point_sprite points", .draw = point_sprites,
     .tolerance = &kTexelConvert, .extension = "GL_OES_point_sprite"},
    {.name = "point_size_array", .features = "oes_point_size_array points", .draw = point_size_array,
     .extension = "GL_OES_point_size_array"},
    {.name = "cull_back", .features = "cull", .draw = cull_back},
    {.name = "cull_front_cw", .features = "cull", .draw = cull_front_cw},
    {.name = "cull_front_and_back", .features = "cull", .draw = cull_front_and_back, .tolerance = &kExact},
    {.name = "polygon_offset", .features = "polygon_offset depth", .draw = polygon_offset},
    {.name = "clip_plane", .features = "clip_plane", .draw = clip_plane},
    {.name = "clip_plane_fixed", .features = "clip_plane", .draw = clip_plane_fixed, .tolerance = &kSmooth},
    {.name = "near_plane_clip", .features = "clip_plane transform", .draw = near_plane_clip},
    {.name = "guard_band", .features = "clip_plane", .draw = guard_band},
};

}  // namespace

std::span<const Scene> raster_scenes() { return kScenes; }

}  // namespace conform
