// scene.h's table: the four scenes sve/, bench/ and the simDavid tests run.
#include "scenes/catalog.h"
#include "scenes/scene.h"

namespace scenes {

namespace {
constexpr std::string_view kNames[] = {"flat_shaded", "gouraud", "textured", "lit_mesh"};
}  // namespace

std::span<const std::string_view> names() { return kNames; }

std::unique_ptr<Scene> make(std::string_view name) {
  if (name == "flat_shaded") return make_flat_shaded();
  if (name == "gouraud") return make_gouraud();
  if (name == "textured") return make_textured();
  if (name == "lit_mesh") return make_lit_mesh();
  return nullptr;
}

}  // namespace scenes
