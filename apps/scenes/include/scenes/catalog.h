// Every demo scene: the catalogue in the order the main job
// (tools/emdavid-demo) runs them, and each scene's own factory. A program
// that calls one factory (as each demo app does) links only that scene and
// the assets it draws; make_demo links them all. lit_mesh stays last: it is
// the 100k-vertex benchmark scene.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "scenes/scene.h"

namespace scenes {

// flat_shaded, gouraud, textured, envmap, teapot, flight, lit_mesh.
std::span<const std::string_view> demo_names();
// nullptr for an unknown name.
std::unique_ptr<Scene> make_demo(std::string_view name);

// A cube, a sphere and a torus, faceted, GL_FLAT, one light.
std::unique_ptr<Scene> make_flat_shaded();
// Per-vertex colours + two lights, specular.
std::unique_ptr<Scene> make_gouraud();
// Mipmapped checkerboard floor to the horizon, RGB565 cube.
std::unique_ptr<Scene> make_textured();
// A sphere with sphere-map coordinates (computed on the CPU per frame, GLES
// 1.1 has no GL_SPHERE_MAP) and a torus with cube-map reflection
// (GL_OES_texture_cube_map texgen), in a cube-mapped sky, orbiting camera.
std::unique_ptr<Scene> make_envmap();
// The Utah teapot (POV-Ray's Bezier patches, tessellated) as polished gold:
// lit base colour modulated by the cube-map reflection of the same world.
std::unique_ptr<Scene> make_teapot();
// Terrain height field with fog, a sky dome, and an aircraft flying a
// banked, climbing circuit followed by a chase camera.
std::unique_ptr<Scene> make_flight();
// The T&L benchmark: 202,752 lit triangles, three lights.
std::unique_ptr<Scene> make_lit_mesh();

}  // namespace scenes
