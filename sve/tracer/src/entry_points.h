// The shim's entry points, one per name of the call table (entry_points.cpp
// expands sve/call_list.inc): the gl* ones are libGLESv1_CM.so.1's exports,
// the egl* ones reach libEGL.so.1's exports through the private table below.
#pragma once

#include "sve/call.h"
#include "sve/dispatch.h"

namespace sve::tracer {

// The tracing wrapper of `id` (what eglGetProcAddress hands the program).
void* wrapper_address(CallId id);

}  // namespace sve::tracer

// libEGL.so.1's egl* functions call these (the session lives here, in
// libGLESv1_CM.so.1, so both libraries share it). The name is versioned by
// hand: a libEGL from another build of the shim must not bind to it.
extern "C" __attribute__((visibility("default"))) const sve::EglDispatch sve_tracer_egl_entry_points_v1;
