// sve-scenes: runs one scene (the four demo scenes of apps/scenes or a stiff
// scene of stiff_scenes.h) in a surfaceless EGL pbuffer, one eglSwapBuffers
// per frame, linked against the system SONAMEs libGLESv1_CM.so.1 and
// libEGL.so.1 — so the tracer shim (LD_LIBRARY_PATH=build/sve/lib) records
// it, and it runs on Mesa or, with LD_LIBRARY_PATH=build/lib, on emDavid.
// The demo apps themselves link emDavid statically and cannot be traced.
// --out DIR writes each frame (glReadPixels before the swap, a traced call the
// replay runs into scratch) as DIR/frame_NNNN.png, the names sve-replay uses,
// so a live run and its replay compare file by file.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "stiff_scenes.h"
#include "sve/verify/image.h"

namespace {

int usage(FILE* to) {
  std::fprintf(to,
               "usage: sve-scenes --scene NAME [--size WxH] [--frames N] [--out DIR]\n"
               "  Renders NAME into a surfaceless pbuffer (RGBA8888, 24-bit depth, 8-bit stencil), N frames\n"
               "  (default 2) at WxH (default 640x480), one eglSwapBuffers each; with --out, each frame as\n"
               "  DIR/frame_NNNN.png (read back before the swap).\n"
               "  scenes:");
  for (std::string_view n : scenes::names()) std::fprintf(to, " %.*s", int(n.size()), n.data());
  for (std::string_view n : sve::verify::stiff_scene_names()) std::fprintf(to, " %.*s", int(n.size()), n.data());
  std::fprintf(to, "\n");
  return to == stdout ? 0 : 2;
}

[[noreturn]] void die(const char* what) {
  std::fprintf(stderr, "sve-scenes: %s failed (EGL error 0x%04x)\n", what, eglGetError());
  std::exit(1);
}

// GL rows run bottom-up, PNG rows top-down.
bool write_frame(const std::string& dir, uint32_t index, int width, int height) {
  sve::verify::Image image;
  image.width = width;
  image.height = height;
  std::vector<uint8_t> rows(image.pixels() * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  image.rgba.resize(rows.size());
  const size_t stride = size_t(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(&image.rgba[size_t(y) * stride], &rows[size_t(height - 1 - y) * stride], stride);
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04u.png", index);
  try {
    std::filesystem::create_directories(dir);
    sve::verify::save_png(std::filesystem::path(dir) / name, image);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sve-scenes: %s\n", e.what());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string name, out;
  int width = 640, height = 480;
  long frames = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(stdout);
    if (i + 1 >= argc) return usage(stderr);
    const char* v = argv[++i];
    if (a == "--scene") {
      name = v;
    } else if (a == "--size") {
      if (std::sscanf(v, "%dx%d", &width, &height) != 2 || width < 1 || height < 1 || width > 2048 || height > 2048) {
        std::fprintf(stderr, "sve-scenes: --size %s: expected WxH, 1..2048 each\n", v);
        return 2;
      }
    } else if (a == "--out") {
      out = v;
    } else if (a == "--frames") {
      char* end = nullptr;
      frames = std::strtol(v, &end, 10);
      if (*end || frames < 1) {
        std::fprintf(stderr, "sve-scenes: --frames %s: expected a positive number\n", v);
        return 2;
      }
    } else {
      return usage(stderr);
    }
  }
  std::unique_ptr<scenes::Scene> scene = scenes::make(name);
  if (!scene) scene = sve::verify::make_stiff_scene(name);
  if (!scene) {
    std::fprintf(stderr, "sve-scenes: unknown scene '%s'\n", name.c_str());
    return usage(stderr);
  }
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay dpy = get_platform_display
                       ? get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                       : eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr)) die("eglInitialize");
  const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &count) || count < 1) die("eglChooseConfig");
  const EGLint surface_attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(dpy, config, surface_attribs);
  if (surface == EGL_NO_SURFACE) die("eglCreatePbufferSurface");
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, surface, surface, ctx)) die("eglMakeCurrent");
  scene->init(uint32_t(width), uint32_t(height));
  for (long f = 0; f < frames; ++f) {
    scene->draw(uint32_t(f));
    if (!out.empty() && !write_frame(out, uint32_t(f), width, height)) return 1;
    if (!eglSwapBuffers(dpy, surface)) die("eglSwapBuffers");
  }
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    std::fprintf(stderr, "sve-scenes: %s left GL error 0x%04x\n", name.c_str(), e);
    return 1;
  }
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, ctx);
  eglDestroySurface(dpy, surface);
  eglTerminate(dpy);
  return 0;
}
