// The world the environment-mapped scenes (envmap, teapot) reflect: a sky
// with a sun over a checkered ground plane (environment.cpp). It fills a
// cube map (six faces, world axes) and a sphere map, and the cube map is
// also the sky box behind the objects, so what the objects reflect is what
// is seen around them.
#pragma once

#include <GLES/gl.h>

#include <cstdint>

#include <glm/glm.hpp>

namespace scenes {

// The environment as a GL_TEXTURE_CUBE_MAP_OES, size x size per face.
GLuint make_cube_map(uint32_t size);
// The environment as a mipmapped sphere map (GL_SPHERE_MAP's
// parameterisation, seen along -z).
GLuint make_sphere_map(uint32_t size);
// The sky box: a cube around the eye (view rotation only, no depth), its
// corners doubling as cube-map texture coordinates. half: its half size,
// beyond the near plane and with the corners (half * sqrt 3) before the far.
void draw_sky_box(GLuint cube_map, const glm::mat4& view, float half);
// Cube-map reflection for what is drawn next (texgen REFLECTION_MAP_OES,
// the texture matrix turning eye axes back into world axes), and its end.
void begin_reflection(GLuint cube_map, const glm::mat4& view);
void end_reflection();
// glm::perspective with a vertical field of view in degrees.
glm::mat4 projection(uint32_t w, uint32_t h, float fovy_deg, float n, float f);

}  // namespace scenes
