// Drawing helpers the scenes share: pixel-space projection, rectangles from
// client arrays, a lit sphere and test textures. Khronos API only.
#pragma once

#include <GLES/gl.h>

#include <cstdint>

#include "scene.h"

namespace conform {

// Clears colour (alpha 1), depth (to 1) and stencil (to 0), whichever the
// config has.
void clear_frame(float r, float g, float b);

// Projection = ortho over the pixels of the frame (x right, y up, z in
// [-1, 1]), modelview = identity: integer coordinates are pixel corners.
void ortho_pixels(const Frame& f);
// A perspective projection (glFrustumf) with the frame's aspect ratio and the
// modelview reset to identity.
void perspective(const Frame& f, float fovy_degrees, float z_near, float z_far);

// Axis-aligned rectangle from a float vertex array (TRIANGLE_STRIP) in the
// current colour, at depth z.
void rect(float x0, float y0, float x1, float y1, float z = 0.0f);
// Same with texture coordinates (s0, t0) at (x0, y0) to (s1, t1) at (x1, y1)
// on the client-active texture unit.
void rect_tex(float x0, float y0, float x1, float y1, float s0 = 0, float t0 = 0, float s1 = 1, float t1 = 1);
// Rectangle with a colour per corner: bottom-left, bottom-right, top-left,
// top-right (RGBA bytes).
void rect_colors(float x0, float y0, float x1, float y1, const GLubyte (&c)[4][4]);

// DrawArrays(mode, 0, count) of tightly packed float positions with `size`
// components, in the current colour.
void draw_positions(GLenum mode, int size, const GLfloat* positions, int count);
// DrawArrays(mode, 0, count) of float positions with `size` components and
// RGBA byte colours, both with the given stride (0: tightly packed).
void draw_colored(GLenum mode, int size, const void* positions, const void* colors, int count, GLsizei stride = 0);

// A unit-radius UV sphere (normals, texcoords) drawn with DrawElements
// (UNSIGNED_SHORT); slices x stacks quads. With normal_as_str the texture
// coordinates are the normal as (s, t, r) instead of the 2D (u, v).
void draw_sphere(int slices = 24, int stacks = 16, bool normal_as_str = false);

// A 2D texture object bound to the active unit with NEAREST filters and
// REPEAT wrap; data is size x size of the given format/type.
GLuint make_texture(int width, int height, GLenum format, GLenum type, const void* data);
// A size x size RGBA checkerboard of `cells` x `cells` squares of a and b.
GLuint make_checker(int size, int cells, const GLubyte (&a)[4], const GLubyte (&b)[4]);
// A size x size RGBA texture with a distinct colour per texel (red = s,
// green = t, blue = (s ^ t), alpha = a ramp), so any mis-addressing shows.
GLuint make_pattern(int size);
void fill_pattern(int width, int height, uint8_t* rgba);

}  // namespace conform
