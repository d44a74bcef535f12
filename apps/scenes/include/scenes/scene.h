// The demo scenes as a library: each is plain GLES 1.1 drawn into whatever
// context is current, so the app mains, tools/emdavid-demo and bench/ run the
// same code. init() creates GL objects once per context; draw() renders one
// frame (clear included) and leaves the swap to the caller.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

namespace scenes {

class Scene {
 public:
  virtual ~Scene() = default;
  virtual const char* name() const = 0;
  virtual void init(uint32_t width, uint32_t height) = 0;
  virtual void draw(uint32_t frame) = 0;
};

// The four scenes sve/, bench/ and the simDavid tests run, in demo order:
// flat_shaded, gouraud, textured, lit_mesh (the whole catalogue and each
// scene's factory: scenes/catalog.h).
std::span<const std::string_view> names();
// nullptr for an unknown name.
std::unique_ptr<Scene> make(std::string_view name);

// Loads a symmetric perspective projection (vertical field of view in
// degrees, as gluPerspective) and an identity modelview, leaving
// GL_MODELVIEW current: the camera set-up every scene starts from.
void perspective(float fovy_deg, float aspect, float n, float f);

}  // namespace scenes
