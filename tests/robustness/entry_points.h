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

// X(name) for each OES function of <GLES/glext.h>; its pointer type is
// PFN<NAME>PROC.
#define ROBUST_GL_OES(X) \
  X(glEGLImageTargetTexture2DOES) X(glEGLImageTargetRenderbufferStorageOES) X(glBlendEquationSeparateOES) \
  X(glBlendFuncSeparateOES) X(glBlendEquationOES) X(glDrawTexsOES) \
  X(glDrawTexiOES) X(glDrawTexxOES) X(glDrawTexsvOES) \
  X(glDrawTexivOES) X(glDrawTexxvOES) X(glDrawTexfOES) \
  X(glDrawTexfvOES) X(glAlphaFuncxOES) X(glClearColorxOES) \
  X(glClearDepthxOES) X(glClipPlanexOES) X(glColor4xOES) \
  X(glDepthRangexOES) X(glFogxOES) X(glFogxvOES) \
  X(glFrustumxOES) X(glGetClipPlanexOES) X(glGetFixedvOES) \
  X(glGetTexEnvxvOES) X(glGetTexParameterxvOES) X(glLightModelxOES) \
  X(glLightModelxvOES) X(glLightxOES) X(glLightxvOES) \
  X(glLineWidthxOES) X(glLoadMatrixxOES) X(glMaterialxOES) \
  X(glMaterialxvOES) X(glMultMatrixxOES) X(glMultiTexCoord4xOES) \
  X(glNormal3xOES) X(glOrthoxOES) X(glPointParameterxvOES) \
  X(glPointSizexOES) X(glPolygonOffsetxOES) X(glRotatexOES) \
  X(glScalexOES) X(glTexEnvxOES) X(glTexEnvxvOES) \
  X(glTexParameterxOES) X(glTexParameterxvOES) X(glTranslatexOES) \
  X(glGetLightxvOES) X(glGetMaterialxvOES) X(glPointParameterxOES) \
  X(glSampleCoveragexOES) X(glGetTexGenxvOES) X(glTexGenxOES) \
  X(glTexGenxvOES) X(glIsRenderbufferOES) X(glBindRenderbufferOES) \
  X(glDeleteRenderbuffersOES) X(glGenRenderbuffersOES) X(glRenderbufferStorageOES) \
  X(glGetRenderbufferParameterivOES) X(glIsFramebufferOES) X(glBindFramebufferOES) \
  X(glDeleteFramebuffersOES) X(glGenFramebuffersOES) X(glCheckFramebufferStatusOES) \
  X(glFramebufferRenderbufferOES) X(glFramebufferTexture2DOES) X(glGetFramebufferAttachmentParameterivOES) \
  X(glGenerateMipmapOES) X(glMapBufferOES) X(glUnmapBufferOES) \
  X(glGetBufferPointervOES) X(glCurrentPaletteMatrixOES) X(glLoadPaletteFromModelViewMatrixOES) \
  X(glMatrixIndexPointerOES) X(glWeightPointerOES) X(glQueryMatrixxOES) \
  X(glClearDepthfOES) X(glClipPlanefOES) X(glDepthRangefOES) \
  X(glFrustumfOES) X(glGetClipPlanefOES) X(glOrthofOES) \
  X(glTexGenfOES) X(glTexGenfvOES) X(glTexGeniOES) \
  X(glTexGenivOES) X(glGetTexGenfvOES) X(glGetTexGenivOES) \
  X(glBindVertexArrayOES) X(glDeleteVertexArraysOES) X(glGenVertexArraysOES) \
  X(glIsVertexArrayOES)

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
