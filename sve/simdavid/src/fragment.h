// Per-fragment work of a draw: attribute evaluation from the primitive's
// planes (perspective correct), texturing, fog, the coverage of smooth
// primitives, then the GL order of tests and writes (GL ES 1.1 4.1):
// alpha test, stencil, depth, blend or logic op, colour mask, write.
// Two colour results are kept: the stored word (rounded to the surface's
// bits, what GL reads back) and the float colour buffer beside it, blended
// against its own unrounded values, for float (EXR) frames. A surface of a
// Rasterizer made without float_colour keeps only the word; the word never
// depends on the float buffer, so it is the same either way.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "graphics_memory.h"
#include "simdavid/raster.h"
#include "texenv.h"
#include "texture.h"

namespace simdavid {

// A surface in graphics memory. Colour words: 4 bytes R, G, B, A in address
// order when the channels need more than 16 bits (8888, 8880); otherwise a
// 16-bit word with the first component in the top bits (GL's
// UNSIGNED_SHORT_5_6_5 / 4_4_4_4 / 5_5_5_1). Depth/stencil words: 16 bits
// (Z16) or 32 bits with Z in the top `depth` bits and stencil in the low 8.
struct Surface {
  SurfaceDesc desc;
  uint32_t color_addr = 0, depth_addr = 0;
  uint32_t color_bytes = 0, depth_bytes = 0;  // per pixel; 0 = no such buffer
  std::array<int, 4> bits{};                  // colour bits per channel
  std::array<int, 4> shift{};                 // position of each channel in the word
  int depth_shift = 0;
  uint32_t depth_max = 0;    // 2^depth - 1
  uint32_t stencil_max = 0;  // 2^stencil - 1
  std::vector<float> color_float;  // RGBA per pixel, unrounded, clamped to [0, 1]; empty: none
  // false: the buffer is another object's (SurfaceBuffers), not released with the surface.
  bool owns_color = true, owns_depth = true;

  bool has_float() const { return !color_float.empty(); }
  // The float colour buffer from the words in memory (a surface on a buffer
  // that already holds an image: a texture level, a renderbuffer); nothing
  // without a float buffer.
  void seed_float(const Memory& m);

  uint32_t pack(const Rgba& c) const;
  Rgba unpack(uint32_t word) const;
  // Inline: clears, read-back and every fragment touch these per pixel.
  uint32_t load_color(const Memory& m, uint32_t pixel) const {
    return load_word(m.at(color_addr + pixel * color_bytes), color_bytes);
  }
  void store_color(Memory& m, uint32_t pixel, uint32_t word) const {
    // An RGB888 word's fourth byte is A = 1 (GL 3.6.2's RGB to RGBA), so an
    // RGB texture level rendered to stays a valid RGBA8 texel word.
    if (color_bytes == 4 && bits[3] == 0) word |= 0xffu << 24;
    store_word(m.at(color_addr + pixel * color_bytes), color_bytes, word);
  }
  uint32_t load_depth(const Memory& m, uint32_t pixel) const {
    return load_word(m.at(depth_addr + pixel * depth_bytes), depth_bytes);
  }
  void store_depth(Memory& m, uint32_t pixel, uint32_t word) const {
    store_word(m.at(depth_addr + pixel * depth_bytes), depth_bytes, word);
  }

 private:
  // A 2- or 4-byte word, least significant byte first.
  static uint32_t load_word(const uint8_t* p, uint32_t bytes) {
    const uint32_t low = uint32_t{p[0]} | uint32_t{p[1]} << 8;
    return bytes == 4 ? low | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24 : low;
  }
  static void store_word(uint8_t* p, uint32_t bytes, uint32_t word) {
    p[0] = static_cast<uint8_t>(word);
    p[1] = static_cast<uint8_t>(word >> 8);
    if (bytes == 4) {
      p[2] = static_cast<uint8_t>(word >> 16);
      p[3] = static_cast<uint8_t>(word >> 24);
    }
  }
};

// Surface layout for a descriptor (addresses left 0), with a float colour
// buffer when float_colour. Throws std::invalid_argument for a colour or
// depth/stencil format it cannot store.
Surface make_surface(const SurfaceDesc& desc, bool float_colour);

// An attribute as a plane over the window, about the primitive's origin:
// value(x, y) = v + a (x - ox) + b (y - oy).
struct Plane {
  double v = 0, a = 0, b = 0;
  double at(double dx, double dy) const { return v + a * dx + b * dy; }
};

// The planes of one primitive. Perspective-correct attributes are stored
// multiplied by 1/w (plane w) and divided back per fragment; z is linear in
// window space (GL 3.5.1). Texture planes are (s, t, r, q) / w, so s/q per
// fragment is both the perspective and the projective divide.
struct Planes {
  double ox = 0, oy = 0;
  Plane w, z, fog;
  std::array<Plane, 4> color;
  std::array<std::array<Plane, 4>, kTexUnits> tex;
  bool flat = false;  // colour = flat_color, not the planes
  Rgba flat_color{};
};

class FragmentPipeline {
 public:
  FragmentPipeline(const RasterState& state, Surface& surface, Memory& memory, const TextureStore& textures,
                   OpCounts& counts);
  bool active_unit(int unit) const { return samplers_[unit].has_value(); }
  // One fragment of pixel (x, y) evaluated at window point (px, py) of the
  // planes; coverage in (0, 1] scales alpha (smooth points and lines).
  void fragment(const Planes& planes, int x, int y, double px, double py, double coverage);

 private:
  void write(int x, int y, double z, Rgba color);
  const RasterState& state_;
  Surface& surface_;
  Memory& memory_;
  OpCounts& counts_;
  std::array<std::optional<Sampler>, kTexUnits> samplers_;
  bool depth_active_, stencil_active_, color_read_;
};

}  // namespace simdavid
