#include "trace_samples.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sve/dispatch_table.h"
#include "sve/trace_reader.h"

namespace sve::test {

namespace {
MemoryBlock block(uint64_t address, std::vector<uint8_t> bytes) { return MemoryBlock{address, std::move(bytes)}; }
}  // namespace

std::vector<Call> every_kind_calls() {
  std::vector<Call> calls;
  auto add = [&](Call c) { calls.push_back(std::move(c)); };

  const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
  Call display = make_call(CallId::eglGetDisplay, EGL_DEFAULT_DISPLAY);  // NativeDisplay
  display.ret = to_arg(ArgKind::Display, reinterpret_cast<EGLDisplay>(0x5555'0000'1000ull));
  add(display);
  Call choose = make_call(CallId::eglChooseConfig, reinterpret_cast<EGLDisplay>(0x5555'0000'1000ull), config_attribs,
                          reinterpret_cast<EGLConfig*>(0x7ffd'0000'0100ull), EGLint{1},
                          reinterpret_cast<EGLint*>(0x7ffd'0000'0200ull));  // AttribList, OutPointer
  choose.ret = to_arg(ArgKind::Boolean, EGLBoolean{EGL_TRUE});
  choose.outputs = {block(0x7ffd'0000'0100ull, {1, 0, 0, 0, 0, 0, 0, 0}), block(0x7ffd'0000'0200ull, {1, 0, 0, 0})};
  add(choose);
  Call window = make_call(CallId::eglCreateWindowSurface, reinterpret_cast<EGLDisplay>(0x5555'0000'1000ull),
                          reinterpret_cast<EGLConfig>(1), static_cast<EGLNativeWindowType>(0x42),
                          static_cast<const EGLint*>(nullptr));  // Config, NativeWindow, null AttribList
  window.ret = to_arg(ArgKind::Surface, reinterpret_cast<EGLSurface>(0x5555'0000'2000ull));
  window.surfaces = {SurfaceInfo{0x5555'0000'2000ull, 640, 480, {EGL_RED_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE}}};
  add(window);
  Call context = make_call(CallId::eglCreateContext, reinterpret_cast<EGLDisplay>(0x5555'0000'1000ull),
                           reinterpret_cast<EGLConfig>(1), EGL_NO_CONTEXT, static_cast<const EGLint*>(nullptr));
  context.ret = to_arg(ArgKind::Context, reinterpret_cast<EGLContext>(0x5555'0000'3000ull));
  add(context);
  Call proc = make_call(CallId::eglGetProcAddress, "glDrawTexiOES");  // String
  proc.ret = to_arg(ArgKind::FunctionPointer, reinterpret_cast<__eglMustCastToProperFunctionPointerType>(0x7f00'1234'5678ull));
  add(proc);
  Call wait = make_call(CallId::eglClientWaitSync, reinterpret_cast<EGLDisplay>(0x5555'0000'1000ull),
                        reinterpret_cast<EGLSync>(0x77), EGLint{0}, EGLTime{EGL_FOREVER});  // Sync, Time
  wait.ret = to_arg(ArgKind::Int, EGLint{EGL_CONDITION_SATISFIED});
  add(wait);
  Call pbuffer = make_call(CallId::eglCreatePbufferFromClientBuffer, reinterpret_cast<EGLDisplay>(0x1000), EGLenum{0x3000},
                           reinterpret_cast<EGLClientBuffer>(0x99), reinterpret_cast<EGLConfig>(2),
                           static_cast<const EGLint*>(nullptr));  // ClientBuffer
  add(pbuffer);
  const EGLAttrib image_attribs[] = {EGL_IMAGE_PRESERVED, EGL_TRUE, EGL_NONE};
  Call image = make_call(CallId::eglCreateImage, reinterpret_cast<EGLDisplay>(0x1000), EGL_NO_CONTEXT, EGLenum{0x30B1},
                         reinterpret_cast<EGLClientBuffer>(0x98), image_attribs);  // EGLAttrib list
  image.ret = to_arg(ArgKind::Image, reinterpret_cast<EGLImage>(0x1234));
  add(image);
  add(make_call(CallId::eglCreatePixmapSurface, reinterpret_cast<EGLDisplay>(0x1000), reinterpret_cast<EGLConfig>(2),
                static_cast<EGLNativePixmapType>(0x31), static_cast<const EGLint*>(nullptr)));  // NativePixmap

  add(make_call(CallId::glClearColor, 0.25f, -0.0f, 1e-40f, 1.0f));  // Float, incl. -0 and a denormal
  add(make_call(CallId::glDepthRangefOES, 0.25f, 1.0f));             // Clampf
  add(make_call(CallId::glClear, GLbitfield{GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT}));  // Bitfield
  add(make_call(CallId::glColorMask, GLboolean{GL_TRUE}, GLboolean{GL_FALSE}, GLboolean{GL_TRUE}, GLboolean{GL_FALSE}));
  add(make_call(CallId::glTranslatex, GLfixed{0x10000}, GLfixed{-0x18000}, GLfixed{INT32_MIN}));  // Fixed
  add(make_call(CallId::glViewport, GLint{-5}, GLint{INT32_MAX}, GLsizei{640}, GLsizei{480}));  // Int, Sizei
  add(make_call(CallId::glBindTexture, GLenum{GL_TEXTURE_2D}, GLuint{UINT32_MAX}));  // Enum, Uint
  add(make_call(CallId::glColor4ub, GLubyte{255}, GLubyte{0}, GLubyte{128}, GLubyte{1}));
  add(make_call(CallId::glDrawTexsOES, GLshort{-32768}, GLshort{32767}, GLshort{0}, GLshort{1}, GLshort{2}));

  const float matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f, -0.5f, 0, 1};
  Call load = make_call(CallId::glLoadMatrixf, matrix);  // ConstPointer
  load.memory = {block(reinterpret_cast<uintptr_t>(matrix),
                       std::vector<uint8_t>(reinterpret_cast<const uint8_t*>(matrix),
                                            reinterpret_cast<const uint8_t*>(matrix) + sizeof matrix))};
  add(load);
  Call buffer = make_call(CallId::glBufferData, GLenum{GL_ARRAY_BUFFER}, GLsizeiptr{1} << 40,
                          reinterpret_cast<const void*>(0x6000), GLenum{GL_STATIC_DRAW});  // Sizeiptr
  buffer.memory = {block(0x6000, std::vector<uint8_t>(3000, 0xAB))};  // longer than a small chunk
  add(buffer);
  add(make_call(CallId::glBufferSubData, GLenum{GL_ARRAY_BUFFER}, GLintptr{-7}, GLsizeiptr{0},
                static_cast<const void*>(nullptr)));  // Intptr
  Call gen = make_call(CallId::glGenTextures, GLsizei{2}, reinterpret_cast<GLuint*>(0x7ffd'0000'0300ull));
  gen.outputs = {block(0x7ffd'0000'0300ull, {1, 0, 0, 0, 2, 0, 0, 0})};
  gen.thread = 3;
  add(gen);
  Call error = make_call(CallId::glGetError);
  error.ret = to_arg(ArgKind::Enum, GLenum{GL_NO_ERROR});
  add(error);
  Call str = make_call(CallId::glGetString, GLenum{GL_VENDOR});
  str.ret = to_arg(ArgKind::String, reinterpret_cast<const GLubyte*>("emDavid \"quoted\"\n"));
  add(str);
  Call null_str = make_call(CallId::glGetString, GLenum{0});
  null_str.ret = to_arg(ArgKind::String, static_cast<const GLubyte*>(nullptr));
  add(null_str);
  const GLushort indices[6] = {0, 1, 2, 2, 1, 3};
  Call draw = make_call(CallId::glDrawElements, GLenum{GL_TRIANGLES}, GLsizei{6}, GLenum{GL_UNSIGNED_SHORT}, indices);
  draw.memory = {block(reinterpret_cast<uintptr_t>(indices),
                       std::vector<uint8_t>(reinterpret_cast<const uint8_t*>(indices),
                                            reinterpret_cast<const uint8_t*>(indices) + sizeof indices)),
                 block(0x9000, {})};  // an empty block is legal
  add(draw);
  Call swap = make_call(CallId::eglSwapBuffers, reinterpret_cast<EGLDisplay>(0x5555'0000'1000ull),
                        reinterpret_cast<EGLSurface>(0x5555'0000'2000ull));
  swap.ret = to_arg(ArgKind::Boolean, EGLBoolean{EGL_TRUE});
  swap.frame = 0;
  add(swap);
  for (uint64_t i = 0; i < calls.size(); ++i) calls[i].index = i;
  return calls;
}

std::string trace_bytes(const std::vector<Call>& calls, WriterOptions options) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("sve_trace_test_" + std::to_string(::getpid()) + "_" + std::to_string(calls.size()) + ".svet");
  {
    TraceWriter w(path, "sve_trace_tests", options);
    for (const Call& c : calls) w.write(c);
    w.close();
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  return bytes;
}

ReadResult read_all(std::string bytes) {
  ReadResult r;
  auto reader = TraceReader::from_bytes(std::move(bytes));
  Call c;
  while (reader.next(c)) r.calls.push_back(c);
  r.error = reader.error();
  return r;
}

}  // namespace sve::test
