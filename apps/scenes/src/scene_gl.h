// GL set-up the scenes share (scene_gl.cpp): the state every frame starts
// from, one light, one material, a box-filtered mip chain, a GLM matrix
// loaded into GL. (scenes::perspective is in scenes/scene.h: sve/ uses it.)
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <GLES/gl.h>

#include <glm/fwd.hpp>

namespace scenes {

inline constexpr float kPi = 3.14159265f;

// Viewport, clear to (r, g, b), depth test LESS, back-face culling, and
// texturing, fog, blending, colour/texcoord arrays and all lights off.
void base_state(uint32_t w, uint32_t h, float r, float g, float b);
void light(GLenum id, const std::array<float, 4>& pos, const std::array<float, 4>& diffuse,
           const std::array<float, 4>& specular, const std::array<float, 4>& ambient);
void material(const std::array<float, 4>& ambient_diffuse, const std::array<float, 4>& specular, float shininess);
// Uploads rgba (size x size, power of two) and its 2x2 box-filtered mip
// chain down to 1x1 into the bound GL_TEXTURE_2D.
void upload_mipmapped(uint32_t size, const std::vector<uint8_t>& rgba);
// Loads m into the GL matrix `mode` (column-major, as GL wants it) and
// leaves `mode` current.
void load_matrix(GLenum mode, const glm::mat4& m);

}  // namespace scenes
