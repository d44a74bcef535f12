// The data tracer_probe draws with, shared with the tests that check the
// trace recorded exactly these bytes. Deterministic, no GL calls.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace probe {

inline constexpr int kWidth = 64;
inline constexpr int kHeight = 48;

struct Vertex {  // interleaved client array: position, colour, texcoord
  float position[3];
  uint8_t color[4];
  float texcoord[2];
};

// Eight vertices; the client-array draw uses 2..7 (first = 2), so the
// recorded block must still start at vertex 0.
inline const std::array<Vertex, 8> kVertices = {{
    {{-0.9f, -0.9f, 0.0f}, {255, 0, 0, 255}, {0.0f, 0.0f}},
    {{0.9f, -0.9f, 0.0f}, {0, 255, 0, 255}, {1.0f, 0.0f}},
    {{-0.8f, -0.8f, 0.1f}, {0, 0, 255, 255}, {0.0f, 0.0f}},
    {{0.8f, -0.8f, 0.1f}, {255, 255, 0, 255}, {1.0f, 0.0f}},
    {{0.0f, 0.8f, 0.1f}, {0, 255, 255, 255}, {0.5f, 1.0f}},
    {{-0.5f, 0.0f, -0.2f}, {255, 0, 255, 255}, {0.0f, 1.0f}},
    {{0.5f, 0.0f, -0.2f}, {128, 128, 128, 255}, {1.0f, 1.0f}},
    {{0.0f, -0.6f, -0.2f}, {64, 192, 32, 255}, {0.5f, 0.0f}},
}};

inline const std::array<float, 3 * 8> kNormals = {0, 0, 1, 0, 0, 1, 0, 0.6f, 0.8f, 0, 0.6f, 0.8f,
                                                  0.6f, 0, 0.8f, 0.6f, 0, 0.8f, 0, 0, 1, 0, 0, 1};
// Client indices: max 6 (so the arrays' blocks end at vertex 6).
inline const std::array<uint16_t, 6> kIndices = {2, 3, 4, 5, 6, 3};
// Indices in an element array buffer: max 7.
inline const std::array<uint8_t, 3> kBufferIndices = {5, 7, 6};

inline const std::array<float, 16> kModelview = {0.9f, 0.1f, 0, 0, -0.1f, 0.9f, 0, 0, 0, 0, 1, 0, 0.05f, 0, 0, 1};
inline const std::array<float, 4> kLightPosition = {0.3f, 0.4f, 1.0f, 0.0f};
inline const std::array<float, 4> kMaterial = {0.8f, 0.6f, 0.4f, 1.0f};

inline constexpr int kTextureLevels = 4;  // 8x8 .. 1x1, RGB, UNPACK_ALIGNMENT 1

// Bytes GL reads for level `level` (w x w RGB rows, alignment 1).
inline std::vector<uint8_t> texture_level(int level) {
  const int w = 8 >> level;
  std::vector<uint8_t> t(static_cast<std::size_t>(w * w * 3));
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<uint8_t>(k * 37 + level * 91);
  return t;
}

}  // namespace probe
