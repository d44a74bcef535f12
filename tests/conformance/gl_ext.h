// The OES entry points that neither stack has to export from
// libGLESv1_CM.so.1 (Mesa's exports only the core names and
// glPointSizePointerOES): a program fetches them with eglGetProcAddress, as
// applications on Mesa do. One list, expanded into the table and the loader.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

namespace conform {

#define CONFORM_EXT_FUNCTIONS(X)                                                      \
  X(PFNGLBLENDEQUATIONOESPROC, glBlendEquationOES)                                   \
  X(PFNGLBLENDEQUATIONSEPARATEOESPROC, glBlendEquationSeparateOES)                   \
  X(PFNGLBLENDFUNCSEPARATEOESPROC, glBlendFuncSeparateOES)                           \
  X(PFNGLDRAWTEXIOESPROC, glDrawTexiOES)                                             \
  X(PFNGLDRAWTEXFOESPROC, glDrawTexfOES)                                             \
  X(PFNGLDRAWTEXXOESPROC, glDrawTexxOES)                                             \
  X(PFNGLGENFRAMEBUFFERSOESPROC, glGenFramebuffersOES)                               \
  X(PFNGLDELETEFRAMEBUFFERSOESPROC, glDeleteFramebuffersOES)                         \
  X(PFNGLBINDFRAMEBUFFEROESPROC, glBindFramebufferOES)                               \
  X(PFNGLISFRAMEBUFFEROESPROC, glIsFramebufferOES)                                   \
  X(PFNGLCHECKFRAMEBUFFERSTATUSOESPROC, glCheckFramebufferStatusOES)                 \
  X(PFNGLFRAMEBUFFERTEXTURE2DOESPROC, glFramebufferTexture2DOES)                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFEROESPROC, glFramebufferRenderbufferOES)               \
  X(PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVOESPROC, glGetFramebufferAttachmentParameterivOES) \
  X(PFNGLGENRENDERBUFFERSOESPROC, glGenRenderbuffersOES)                             \
  X(PFNGLDELETERENDERBUFFERSOESPROC, glDeleteRenderbuffersOES)                       \
  X(PFNGLBINDRENDERBUFFEROESPROC, glBindRenderbufferOES)                             \
  X(PFNGLISRENDERBUFFEROESPROC, glIsRenderbufferOES)                                 \
  X(PFNGLRENDERBUFFERSTORAGEOESPROC, glRenderbufferStorageOES)                       \
  X(PFNGLGETRENDERBUFFERPARAMETERIVOESPROC, glGetRenderbufferParameterivOES)         \
  X(PFNGLGENERATEMIPMAPOESPROC, glGenerateMipmapOES)                                 \
  X(PFNGLCURRENTPALETTEMATRIXOESPROC, glCurrentPaletteMatrixOES)                     \
  X(PFNGLLOADPALETTEFROMMODELVIEWMATRIXOESPROC, glLoadPaletteFromModelViewMatrixOES) \
  X(PFNGLMATRIXINDEXPOINTEROESPROC, glMatrixIndexPointerOES)                         \
  X(PFNGLWEIGHTPOINTEROESPROC, glWeightPointerOES)                                   \
  X(PFNGLQUERYMATRIXXOESPROC, glQueryMatrixxOES)                                     \
  X(PFNGLTEXGENIOESPROC, glTexGeniOES)                                               \
  X(PFNGLTEXGENFVOESPROC, glTexGenfvOES)                                             \
  X(PFNGLGETTEXGENIVOESPROC, glGetTexGenivOES)

struct ExtFunctions {
#define CONFORM_EXT_MEMBER(type, name) type name = nullptr;
  CONFORM_EXT_FUNCTIONS(CONFORM_EXT_MEMBER)
#undef CONFORM_EXT_MEMBER
};

// Filled by load_ext_functions() after a context is current.
extern ExtFunctions ext;
void load_ext_functions();

// Whether GL_EXTENSIONS of the current context names `name` exactly.
bool has_extension(const char* name);

}  // namespace conform
