// OES_texture_cube_map texgen as the T&L stage table sees it (texgen.cpp).
#pragma once

#include <cstdint>

#include "context.h"

namespace gles {

// Whether an active unit generates its coordinates (the position stage must
// then keep eye coordinates for REFLECTION_MAP).
bool texgen_on(const Context& ctx);
// The stage that generates unit's (s, t, r, q) in place of its texcoord
// stage, or nullptr when GL_TEXTURE_GEN_STR_OES is off on that unit.
StageFn texgen_stage(const Context& ctx, uint32_t unit);

}  // namespace gles
