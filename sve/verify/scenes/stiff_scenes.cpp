#include "stiff_scenes.h"

#include <GLES/gl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sve::verify {
namespace {

class PerspectiveFloor final : public scenes::Scene {
 public:
  const char* name() const override { return "perspective_floor"; }

  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    glGenTextures(1, &tex_);
    glBindTexture(GL_TEXTURE_2D, tex_);
    // 8x8-texel checks with a thin line on each: every mip level keeps
    // edges, so a wrong LOD or coordinate shows as a colour error.
    for (uint32_t level = 0, s = 64; s >= 1; ++level, s /= 2) {
      std::vector<uint8_t> texels(size_t(s) * s * 4);
      for (uint32_t y = 0; y < s; ++y)
        for (uint32_t x = 0; x < s; ++x) {
          const uint32_t u = x * 64 / s, v = y * 64 / s;
          const bool check = ((u / 8) ^ (v / 8)) & 1;
          const bool line = u % 8 == 0 || v % 8 == 0;
          uint8_t* p = &texels[(size_t(y) * s + x) * 4];
          p[0] = line ? 20 : (check ? 230 : 40);
          p[1] = line ? 20 : (check ? 200 : 90);
          p[2] = line ? 200 : (check ? 60 : 160);
          p[3] = 255;
        }
      glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_RGBA, GLsizei(s), GLsizei(s), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   texels.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }

  void draw(uint32_t frame) override {
    glViewport(0, 0, GLsizei(w_), GLsizei(h_));
    glClearColor(0.55f, 0.7f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    scenes::perspective(60, float(w_) / float(h_), 0.5f, 200);
    glRotatef(4.0f * float(frame), 0, 1, 0);  // the checks turn against the pixel grid
    glTranslatef(0, -1.0f, 0);
    // One quad 400 x 400 units, 100 texture repeats: s/w, t/w span 1e2.
    const GLfloat v[] = {-200, 0, 2, 200, 0, 2, -200, 0, -198, 200, 0, -198};
    const GLfloat t[] = {0, 0, 100, 0, 0, 100, 100, 100};
    glColor4f(1, 1, 1, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glTexCoordPointer(2, GL_FLOAT, 0, t);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_TEXTURE_2D);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  GLuint tex_ = 0;
};

class ZFight final : public scenes::Scene {
 public:
  const char* name() const override { return "z_fight"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
  }

  void draw(uint32_t frame) override {
    glViewport(0, 0, GLsizei(w_), GLsizei(h_));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    scenes::perspective(40, float(w_) / float(h_), 1, 1000);
    glTranslatef(0, 0, -60);
    glRotatef(70.0f + float(frame), 1, 0, 0);  // seen at a grazing angle: depth from ~50 to ~900
    glEnableClientState(GL_VERTEX_ARRAY);
    // Stripes of planes drawn far to near at alternating heights 0.05 units
    // apart (1/2000 of the depth range near the back), red under green.
    const std::array<std::array<float, 4>, 2> colours = {{{0.9f, 0.1f, 0.1f, 1}, {0.1f, 0.9f, 0.2f, 1}}};
    for (int layer = 0; layer < 2; ++layer) {
      const float y = 0.05f * float(layer);
      const GLfloat v[] = {-30, y, -400, 30, y, -400, -30, y, 400, 30, y, 400};
      glColor4f(colours[size_t(layer)][0], colours[size_t(layer)][1], colours[size_t(layer)][2], 1);
      glVertexPointer(3, GL_FLOAT, 0, v);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    // A blue plane crossing both at a shallow angle: the intersection line
    // moves with depth precision.
    const GLfloat cross[] = {-30, -2, -400, 30, -2, -400, -30, 2, 400, 30, 2, 400};
    glColor4f(0.2f, 0.3f, 1, 1);
    glVertexPointer(3, GL_FLOAT, 0, cross);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
};

constexpr std::string_view kNames[] = {"perspective_floor", "z_fight"};

}  // namespace

std::span<const std::string_view> stiff_scene_names() { return kNames; }

std::unique_ptr<scenes::Scene> make_stiff_scene(std::string_view name) {
  if (name == "perspective_floor") return std::make_unique<PerspectiveFloor>();
  if (name == "z_fight") return std::make_unique<ZFight>();
  return nullptr;
}

}  // namespace sve::verify
