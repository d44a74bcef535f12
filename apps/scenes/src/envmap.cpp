// envmap: a sphere-mapped mirror sphere and a cube-map reflecting torus side
// by side in the cube-mapped sky of environment.h, seen from an orbiting
// camera.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets.h"
#include "embedded_assets.h"
#include "environment.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

class EnvMap final : public Scene {
 public:
  const char* name() const override { return "envmap"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    sphere_ = decode_mesh(asset::sphere);  // its texcoords are rewritten every frame
    torus_ = decode_mesh(asset::torus);
    cube_map_ = make_cube_map(128);
    sphere_map_ = make_sphere_map(256);
  }
  void draw(uint32_t frame) override {
    const float f = static_cast<float>(frame);
    base_state(w_, h_, 0, 0, 0);
    load_matrix(GL_PROJECTION, projection(w_, h_, 50, 0.5f, 50));
    const float orbit = f * 2.0f * kPi / 180.0f;
    const glm::vec3 eye(5.2f * std::sin(orbit), 1.2f + 0.6f * std::sin(f * 0.05f), 5.2f * std::cos(orbit));
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    draw_sky_box(cube_map_, view, 10);

    // Left: the mirror sphere, sphere-mapped. The coordinates are GL's
    // sphere-map formula applied to the reflection vector in world axes
    // (not eye axes), so the reflection stays true to the sky box while the
    // camera orbits; only directions straight behind the map's capture view
    // (-z) squeeze into its rim.
    const glm::mat4 sphere_model = glm::scale(glm::translate(glm::mat4(1), glm::vec3(-1.3f, 0, 0)), glm::vec3(0.95f));
    const glm::mat4 mv = view * sphere_model;
    const glm::mat3 eye_to_world = glm::transpose(glm::mat3(view));
    for (uint32_t v = 0; v < sphere_.vertex_count(); ++v) {
      const glm::vec3 p = glm::make_vec3(&sphere_.position[3 * v]);
      const glm::vec3 n = glm::make_vec3(&sphere_.normal[3 * v]);
      const glm::vec3 e = glm::vec3(mv * glm::vec4(p, 1));
      const glm::vec3 r = eye_to_world * glm::reflect(glm::normalize(e), glm::normalize(glm::mat3(mv) * n));
      const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
      sphere_.texcoord[2 * v] = m > 0 ? r.x / m + 0.5f : 0.5f;
      sphere_.texcoord[2 * v + 1] = m > 0 ? r.y / m + 0.5f : 0.5f;
    }
    load_matrix(GL_MODELVIEW, mv);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, sphere_map_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_mesh(sphere_, true);
    glDisable(GL_TEXTURE_2D);

    // Right: a tumbling torus, lit and cube-map reflecting (GL_MODULATE:
    // the lit colour tints the reflection).
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    load_matrix(GL_MODELVIEW, glm::mat4(1));
    light(GL_LIGHT0, {0.3f, 0.6f, 1.0f, 0}, {0.85f, 0.85f, 0.85f, 1}, {0, 0, 0, 1}, {0.25f, 0.25f, 0.25f, 1});
    material({0.75f, 0.9f, 1.0f, 1}, {0, 0, 0, 1}, 0);
    glm::mat4 torus_model = glm::translate(glm::mat4(1), glm::vec3(1.3f, 0, 0));
    torus_model = glm::rotate(torus_model, f * 3.0f * kPi / 180.0f, glm::normalize(glm::vec3(1, 0.4f, 0.2f)));
    begin_reflection(cube_map_, view);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    load_matrix(GL_MODELVIEW, view * torus_model);
    draw_mesh(torus_, false);
    end_reflection();
    glDisable(GL_NORMALIZE);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  Mesh sphere_, torus_;
  GLuint cube_map_ = 0, sphere_map_ = 0;
};

}  // namespace

std::unique_ptr<Scene> make_envmap() { return std::make_unique<EnvMap>(); }

}  // namespace scenes
