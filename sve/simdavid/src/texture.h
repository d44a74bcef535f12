// Texture storage and sampling. Storage: every level of every face is its
// own block of RGBA8 texels in graphics memory (rows bottom-up), so texel
// addresses are real. Sampling follows GL ES 1.1 section 3.8 in double:
// lambda per fragment from the exact screen-space derivatives of the
// perspective-correct coordinates (rho = the larger of the two derivative
// lengths in texels, 3.8.8 eq. 3.16 without the approximation), the c = 1/2
// magnification switch, mipmap level selection, and texel-index wrapping
// (REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT_OES in the integer form of ES 2.0,
// which for ES 1.1's modes equals the coordinate clamps). Cube maps select
// the face by the major axis (OES_texture_cube_map's table; ties to x, then
// y) and clamp to the face's edge.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "graphics_memory.h"
#include "simdavid/raster.h"

namespace simdavid {

struct TexLevel {
  int width = 0, height = 0;
  uint32_t addr = 0;
  BaseFormat format = BaseFormat::rgba;
  bool present() const { return width > 0; }
};

struct Texture {
  bool cube = false;
  std::array<std::array<TexLevel, kMaxTextureLevels>, 6> faces{};
};

class TextureStore {
 public:
  explicit TextureStore(Memory& memory) : memory_(memory) {}
  TextureId create();
  void destroy(TextureId id);
  void image(TextureId id, int face, int level, int width, int height, BaseFormat format, const uint8_t* rgba);
  void sub_image(TextureId id, int face, int level, int x, int y, int width, int height, const uint8_t* rgba);
  void generate_mipmap(TextureId id);
  bool complete(TextureId id, Filter min_filter) const;
  // nullptr for an unknown id.
  const Texture* find(TextureId id) const;

 private:
  Texture& get(TextureId id);
  Memory& memory_;
  std::vector<std::unique_ptr<Texture>> textures_;  // index id - 1; null once destroyed
};

// Derivatives of the texture coordinates (s, t) or, for cube maps, of
// (s, t, r) at one fragment, in coordinate units per pixel.
struct TexDerivs {
  double dsdx = 0, dtdx = 0, drdx = 0, dsdy = 0, dtdy = 0, drdy = 0;
};

// One enabled, complete unit prepared for a draw.
class Sampler {
 public:
  Sampler(const TextureUnit& unit, const Texture& texture, Memory& memory, OpCounts& counts);
  // (s, t, r) already divided by q; filtered RGBA in [0, 1].
  std::array<double, 4> sample(double s, double t, double r, const TexDerivs& d) const;
  BaseFormat format() const { return texture_.faces[0][0].format; }

 private:
  std::array<double, 4> sample_face(int face, double s, double t, double lambda) const;
  std::array<double, 4> filter(const TexLevel& level, bool linear, double s, double t) const;
  std::array<double, 4> fetch(const TexLevel& level, int i, int j) const;
  const TextureUnit& unit_;
  const Texture& texture_;
  Memory& memory_;
  OpCounts& counts_;
  Wrap wrap_s_, wrap_t_;  // a cube map clamps to the face's edge
  int top_level_ = 0;  // the last level of the chain (q of GL 3.8.8)
  double mag_switch_ = 0;  // c of GL 3.8.9
  bool mipmapped_ = false;
  bool needs_lambda_ = false;  // false when no lambda can change the texel (one filter, no mipmaps)
};

// lambda of GL 3.8.8 for a level-0 size and coordinate derivatives in
// normalised units per pixel (-inf when nothing changes across the pixel).
double texture_lambda(int width, int height, double dsdx, double dtdx, double dsdy, double dtdy);
// The texel index of i for a level of `size` texels under `wrap`.
int wrap_index(Wrap wrap, int i, int size);

}  // namespace simdavid
