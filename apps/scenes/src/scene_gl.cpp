// The GL helpers every scene uses (scene_gl.h, mesh.h, scenes/scene.h's
// perspective).
#include "scene_gl.h"

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "mesh.h"
#include "scenes/scene.h"

namespace scenes {

void perspective(float fovy_deg, float aspect, float n, float f) {
  const float t = n * std::tan(fovy_deg * kPi / 360.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumf(-t * aspect, t * aspect, -t, t, n, f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void load_matrix(GLenum mode, const glm::mat4& m) {
  glMatrixMode(mode);
  glLoadMatrixf(glm::value_ptr(m));
}

void light(GLenum id, const std::array<float, 4>& pos, const std::array<float, 4>& diffuse,
           const std::array<float, 4>& specular, const std::array<float, 4>& ambient) {
  glEnable(id);
  glLightfv(id, GL_POSITION, pos.data());
  glLightfv(id, GL_DIFFUSE, diffuse.data());
  glLightfv(id, GL_SPECULAR, specular.data());
  glLightfv(id, GL_AMBIENT, ambient.data());
}

void material(const std::array<float, 4>& ambient_diffuse, const std::array<float, 4>& specular, float shininess) {
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, ambient_diffuse.data());
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular.data());
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

void base_state(uint32_t w, uint32_t h, float r, float g, float b) {
  glViewport(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_FOG);
  glDisable(GL_BLEND);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  for (GLenum l = GL_LIGHT0; l < GL_LIGHT0 + 8; ++l) glDisable(l);
}

void upload_mipmapped(uint32_t size, const std::vector<uint8_t>& rgba) {
  std::vector<uint8_t> level = rgba;
  for (uint32_t s = size, l = 0;; s /= 2, ++l) {
    glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), GL_RGBA, static_cast<GLsizei>(s), static_cast<GLsizei>(s), 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, level.data());
    if (s == 1) break;
    const uint32_t n = s / 2;
    std::vector<uint8_t> next(n * n * 4);
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x)
        for (uint32_t c = 0; c < 4; ++c) {
          uint32_t sum = 0;
          for (uint32_t dy = 0; dy < 2; ++dy)
            for (uint32_t dx = 0; dx < 2; ++dx) sum += level[((2 * y + dy) * s + 2 * x + dx) * 4 + c];
          next[(y * n + x) * 4 + c] = static_cast<uint8_t>((sum + 2) / 4);
        }
    level.swap(next);
  }
}

void draw_mesh(const Mesh& m, bool with_texcoords) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, m.position.data());
  glNormalPointer(GL_FLOAT, 0, m.normal.data());
  if (with_texcoords) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, m.texcoord.data());
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index.size()), GL_UNSIGNED_SHORT, m.index.data());
}

}  // namespace scenes
