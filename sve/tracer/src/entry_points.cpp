// Every traced entry point, written once by expanding the call table's
// X-macro list: gl* names are exported as themselves (the version script
// decides which), egl* names are internal and reach the program through
// libEGL.so.1 (egl_forward.cpp).
#include "entry_points.h"

#include <array>

#include "traced_call.h"

#define SVE_GL_CALL(name, ret, params, args)                                        \
  extern "C" GL_API ret GL_APIENTRY name params {                                  \
    return ::sve::tracer::traced<::sve::CallId::name, &::sve::GlesDispatch::name> args; \
  }
// An OES alias is traced under its own name (not exported; eglGetProcAddress only).
#define SVE_GL_ALIAS(name, ret, params, args, core) SVE_GL_CALL(name, ret, params, args)
#define SVE_EGL_CALL(name, ret, params, args)                                      \
  namespace sve::tracer::egl {                                                     \
  static ret EGLAPIENTRY name params {                                             \
    return ::sve::tracer::traced<::sve::CallId::name, &::sve::EglDispatch::name> args; \
  }                                                                                \
  }
#include "sve/call_list.inc"
#undef SVE_GL_CALL
#undef SVE_EGL_CALL

const sve::EglDispatch sve_tracer_egl_entry_points_v1 = [] {
  sve::EglDispatch d;
#define SVE_GL_CALL(name, ret, params, args)
#define SVE_EGL_CALL(name, ret, params, args) d.name = &::sve::tracer::egl::name;
#include "sve/call_list.inc"
#undef SVE_GL_CALL
#undef SVE_EGL_CALL
  return d;
}();

namespace sve::tracer {

void* wrapper_address(CallId id) {
  static const std::array<void*, kCallCount> table = [] {
    std::array<void*, kCallCount> t{};
#define SVE_GL_CALL(name, ret, params, args) t[static_cast<std::size_t>(CallId::name)] = reinterpret_cast<void*>(&::name);
#define SVE_GL_ALIAS(name, ret, params, args, core) SVE_GL_CALL(name, ret, params, args)
#define SVE_EGL_CALL(name, ret, params, args) \
  t[static_cast<std::size_t>(CallId::name)] = reinterpret_cast<void*>(&::sve::tracer::egl::name);
#include "sve/call_list.inc"
#undef SVE_GL_CALL
#undef SVE_EGL_CALL
    return t;
  }();
  return table[static_cast<std::size_t>(id)];
}

}  // namespace sve::tracer
