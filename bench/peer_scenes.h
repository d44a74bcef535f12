// Scenes the Mesa-peer benchmark adds to the demo scenes: plain GLES 1.1,
// like those, so the same code runs on every library.
//   points_lines   8,000 points of sizes 1-4 and 6,000 line segments (the
//                  point/line path)
//   texture_heavy  two 256x256 mipmapped textures combined on two units,
//                  trilinear, 4 blended full-screen layers (texture- and
//                  fragment-bound)
#pragma once

#include <memory>
#include <string_view>

#include "scenes/scene.h"

namespace bench {

// The demo scenes (apps/scenes) and the two above, in the benchmark's order.
inline constexpr std::string_view kPeerScenes[] = {"flat_shaded", "gouraud",      "textured",
                                                   "lit_mesh",    "points_lines", "texture_heavy"};

// A scene of kPeerScenes; nullptr for an unknown name.
std::unique_ptr<scenes::Scene> make_peer_scene(std::string_view name);

}  // namespace bench
