// gouraud: a sphere with per-vertex rainbow colours (GL_COLOR_MATERIAL) and
// a gold torus, smooth-shaded under a directional and a point light with
// specular highlights.
#include <GLES/gl.h>

#include <array>
#include <cmath>
#include <vector>

#include "assets.h"
#include "embedded_assets.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

class Gouraud final : public Scene {
 public:
  const char* name() const override { return "gouraud"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    sphere_ = decode_mesh(asset::gouraud_sphere);
    torus_ = decode_mesh(asset::gouraud_torus);
    // Per-vertex colours with COLOR_MATERIAL: a rainbow around the sphere,
    // by texcoord s (the longitude).
    colors_.reserve(sphere_.vertex_count() * 4);
    for (uint32_t v = 0; v < sphere_.vertex_count(); ++v) {
      const float u = sphere_.texcoord[2 * v];
      colors_.insert(colors_.end(), {0.5f + 0.5f * std::cos(6.2831853f * u),
                                     0.5f + 0.5f * std::cos(6.2831853f * (u - 0.333f)),
                                     0.5f + 0.5f * std::cos(6.2831853f * (u - 0.667f)), 1.0f});
    }
  }
  void draw(uint32_t frame) override {
    base_state(w_, h_, 0.05f, 0.05f, 0.1f);
    perspective(45, static_cast<float>(w_) / h_, 1, 20);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, {-0.5f, 0.7f, 1.0f, 0}, {0.8f, 0.8f, 0.8f, 1}, {1, 1, 1, 1}, {0.05f, 0.05f, 0.05f, 1});
    light(GL_LIGHT1, {2.0f, -1.0f, -2.0f, 1}, {0.4f, 0.3f, 0.2f, 1}, {0, 0, 0, 1}, {0, 0, 0, 1});

    glLoadIdentity();
    glTranslatef(-1.3f, 0, -5);
    glRotatef(static_cast<float>(frame) * 4.0f, 0, 1, 0);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, std::array<float, 4>{0.6f, 0.6f, 0.6f, 1}.data());
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors_.data());
    draw_mesh(sphere_, false);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_COLOR_MATERIAL);

    glLoadIdentity();
    glTranslatef(1.3f, 0, -5);
    glRotatef(static_cast<float>(frame) * 5.0f, 1, 0.5f, 0);
    material({0.8f, 0.6f, 0.2f, 1}, {1, 1, 1, 1}, 96);
    draw_mesh(torus_, false);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  Mesh sphere_, torus_;
  std::vector<float> colors_;
};

}  // namespace

std::unique_ptr<Scene> make_gouraud() { return std::make_unique<Gouraud>(); }

}  // namespace scenes
