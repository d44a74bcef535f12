// Opens an EGL display the way headless GLES 1.1 tooling does (surfaceless
// platform, else the default display), picks a config by its exact channel
// sizes and makes an ES 1 context current on a pbuffer. Khronos API only:
// the same code runs on Mesa and on our libraries.
#pragma once

#include <EGL/egl.h>

namespace conform {

// The render-target configurations the suite renders with; both stacks have
// each of them with exactly these sizes.
enum class Config { kRgba8888Z24S8, kRgba8888, kRgb565Z24S8, kRgb565 };

const char* config_name(Config c);

struct EglSession {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context = EGL_NO_CONTEXT;
};

// The surfaceless-platform display (eglGetPlatformDisplayEXT) or, when the
// implementation has no such entry point or platform, eglGetDisplay; then
// eglInitialize. Returns EGL_NO_DISPLAY with a message on stderr on failure.
EGLDisplay open_display();

// A config with exactly the sizes of `c`, pbuffer-capable and ES 1
// renderable; nullptr when there is none.
EGLConfig find_config(EGLDisplay d, Config c);

// open_display + find_config + a width x height pbuffer + an ES 1 context,
// made current. False with a message on stderr when any step fails.
bool open_session(Config c, int width, int height, EglSession* s);
void close_session(EglSession* s);

}  // namespace conform
