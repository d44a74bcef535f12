// GLES 1.1 vertex lighting (spec section 2.12.1): up to 8 directional, point
// and spot lights with attenuation, ambient/diffuse/specular/emission
// materials, shininess up to 128, the light-model ambient, two-sided lighting
// and COLOR_MATERIAL (which in ES always means AMBIENT_AND_DIFFUSE). ES 1.1 has
// no local viewer, so the half vector is L + (0, 0, 1).
//
// Strategy: what the application set (Light, Material, LightModel) is kept
// apart from LightingSetup, the products and cosines derived from it once per
// state change; shade() is the per-vertex loop and touches only the setup.
#pragma once

#include <cmath>
#include <cstdint>

namespace gles {

inline constexpr uint32_t kMaxLights = 8;
inline constexpr float kMaxShininess = 128.0f;

struct Light {
  float ambient[4] = {0, 0, 0, 1};
  float diffuse[4] = {0, 0, 0, 1};   // LIGHT0 starts at (1, 1, 1, 1)
  float specular[4] = {0, 0, 0, 1};  // LIGHT0 starts at (1, 1, 1, 1)
  float position[4] = {0, 0, 1, 0};  // eye space: transformed by the modelview when set
  float spot_direction[3] = {0, 0, -1};  // eye space
  float spot_exponent = 0;               // 0..128
  float spot_cutoff = 180;               // 0..90 or 180 (no spot)
  float attenuation[3] = {1, 0, 0};      // constant, linear, quadratic; all >= 0
};

struct Material {
  float ambient[4] = {0.2f, 0.2f, 0.2f, 1};
  float diffuse[4] = {0.8f, 0.8f, 0.8f, 1};
  float specular[4] = {0, 0, 0, 1};
  float emission[4] = {0, 0, 0, 1};
  float shininess = 0;  // 0..128
};

struct LightModel {
  float ambient[4] = {0.2f, 0.2f, 0.2f, 1};
  bool two_side = false;
};

// Derived once per lighting state change. With colour material the ambient
// and diffuse products depend on the vertex colour, so they are kept as the
// light's own colours and multiplied per vertex instead.
struct LightSetup {
  float ambient[3], diffuse[3], specular[3];  // light * material (or light alone: colour material)
  float position[3];                          // eye space; a direction (unit) when !positional
  float half_dir[3];                          // directional lights: normalised L + (0, 0, 1)
  float spot_dir[3];                          // unit
  float spot_exponent, spot_cos_cutoff;
  int32_t spot_exponent_int;  // the exponent when it is a whole number, else -1
  float attenuation[3];
  bool positional, spot, attenuated, specular_on;
};

struct LightingSetup {
  uint32_t count = 0;
  LightSetup light[kMaxLights];
  // Side 0 front, side 1 back (ES 1.1 has one material for both sides).
  float base[3];          // emission + ambient_model * ambient_material (no colour material)
  float emission[3];
  float model_ambient[3];
  float material_specular[3];
  float alpha;            // diffuse alpha of the material
  float shininess;
  int32_t shininess_int;  // the shininess when it is a whole number, else -1
  // n.h below this raises to less than kNegligibleSpecular: skipped.
  float specular_floor;
  bool color_material;
};

// A specular term below this is a 40th of an 8-bit colour step; most
// vertices of a shiny surface are that far from the highlight, and skipping
// the power there is what makes high shininess cheap.
inline constexpr float kNegligibleSpecular = 1e-4f;

// Whole-number exponents (what applications almost always use) are raised by
// repeated squaring: at most 7 squarings for 128, where powf costs an exp
// and a log per call, per light, per vertex.
inline int32_t whole_exponent(float e) {
  const auto i = static_cast<int32_t>(e);
  return static_cast<float>(i) == e ? i : -1;
}

inline float raise(float x, float e, int32_t whole) {
  if (whole < 0) return std::pow(x, e);
  float r = 1.0f;
  for (float b = x; whole; whole >>= 1, b *= b)
    if (whole & 1) r *= b;
  return r;
}

inline void setup_lighting(const Light* lights, const bool* enabled, const Material& mat,
                           const LightModel& model, bool color_material, LightingSetup* out) {
  out->count = 0;
  out->color_material = color_material;
  out->shininess = mat.shininess;
  out->shininess_int = whole_exponent(mat.shininess);
  out->specular_floor = mat.shininess > 0.0f ? std::pow(kNegligibleSpecular, 1.0f / mat.shininess) : 0.0f;
  out->alpha = mat.diffuse[3];
  for (int c = 0; c < 3; ++c) {
    out->emission[c] = mat.emission[c];
    out->model_ambient[c] = model.ambient[c];
    out->material_specular[c] = mat.specular[c];
    out->base[c] = mat.emission[c] + model.ambient[c] * mat.ambient[c];
  }
  for (uint32_t i = 0; i < kMaxLights; ++i) {
    if (!enabled[i]) continue;
    const Light& l = lights[i];
    LightSetup& s = out->light[out->count++];
    bool any_specular = false;
    for (int c = 0; c < 3; ++c) {
      s.ambient[c] = color_material ? l.ambient[c] : l.ambient[c] * mat.ambient[c];
      s.diffuse[c] = color_material ? l.diffuse[c] : l.diffuse[c] * mat.diffuse[c];
      s.specular[c] = l.specular[c] * mat.specular[c];
      any_specular = any_specular || s.specular[c] != 0.0f;
    }
    s.specular_on = any_specular;
    s.positional = l.position[3] != 0.0f;
    if (s.positional) {
      for (int c = 0; c < 3; ++c) s.position[c] = l.position[c] / l.position[3];
    } else {
      const float len = std::sqrt(l.position[0] * l.position[0] + l.position[1] * l.position[1] +
                                  l.position[2] * l.position[2]);
      const float inv = len > 0.0f ? 1.0f / len : 0.0f;
      for (int c = 0; c < 3; ++c) s.position[c] = l.position[c] * inv;
      float h[3] = {s.position[0], s.position[1], s.position[2] + 1.0f};
      const float hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      const float hinv = hl > 0.0f ? 1.0f / hl : 0.0f;
      for (int c = 0; c < 3; ++c) s.half_dir[c] = h[c] * hinv;
    }
    s.spot = l.spot_cutoff != 180.0f;
    const float dl = std::sqrt(l.spot_direction[0] * l.spot_direction[0] +
                               l.spot_direction[1] * l.spot_direction[1] +
                               l.spot_direction[2] * l.spot_direction[2]);
    const float dinv = dl > 0.0f ? 1.0f / dl : 0.0f;
    for (int c = 0; c < 3; ++c) s.spot_dir[c] = l.spot_direction[c] * dinv;
    s.spot_exponent = l.spot_exponent;
    s.spot_exponent_int = whole_exponent(l.spot_exponent);
    s.spot_cos_cutoff = std::cos(l.spot_cutoff * 3.14159265358979323846f / 180.0f);
    for (int c = 0; c < 3; ++c) s.attenuation[c] = l.attenuation[c];
    s.attenuated = s.positional && (l.attenuation[0] != 1.0f || l.attenuation[1] != 0.0f ||
                                    l.attenuation[2] != 0.0f);
  }
}

// [0, 1] clamp that maps NaN to 0 (a NaN normal must not reach the driver
// as a colour) and compiles to compares, unlike std::fmin/fmax.
inline float clamp_unit(float v) { return !(v > 0.0f) ? 0.0f : (v < 1.0f ? v : 1.0f); }

// Lit colour of one side. eye: vertex in eye space (x, y, z; w divided out);
// n: the eye-space normal facing the side being lit; cm: the vertex colour
// when colour material is on (ambient and diffuse follow it), else unused.
// The result is clamped to [0, 1] as GL requires before interpolation.
inline void shade(const LightingSetup& s, const float eye[3], const float n[3], const float cm[4],
                  float out[4]) {
  float r[3];
  if (s.color_material)
    for (int c = 0; c < 3; ++c) r[c] = s.emission[c] + s.model_ambient[c] * cm[c];
  else
    for (int c = 0; c < 3; ++c) r[c] = s.base[c];
  for (uint32_t i = 0; i < s.count; ++i) {
    const LightSetup& l = s.light[i];
    float L[3], h[3];
    float k = 1.0f;
    if (l.positional) {
      for (int c = 0; c < 3; ++c) L[c] = l.position[c] - eye[c];
      const float d2 = L[0] * L[0] + L[1] * L[1] + L[2] * L[2];
      const float d = std::sqrt(d2);
      const float inv = d > 0.0f ? 1.0f / d : 0.0f;
      for (int c = 0; c < 3; ++c) L[c] *= inv;
      if (l.attenuated) {
        const float den = l.attenuation[0] + l.attenuation[1] * d + l.attenuation[2] * d2;
        k = den > 0.0f ? 1.0f / den : 0.0f;
      }
      if (l.spot) {
        const float cos_a = -(L[0] * l.spot_dir[0] + L[1] * l.spot_dir[1] + L[2] * l.spot_dir[2]);
        if (cos_a < l.spot_cos_cutoff) continue;  // outside the cone: this light adds nothing
        if (l.spot_exponent != 0.0f) k *= raise(cos_a, l.spot_exponent, l.spot_exponent_int);
      }
      h[0] = L[0];
      h[1] = L[1];
      h[2] = L[2] + 1.0f;
      const float hl2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
      const float hinv = hl2 > 0.0f ? 1.0f / std::sqrt(hl2) : 0.0f;
      for (int c = 0; c < 3; ++c) h[c] *= hinv;
    } else {
      for (int c = 0; c < 3; ++c) {
        L[c] = l.position[c];
        h[c] = l.half_dir[c];
      }
    }
    const float ndotl = n[0] * L[0] + n[1] * L[1] + n[2] * L[2];
    float c_amb[3], c_dif[3];
    for (int c = 0; c < 3; ++c) {
      c_amb[c] = s.color_material ? l.ambient[c] * cm[c] : l.ambient[c];
      c_dif[c] = s.color_material ? l.diffuse[c] * cm[c] : l.diffuse[c];
    }
    float spec = 0.0f;
    if (ndotl > 0.0f && l.specular_on) {
      const float ndoth = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
      if (ndoth > s.specular_floor) spec = raise(ndoth, s.shininess, s.shininess_int);
    }
    const float d = ndotl > 0.0f ? ndotl : 0.0f;
    for (int c = 0; c < 3; ++c) r[c] += k * (c_amb[c] + d * c_dif[c] + spec * l.specular[c]);
  }
  for (int c = 0; c < 3; ++c) out[c] = clamp_unit(r[c]);
  out[3] = clamp_unit(s.color_material ? cm[3] : s.alpha);
}

}  // namespace gles
