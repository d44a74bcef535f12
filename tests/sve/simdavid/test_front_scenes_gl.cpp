// The gl* symbols the compiled-in demo scenes call, each forwarding through
// one table chosen at run time (simDavid's dispatch or Mesa's, dlopened), so
// the same scene code draws on both in one process. The executable is not
// linked against any GL library, so these are the only gl* it sees.
#include "test_front_scenes_gl.h"

namespace simdavid::testing {
sve::GlesDispatch g_scene_gl;
}  // namespace simdavid::testing

#define SVE_GL_CALL(name, ret, params, args) \
  ret GL_APIENTRY name params { return simdavid::testing::g_scene_gl.name args; }
#define SVE_EGL_CALL(name, ret, params, args)
#include "sve/call_list.inc"
#undef SVE_GL_CALL
#undef SVE_EGL_CALL
