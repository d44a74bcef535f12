// Bad input: every entry point without a current context, NULL pointers
// where the spec allows them, absurd sizes, and one case of each invalid
// argument class per entry point family, each raising exactly the spec's
// error with every queryable piece of state unchanged (state_probe.h).
#include <EGL/egl.h>
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "entry_points.h"
#include "scene_util.h"
#include "stack.h"
#include "state_probe.h"

namespace robust {
namespace {

// ---- without a current context -------------------------------------------

// Arguments that would make a call do something if a context existed: every
// pointer points into `buf`, every number is 1 (GL_LINES, a count of one, a
// unit size), so a call that forgot to check for the context writes or
// reads there (and ASan sees a read through a bad pointer).
template <typename T>
T live_arg(void* buf) {
  if constexpr (std::is_pointer_v<T>)
    return reinterpret_cast<T>(buf);
  else
    return static_cast<T>(1);
}

template <typename R, typename... A>
R call_live(R (*f)(A...), [[maybe_unused]] void* buf) {
  return f(live_arg<A>(buf)...);
}

template <typename R, typename... A>
R call_zero(R (*f)(A...)) {
  return f(A{}...);
}

// Nothing the call returns may claim success: 0, NULL or GL_FALSE.
template <typename R>
bool is_nothing(R r) {
  if constexpr (std::is_pointer_v<R>)
    return r == nullptr;
  else
    return r == R{};
}

// `nothing` is what the call answers when it has nothing to say: 0/NULL,
// except glQueryMatrixxOES, whose status bits mark invalid components, so
// "no matrix" is all bits set.
template <typename R, typename... A>
bool quiet_without_context(R (*f)(A...), std::vector<unsigned char>& buf, std::string_view name) {
  const std::vector<unsigned char> before = buf;
  bool quiet = true;
  if constexpr (std::is_void_v<R>) {
    call_zero(f);
    call_live(f, buf.data());
  } else {
    const auto answer_zero = call_zero(f), answer_live = call_live(f, buf.data());
    if constexpr (std::is_integral_v<R>) {
      if (name == "glQueryMatrixxOES") return answer_zero == R(~0u) && answer_live == R(~0u) && buf == before;
    }
    quiet = is_nothing(answer_zero) && is_nothing(answer_live);
  }
  return quiet && buf == before;
}

TEST(NoContext, EveryGlEntryPointDoesNothing) {
  ASSERT_EQ(gles::current_context(), nullptr);
  std::vector<unsigned char> buf(1 << 16, 0xA5);
  std::vector<std::string> missing;
  uint32_t called = 0;
#define ROBUST_CALL(f)                                                              \
  if (exists(f)) {                                                                  \
    ++called;                                                                       \
    EXPECT_TRUE(quiet_without_context(f, buf, #f)) << #f " acted without a context"; \
  } else {                                                                          \
    missing.push_back(#f);                                                          \
  }
  ROBUST_GL_CORE(ROBUST_CALL)
#undef ROBUST_CALL
  EXPECT_GT(called, 50u);
  std::string list;
  for (const std::string& m : missing) list += " " + m;
  if (!missing.empty()) RecordProperty("missing_gl_entry_points", list);
  std::printf("GLES 1.1 entry points called without a context: %u; not defined yet (%zu):%s\n", called,
              missing.size(), list.c_str());
}

// OES functions are reached through eglGetProcAddress; those it returns
// must be as inert as the core ones without a context.
TEST(NoContext, EveryExtensionEntryPointEglReturnsDoesNothing) {
  if (!exists(eglGetProcAddress)) GTEST_SKIP() << "eglGetProcAddress missing";
  std::vector<unsigned char> buf(1 << 16, 0xA5);
  uint32_t found = 0;
#define ROBUST_CALL(f, pfn)                                                          \
  if (auto* p = reinterpret_cast<pfn>(eglGetProcAddress(#f))) {                      \
    ++found;                                                                         \
    EXPECT_TRUE(quiet_without_context(p, buf, #f)) << #f " acted without a context"; \
  }
  ROBUST_GL_OES(ROBUST_CALL)
#undef ROBUST_CALL
  std::printf("OES entry points eglGetProcAddress returns: %u\n", found);
}

// EGL without an initialised display: every function fails cleanly with
// EGL_NO_DISPLAY / NULL arguments (eglGetDisplay of the default display
// and the thread-state calls may succeed).
TEST(NoContext, EveryEglEntryPointSurvivesNullArguments) {
  uint32_t called = 0;
#define ROBUST_CALL(f) \
  if (exists(f)) {     \
    ++called;          \
    call_zero(f);      \
  }
  ROBUST_EGL(ROBUST_CALL)
#undef ROBUST_CALL
  EXPECT_GT(called, 20u);
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  EXPECT_EQ(eglMakeCurrent(EGL_NO_DISPLAY, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), EGL_FALSE);
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
  EXPECT_EQ(glGetString(GL_VENDOR), nullptr) << "glGetString without a context";
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// ---- with a context --------------------------------------------------------

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    stack_ = std::make_unique<Stack>(32, 32);
    ASSERT_TRUE(stack_->ok());
    probe_.discover();
    ASSERT_GT(probe_.size(), 50u);
  }
  void TearDown() override { stack_->expect_clean(::testing::UnitTest::GetInstance()->current_test_info()->name()); }

  // The call raises `error` (and only that: the next glGetError is clean)
  // and changes no state any query reports.
  void expect_error(GLenum error, const char* what, const std::function<void()>& call) {
    const StateProbe::Snapshot before = probe_.take();
    call();
    EXPECT_EQ(glGetError(), error) << what;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << what << ": a second error was left";
    const std::string changed = probe_.diff(before, probe_.take());
    EXPECT_TRUE(changed.empty()) << what << " changed " << changed;
  }

  std::unique_ptr<Stack> stack_;
  StateProbe probe_;
};

const uint8_t kTexels[4 * 4 * 4] = {};
const GLfloat kTri[6] = {-1, -1, 1, -1, 0, 1};

// Sizes, limits and formats by family. Each call is wrong in exactly one
// argument, so the spec names exactly one error.
TEST_F(BadInput, InvalidEnumsRaiseInvalidEnumAndChangeNothing) {
  const GLenum kNotAnything = GL_TEXTURE_ENV;  // a valid enum no setter below takes
  expect_error(GL_INVALID_ENUM, "glEnable", [&] { glEnable(kNotAnything); });
  expect_error(GL_INVALID_ENUM, "glDisable", [&] { glDisable(kNotAnything); });
  expect_error(GL_INVALID_ENUM, "glIsEnabled", [&] { EXPECT_EQ(glIsEnabled(kNotAnything), GL_FALSE); });
  expect_error(GL_INVALID_ENUM, "glEnableClientState", [&] { glEnableClientState(GL_TEXTURE_2D); });
  expect_error(GL_INVALID_ENUM, "glMatrixMode", [&] { glMatrixMode(GL_TEXTURE_2D); });
  expect_error(GL_INVALID_ENUM, "glDepthFunc", [&] { glDepthFunc(GL_KEEP); });
  expect_error(GL_INVALID_ENUM, "glAlphaFunc", [&] { glAlphaFunc(GL_ONE, 0.5f); });
  expect_error(GL_INVALID_ENUM, "glStencilFunc", [&] { glStencilFunc(GL_KEEP, 0, 0xFF); });
  expect_error(GL_INVALID_ENUM, "glStencilOp", [&] { glStencilOp(GL_KEEP, GL_NEVER, GL_KEEP); });
  expect_error(GL_INVALID_ENUM, "glBlendFunc src", [&] { glBlendFunc(GL_LESS, GL_ONE); });
  expect_error(GL_INVALID_ENUM, "glBlendFunc dst SRC_ALPHA_SATURATE",
               [&] { glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); });
  expect_error(GL_INVALID_ENUM, "glCullFace", [&] { glCullFace(GL_CW); });
  expect_error(GL_INVALID_ENUM, "glFrontFace", [&] { glFrontFace(GL_BACK); });
  expect_error(GL_INVALID_ENUM, "glShadeModel", [&] { glShadeModel(GL_LINEAR); });
  expect_error(GL_INVALID_ENUM, "glLogicOp", [&] { glLogicOp(GL_ZERO); });
  if (exists(glHint)) {
    expect_error(GL_INVALID_ENUM, "glHint target", [&] { glHint(GL_TEXTURE_2D, GL_NICEST); });
    expect_error(GL_INVALID_ENUM, "glHint mode", [&] { glHint(GL_FOG_HINT, GL_LINEAR); });
  }
  expect_error(GL_INVALID_ENUM, "glFogf pname", [&] { glFogf(GL_TEXTURE_2D, 1); });
  expect_error(GL_INVALID_ENUM, "glFogf GL_FOG_MODE value", [&] { glFogf(GL_FOG_MODE, GL_NEAREST); });
  expect_error(GL_INVALID_ENUM, "glLightf light", [&] { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1); });
  expect_error(GL_INVALID_ENUM, "glLightf vector pname", [&] { glLightf(GL_LIGHT0, GL_POSITION, 1); });
  expect_error(GL_INVALID_ENUM, "glMaterialf face FRONT", [&] { glMaterialf(GL_FRONT, GL_SHININESS, 1); });
  expect_error(GL_INVALID_ENUM, "glMaterialf vector pname", [&] { glMaterialf(GL_FRONT_AND_BACK, GL_DIFFUSE, 1); });
  expect_error(GL_INVALID_ENUM, "glLightModelf vector pname", [&] { glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1); });
  expect_error(GL_INVALID_ENUM, "glTexParameteri target", [&] { glTexParameteri(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_LINEAR); });
  expect_error(GL_INVALID_ENUM, "glTexParameteri MIN_FILTER",
               [&] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); });
  expect_error(GL_INVALID_ENUM, "glTexParameteri MAG_FILTER mipmap",
               [&] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); });
  expect_error(GL_INVALID_ENUM, "glTexParameteri WRAP_S", [&] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR); });
  expect_error(GL_INVALID_ENUM, "glTexEnvi mode", [&] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR); });
  expect_error(GL_INVALID_ENUM, "glBindTexture", [&] { glBindTexture(GL_TEXTURE_ENV, 1); });
  expect_error(GL_INVALID_ENUM, "glTexImage2D target",
               [&] { glTexImage2D(GL_TEXTURE_ENV, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); });
  expect_error(GL_INVALID_ENUM, "glTexImage2D format",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, kTexels); });
  expect_error(GL_INVALID_ENUM, "glTexImage2D type",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_TEXTURE_2D, kTexels); });
  expect_error(GL_INVALID_ENUM, "glVertexPointer type", [&] { glVertexPointer(2, GL_UNSIGNED_BYTE, 0, kTri); });
  expect_error(GL_INVALID_ENUM, "glColorPointer type", [&] { glColorPointer(4, GL_BYTE, 0, kTri); });
  expect_error(GL_INVALID_ENUM, "glNormalPointer type", [&] { glNormalPointer(GL_UNSIGNED_BYTE, 0, kTri); });
  expect_error(GL_INVALID_ENUM, "glTexCoordPointer type", [&] { glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, kTri); });
  expect_error(GL_INVALID_ENUM, "glDrawArrays mode", [&] { glDrawArrays(0x0007 /* GL_QUADS of desktop GL */, 0, 3); });
  const GLubyte idx[3] = {0, 1, 2};
  expect_error(GL_INVALID_ENUM, "glDrawElements type", [&] { glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx); });
  GLfloat f[16];
  expect_error(GL_INVALID_ENUM, "glGetFloatv", [&] { glGetFloatv(GL_TEXTURE_ENV, f); });
  expect_error(GL_INVALID_ENUM, "glGetString", [&] { EXPECT_EQ(glGetString(GL_TEXTURE_2D), nullptr); });
  expect_error(GL_INVALID_ENUM, "glActiveTexture", [&] { glActiveTexture(GL_TEXTURE2); });
  expect_error(GL_INVALID_ENUM, "glClientActiveTexture", [&] { glClientActiveTexture(GL_TEXTURE2); });
  expect_error(GL_INVALID_ENUM, "glPixelStorei", [&] { glPixelStorei(GL_TEXTURE_2D, 4); });
  uint32_t px[4];
  expect_error(GL_INVALID_ENUM, "glReadPixels format",
               [&] { glReadPixels(0, 0, 1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px); });
}

TEST_F(BadInput, InvalidValuesRaiseInvalidValueAndChangeNothing) {
  expect_error(GL_INVALID_VALUE, "glViewport width", [&] { glViewport(0, 0, -1, 1); });
  expect_error(GL_INVALID_VALUE, "glScissor height", [&] { glScissor(0, 0, 1, -1); });
  expect_error(GL_INVALID_VALUE, "glClear bits", [&] { glClear(0x80000000u); });
  if (exists(glLineWidth)) {
    expect_error(GL_INVALID_VALUE, "glLineWidth 0", [&] { glLineWidth(0); });
    expect_error(GL_INVALID_VALUE, "glLineWidth -1", [&] { glLineWidth(-1); });
  }
  if (exists(glPointSize)) expect_error(GL_INVALID_VALUE, "glPointSize 0", [&] { glPointSize(0); });
  if (exists(glPointParameterf))
    expect_error(GL_INVALID_VALUE, "glPointParameterf MIN -1", [&] { glPointParameterf(GL_POINT_SIZE_MIN, -1); });
  expect_error(GL_INVALID_VALUE, "glLightf SPOT_EXPONENT 128.5",
               [&] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f); });
  expect_error(GL_INVALID_VALUE, "glLightf SPOT_EXPONENT -1", [&] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1); });
  expect_error(GL_INVALID_VALUE, "glLightf SPOT_CUTOFF 91", [&] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91); });
  expect_error(GL_INVALID_VALUE, "glLightf SPOT_CUTOFF 179", [&] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179); });
  expect_error(GL_INVALID_VALUE, "glLightf SPOT_CUTOFF NaN",
               [&] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, std::numeric_limits<float>::quiet_NaN()); });
  expect_error(GL_INVALID_VALUE, "glLightf CONSTANT_ATTENUATION -1",
               [&] { glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1); });
  expect_error(GL_INVALID_VALUE, "glMaterialf SHININESS 129",
               [&] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 129); });
  expect_error(GL_INVALID_VALUE, "glMaterialf SHININESS -1",
               [&] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, -1); });
  expect_error(GL_INVALID_VALUE, "glFogf DENSITY -1", [&] { glFogf(GL_FOG_DENSITY, -1); });
  expect_error(GL_INVALID_VALUE, "glFrustumf near 0", [&] { glFrustumf(-1, 1, -1, 1, 0, 10); });
  expect_error(GL_INVALID_VALUE, "glFrustumf far < 0", [&] { glFrustumf(-1, 1, -1, 1, 1, -10); });
  expect_error(GL_INVALID_VALUE, "glFrustumf left == right", [&] { glFrustumf(1, 1, -1, 1, 1, 10); });
  expect_error(GL_INVALID_VALUE, "glFrustumf near == far", [&] { glFrustumf(-1, 1, -1, 1, 2, 2); });
  expect_error(GL_INVALID_VALUE, "glOrthof bottom == top", [&] { glOrthof(-1, 1, 1, 1, -1, 1); });
  expect_error(GL_INVALID_VALUE, "glTexEnvf RGB_SCALE 3", [&] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D width 3",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D border 1",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D level -1",
               [&] { glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D width -4",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); });
  GLuint names[2] = {};
  expect_error(GL_INVALID_VALUE, "glGenTextures -1", [&] { glGenTextures(-1, names); });
  expect_error(GL_INVALID_VALUE, "glDeleteTextures -1", [&] { glDeleteTextures(-1, names); });
  if (exists(glGenBuffers)) expect_error(GL_INVALID_VALUE, "glGenBuffers -1", [&] { glGenBuffers(-1, names); });
  if (exists(glDeleteBuffers))
    expect_error(GL_INVALID_VALUE, "glDeleteBuffers -1", [&] { glDeleteBuffers(-1, names); });
  expect_error(GL_INVALID_VALUE, "glVertexPointer size 1", [&] { glVertexPointer(1, GL_FLOAT, 0, kTri); });
  expect_error(GL_INVALID_VALUE, "glVertexPointer size 5", [&] { glVertexPointer(5, GL_FLOAT, 0, kTri); });
  expect_error(GL_INVALID_VALUE, "glVertexPointer stride -4", [&] { glVertexPointer(2, GL_FLOAT, -4, kTri); });
  expect_error(GL_INVALID_VALUE, "glColorPointer size 3", [&] { glColorPointer(3, GL_FLOAT, 0, kTri); });
  expect_error(GL_INVALID_VALUE, "glTexCoordPointer size 1", [&] { glTexCoordPointer(1, GL_FLOAT, 0, kTri); });
  expect_error(GL_INVALID_VALUE, "glNormalPointer stride -1", [&] { glNormalPointer(GL_FLOAT, -1, kTri); });
  expect_error(GL_INVALID_VALUE, "glDrawArrays count -1", [&] { glDrawArrays(GL_TRIANGLES, 0, -1); });
  expect_error(GL_INVALID_VALUE, "glDrawArrays first -1", [&] { glDrawArrays(GL_TRIANGLES, -1, 3); });
  const GLubyte idx[3] = {0, 1, 2};
  expect_error(GL_INVALID_VALUE, "glDrawElements count -3",
               [&] { glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, idx); });
  uint32_t px[4];
  expect_error(GL_INVALID_VALUE, "glReadPixels width -1",
               [&] { glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); });
  expect_error(GL_INVALID_VALUE, "glPixelStorei alignment 3", [&] { glPixelStorei(GL_UNPACK_ALIGNMENT, 3); });
}

TEST_F(BadInput, InvalidOperationsAndStackErrorsChangeNothing) {
  expect_error(GL_INVALID_OPERATION, "glTexImage2D internalformat != format",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, kTexels); });
  expect_error(GL_INVALID_OPERATION, "glTexImage2D RGBA with 565",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, kTexels); });
  uint32_t px[4];
  expect_error(GL_INVALID_OPERATION, "glReadPixels ALPHA/4444 (neither RGBA/UNSIGNED_BYTE nor the read format)",
               [&] { glReadPixels(0, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_SHORT_4_4_4_4, px); });

  expect_error(GL_STACK_UNDERFLOW, "glPopMatrix modelview at depth 1", [&] { glPopMatrix(); });
  glMatrixMode(GL_PROJECTION);
  expect_error(GL_STACK_UNDERFLOW, "glPopMatrix projection at depth 1", [&] { glPopMatrix(); });
  GLint max_depth = 0;
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max_depth);
  ASSERT_GE(max_depth, 2);
  for (GLint i = 1; i < max_depth; ++i) glPushMatrix();
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  expect_error(GL_STACK_OVERFLOW, "glPushMatrix projection at the limit", [&] { glPushMatrix(); });
  for (GLint i = 1; i < max_depth; ++i) glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max_depth);
  ASSERT_GE(max_depth, 16);
  for (GLint i = 1; i < max_depth; ++i) glPushMatrix();
  expect_error(GL_STACK_OVERFLOW, "glPushMatrix modelview at the limit", [&] { glPushMatrix(); });
  for (GLint i = 1; i < max_depth; ++i) glPopMatrix();
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL keeps the first error until glGetError reads it.
TEST_F(BadInput, OnlyTheFirstErrorIsReported) {
  glEnable(GL_TEXTURE_ENV);
  glViewport(0, 0, -1, -1);
  glPopMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(BadInput, NullPointersTheSpecAllowsAreAccepted) {
  // glTexImage2D with NULL data: storage of undefined contents.
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, kTri);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_TEXTURE_2D);
  // Zero-count name calls with NULL arrays.
  glGenTextures(0, nullptr);
  glDeleteTextures(0, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // A NULL client pointer with no buffer bound is legal to set; drawing
  // from it is the application's fault, but it must not bring the stack down.
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glGetError();
  glDisableClientState(GL_VERTEX_ARRAY);
  if (exists(glBufferData) && exists(glBindBuffer) && exists(glGenBuffers)) {
    GLuint buf = 0;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, 256, nullptr, GL_STATIC_DRAW);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "glBufferData(NULL)";
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buf);
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(BadInput, AbsurdSizesFailWithTheSpecErrorAndTheStackKeepsWorking) {
  expect_error(GL_INVALID_VALUE, "glTexImage2D 2^30 wide",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 30, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D 2^30 high",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1 << 30, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D INT_MAX wide",
               [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, INT_MAX, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); });
  expect_error(GL_INVALID_VALUE, "glTexImage2D level 30",
               [&] { glTexImage2D(GL_TEXTURE_2D, 30, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); });
  expect_error(GL_INVALID_VALUE, "glGenTextures INT_MIN", [&] {
    GLuint n = 0;
    glGenTextures(INT_MIN, &n);
  });

  // Fill graphics memory with the largest textures until the driver's heap
  // says no: GL_OUT_OF_MEMORY, then everything still draws.
  GLint max_side = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_side);
  ASSERT_GE(max_side, 64);
  std::vector<GLuint> names(64);
  glGenTextures(static_cast<GLsizei>(names.size()), names.data());
  GLenum err = GL_NO_ERROR;
  size_t made = 0;
  for (; made < names.size() && err == GL_NO_ERROR; ++made) {
    glBindTexture(GL_TEXTURE_2D, names[made]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, max_side, max_side, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    err = glGetError();
  }
  EXPECT_EQ(err, static_cast<GLenum>(GL_OUT_OF_MEMORY)) << "after " << made << " textures of " << max_side;
  glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  stack_->ctx().device_status = ddi::Status::ok;  // the out-of-memory was this frame's expected failure
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  if (exists(glBufferData) && exists(glBindBuffer) && exists(glGenBuffers)) {
    GLuint buf = 0;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    expect_error(GL_OUT_OF_MEMORY, "glBufferData 2^31",
                 [&] { glBufferData(GL_ARRAY_BUFFER, GLsizeiptr{1} << 31, nullptr, GL_STATIC_DRAW); });
    expect_error(GL_INVALID_VALUE, "glBufferData -1", [&] { glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW); });
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buf);
  }

  // Huge counts with the position array disabled draw nothing, at once.
  glDrawArrays(GL_TRIANGLES, 0, INT_MAX);
  glDrawArrays(GL_TRIANGLE_STRIP, INT_MAX, INT_MAX);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // A viewport beyond the limit is clamped, not an error (spec 2.11.1).
  glViewport(0, 0, INT_MAX, INT_MAX);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint vp[4] = {}, max_vp[2] = {};
  glGetIntegerv(GL_VIEWPORT, vp);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
  EXPECT_LE(vp[2], max_vp[0]);
  EXPECT_LE(vp[3], max_vp[1]);
  glViewport(0, 0, stack_->width(), stack_->height());

  // The stack still renders: a full-screen triangle pair is all white.
  clear_to(0, 0, 0);
  draw({vtx(-1, -1), vtx(1, -1), vtx(1, 1), vtx(-1, -1), vtx(1, 1), vtx(-1, 1)}, 0);
  EXPECT_EQ(count_equal(stack_->pixels(), rgba(255, 255, 255)), size_t{32} * 32);
}

}  // namespace
}  // namespace robust
