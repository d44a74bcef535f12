// Every entry point of the Khronos headers (<GLES/gl.h> 1.1 common profile,
// the OES functions of <GLES/glext.h>, <EGL/egl.h>) as X-macro lists, so the
// bad-input tests can call each one. The GL and EGL functions are declared
// weak here: a function nobody has written yet has a null address and is
// reported as missing instead of breaking the link (the test links the GL
// libraries whole, so a weak reference never hides one that exists).
// Extension functions are reached through eglGetProcAddress, as applications
// reach them.
#pragma once

#include <EGL/egl.h>
#include <GLES/gl.h>
#include <GLES/glext.h>

// X(name) for each function of <GLES/gl.h>.
#define ROBUST_GL_CORE(X) \
  X(glAlphaFunc) X(glClearColor) X(glClearDepthf) X(glClipPlanef) \
  X(glColor4f) X(glDepthRangef) X(glFogf) X(glFogfv) \
  X(glFrustumf) X(glGetClipPlanef) X(glGetFloatv) X(glGetLightfv) \
  X(glGetMaterialfv) X(glGetTexEnvfv) X(glGetTexParameterfv) X(glLightModelf) \
  X(glLightModelfv) X(glLightf) X(glLightfv) X(glLineWidth) \
  X(glLoadMatrixf) X(glMaterialf) X(glMaterialfv) X(glMultMatrixf) \
  X(glMultiTexCoord4f) X(glNormal3f) X(glOrthof) X(glPointParameterf) \
  X(glPointParameterfv) X(glPointSize) X(glPolygonOffset) X(glRotatef) \
  X(glScalef) X(glTexEnvf) X(glTexEnvfv) X(glTexParameterf) \
  X(glTexParameterfv) X(glTranslatef) X(glActiveTexture) X(glAlphaFuncx) \
  X(glBindBuffer) X(glBindTexture) X(glBlendFunc) X(glBufferData) \
  X(glBufferSubData) X(glClear) X(glClearColorx) X(glClearDepthx) \
  X(glClearStencil) X(glClientActiveTexture) X(glClipPlanex) X(glColor4ub) \
  X(glColor4x) X(glColorMask) X(glColorPointer) X(glCompressedTexImage2D) \
  X(glCompressedTexSubImage2D) X(glCopyTexImage2D) X(glCopyTexSubImage2D) X(glCullFace) \
  X(glDeleteBuffers) X(glDeleteTextures) X(glDepthFunc) X(glDepthMask) \
  X(glDepthRangex) X(glDisable) X(glDisableClientState) X(glDrawArrays) \
  X(glDrawElements) X(glEnable) X(glEnableClientState) X(glFinish) \
  X(glFlush) X(glFogx) X(glFogxv) X(glFrontFace) \
  X(glFrustumx) X(glGetBooleanv) X(glGetBufferParameteriv) X(glGetClipPlanex) \
  X(glGenBuffers) X(glGenTextures) X(glGetError) X(glGetFixedv) \
  X(glGetIntegerv) X(glGetLightxv) X(glGetMaterialxv) X(glGetPointerv) \
  X(glGetString) X(glGetTexEnviv) X(glGetTexEnvxv) X(glGetTexParameteriv) \
  X(glGetTexParameterxv) X(glHint) X(glIsBuffer) X(glIsEnabled) \
  X(glIsTexture) X(glLightModelx) X(glLightModelxv) X(glLightx) \
  X(glLightxv) X(glLineWidthx) X(glLoadIdentity) X(glLoadMatrixx) \
  X(glLogicOp) X(glMaterialx) X(glMaterialxv) X(glMatrixMode) \
  X(glMultMatrixx) X(glMultiTexCoord4x) X(glNormal3x) X(glNormalPointer) \
  X(glOrthox) X(glPixelStorei) X(glPointParameterx) X(glPointParameterxv) \
  X(glPointSizex) X(glPolygonOffsetx) X(glPopMatrix) X(glPushMatrix) \
  X(glReadPixels) X(glRotatex) X(glSampleCoverage) X(glSampleCoveragex) \
  X(glScalex) X(glScissor) X(glShadeModel) X(glStencilFunc) \
  X(glStencilMask) X(glStencilOp) X(glTexCoordPointer) X(glTexEnvi) \
  X(glTexEnvx) X(glTexEnviv) X(glTexEnvxv) X(glTexImage2D) \
  X(glTexParameteri) X(glTexParameterx) X(glTexParameteriv) X(glTexParameterxv) \
  X(glTexSubImage2D) X(glTranslatex) X(glVertexPointer) X(glViewport) \
  X(glPointSizePointerOES)

// X(name, pointer type) for each OES function of <GLES/glext.h>.
#define ROBUST_GL_OES(X) \
  X(glEGLImageTargetTexture2DOES, PFNGLEGLIMAGETARGETTEXTURE2DOESPROC) X(glEGLImageTargetRenderbufferStorageOES, PFNGLEGLIMAGETARGETRENDERBUFFERSTORAGEOESPROC) \
  X(glBlendEquationSeparateOES, PFNGLBLENDEQUATIONSEPARATEOESPROC) X(glBlendFuncSeparateOES, PFNGLBLENDFUNCSEPARATEOESPROC) \
  X(glBlendEquationOES, PFNGLBLENDEQUATIONOESPROC) X(glDrawTexsOES, PFNGLDRAWTEXSOESPROC) \
  X(glDrawTexiOES, PFNGLDRAWTEXIOESPROC) X(glDrawTexxOES, PFNGLDRAWTEXXOESPROC) \
  X(glDrawTexsvOES, PFNGLDRAWTEXSVOESPROC) X(glDrawTexivOES, PFNGLDRAWTEXIVOESPROC) \
  X(glDrawTexxvOES, PFNGLDRAWTEXXVOESPROC) X(glDrawTexfOES, PFNGLDRAWTEXFOESPROC) \
  X(glDrawTexfvOES, PFNGLDRAWTEXFVOESPROC) X(glAlphaFuncxOES, PFNGLALPHAFUNCXOESPROC) \
  X(glClearColorxOES, PFNGLCLEARCOLORXOESPROC) X(glClearDepthxOES, PFNGLCLEARDEPTHXOESPROC) \
  X(glClipPlanexOES, PFNGLCLIPPLANEXOESPROC) X(glColor4xOES, PFNGLCOLOR4XOESPROC) \
  X(glDepthRangexOES, PFNGLDEPTHRANGEXOESPROC) X(glFogxOES, PFNGLFOGXOESPROC) \
  X(glFogxvOES, PFNGLFOGXVOESPROC) X(glFrustumxOES, PFNGLFRUSTUMXOESPROC) \
  X(glGetClipPlanexOES, PFNGLGETCLIPPLANEXOESPROC) X(glGetFixedvOES, PFNGLGETFIXEDVOESPROC) \
  X(glGetTexEnvxvOES, PFNGLGETTEXENVXVOESPROC) X(glGetTexParameterxvOES, PFNGLGETTEXPARAMETERXVOESPROC) \
  X(glLightModelxOES, PFNGLLIGHTMODELXOESPROC) X(glLightModelxvOES, PFNGLLIGHTMODELXVOESPROC) \
  X(glLightxOES, PFNGLLIGHTXOESPROC) X(glLightxvOES, PFNGLLIGHTXVOESPROC) \
  X(glLineWidthxOES, PFNGLLINEWIDTHXOESPROC) X(glLoadMatrixxOES, PFNGLLOADMATRIXXOESPROC) \
  X(glMaterialxOES, PFNGLMATERIALXOESPROC) X(glMaterialxvOES, PFNGLMATERIALXVOESPROC) \
  X(glMultMatrixxOES, PFNGLMULTMATRIXXOESPROC) X(glMultiTexCoord4xOES, PFNGLMULTITEXCOORD4XOESPROC) \
  X(glNormal3xOES, PFNGLNORMAL3XOESPROC) X(glOrthoxOES, PFNGLORTHOXOESPROC) \
  X(glPointParameterxvOES, PFNGLPOINTPARAMETERXVOESPROC) X(glPointSizexOES, PFNGLPOINTSIZEXOESPROC) \
  X(glPolygonOffsetxOES, PFNGLPOLYGONOFFSETXOESPROC) X(glRotatexOES, PFNGLROTATEXOESPROC) \
  X(glScalexOES, PFNGLSCALEXOESPROC) X(glTexEnvxOES, PFNGLTEXENVXOESPROC) \
  X(glTexEnvxvOES, PFNGLTEXENVXVOESPROC) X(glTexParameterxOES, PFNGLTEXPARAMETERXOESPROC) \
  X(glTexParameterxvOES, PFNGLTEXPARAMETERXVOESPROC) X(glTranslatexOES, PFNGLTRANSLATEXOESPROC) \
  X(glGetLightxvOES, PFNGLGETLIGHTXVOESPROC) X(glGetMaterialxvOES, PFNGLGETMATERIALXVOESPROC) \
  X(glPointParameterxOES, PFNGLPOINTPARAMETERXOESPROC) X(glSampleCoveragexOES, PFNGLSAMPLECOVERAGEXOESPROC) \
  X(glGetTexGenxvOES, PFNGLGETTEXGENXVOESPROC) X(glTexGenxOES, PFNGLTEXGENXOESPROC) \
  X(glTexGenxvOES, PFNGLTEXGENXVOESPROC) X(glIsRenderbufferOES, PFNGLISRENDERBUFFEROESPROC) \
  X(glBindRenderbufferOES, PFNGLBINDRENDERBUFFEROESPROC) X(glDeleteRenderbuffersOES, PFNGLDELETERENDERBUFFERSOESPROC) \
  X(glGenRenderbuffersOES, PFNGLGENRENDERBUFFERSOESPROC) X(glRenderbufferStorageOES, PFNGLRENDERBUFFERSTORAGEOESPROC) \
  X(glGetRenderbufferParameterivOES, PFNGLGETRENDERBUFFERPARAMETERIVOESPROC) X(glIsFramebufferOES, PFNGLISFRAMEBUFFEROESPROC) \
  X(glBindFramebufferOES, PFNGLBINDFRAMEBUFFEROESPROC) X(glDeleteFramebuffersOES, PFNGLDELETEFRAMEBUFFERSOESPROC) \
  X(glGenFramebuffersOES, PFNGLGENFRAMEBUFFERSOESPROC) X(glCheckFramebufferStatusOES, PFNGLCHECKFRAMEBUFFERSTATUSOESPROC) \
  X(glFramebufferRenderbufferOES, PFNGLFRAMEBUFFERRENDERBUFFEROESPROC) X(glFramebufferTexture2DOES, PFNGLFRAMEBUFFERTEXTURE2DOESPROC) \
  X(glGetFramebufferAttachmentParameterivOES, PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVOESPROC) X(glGenerateMipmapOES, PFNGLGENERATEMIPMAPOESPROC) \
  X(glMapBufferOES, PFNGLMAPBUFFEROESPROC) X(glUnmapBufferOES, PFNGLUNMAPBUFFEROESPROC) \
  X(glGetBufferPointervOES, PFNGLGETBUFFERPOINTERVOESPROC) X(glCurrentPaletteMatrixOES, PFNGLCURRENTPALETTEMATRIXOESPROC) \
  X(glLoadPaletteFromModelViewMatrixOES, PFNGLLOADPALETTEFROMMODELVIEWMATRIXOESPROC) X(glMatrixIndexPointerOES, PFNGLMATRIXINDEXPOINTEROESPROC) \
  X(glWeightPointerOES, PFNGLWEIGHTPOINTEROESPROC) X(glQueryMatrixxOES, PFNGLQUERYMATRIXXOESPROC) \
  X(glClearDepthfOES, PFNGLCLEARDEPTHFOESPROC) X(glClipPlanefOES, PFNGLCLIPPLANEFOESPROC) \
  X(glDepthRangefOES, PFNGLDEPTHRANGEFOESPROC) X(glFrustumfOES, PFNGLFRUSTUMFOESPROC) \
  X(glGetClipPlanefOES, PFNGLGETCLIPPLANEFOESPROC) X(glOrthofOES, PFNGLORTHOFOESPROC) \
  X(glTexGenfOES, PFNGLTEXGENFOESPROC) X(glTexGenfvOES, PFNGLTEXGENFVOESPROC) \
  X(glTexGeniOES, PFNGLTEXGENIOESPROC) X(glTexGenivOES, PFNGLTEXGENIVOESPROC) \
  X(glGetTexGenfvOES, PFNGLGETTEXGENFVOESPROC) X(glGetTexGenivOES, PFNGLGETTEXGENIVOESPROC) \
  X(glBindVertexArrayOES, PFNGLBINDVERTEXARRAYOESPROC) X(glDeleteVertexArraysOES, PFNGLDELETEVERTEXARRAYSOESPROC) \
  X(glGenVertexArraysOES, PFNGLGENVERTEXARRAYSOESPROC) X(glIsVertexArrayOES, PFNGLISVERTEXARRAYOESPROC)

// X(name) for each function of <EGL/egl.h> (1.5 included; the ones EGL 1.4
// lacks are allowed to be missing).
#define ROBUST_EGL(X) \
  X(eglChooseConfig) X(eglCopyBuffers) X(eglCreateContext) X(eglCreatePbufferSurface) \
  X(eglCreatePixmapSurface) X(eglCreateWindowSurface) X(eglDestroyContext) X(eglDestroySurface) \
  X(eglGetConfigAttrib) X(eglGetConfigs) X(eglGetCurrentDisplay) X(eglGetCurrentSurface) \
  X(eglGetDisplay) X(eglGetError) X(eglGetProcAddress) X(eglInitialize) \
  X(eglMakeCurrent) X(eglQueryContext) X(eglQueryString) X(eglQuerySurface) \
  X(eglSwapBuffers) X(eglTerminate) X(eglWaitGL) X(eglWaitNative) \
  X(eglBindTexImage) X(eglReleaseTexImage) X(eglSurfaceAttrib) X(eglSwapInterval) \
  X(eglBindAPI) X(eglQueryAPI) X(eglCreatePbufferFromClientBuffer) X(eglReleaseThread) \
  X(eglWaitClient) X(eglGetCurrentContext) X(eglCreateSync) X(eglDestroySync) \
  X(eglClientWaitSync) X(eglGetSyncAttrib) X(eglCreateImage) X(eglDestroyImage) \
  X(eglGetPlatformDisplay) X(eglCreatePlatformWindowSurface) X(eglCreatePlatformPixmapSurface) X(eglWaitSync)

#define ROBUST_PRAGMA(x) _Pragma(#x)
#define ROBUST_WEAK(f) ROBUST_PRAGMA(weak f)
ROBUST_GL_CORE(ROBUST_WEAK)
ROBUST_EGL(ROBUST_WEAK)
#undef ROBUST_WEAK

namespace robust {

template <typename F>
bool exists(F* f) {
  return f != nullptr;
}

}  // namespace robust
