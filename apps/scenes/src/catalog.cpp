// The demo catalogue (scenes/catalog.h): every scene, in the main job's order.
#include "scenes/catalog.h"

namespace scenes {

namespace {
constexpr std::string_view kDemo[] = {"flat_shaded", "gouraud", "textured", "envmap", "teapot", "flight", "lit_mesh"};
}  // namespace

std::span<const std::string_view> demo_names() { return kDemo; }

std::unique_ptr<Scene> make_demo(std::string_view name) {
  if (name == "envmap") return make_envmap();
  if (name == "teapot") return make_teapot();
  if (name == "flight") return make_flight();
  return make(name);
}

}  // namespace scenes
