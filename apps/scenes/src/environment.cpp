// The reflected world of environment.h: environment() gives its colour
// along a direction; the cube map, sphere map and sky box are filled from it.
#include "environment.h"

#include <GLES/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "scene_gl.h"

namespace scenes {

namespace {

// The reflected world, seen along unit direction d (world space, y up).
glm::vec3 environment(const glm::vec3& d) {
  const glm::vec3 horizon(0.78f, 0.84f, 0.92f), zenith(0.16f, 0.34f, 0.78f);
  if (d.y >= 0) {
    glm::vec3 c = glm::mix(horizon, zenith, std::sqrt(d.y));
    const float sun = glm::dot(d, glm::normalize(glm::vec3(0.5f, 0.55f, -0.65f)));
    if (sun > 0.97f) c = glm::mix(c, glm::vec3(1.0f, 0.96f, 0.82f), std::min(1.0f, (sun - 0.97f) / 0.02f));
    return c;
  }
  // A checkerboard of 1-unit squares on the plane y = -1, fading into the
  // haze toward the horizon (where the squares would alias).
  const float t = -1.0f / d.y;
  const bool light = (static_cast<int>(std::floor(d.x * t)) + static_cast<int>(std::floor(d.z * t))) & 1;
  const glm::vec3 ground = light ? glm::vec3(0.80f, 0.72f, 0.58f) : glm::vec3(0.28f, 0.22f, 0.18f);
  return glm::mix(horizon, ground, std::min(1.0f, -d.y * 5.0f));
}

void put_rgba(uint8_t* p, const glm::vec3& c) {
  for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
  p[3] = 255;
}

}  // namespace

// The six faces of the environment in GL's cube-map layout: face k's texel
// (s, t) looks along the direction the OES_texture_cube_map table gives for
// major axis k (sc, tc in [-1, 1]).
GLuint make_cube_map(uint32_t size) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_CUBE_MAP_OES, tex);
  std::vector<uint8_t> px(static_cast<size_t>(size) * size * 4);
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t t = 0; t < size; ++t)
      for (uint32_t s = 0; s < size; ++s) {
        static constexpr std::array<std::array<float, 9>, 6> kAxes = {{
            // direction = sc * a + tc * b + c
            {0, 0, -1, 0, -1, 0, 1, 0, 0},   // +X
            {0, 0, 1, 0, -1, 0, -1, 0, 0},   // -X
            {1, 0, 0, 0, 0, 1, 0, 1, 0},     // +Y
            {1, 0, 0, 0, 0, -1, 0, -1, 0},   // -Y
            {1, 0, 0, 0, -1, 0, 0, 0, 1},    // +Z
            {-1, 0, 0, 0, -1, 0, 0, 0, -1},  // -Z
        }};
        const auto& a = kAxes[face];
        // 2x2 samples per texel: the checker edges would alias otherwise.
        glm::vec3 sum(0);
        for (const float dt : {0.25f, 0.75f})
          for (const float ds : {0.25f, 0.75f}) {
            const float sc = 2.0f * (static_cast<float>(s) + ds) / static_cast<float>(size) - 1.0f;
            const float tc = 2.0f * (static_cast<float>(t) + dt) / static_cast<float>(size) - 1.0f;
            const glm::vec3 d(sc * a[0] + tc * a[3] + a[6], sc * a[1] + tc * a[4] + a[7],
                              sc * a[2] + tc * a[5] + a[8]);
            sum += environment(glm::normalize(d));
          }
        put_rgba(&px[(static_cast<size_t>(t) * size + s) * 4], sum * 0.25f);
      }
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES + face, 0, GL_RGBA, static_cast<GLsizei>(size),
                 static_cast<GLsizei>(size), 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return tex;
}

// The environment as a sphere map: texel (s, t) is the mirror sphere's
// point whose normal reflects a view along -z into direction r (OpenGL's
// GL_SPHERE_MAP parameterisation), mipmapped.
GLuint make_sphere_map(uint32_t size) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  std::vector<uint8_t> px(static_cast<size_t>(size) * size * 4);
  for (uint32_t t = 0; t < size; ++t)
    for (uint32_t s = 0; s < size; ++s) {
      glm::vec2 xy(2.0f * (static_cast<float>(s) + 0.5f) / static_cast<float>(size) - 1.0f,
                   2.0f * (static_cast<float>(t) + 0.5f) / static_cast<float>(size) - 1.0f);
      if (glm::dot(xy, xy) > 0.999f) xy *= 0.999f / std::sqrt(glm::dot(xy, xy));  // rim: directions straight behind
      const glm::vec3 n(xy, std::sqrt(1.0f - glm::dot(xy, xy)));
      const glm::vec3 r = glm::reflect(glm::vec3(0, 0, -1), n);
      put_rgba(&px[(static_cast<size_t>(t) * size + s) * 4], environment(glm::normalize(r)));
    }
  upload_mipmapped(size, px);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return tex;
}

// The sky box: a cube around the eye (view rotation only, no depth), its
// corners doubling as cube-map texture coordinates. half: its half size,
// beyond the near plane and with the corners (half * sqrt 3) before the far.
void draw_sky_box(GLuint cube_map, const glm::mat4& view, float half) {
  static constexpr float kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static constexpr uint16_t kFaces[36] = {0, 1, 2, 0, 2, 3, 5, 4, 7, 5, 7, 6, 4, 0, 3, 4, 3, 7,
                                          1, 5, 6, 1, 6, 2, 3, 2, 6, 3, 6, 7, 4, 5, 1, 4, 1, 0};
  load_matrix(GL_MODELVIEW, glm::scale(glm::mat4(glm::mat3(view)), glm::vec3(half)));
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glEnable(GL_TEXTURE_CUBE_MAP_OES);
  glBindTexture(GL_TEXTURE_CUBE_MAP_OES, cube_map);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, kCorner);
  glTexCoordPointer(3, GL_FLOAT, 0, kCorner);
  glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, kFaces);
  glDisable(GL_TEXTURE_CUBE_MAP_OES);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
}

// Cube-map reflection for what is drawn next: texgen gives the eye-space
// reflection vector, the texture matrix turns it back into world axes (the
// inverse of the view's rotation is its transpose).
void begin_reflection(GLuint cube_map, const glm::mat4& view) {
  glEnable(GL_TEXTURE_CUBE_MAP_OES);
  glBindTexture(GL_TEXTURE_CUBE_MAP_OES, cube_map);
  glTexGeniOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, GL_REFLECTION_MAP_OES);
  glEnable(GL_TEXTURE_GEN_STR_OES);
  load_matrix(GL_TEXTURE, glm::mat4(glm::transpose(glm::mat3(view))));
  glMatrixMode(GL_MODELVIEW);
}

void end_reflection() {
  glDisable(GL_TEXTURE_GEN_STR_OES);
  glDisable(GL_TEXTURE_CUBE_MAP_OES);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
}

glm::mat4 projection(uint32_t w, uint32_t h, float fovy_deg, float n, float f) {
  return glm::perspective(fovy_deg * kPi / 180.0f, static_cast<float>(w) / static_cast<float>(h), n, f);
}

}  // namespace scenes
