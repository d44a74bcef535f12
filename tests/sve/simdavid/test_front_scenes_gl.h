// The table test_front_scenes_gl.cpp's gl* forwarders call.
#pragma once

#include "sve/dispatch.h"

namespace simdavid::testing {
extern sve::GlesDispatch g_scene_gl;
}  // namespace simdavid::testing
