// emdavid-bench-peer-runner: one scene on whichever libGLESv1_CM.so.1 /
// libEGL.so.1 the dynamic linker finds: Mesa's from the system, or ours when
// LD_LIBRARY_PATH points at our build's lib/. It links only the Khronos
// SONAMEs, so the two stacks never share a process and run the same code.
// emdavid-bench-peer starts it once per scene, library and run.
//
//   emdavid-bench-peer-runner --scene NAME [--size WxH] [--frames N] [--warmup N]
//
// Prints one JSON object: GL_RENDERER, the host time of every timed frame
// (scene draw + glFinish + eglSwapBuffers, as apps/ measures it) and, when
// the library offers EGL_EMDAVID_frame_stats, the device cycles of each frame
// and the device clock.
#include <EGL/egl.h>
#include <EGL/eglext_emdavid.h>
#include <GLES/gl.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_cli.h"
#include "peer_scenes.h"

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "%s\nusage: emdavid-bench-peer-runner --scene NAME [--size WxH] [--frames N] [--warmup N]\n", why);
  return 2;
}

int egl_failure(const char* what) {
  std::fprintf(stderr, "emdavid-bench-peer-runner: %s failed (EGL error 0x%04X)\n", what, eglGetError());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_name;
  unsigned width = 640, height = 480, frames = 10, warmup = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage("one scene on the GLES 1.1 library the dynamic linker finds");
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const char* v = argv[++i];
    if (a == "--scene") {
      scene_name = v;
    } else if (a == "--size") {
      if (std::sscanf(v, "%ux%u", &width, &height) != 2 || !width || !height) return usage("--size wants WxH");
    } else if (a == "--frames" || a == "--warmup") {
      uint64_t n = 0;
      if (!bench::parse_count("emdavid-bench-peer-runner", a.c_str(), v, a == "--frames" ? 1 : 0, UINT32_MAX, &n))
        return 2;
      (a == "--frames" ? frames : warmup) = static_cast<unsigned>(n);
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }
  auto scene = bench::make_peer_scene(scene_name);
  if (!scene) return usage(("unknown scene '" + scene_name + "'").c_str());

  EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr)) return egl_failure("eglInitialize");
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT,
                                   EGL_RED_SIZE,     8,               EGL_GREEN_SIZE,      8,
                                   EGL_BLUE_SIZE,    8,               EGL_ALPHA_SIZE,      8,
                                   EGL_DEPTH_SIZE,   24,              EGL_STENCIL_SIZE,    8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) return egl_failure("eglChooseConfig");
  const EGLint surface_attribs[] = {EGL_WIDTH, static_cast<EGLint>(width), EGL_HEIGHT, static_cast<EGLint>(height),
                                    EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(dpy, config, surface_attribs);
  if (surface == EGL_NO_SURFACE) return egl_failure("eglCreatePbufferSurface");
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return egl_failure("eglCreateContext");
  if (!eglMakeCurrent(dpy, surface, surface, context)) return egl_failure("eglMakeCurrent");
  const auto query_stats =
      reinterpret_cast<PFNEGLQUERYFRAMESTATSEMDAVIDPROC>(eglGetProcAddress("eglQueryFrameStatsEMDAVID"));

  scene->init(width, height);
  nlohmann::json out;
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  out["scene"] = scene_name;
  out["renderer"] = renderer ? renderer : "";
  out["width"] = width;
  out["height"] = height;
  nlohmann::json host_ms = nlohmann::json::array(), cycles = nlohmann::json::array();
  double clock_hz = 0;
  for (unsigned f = 0; f < warmup + frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    scene->draw(f);
    glFinish();
    eglSwapBuffers(dpy, surface);
    const auto t1 = std::chrono::steady_clock::now();
    if (f < warmup) continue;
    host_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    EGLFrameStatsEMDAVID s{};
    if (query_stats && query_stats(dpy, surface, &s)) {
      cycles.push_back(s.counters[EGL_EMDAVID_COUNTER_CYCLES]);
      clock_hz = s.clock_hz;
    }
  }
  out["gl_error"] = glGetError();
  out["host_ms"] = host_ms;
  if (!cycles.empty()) {
    out["device_cycles"] = cycles;
    out["clock_hz"] = clock_hz;
  }
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, context);
  eglDestroySurface(dpy, surface);
  eglTerminate(dpy);
  std::cout << out.dump() << "\n";
  return 0;
}
