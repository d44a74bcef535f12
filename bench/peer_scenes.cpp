#include "peer_scenes.h"

#include <GLES/gl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace bench {

namespace {

constexpr float kPi = 3.14159265f;

void ortho_frame(uint32_t w, uint32_t h) {
  glViewport(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
}

class PointsLines final : public scenes::Scene {
 public:
  const char* name() const override { return "points_lines"; }
  void init(uint32_t width, uint32_t height) override {
    width_ = width;
    height_ = height;
    // A spiral of points and a fan of line segments, colours per vertex.
    for (uint32_t i = 0; i < kPoints; ++i) {
      const float t = static_cast<float>(i) / kPoints, a = t * 40 * kPi, r = 0.05f + 0.9f * t;
      points_.push_back({r * std::cos(a), r * std::sin(a)});
      colours_.push_back({static_cast<GLubyte>(255 * t), static_cast<GLubyte>(255 * (1 - t)), 200, 255});
    }
    for (uint32_t i = 0; i < kSegments; ++i) {
      const float a = 2 * kPi * static_cast<float>(i) / kSegments, r0 = 0.1f + 0.3f * ((i * 7) % 11) / 11.0f;
      lines_.push_back({r0 * std::cos(a), r0 * std::sin(a)});
      lines_.push_back({0.95f * std::cos(a * 3), 0.95f * std::sin(a * 2)});
    }
  }
  void draw(uint32_t frame) override {
    ortho_frame(width_, height_);
    glClearColor(0, 0, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glRotatef(static_cast<float>(frame) * 3.0f, 0, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, points_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours_.data());
    for (uint32_t s = 0; s < 4; ++s) {  // four sizes, a quarter of the points each
      glPointSize(static_cast<float>(s + 1));
      glDrawArrays(GL_POINTS, static_cast<GLint>(s * kPoints / 4), kPoints / 4);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glColor4f(0.9f, 0.8f, 0.2f, 1);
    glVertexPointer(2, GL_FLOAT, 0, lines_.data());
    glLineWidth(1);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines_.size()));
    glDisableClientState(GL_VERTEX_ARRAY);
  }

 private:
  static constexpr uint32_t kPoints = 8000, kSegments = 6000;
  uint32_t width_ = 0, height_ = 0;
  std::vector<std::array<float, 2>> points_, lines_;
  std::vector<std::array<GLubyte, 4>> colours_;
};

class TextureHeavy final : public scenes::Scene {
 public:
  const char* name() const override { return "texture_heavy"; }
  void init(uint32_t width, uint32_t height) override {
    width_ = width;
    height_ = height;
    glGenTextures(2, tex_);
    for (uint32_t t = 0; t < 2; ++t) {
      glBindTexture(GL_TEXTURE_2D, tex_[t]);
      // Every level given explicitly (no GENERATE_MIPMAP): a box-filtered
      // pattern, so each library samples the same chain.
      std::vector<GLubyte> level(kSide * kSide * 4);
      for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
          GLubyte* p = &level[(y * kSide + x) * 4];
          const bool check = ((x >> (3 + t)) ^ (y >> (3 + t))) & 1;
          p[0] = static_cast<GLubyte>(check ? 255 : x);
          p[1] = static_cast<GLubyte>(t ? y : 128);
          p[2] = static_cast<GLubyte>(check ? 64 : 255 - x);
          p[3] = 255;
        }
      for (uint32_t l = 0, side = kSide;; ++l, side /= 2) {
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), GL_RGBA, static_cast<GLsizei>(side),
                     static_cast<GLsizei>(side), 0, GL_RGBA, GL_UNSIGNED_BYTE, level.data());
        if (side == 1) break;
        const uint32_t half = side / 2;
        std::vector<GLubyte> next(half * half * 4);
        for (uint32_t y = 0; y < half; ++y)
          for (uint32_t x = 0; x < half; ++x)
            for (uint32_t c = 0; c < 4; ++c) {
              const auto at = [&](uint32_t xx, uint32_t yy) { return level[(yy * side + xx) * 4 + c]; };
              next[(y * half + x) * 4 + c] = static_cast<GLubyte>(
                  (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1) + 2) / 4);
            }
        level.swap(next);
      }
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
  }
  void draw(uint32_t frame) override {
    ortho_frame(width_, height_);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (uint32_t u = 0; u < 2; ++u) {
      glActiveTexture(GL_TEXTURE0 + u);
      glBindTexture(GL_TEXTURE_2D, tex_[u]);
      glEnable(GL_TEXTURE_2D);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
      glMatrixMode(GL_TEXTURE);
      glLoadIdentity();
      glRotatef(static_cast<float>(frame) * (u ? -2.0f : 1.5f), 0, 0, 1);
      glMatrixMode(GL_MODELVIEW);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const GLfloat quad[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    for (uint32_t u = 0; u < 2; ++u) {
      glClientActiveTexture(GL_TEXTURE0 + u);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    for (uint32_t layer = 0; layer < kLayers; ++layer) {
      // Each layer magnifies differently, so the LOD (and the mip levels
      // the trilinear filter reads) changes from layer to layer.
      const float s = 0.5f + 1.5f * static_cast<float>(layer) / kLayers;
      const GLfloat st[8] = {0, 0, 4 * s, 0, 0, 3 * s, 4 * s, 3 * s};
      for (uint32_t u = 0; u < 2; ++u) {
        glClientActiveTexture(GL_TEXTURE0 + u);
        glTexCoordPointer(2, GL_FLOAT, 0, st);
      }
      glColor4f(1, 1, 1, 0.35f);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    for (uint32_t u = 0; u < 2; ++u) {
      glClientActiveTexture(GL_TEXTURE0 + u);
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      glActiveTexture(GL_TEXTURE0 + u);
      glDisable(GL_TEXTURE_2D);
      glMatrixMode(GL_TEXTURE);
      glLoadIdentity();
    }
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_BLEND);
  }

 private:
  static constexpr uint32_t kSide = 256, kLayers = 4;
  uint32_t width_ = 0, height_ = 0;
  GLuint tex_[2] = {};
};

}  // namespace

std::unique_ptr<scenes::Scene> make_peer_scene(std::string_view name) {
  if (name == "points_lines") return std::make_unique<PointsLines>();
  if (name == "texture_heavy") return std::make_unique<TextureHeavy>();
  return scenes::make(name);
}

}  // namespace bench
