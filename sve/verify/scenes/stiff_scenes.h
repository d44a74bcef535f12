// Scenes that stress one fixed-point format each, beside the four demo
// scenes (apps/scenes): the sweep's "stiff" cases. Plain GLES 1.1 through the
// scenes::Scene interface, animated from the frame number only.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "scenes/scene.h"

namespace sve::verify {

// perspective_floor: a mipmapped checkerboard floor from the viewer's feet
//   to the horizon (far/near 400): texture-coordinate precision and LOD.
// z_fight: planes 1/2000 of the depth range apart, seen from 50 to 900
//   units with near = 1: depth precision (z bits) decides which one wins.
std::span<const std::string_view> stiff_scene_names();
std::unique_ptr<scenes::Scene> make_stiff_scene(std::string_view name);

}  // namespace sve::verify
