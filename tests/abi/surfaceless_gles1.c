/* A plain GLES 1.1 program in the pattern headless tools use on Mesa's
 * surfaceless platform: client extensions, eglGetPlatformDisplayEXT through
 * eglGetProcAddress, EGL_PLATFORM_SURFACELESS_MESA, a chosen config, a
 * pbuffer, an ES 1 context. It is built against Debian's Mesa libraries
 * (-lGLESv1_CM -lEGL) and knows nothing of emDavid; the ABI tests run it
 * with LD_LIBRARY_PATH pointing at ours and check what it reports.
 *
 * It clears a 64x64 pbuffer to blue, draws a red triangle over the lower
 * left half, reads back two pixels and prints GL_RENDERER. Exit status 0
 * when the pixels are right and GL_RENDERER starts with --expect-renderer.
 *
 *   --gl-via-getprocaddress  call every GL function through eglGetProcAddress
 *                            (EGL_KHR_client_get_all_proc_addresses)
 *   --dlopen-libgl           dlopen Mesa's libGL.so.1 (RTLD_GLOBAL) first, so
 *                            a second set of gl* symbols is in the process
 *   --expect-interposed      the directly linked glGetString must differ from
 *                            eglGetProcAddress's (run with LD_PRELOAD=libGL.so.1:
 *                            proves our libraries bind their own symbols)
 */
#define _GNU_SOURCE /* dladdr */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#define GL_FUNCTIONS(X) \
  X(glClearColor) X(glClear) X(glViewport) X(glMatrixMode) X(glLoadIdentity) X(glOrthof) X(glColor4f) \
  X(glEnableClientState) X(glVertexPointer) X(glDrawArrays) X(glFinish) X(glReadPixels) X(glGetString) X(glGetError)

static struct {
#define MEMBER(name) __typeof__(&name) name;
  GL_FUNCTIONS(MEMBER)
#undef MEMBER
} gl;

static int fail(const char* what) {
  fprintf(stderr, "surfaceless_gles1: %s failed (EGL error 0x%04X)\n", what, eglGetError());
  return 1;
}

static int has_word(const char* list, const char* word) {
  const size_t n = strlen(word);
  for (const char* p = list ? strstr(list, word) : NULL; p; p = strstr(p + 1, word))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

int main(int argc, char** argv) {
  int via_gpa = 0, dlopen_libgl = 0, expect_interposed = 0;
  const char* expect_renderer = "";
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--gl-via-getprocaddress")) via_gpa = 1;
    else if (!strcmp(argv[i], "--dlopen-libgl")) dlopen_libgl = 1;
    else if (!strcmp(argv[i], "--expect-interposed")) expect_interposed = 1;
    else if (!strcmp(argv[i], "--expect-renderer") && i + 1 < argc) expect_renderer = argv[++i];
    else {
      fprintf(stderr, "usage: %s [--gl-via-getprocaddress] [--dlopen-libgl] [--expect-interposed] "
              "[--expect-renderer PREFIX]\n", argv[0]);
      return 2;
    }
  }
  void* libgl = NULL;
  if (dlopen_libgl && !(libgl = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL))) {
    fprintf(stderr, "surfaceless_gles1: dlopen libGL.so.1: %s\n", dlerror());
    return 1;
  }

  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_word(client, "EGL_EXT_platform_base") || !has_word(client, "EGL_MESA_platform_surfaceless")) {
    fprintf(stderr, "surfaceless_gles1: client extensions lack the surfaceless platform: %s\n", client ? client : "(null)");
    return 1;
  }
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
      (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  if (!get_platform_display) return fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) return fail("eglInitialize");
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return fail("eglBindAPI");
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) return fail("eglChooseConfig");
  const EGLint pbuffer_attribs[] = {EGL_WIDTH, 64, EGL_HEIGHT, 64, EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(dpy, config, pbuffer_attribs);
  if (surface == EGL_NO_SURFACE) return fail("eglCreatePbufferSurface");
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return fail("eglCreateContext");
  if (!eglMakeCurrent(dpy, surface, surface, context)) return fail("eglMakeCurrent");

#define FETCH(name) \
  gl.name = via_gpa ? (__typeof__(&name))eglGetProcAddress(#name) : name; \
  if (!gl.name) return fail("eglGetProcAddress(" #name ")");
  GL_FUNCTIONS(FETCH)
#undef FETCH

  /* Which library each glGetString lives in: the one this program calls
   * directly (the first in the global scope) and the one EGL hands out. */
  Dl_info direct_info = {0}, egl_info = {0};
  dladdr((void*)glGetString, &direct_info);
  dladdr((void*)eglGetProcAddress("glGetString"), &egl_info);
  const char* direct_lib = direct_info.dli_fname ? direct_info.dli_fname : "?";
  const char* egl_lib = egl_info.dli_fname ? egl_info.dli_fname : "?";
  int interposed = strcmp(direct_lib, egl_lib) != 0;
  if (expect_interposed && (!interposed || !strstr(direct_lib, "libGL.so"))) {
    fprintf(stderr, "surfaceless_gles1: expected the directly linked glGetString in libGL.so.1 (preloaded) and "
            "eglGetProcAddress's in another library; got %s and %s\n", direct_lib, egl_lib);
    return 1;
  }
  if (libgl && dlsym(libgl, "glClear") == (void*)gl.glClear) {
    fprintf(stderr, "surfaceless_gles1: libGL.so.1's glClear is the one we call\n");
    return 1;
  }

  gl.glViewport(0, 0, 64, 64);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrthof(0, 64, 0, 64, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glClearColor(0, 0, 1, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat triangle[] = {0, 0, 64, 0, 0, 64};
  gl.glColor4f(1, 0, 0, 1);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glVertexPointer(2, GL_FLOAT, 0, triangle);
  gl.glDrawArrays(GL_TRIANGLES, 0, 3);
  gl.glFinish();
  unsigned char below[4] = {0}, above[4] = {0};
  gl.glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, below);
  gl.glReadPixels(56, 56, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, above);
  /* A copy: the string belongs to the context, which the teardown below frees. */
  char renderer[256] = "";
  const GLubyte* name = gl.glGetString(GL_RENDERER);
  if (name) snprintf(renderer, sizeof renderer, "%s", (const char*)name);
  const GLenum error = gl.glGetError();
  printf("EGL %d.%d\nGL_RENDERER=%s\nbelow=%u,%u,%u,%u above=%u,%u,%u,%u\nglGetString: called directly from %s, "
         "from eglGetProcAddress in %s\n", major, minor, name ? renderer : "(null)", below[0], below[1], below[2],
         below[3], above[0], above[1], above[2], above[3], direct_lib, egl_lib);
  if (!eglSwapBuffers(dpy, surface)) return fail("eglSwapBuffers");
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, context);
  eglDestroySurface(dpy, surface);
  eglTerminate(dpy);
  eglReleaseThread();

  int ok = error == GL_NO_ERROR && name && !strncmp(renderer, expect_renderer, strlen(expect_renderer)) &&
           below[0] == 255 && below[1] == 0 && below[2] == 0 && above[0] == 0 && above[1] == 0 && above[2] == 255;
  if (!ok) fprintf(stderr, "surfaceless_gles1: unexpected result (GL error 0x%04X, want renderer '%s')\n", error, expect_renderer);
  return ok ? 0 : 1;
}
