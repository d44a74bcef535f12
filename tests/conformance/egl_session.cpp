#include "egl_session.h"

#include <EGL/eglext.h>

#include <cstdio>

namespace conform {

const char* config_name(Config c) {
  switch (c) {
    case Config::kRgba8888Z24S8: return "rgba8888_z24s8";
    case Config::kRgba8888: return "rgba8888";
    case Config::kRgb565Z24S8: return "rgb565_z24s8";
    case Config::kRgb565: return "rgb565";
  }
  return "?";
}

EGLDisplay open_display() {
  EGLDisplay d = EGL_NO_DISPLAY;
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display) d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d == EGL_NO_DISPLAY) {
    std::fprintf(stderr, "conform: no EGL display (error 0x%04x)\n", eglGetError());
    return EGL_NO_DISPLAY;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) {
    std::fprintf(stderr, "conform: eglInitialize failed (error 0x%04x)\n", eglGetError());
    return EGL_NO_DISPLAY;
  }
  return d;
}

EGLConfig find_config(EGLDisplay d, Config c) {
  const bool rgb565 = c == Config::kRgb565 || c == Config::kRgb565Z24S8;
  const bool depth = c == Config::kRgba8888Z24S8 || c == Config::kRgb565Z24S8;
  const EGLint want[][2] = {{EGL_RED_SIZE, rgb565 ? 5 : 8},    {EGL_GREEN_SIZE, rgb565 ? 6 : 8},
                            {EGL_BLUE_SIZE, rgb565 ? 5 : 8},   {EGL_ALPHA_SIZE, rgb565 ? 0 : 8},
                            {EGL_DEPTH_SIZE, depth ? 24 : 0}, {EGL_STENCIL_SIZE, depth ? 8 : 0}};
  EGLint attribs[2 * 6 + 5];
  int n = 0;
  for (const auto& w : want) {
    attribs[n++] = w[0];
    attribs[n++] = w[1];
  }
  attribs[n++] = EGL_SURFACE_TYPE;
  attribs[n++] = EGL_PBUFFER_BIT;
  attribs[n++] = EGL_RENDERABLE_TYPE;
  attribs[n++] = EGL_OPENGL_ES_BIT;
  attribs[n++] = EGL_NONE;
  // eglChooseConfig treats sizes as minimums; take the first exact match.
  EGLConfig configs[128];
  EGLint count = 0;
  if (!eglChooseConfig(d, attribs, configs, 128, &count)) return nullptr;
  for (EGLint i = 0; i < count; ++i) {
    bool exact = true;
    for (const auto& w : want) {
      EGLint v = -1;
      exact = exact && eglGetConfigAttrib(d, configs[i], w[0], &v) && v == w[1];
    }
    if (exact) return configs[i];
  }
  return nullptr;
}

bool open_session(Config c, int width, int height, EglSession* s) {
  s->display = open_display();
  if (s->display == EGL_NO_DISPLAY) return false;
  s->config = find_config(s->display, c);
  if (!s->config) {
    std::fprintf(stderr, "conform: no config %s\n", config_name(c));
    return false;
  }
  const EGLint surface_attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  s->surface = eglCreatePbufferSurface(s->display, s->config, surface_attribs);
  if (s->surface == EGL_NO_SURFACE) {
    std::fprintf(stderr, "conform: eglCreatePbufferSurface failed (0x%04x)\n", eglGetError());
    return false;
  }
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  s->context = eglCreateContext(s->display, s->config, EGL_NO_CONTEXT, context_attribs);
  if (s->context == EGL_NO_CONTEXT) {
    std::fprintf(stderr, "conform: eglCreateContext failed (0x%04x)\n", eglGetError());
    return false;
  }
  if (!eglMakeCurrent(s->display, s->surface, s->surface, s->context)) {
    std::fprintf(stderr, "conform: eglMakeCurrent failed (0x%04x)\n", eglGetError());
    return false;
  }
  return true;
}

void close_session(EglSession* s) {
  if (s->display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (s->context != EGL_NO_CONTEXT) eglDestroyContext(s->display, s->context);
  if (s->surface != EGL_NO_SURFACE) eglDestroySurface(s->display, s->surface);
  eglTerminate(s->display);
  *s = EglSession{};
}

}  // namespace conform
