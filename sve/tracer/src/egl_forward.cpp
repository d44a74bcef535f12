// libEGL.so.1 of the shim: each egl* export calls the tracing wrapper in
// libGLESv1_CM.so.1 (entry_points.cpp), where the one session lives.
#include "entry_points.h"

#define SVE_GL_CALL(name, ret, params, args)
#define SVE_EGL_CALL(name, ret, params, args) \
  extern "C" EGLAPI ret EGLAPIENTRY name params { return sve_tracer_egl_entry_points_v1.name args; }
#include "sve/call_list.inc"
