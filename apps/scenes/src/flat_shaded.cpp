// flat_shaded: a cube, a sphere and a torus, faceted (each triangle its own
// vertices with the face normal), GL_FLAT under one directional light.
#include <GLES/gl.h>

#include <array>
#include <vector>

#include "assets.h"
#include "embedded_assets.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

class FlatShaded final : public Scene {
 public:
  const char* name() const override { return "flat_shaded"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    objects_ = {decode_mesh(asset::flat_cube), decode_mesh(asset::flat_sphere), decode_mesh(asset::flat_torus)};
  }
  void draw(uint32_t frame) override {
    base_state(w_, h_, 0.1f, 0.1f, 0.15f);
    perspective(45, static_cast<float>(w_) / h_, 1, 20);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, {0.4f, 0.8f, 1.0f, 0}, {0.9f, 0.9f, 0.8f, 1}, {0, 0, 0, 1}, {0.1f, 0.1f, 0.1f, 1});
    const std::array<float, 4> colors[3] = {{0.9f, 0.3f, 0.2f, 1}, {0.2f, 0.7f, 0.3f, 1}, {0.3f, 0.4f, 0.9f, 1}};
    for (size_t i = 0; i < objects_.size(); ++i) {
      glLoadIdentity();
      glTranslatef(-2.2f + 2.2f * static_cast<float>(i), 0, -6);
      glRotatef(static_cast<float>(frame) * 3.0f + 40.0f * i, 0.3f, 1, 0.2f);
      material(colors[i], {0, 0, 0, 1}, 0);
      draw_mesh(objects_[i], false);
    }
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  std::vector<Mesh> objects_;
};

}  // namespace

std::unique_ptr<Scene> make_flat_shaded() { return std::make_unique<FlatShaded>(); }

}  // namespace scenes
