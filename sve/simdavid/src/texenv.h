// Texture environments (GL ES 1.1 3.7.12, tables 3.17-3.20): the five
// fixed modes by base internal format and GL_COMBINE with every function,
// source and operand, in double with the final clamp to [0, 1].
#pragma once

#include <array>

#include "simdavid/raster.h"

namespace simdavid {

using Rgba = std::array<double, 4>;

// previous: the colour from the unit before (the primary colour for unit 0);
// primary: the fragment's colour; texel: this unit's filtered texel in GL's
// RGBA expansion of `format`; unit_texels: every unit's texel, for the
// crossbar sources (a disabled unit's is undefined by the extension; the
// caller passes zero).
Rgba apply_env(const TexEnv& env, BaseFormat format, const Rgba& primary, const Rgba& previous, const Rgba& texel,
               const std::array<Rgba, kTexUnits>& unit_texels);

}  // namespace simdavid
