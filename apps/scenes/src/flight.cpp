// The flight simulation: a 160 x 160 unit height field (lake, meadows,
// rock, snow by height and slope) under a sky dome, in linear fog; an
// aircraft flies a banked circuit that climbs and dives, followed by a chase
// camera. Everything moves with the frame number only (one degree of the
// circuit per frame).
#include <GLES/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "assets.h"
#include "embedded_assets.h"
#include "scene_gl.h"
#include "scenes/catalog.h"

namespace scenes {

namespace {

constexpr float kCircuitRadius = 34.0f;
const glm::vec3 kHorizon(0.74f, 0.80f, 0.88f), kZenith(0.22f, 0.42f, 0.80f);

std::vector<float> rgba_per_vertex(uint32_t n, const auto& colour_of) {
  std::vector<float> out;
  out.reserve(n * 4);
  for (uint32_t v = 0; v < n; ++v) {
    const glm::vec3 c = colour_of(v);
    out.insert(out.end(), {c.r, c.g, c.b, 1.0f});
  }
  return out;
}

class Flight final : public Scene {
 public:
  const char* name() const override { return "flight"; }
  void init(uint32_t w, uint32_t h) override {
    w_ = w;
    h_ = h;
    terrain_ = decode_mesh(asset::terrain);
    sky_ = decode_mesh(asset::skydome);
    aircraft_ = decode_mesh(asset::aircraft);
    float top = 0;
    for (uint32_t v = 0; v < terrain_.vertex_count(); ++v) top = std::max(top, terrain_.position[3 * v + 1]);
    altitude_ = top + 6.0f;
    terrain_rgba_ = rgba_per_vertex(terrain_.vertex_count(), [&](uint32_t v) {
      const float y = terrain_.position[3 * v + 1], up = terrain_.normal[3 * v + 1];
      if (y < 0.05f) return glm::vec3(0.18f, 0.34f, 0.58f);                   // lake
      if (y > 0.78f * top && up > 0.6f) return glm::vec3(0.95f, 0.95f, 0.97f);  // snow where it can lie
      if (up < 0.8f || y > 0.55f * top) return glm::vec3(0.48f, 0.42f, 0.34f);  // rock: steep or high
      return glm::mix(glm::vec3(0.30f, 0.55f, 0.22f), glm::vec3(0.45f, 0.55f, 0.25f), y / top);
    });
    // The dome's texcoord t runs from 10 degrees below the horizon (0) to
    // the zenith (1).
    sky_rgba_ = rgba_per_vertex(sky_.vertex_count(), [&](uint32_t v) {
      const float elevation = std::max(0.0f, (sky_.texcoord[2 * v + 1] - 0.1f) / 0.9f);
      return glm::mix(kHorizon, kZenith, std::sqrt(elevation));
    });
    // Aircraft palette, picked by texcoord s: fuselage, wings, canopy, fin.
    const std::array<glm::vec3, 4> palette = {glm::vec3(0.92f, 0.92f, 0.90f), glm::vec3(0.85f, 0.30f, 0.15f),
                                              glm::vec3(0.15f, 0.20f, 0.30f), glm::vec3(0.85f, 0.30f, 0.15f)};
    aircraft_rgba_ = rgba_per_vertex(aircraft_.vertex_count(), [&](uint32_t v) {
      return palette[std::min<size_t>(3, static_cast<size_t>(aircraft_.texcoord[2 * v] * 4.0f))];
    });
  }

  // Where the aircraft is at circuit angle a (radians): a circle with two
  // climbs and dives per lap.
  glm::vec3 circuit(float a) const {
    return {kCircuitRadius * std::cos(a), altitude_ + 4.0f * std::sin(2.0f * a), kCircuitRadius * std::sin(a)};
  }

  void draw(uint32_t frame) override {
    const float a = static_cast<float>(frame) * kPi / 180.0f;
    const glm::vec3 pos = circuit(a);
    const glm::vec3 forward = glm::normalize(circuit(a + 0.01f) - pos);
    // Banked into the turn (the circuit turns toward the centre): the lift
    // vector leans toward the centre by the bank angle.
    const float bank = 28.0f * kPi / 180.0f;
    const glm::vec3 inward = glm::normalize(glm::vec3(-pos.x, 0, -pos.z));
    const glm::vec3 lift = glm::normalize(std::cos(bank) * glm::vec3(0, 1, 0) + std::sin(bank) * inward);
    const glm::vec3 right = glm::normalize(glm::cross(forward, lift));
    const glm::vec3 up = glm::cross(right, forward);
    // The model's nose is -z, its wings x, its top y.
    const glm::mat4 aircraft_model(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(-forward, 0), glm::vec4(pos, 1));

    // Chase camera: 12 degrees back along the circuit, outside and above,
    // looking at the aircraft.
    const glm::vec3 behind = circuit(a - 12.0f * kPi / 180.0f);
    const glm::vec3 eye = glm::vec3(behind.x * 1.12f, behind.y + 3.5f, behind.z * 1.12f);
    const glm::mat4 view = glm::lookAt(eye, pos, glm::vec3(0, 1, 0));

    base_state(w_, h_, kHorizon.r, kHorizon.g, kHorizon.b);
    load_matrix(GL_PROJECTION,
                glm::perspective(55.0f * kPi / 180.0f, static_cast<float>(w_) / static_cast<float>(h_), 0.5f, 400.0f));
    glShadeModel(GL_SMOOTH);

    // Sky dome around the eye, behind everything (no depth), unlit.
    load_matrix(GL_MODELVIEW, glm::scale(glm::mat4(glm::mat3(view)), glm::vec3(300.0f)));
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);  // seen from inside
    glDisable(GL_LIGHTING);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, sky_rgba_.data());
    draw_mesh(sky_, false);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    // Terrain and aircraft: sun light, vertex colours as material, fog to
    // the horizon colour so the terrain's edge melts into the sky.
    load_matrix(GL_MODELVIEW, view);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, {0.45f, 0.8f, 0.35f, 0}, {0.85f, 0.82f, 0.75f, 1}, {0, 0, 0, 1}, {0.35f, 0.37f, 0.42f, 1});
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_FOG);
    glFogf(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 40.0f);
    glFogf(GL_FOG_END, 140.0f);
    const float fog_colour[] = {kHorizon.r, kHorizon.g, kHorizon.b, 1};
    glFogfv(GL_FOG_COLOR, fog_colour);
    glColorPointer(4, GL_FLOAT, 0, terrain_rgba_.data());
    draw_mesh(terrain_, false);

    load_matrix(GL_MODELVIEW, view * aircraft_model);
    glColorPointer(4, GL_FLOAT, 0, aircraft_rgba_.data());
    draw_mesh(aircraft_, false);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_FOG);
  }

 private:
  uint32_t w_ = 0, h_ = 0;
  float altitude_ = 0;
  Mesh terrain_, sky_, aircraft_;
  std::vector<float> terrain_rgba_, sky_rgba_, aircraft_rgba_;
};

}  // namespace

std::unique_ptr<Scene> make_flight() { return std::make_unique<Flight>(); }

}  // namespace scenes
