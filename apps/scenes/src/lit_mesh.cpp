// lit_mesh: the T&L benchmark. A (2, 3) torus knot of 101,376 vertices and
// 202,752 triangles (the torus_knot asset, decoded into pieces of <= 65536
// vertices for 16-bit indices) under a directional, an attenuated point and
// a spot light.
#include <GLES/gl.h>

#include <vector>

#include "assets.h"
#include "embedded_assets.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

class LitMesh final : public Scene {
 public:
  const char* name() const override { return "lit_mesh"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    pieces_ = decode_pieces(asset::torus_knot);
  }
  void draw(uint32_t frame) override {
    base_state(w_, h_, 0.02f, 0.02f, 0.04f);
    perspective(45, static_cast<float>(w_) / h_, 1, 20);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    const float model_ambient[] = {0.08f, 0.08f, 0.1f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    // Key light (directional), a warm point light with attenuation, and a
    // spot from above; positions are given in eye space (identity modelview).
    light(GL_LIGHT0, {0.3f, 0.5f, 1.0f, 0}, {0.6f, 0.6f, 0.7f, 1}, {0.8f, 0.8f, 0.8f, 1}, {0, 0, 0, 1});
    light(GL_LIGHT1, {-2.5f, 0.5f, -3.0f, 1}, {0.9f, 0.5f, 0.2f, 1}, {0.5f, 0.3f, 0.1f, 1}, {0, 0, 0, 1});
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.25f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
    light(GL_LIGHT2, {0.0f, 4.0f, -5.0f, 1}, {0.4f, 0.6f, 1.0f, 1}, {0.6f, 0.8f, 1.0f, 1}, {0, 0, 0, 1});
    const float down[] = {0, -1, 0};
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 35);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8);
    material({0.7f, 0.7f, 0.75f, 1}, {0.9f, 0.9f, 0.9f, 1}, 64);

    glLoadIdentity();
    glTranslatef(0, 0, -5.5f);
    glRotatef(static_cast<float>(frame) * 2.0f, 0.2f, 1, 0);
    for (const Mesh& m : pieces_) draw_mesh(m, false);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  std::vector<Mesh> pieces_;
};

}  // namespace

std::unique_ptr<Scene> make_lit_mesh() { return std::make_unique<LitMesh>(); }

}  // namespace scenes
