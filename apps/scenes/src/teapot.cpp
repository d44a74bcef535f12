// teapot: the Utah teapot in gold, lighting modulated by the cube-map
// reflection of environment.h's world, which is also the sky behind it.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "assets.h"
#include "embedded_assets.h"
#include "environment.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

class Teapot final : public Scene {
 public:
  const char* name() const override { return "teapot"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    teapot_ = decode_mesh(asset::teapot);
    cube_map_ = make_cube_map(128);
  }
  void draw(uint32_t frame) override {
    const float f = static_cast<float>(frame);
    base_state(w_, h_, 0, 0, 0);
    load_matrix(GL_PROJECTION, projection(w_, h_, 40, 1, 60));
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 2.2f, 7.0f), glm::vec3(0, 0.1f, 0), glm::vec3(0, 1, 0));
    draw_sky_box(cube_map_, view, 10);

    // The patches do not close the surface (the lid sits loose and the
    // spout is open), so both faces are drawn.
    glDisable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    load_matrix(GL_MODELVIEW, glm::mat4(1));
    light(GL_LIGHT0, {-0.4f, 0.8f, 0.6f, 0}, {0.9f, 0.9f, 0.85f, 1}, {1, 1, 1, 1}, {0.3f, 0.3f, 0.3f, 1});
    material({1.0f, 0.8f, 0.4f, 1}, {1.0f, 0.95f, 0.8f, 1}, 40);
    // Teapot units: 3.15 high, -3..3.4 across; centred and scaled to ~2.
    glm::mat4 model = glm::rotate(glm::mat4(1), f * 2.5f * kPi / 180.0f, glm::vec3(0, 1, 0));
    model = glm::rotate(model, 0.25f * std::sin(f * 0.07f), glm::vec3(1, 0, 0));
    model = glm::scale(model, glm::vec3(0.62f));
    model = glm::translate(model, glm::vec3(-0.2f, -1.575f, 0));
    begin_reflection(cube_map_, view);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    load_matrix(GL_MODELVIEW, view * model);
    draw_mesh(teapot_, false);
    end_reflection();
    glDisable(GL_NORMALIZE);
    glEnable(GL_CULL_FACE);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  Mesh teapot_;
  GLuint cube_map_ = 0;
};

}  // namespace

std::unique_ptr<Scene> make_teapot() { return std::make_unique<Teapot>(); }

}  // namespace scenes
