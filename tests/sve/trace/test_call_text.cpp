// The text form of docs/TRACE.md, one example per rule.
#include <gtest/gtest.h>

#include "sve/call_text.h"
#include "sve/dispatch_table.h"

namespace sve {
namespace {

std::string text(Call c, uint64_t index = 7) {
  c.index = index;
  return format_call(c);
}

TEST(TraceCallText, DrawElementsAsInTheSpec) {
  Call c = make_call(CallId::glDrawElements, GLenum{GL_TRIANGLES}, GLsizei{36}, GLenum{GL_UNSIGNED_SHORT},
                     reinterpret_cast<const void*>(0x7f12a0));
  c.memory = {MemoryBlock{0x7f12a0, std::vector<uint8_t>(72)}};
  EXPECT_EQ(text(c, 123), "#123 glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, 0x7f12a0[72 bytes])");
}

TEST(TraceCallText, ZeroAndOneAreNamedByTheParametersGroup) {
  EXPECT_EQ(text(make_call(CallId::glDrawArrays, GLenum{GL_POINTS}, GLint{0}, GLsizei{3})), "#7 glDrawArrays(GL_POINTS, 0, 3)");
  EXPECT_EQ(text(make_call(CallId::glDrawArrays, GLenum{GL_LINES}, GLint{0}, GLsizei{2})), "#7 glDrawArrays(GL_LINES, 0, 2)");
  EXPECT_EQ(text(make_call(CallId::glBlendFunc, GLenum{GL_ONE}, GLenum{GL_ONE_MINUS_SRC_ALPHA})),
            "#7 glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)");
  EXPECT_EQ(text(make_call(CallId::glEnable, GLenum{1})), "#7 glEnable(0x1)");
  Call err = make_call(CallId::glGetError);
  err.ret = to_arg(ArgKind::Enum, GLenum{GL_NO_ERROR});
  EXPECT_EQ(text(err), "#7 glGetError() = GL_NO_ERROR");
}

TEST(TraceCallText, BitfieldsBooleansFixedAndFloats) {
  EXPECT_EQ(text(make_call(CallId::glClear, GLbitfield{GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | 0x1})),
            "#7 glClear(GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT|0x1)");
  EXPECT_EQ(text(make_call(CallId::glDepthMask, GLboolean{GL_FALSE})), "#7 glDepthMask(GL_FALSE)");
  EXPECT_EQ(text(make_call(CallId::glTranslatex, GLfixed{0x10000}, GLfixed{-0x18000}, GLfixed{1})),
            "#7 glTranslatex(fixed(1), fixed(-1.5), fixed(1.52587890625e-05))");
  EXPECT_EQ(text(make_call(CallId::glClearColor, 0.1f, 0.0f, -2.5f, 1.0f)), "#7 glClearColor(0.1, 0, -2.5, 1)");
  EXPECT_EQ(text(make_call(CallId::glEnable, GLenum{0x12345})), "#7 glEnable(0x12345)");
}

TEST(TraceCallText, EglCallsStringsAttribListsThreadsFramesSurfaces) {
  const EGLint attribs[] = {EGL_RED_SIZE, 8, EGL_NONE};
  Call choose = make_call(CallId::eglChooseConfig, reinterpret_cast<EGLDisplay>(0x10), attribs,
                          static_cast<EGLConfig*>(nullptr), EGLint{0}, reinterpret_cast<EGLint*>(0x20));
  choose.ret = to_arg(ArgKind::Boolean, EGLBoolean{EGL_TRUE});
  choose.outputs = {MemoryBlock{0x20, {1, 0, 0, 0}}};
  choose.thread = 2;
  EXPECT_EQ(text(choose), "#7 [t2] eglChooseConfig(0x10, {EGL_RED_SIZE, 8, EGL_NONE}, NULL, 0, 0x20[4 bytes out]) = EGL_TRUE");
  Call attr = make_call(CallId::eglGetConfigAttrib, reinterpret_cast<EGLDisplay>(0x10), reinterpret_cast<EGLConfig>(0x1),
                        EGLint{EGL_DEPTH_SIZE}, static_cast<EGLint*>(nullptr));
  EXPECT_EQ(text(attr), "#7 eglGetConfigAttrib(0x10, 0x1, EGL_DEPTH_SIZE, NULL) = EGL_FALSE");
  Call str = make_call(CallId::glGetString, GLenum{GL_RENDERER});
  str.ret = to_arg(ArgKind::String, reinterpret_cast<const GLubyte*>("a\"b\n"));
  EXPECT_EQ(text(str), "#7 glGetString(GL_RENDERER) = \"a\\\"b\\x0a\"");
  Call swap = make_call(CallId::eglSwapBuffers, reinterpret_cast<EGLDisplay>(0x10), reinterpret_cast<EGLSurface>(0x30));
  swap.ret = to_arg(ArgKind::Boolean, EGLBoolean{EGL_TRUE});
  swap.frame = 4;
  EXPECT_EQ(text(swap), "#7 eglSwapBuffers(0x10, 0x30) = EGL_TRUE -- frame 4");
  Call win = make_call(CallId::eglCreateWindowSurface, reinterpret_cast<EGLDisplay>(0x10), reinterpret_cast<EGLConfig>(0x1),
                       static_cast<EGLNativeWindowType>(0), static_cast<const EGLint*>(nullptr));
  win.ret = to_arg(ArgKind::Surface, reinterpret_cast<EGLSurface>(0x30));
  win.surfaces = {SurfaceInfo{0x30, 64, 32, {}}};
  EXPECT_EQ(text(win), "#7 eglCreateWindowSurface(0x10, 0x1, NULL, NULL) = 0x30 {surface 0x30 64x32}");
}

TEST(TraceCallText, MemoryOptionDumpsTheBlocks) {
  Call c = make_call(CallId::glLoadMatrixf, reinterpret_cast<const GLfloat*>(0x100));
  c.memory = {MemoryBlock{0x100, {0, 0, 0x80, 0x3f, 1, 2}}};
  TextOptions o;
  o.memory = true;
  o.memory_limit = 4;
  c.index = 0;
  EXPECT_EQ(format_call(c, o), "#0 glLoadMatrixf(0x100[6 bytes])\n    in 0x100 6 bytes: 00 00 80 3f ...");
}

TEST(TraceCallText, EnumNamesPreferCoreNames) {
  EXPECT_EQ(gl_enum_name(GL_TEXTURE_2D), "GL_TEXTURE_2D");
  EXPECT_EQ(gl_enum_name(GL_FRAMEBUFFER_OES), "GL_FRAMEBUFFER_OES");
  EXPECT_EQ(gl_enum_name(0x12345), "");
  EXPECT_EQ(egl_enum_name(EGL_NONE), "EGL_NONE");
  EXPECT_EQ(egl_enum_name(EGL_SURFACE_TYPE), "EGL_SURFACE_TYPE");
}

}  // namespace
}  // namespace sve
