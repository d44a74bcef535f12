// The GLES 1.1 texture environment of one texture unit: decoded from
// TEXn_ENV, TEXn_ENV_COLOR, TEXn_COMBINE_RGB/ALPHA and applied per fragment.
//
// Strategy: exact integer arithmetic on 0..255 channels. Every function is
// evaluated as an exact rational in units of 1/255 and rounded to nearest
// once, after the RGB/ALPHA scale and before the clamp to [0, 1], so
// x * y / 255 is round(x * y / 255) (ties cannot occur for a product of two
// bytes; (2n + d) / (2d) rounds half up elsewhere) and ADD_SIGNED's 0.5 and
// DOT3's 0.5 bias are the exact 127.5, not 128.
//
// Choices where GLES 1.1 leaves the result undefined:
//  - DECAL on ALPHA, LUMINANCE or LUMINANCE_ALPHA textures passes the
//    previous colour and alpha through unchanged;
//  - DOT3_RGBA writes the RGB_SCALE-scaled dot product to alpha as well (the
//    alpha function and ALPHA_SCALE are ignored, as in Mesa).
#pragma once

#include <array>
#include <cstdint>

#include "color.h"
#include "hw_regs/emdavid_regs.h"

namespace emdavid {

// GL base internal format a texel format expands from (tables 3.15/3.16).
enum class BaseFormat : uint8_t { ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, RGBA };

constexpr BaseFormat base_format(hw::emdavid::TexFormat f) {
  using hw::emdavid::TexFormat;
  switch (f) {
    case TexFormat::L8: return BaseFormat::LUMINANCE;
    case TexFormat::A8: return BaseFormat::ALPHA;
    case TexFormat::LA88: return BaseFormat::LUMINANCE_ALPHA;
    case TexFormat::RGB565:
    case TexFormat::RGB888: return BaseFormat::RGB;
    case TexFormat::RGBA8888:
    case TexFormat::RGBA4444:
    case TexFormat::RGBA5551: return BaseFormat::RGBA;
  }
  return BaseFormat::RGBA;
}

// One COMBINE_RGB or COMBINE_ALPHA word.
struct CombineStage {
  hw::emdavid::CombineFunc func = hw::emdavid::CombineFunc::MODULATE;
  std::array<hw::emdavid::CombineSource, 3> src{};
  std::array<hw::emdavid::CombineOperand, 3> op{};
  uint32_t log2_scale = 0;  // RGB_SCALE / ALPHA_SCALE code: 0 = 1, 1 = 2, 2 = 4
};

struct EnvState {
  hw::emdavid::TexEnvMode mode = hw::emdavid::TexEnvMode::MODULATE;
  Rgba8 color{0, 0, 0, 0};  // TEXn_ENV_COLOR, the CONSTANT source and BLEND's Cc
  CombineStage rgb, alpha;

  static EnvState decode(uint32_t env, uint32_t env_color, uint32_t combine_rgb, uint32_t combine_alpha);
};

// NONE or BAD_TEX_CONFIG: a MODE, source or scale code past the enum, a DOT3
// alpha function, or a colour operand (SRC_COLOR, ONE_MINUS_SRC_COLOR) for
// alpha. Checked once per state change so apply_env() needs no checks.
hw::emdavid::ErrorCode validate_env(const EnvState& env);

// Whether COMBINE reads the texel of `unit` through the crossbar sources
// TEXTURE0/TEXTURE1, so the span routine knows which texels to provide.
bool env_reads_unit(const EnvState& env, uint32_t unit);

// The colour after this unit. primary: the fragment's interpolated colour;
// previous: the output of the unit before (primary for unit 0); texel: this
// unit's filtered texel in GL expansion; unit_texels: the texels of units 0
// and 1 for TEXTURE0/TEXTURE1, needed only when env_reads_unit() says so (may
// be null otherwise). `env` must have passed validate_env().
Rgba8 apply_env(const EnvState& env, hw::emdavid::TexFormat fmt, Rgba8 primary, Rgba8 previous, Rgba8 texel,
                const Rgba8* unit_texels);

}  // namespace emdavid
