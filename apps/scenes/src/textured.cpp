// textured: a mipmapped checkerboard floor receding to the horizon
// (trilinear, scrolling) and a tumbling cube with an RGB565 ring texture
// (bilinear), GL_MODULATE. The textures are made here (they are images, not
// meshes); the floor is one literal quad whose texcoords scroll per frame.
#include <GLES/gl.h>

#include <cmath>
#include <vector>

#include "assets.h"
#include "embedded_assets.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

class Textured final : public Scene {
 public:
  const char* name() const override { return "textured"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    cube_ = decode_mesh(asset::textured_cube);
    glGenTextures(2, tex_);
    // Floor: a checkerboard with a thin grid, 256x256, full mip chain.
    std::vector<uint8_t> floor(256 * 256 * 4);
    for (uint32_t y = 0; y < 256; ++y)
      for (uint32_t x = 0; x < 256; ++x) {
        const bool check = ((x / 32) ^ (y / 32)) & 1;
        const bool line = x % 32 < 2 || y % 32 < 2;
        uint8_t* p = &floor[(y * 256 + x) * 4];
        p[0] = line ? 40 : (check ? 230 : 60);
        p[1] = line ? 40 : (check ? 200 : 90);
        p[2] = line ? 40 : (check ? 150 : 160);
        p[3] = 255;
      }
    glBindTexture(GL_TEXTURE_2D, tex_[0]);
    upload_mipmapped(256, floor);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Cube: concentric rings in RGB565, one level, bilinear.
    std::vector<uint16_t> rings(64 * 64);
    for (uint32_t y = 0; y < 64; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        const float dx = x - 31.5f, dy = y - 31.5f;
        const float d = std::sqrt(dx * dx + dy * dy);
        const bool ring = static_cast<int>(d / 5) % 2 == 0;
        const uint16_t r = ring ? 31 : 8, g = ring ? 20 : 50, b = ring ? 4 : 28;
        rings[y * 64 + x] = static_cast<uint16_t>((r << 11) | (g << 5) | b);
      }
    glBindTexture(GL_TEXTURE_2D, tex_[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rings.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  void draw(uint32_t frame) override {
    base_state(w_, h_, 0.55f, 0.65f, 0.8f);
    perspective(50, static_cast<float>(w_) / h_, 0.5f, 60);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(1, 1, 1, 1);

    // The floor recedes to the horizon: mip levels change across it.
    glLoadIdentity();
    glTranslatef(0, -1.2f, 0);
    glBindTexture(GL_TEXTURE_2D, tex_[0]);
    const float s = 30, reps = 12, scroll = static_cast<float>(frame) * 0.05f;
    const float quad[] = {-s, 0, s, s, 0, s, s, 0, -s, -s, 0, -s};
    const float uv[] = {0, scroll, reps, scroll, reps, reps + scroll, 0, reps + scroll};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, quad);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);

    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(static_cast<float>(frame) * 3.0f, 0.4f, 1, 0.1f);
    glBindTexture(GL_TEXTURE_2D, tex_[1]);
    glColor4f(1, 0.95f, 0.9f, 1);
    draw_mesh(cube_, true);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  Mesh cube_;
  GLuint tex_[2] = {0, 0};
};

}  // namespace

std::unique_ptr<Scene> make_textured() { return std::make_unique<Textured>(); }

}  // namespace scenes
