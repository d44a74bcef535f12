// What the shim costs a program: a GLES 1.1 loop of cheap state calls and of
// client-array draws, timed in-process. Linked against the system SONAMEs
// like any program, so the same binary runs plainly and under the shim:
//
//   build/sve/tracer/sve-tracer-overhead                               # Mesa
//   SVE_TRACE=/tmp/o.svetrace LD_LIBRARY_PATH=build/sve/lib build/sve/tracer/sve-tracer-overhead
//
// Prints one JSON object: ns per state call, us per draw (each draw records
// its 1,000-vertex position and colour arrays), and the options used.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  long calls = 1000000, draws = 2000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--calls") && i + 1 < argc) {
      calls = std::atol(argv[++i]);
    } else if (!std::strcmp(argv[i], "--draws") && i + 1 < argc) {
      draws = std::atol(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: sve-tracer-overhead [--calls N] [--draws N]\n"
                           "  times N glColor4f calls and N 1,000-vertex client-array draws; JSON on stdout\n");
      return !std::strcmp(argv[i], "--help") ? 0 : 2;
    }
  }
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay d = get_platform_display ? get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                                      : EGL_NO_DISPLAY;
  const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
  const EGLint surface_attribs[] = {EGL_WIDTH, 64, EGL_HEIGHT, 64, EGL_NONE};
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, nullptr, nullptr) ||
      !eglChooseConfig(d, config_attribs, &config, 1, &n) || n != 1) {
    std::fprintf(stderr, "sve-tracer-overhead: no EGL display/config (0x%04x)\n", eglGetError());
    return 1;
  }
  EGLSurface s = eglCreatePbufferSurface(d, config, surface_attribs);
  EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attribs);
  if (!eglMakeCurrent(d, s, s, c)) {
    std::fprintf(stderr, "sve-tracer-overhead: eglMakeCurrent failed (0x%04x)\n", eglGetError());
    return 1;
  }

  auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < calls; ++i) glColor4f(0.5f, static_cast<float>(i & 1), 0.25f, 1.0f);
  glFinish();
  const double state_s = seconds_since(t0);

  constexpr int kVertices = 1000;
  std::vector<float> positions(kVertices * 3);
  std::vector<unsigned char> colors(kVertices * 4, 200);
  for (int v = 0; v < kVertices; ++v) {
    positions[v * 3] = static_cast<float>(v % 31) / 31.0f - 0.5f;
    positions[v * 3 + 1] = static_cast<float>(v % 17) / 17.0f - 0.5f;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors.data());
  t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < draws; ++i) glDrawArrays(GL_POINTS, 0, kVertices);
  glFinish();
  const double draw_s = seconds_since(t0);
  eglSwapBuffers(d, s);
  eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglTerminate(d);

  std::printf("{\"calls\": %ld, \"ns_per_state_call\": %.1f, \"draws\": %ld, \"vertices_per_draw\": %d, "
              "\"us_per_draw\": %.2f, \"traced\": %s}\n",
              calls, calls ? 1e9 * state_s / static_cast<double>(calls) : 0.0, draws, kVertices,
              draws ? 1e6 * draw_s / static_cast<double>(draws) : 0.0, std::getenv("SVE_TRACE") ? "true" : "false");
  return 0;
}
