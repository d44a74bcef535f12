// A small GLES 1.1 program for the tracer tests, linked against the system
// SONAMEs like any program built for Mesa: client arrays (interleaved, with
// first > 0), client and buffer-object indices, a vertex buffer, a mipmapped
// texture with UNPACK_ALIGNMENT 1, a light, draw-texture fetched through
// eglGetProcAddress, two frames and a call from a second thread. Its call
// sequence is fixed (no loops over configs or queries that differ between
// implementations), so a test can expect it call by call.
//
//   tracer_probe --out FRAMES [--abort-after-first-frame]
//     writes both frames (RGBA8, GL row order) to FRAMES; with the flag it
//     dies by SIGABRT right after the first eglSwapBuffers (a crash test)
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "probe_scene.h"

namespace {

int fail(const char* what) {
  std::fprintf(stderr, "tracer_probe: %s failed (EGL 0x%04x, GL 0x%04x)\n", what, eglGetError(), glGetError());
  return 1;
}

void read_frame(std::vector<uint8_t>* frames) {
  const std::size_t at = frames->size();
  frames->resize(at + std::size_t{probe::kWidth} * probe::kHeight * 4);
  glReadPixels(0, 0, probe::kWidth, probe::kHeight, GL_RGBA, GL_UNSIGNED_BYTE, frames->data() + at);
}

}  // namespace

int main(int argc, char** argv) {
  const bool crash = argc == 4 && std::strcmp(argv[3], "--abort-after-first-frame") == 0;
  if ((argc != 3 && !crash) || std::strcmp(argv[1], "--out") != 0) {
    std::fprintf(stderr, "usage: tracer_probe --out FRAMES [--abort-after-first-frame]\n");
    return 2;
  }
  using probe::kVertices;
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) return fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) return fail("eglInitialize");
  const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(d, config_attribs, &config, 1, &configs) || configs != 1) return fail("eglChooseConfig");
  const EGLint surface_attribs[] = {EGL_WIDTH, probe::kWidth, EGL_HEIGHT, probe::kHeight, EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(d, config, surface_attribs);
  if (surface == EGL_NO_SURFACE) return fail("eglCreatePbufferSurface");
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(d, surface, surface, context)) return fail("eglMakeCurrent");
  std::vector<uint8_t> frames;

  // Frame 0: interleaved client arrays drawn from vertex 2 on.
  glViewport(0, 0, probe::kWidth, probe::kHeight);
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(probe::kModelview.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(probe::Vertex), kVertices[0].position);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(probe::Vertex), kVertices[0].color);
  glDrawArrays(GL_TRIANGLES, 2, 3);

  // A lit draw with client indices.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, probe::kLightPosition.data());
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, probe::kMaterial.data());
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, probe::kNormals.data());
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, probe::kIndices.data());
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_NORMAL_ARRAY);

  // A mipmapped RGB texture with byte-aligned rows (the 2x2 and 1x1 levels
  // are shorter than with the default alignment of 4).
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  std::vector<uint8_t> levels[probe::kTextureLevels];
  for (int level = 0; level < probe::kTextureLevels; ++level) levels[level] = probe::texture_level(level);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, levels[0].data());
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, levels[1].data());
  glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, levels[2].data());
  glTexImage2D(GL_TEXTURE_2D, 3, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, levels[3].data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glClientActiveTexture(GL_TEXTURE0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, sizeof(probe::Vertex), kVertices[0].texcoord);

  // Positions from a vertex buffer, indices from an element array buffer,
  // colours and texture coordinates still client arrays.
  GLuint buffers[2] = {};
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof(kVertices), kVertices.data(), GL_STATIC_DRAW);
  glVertexPointer(3, GL_FLOAT, sizeof(probe::Vertex), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(probe::kBufferIndices), probe::kBufferIndices.data(), GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, nullptr);
  read_frame(&frames);
  if (!eglSwapBuffers(d, surface)) return fail("eglSwapBuffers");
  if (crash) std::abort();

  // Frame 1: draw-texture through eglGetProcAddress; deleting the buffers
  // unbinds them, so the last draw's indices are client memory again.
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLint crop[4] = {0, 0, 8, 8};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
  const auto draw_tex = reinterpret_cast<PFNGLDRAWTEXIOESPROC>(eglGetProcAddress("glDrawTexiOES"));
  if (!draw_tex) return fail("eglGetProcAddress(glDrawTexiOES)");
  if (eglGetProcAddress("eglNotAnEntryPointEXT")) return fail("eglGetProcAddress(eglNotAnEntryPointEXT) != NULL");
  draw_tex(4, 4, 0, 16, 16);
  glDeleteBuffers(2, buffers);
  glVertexPointer(3, GL_FLOAT, sizeof(probe::Vertex), kVertices[0].position);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, probe::kIndices.data());
  read_frame(&frames);
  if (!eglSwapBuffers(d, surface)) return fail("eglSwapBuffers");

  std::thread([] { eglQueryAPI(); }).join();
  eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(d, context);
  eglDestroySurface(d, surface);
  eglTerminate(d);

  const std::string tmp = std::string(argv[2]) + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f || std::fwrite(frames.data(), 1, frames.size(), f) != frames.size() || std::fclose(f) != 0 ||
      std::rename(tmp.c_str(), argv[2]) != 0) {
    std::fprintf(stderr, "tracer_probe: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
