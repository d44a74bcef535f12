// The generated call table: it covers entry_points.list exactly, its kinds
// and pointer extents are right for representative calls, every pointer
// parameter has an extent, and invoke() passes decoded arguments through a
// dispatch table.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "sve/dispatch.h"
#include "sve/invoke.h"
#include "sve/memory_size.h"

namespace sve {
namespace {

struct Listed {
  std::string name;
  std::string alias_of;
};

// The names of entry_points.list: `name` or `alias = core`, '#' comments.
// (Plain parsing: std::regex trips GCC 12's -Wmaybe-uninitialized under ASan.)
std::vector<Listed> entry_points() {
  std::ifstream in(SVE_ENTRY_POINTS_LIST);
  std::vector<Listed> out;
  std::string line;
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  while (std::getline(in, line)) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      out.push_back({line, ""});
    } else {
      out.push_back({trim(line.substr(0, eq)), trim(line.substr(eq + 1))});
    }
  }
  return out;
}

TEST(TraceCallTable, CoversEveryNameOfEntryPointsListAndNothingElse) {
  const auto listed = entry_points();
  ASSERT_GT(listed.size(), 200u);
  EXPECT_EQ(listed.size(), kCallCount);
  for (const Listed& l : listed) {
    const auto id = find_call(l.name);
    ASSERT_TRUE(id) << l.name << " is listed but not in the call table";
    EXPECT_EQ(call_info(*id).name, l.name);
    EXPECT_EQ(call_info(*id).alias_of, l.alias_of) << l.name;
    EXPECT_EQ(call_info(*id).egl, l.name.starts_with("egl")) << l.name;
  }
  EXPECT_FALSE(find_call("glBegin"));
  EXPECT_FALSE(find_call(""));
}

TEST(TraceCallTable, IdsIndexTheTable) {
  for (std::size_t i = 0; i < kCallCount; ++i) EXPECT_EQ(static_cast<std::size_t>(all_calls()[i].id), i);
}

ArgKind param_kind(CallId id, std::size_t i) { return call_info(id).params[i].kind; }

TEST(TraceCallTable, KindsFollowTheCTypes) {
  EXPECT_EQ(param_kind(CallId::glLoadMatrixf, 0), ArgKind::ConstPointer);
  EXPECT_EQ(param_kind(CallId::glGetFloatv, 0), ArgKind::Enum);
  EXPECT_EQ(param_kind(CallId::glGetFloatv, 1), ArgKind::OutPointer);
  EXPECT_EQ(param_kind(CallId::glClear, 0), ArgKind::Bitfield);
  EXPECT_EQ(param_kind(CallId::glTranslatex, 0), ArgKind::Fixed);
  EXPECT_EQ(param_kind(CallId::glClearColor, 0), ArgKind::Float);  // the Khronos header says GLfloat
  EXPECT_EQ(param_kind(CallId::glClearDepthfOES, 0), ArgKind::Clampf);
  EXPECT_EQ(param_kind(CallId::glBufferData, 1), ArgKind::Sizeiptr);
  EXPECT_EQ(param_kind(CallId::glBufferSubData, 1), ArgKind::Intptr);
  EXPECT_EQ(param_kind(CallId::glGetPointerv, 1), ArgKind::OutPointer);
  EXPECT_EQ(param_kind(CallId::eglCreateWindowSurface, 2), ArgKind::NativeWindow);
  EXPECT_EQ(param_kind(CallId::eglCreateWindowSurface, 3), ArgKind::AttribList);
  EXPECT_EQ(param_kind(CallId::eglGetPlatformDisplay, 1), ArgKind::NativeDisplay);
  EXPECT_EQ(param_kind(CallId::eglGetPlatformDisplay, 2), ArgKind::AttribList);
  EXPECT_EQ(param_kind(CallId::eglGetProcAddress, 0), ArgKind::String);
  EXPECT_EQ(call_info(CallId::eglGetProcAddress).return_kind, ArgKind::FunctionPointer);
  EXPECT_EQ(call_info(CallId::glGetString).return_kind, ArgKind::String);
  EXPECT_EQ(call_info(CallId::glClientActiveTexture).return_kind, ArgKind::Void);
  EXPECT_EQ(call_info(CallId::glLightfv).params[2].c_type, "const GLfloat *");
  EXPECT_EQ(call_info(CallId::glAlphaFuncxOES).alias_of, "glAlphaFuncx");
}

struct FakeState : GlState {
  std::map<uint32_t, int32_t> values;
  int32_t integer(uint32_t pname) const override {
    auto it = values.find(pname);
    return it == values.end() ? (pname == GL_UNPACK_ALIGNMENT || pname == GL_PACK_ALIGNMENT ? 4 : 0) : it->second;
  }
};

PointerExtent extent(const Call& c, std::size_t param, const GlState& s = FakeState{}) {
  return pointer_extent(c, param, s);
}
const void* kSomewhere = reinterpret_cast<const void*>(0x1000);

TEST(TracePointerExtent, VectorSettersCountByPname) {
  const auto* p = static_cast<const GLfloat*>(kSomewhere);
  EXPECT_EQ(extent(make_call(CallId::glLightfv, GLenum{GL_LIGHT0}, GLenum{GL_POSITION}, p), 2).bytes, 16u);
  EXPECT_EQ(extent(make_call(CallId::glLightfv, GLenum{GL_LIGHT0}, GLenum{GL_SPOT_DIRECTION}, p), 2).bytes, 12u);
  EXPECT_EQ(extent(make_call(CallId::glLightfv, GLenum{GL_LIGHT0}, GLenum{GL_SPOT_CUTOFF}, p), 2).bytes, 4u);
  EXPECT_EQ(extent(make_call(CallId::glLoadMatrixf, p), 0).use, PointerUse::Input);
  EXPECT_EQ(extent(make_call(CallId::glLoadMatrixxOES, p), 0).bytes, 64u);  // an alias uses its core entry
  EXPECT_EQ(extent(make_call(CallId::glFogxv, GLenum{GL_FOG_COLOR}, p), 1).bytes, 16u);
}

TEST(TracePointerExtent, ImagesFollowFormatTypeAndAlignment) {
  FakeState s;
  const Call rgb = make_call(CallId::glTexImage2D, GLenum{GL_TEXTURE_2D}, GLint{0}, GLint{GL_RGB}, GLsizei{3}, GLsizei{2},
                             GLint{0}, GLenum{GL_RGB}, GLenum{GL_UNSIGNED_BYTE}, kSomewhere);
  EXPECT_EQ(extent(rgb, 8, s).bytes, 12u + 9u);  // rows of 9 bytes padded to 12, the last not padded
  s.values[GL_UNPACK_ALIGNMENT] = 1;
  EXPECT_EQ(extent(rgb, 8, s).bytes, 18u);
  const Call r565 = make_call(CallId::glTexSubImage2D, GLenum{GL_TEXTURE_2D}, GLint{0}, GLint{0}, GLint{0}, GLsizei{5},
                              GLsizei{1}, GLenum{GL_RGB}, GLenum{GL_UNSIGNED_SHORT_5_6_5}, kSomewhere);
  EXPECT_EQ(extent(r565, 8, s).bytes, 10u);
  const Call read = make_call(CallId::glReadPixels, GLint{0}, GLint{0}, GLsizei{2}, GLsizei{2}, GLenum{GL_RGBA},
                              GLenum{GL_UNSIGNED_BYTE}, const_cast<void*>(kSomewhere));
  EXPECT_EQ(extent(read, 6, s).use, PointerUse::Output);
  EXPECT_EQ(extent(read, 6, s).bytes, 16u);
  const Call null_pixels = make_call(CallId::glTexImage2D, GLenum{GL_TEXTURE_2D}, GLint{0}, GLint{GL_RGB}, GLsizei{3},
                                     GLsizei{2}, GLint{0}, GLenum{GL_RGB}, GLenum{GL_UNSIGNED_BYTE},
                                     static_cast<const void*>(nullptr));
  EXPECT_EQ(extent(null_pixels, 8, s).use, PointerUse::Null);
}

TEST(TracePointerExtent, IndicesAndArraysAreBufferOffsetsWhenABufferIsBound) {
  FakeState s;
  const Call draw = make_call(CallId::glDrawElements, GLenum{GL_TRIANGLES}, GLsizei{6}, GLenum{GL_UNSIGNED_SHORT}, kSomewhere);
  EXPECT_EQ(extent(draw, 3, s).use, PointerUse::Input);
  EXPECT_EQ(extent(draw, 3, s).bytes, 12u);
  s.values[GL_ELEMENT_ARRAY_BUFFER_BINDING] = 1;
  const Call draw0 = make_call(CallId::glDrawElements, GLenum{GL_TRIANGLES}, GLsizei{6}, GLenum{GL_UNSIGNED_BYTE},
                               static_cast<const void*>(nullptr));
  EXPECT_EQ(extent(draw0, 3, s).use, PointerUse::BufferOffset);  // offset 0 is not a null pointer
  const Call vp = make_call(CallId::glVertexPointer, GLint{3}, GLenum{GL_FLOAT}, GLsizei{0}, kSomewhere);
  EXPECT_EQ(extent(vp, 3, s).use, PointerUse::ClientArray);
  s.values[GL_ARRAY_BUFFER_BINDING] = 2;
  EXPECT_EQ(extent(vp, 3, s).use, PointerUse::BufferOffset);
}

TEST(TracePointerExtent, GettersAndGenerators) {
  FakeState s;
  auto* out = reinterpret_cast<GLfloat*>(0x2000);
  EXPECT_EQ(extent(make_call(CallId::glGetFloatv, GLenum{GL_MODELVIEW_MATRIX}, out), 1, s).bytes, 64u);
  EXPECT_EQ(extent(make_call(CallId::glGetFloatv, GLenum{GL_DEPTH_RANGE}, out), 1, s).bytes, 8u);
  s.values[GL_NUM_COMPRESSED_TEXTURE_FORMATS] = 10;
  EXPECT_EQ(extent(make_call(CallId::glGetIntegerv, GLenum{GL_COMPRESSED_TEXTURE_FORMATS}, reinterpret_cast<GLint*>(out)), 1, s)
                .bytes,
            40u);
  const Call gen = make_call(CallId::glGenTextures, GLsizei{3}, reinterpret_cast<GLuint*>(out));
  EXPECT_EQ(extent(gen, 1, s).use, PointerUse::Output);
  EXPECT_EQ(extent(gen, 1, s).bytes, 12u);
  const Call neg = make_call(CallId::glDeleteTextures, GLsizei{-1}, reinterpret_cast<const GLuint*>(out));
  EXPECT_EQ(extent(neg, 1, s).bytes, 0u);
  EXPECT_THROW(extent(gen, 0, s), std::invalid_argument);
}

TEST(TracePointerExtent, EveryPointerParameterOfEveryCallHasAnExtent) {
  FakeState s;
  for (const CallInfo& info : all_calls()) {
    Call c = make_call(info.id);
    for (std::size_t i = 0; i < info.params.size(); ++i) {
      if (info.params[i].kind != ArgKind::ConstPointer && info.params[i].kind != ArgKind::OutPointer) continue;
      c.args[i].u = 0x1000;
      EXPECT_NO_THROW(pointer_extent(c, i, s)) << info.name << " " << info.params[i].name;
    }
  }
}

TEST(TraceClientArray, LayoutOfEachPointerCall) {
  const auto tc = client_array(make_call(CallId::glTexCoordPointer, GLint{2}, GLenum{GL_SHORT}, GLsizei{0}, kSomewhere));
  ASSERT_TRUE(tc);
  EXPECT_EQ(tc->array, static_cast<uint32_t>(GL_TEXTURE_COORD_ARRAY));
  EXPECT_EQ(tc->pointer, 0x1000u);
  EXPECT_EQ(tc->param, 3u);
  EXPECT_EQ(array_stride(*tc), 4u);
  const auto n = client_array(make_call(CallId::glNormalPointer, GLenum{GL_FIXED}, GLsizei{20}, kSomewhere));
  ASSERT_TRUE(n);
  EXPECT_EQ(n->size, 3);
  EXPECT_EQ(array_stride(*n), 20u);
  EXPECT_EQ(array_element_bytes(n->size, n->type), 12u);
  EXPECT_FALSE(client_array(make_call(CallId::glDrawArrays, GLenum{GL_POINTS}, GLint{0}, GLsizei{1})));
}

// invoke(): fake implementations record what they were called with.
struct Seen {
  GLenum light = 0, pname = 0;
  std::vector<GLfloat> params;
  EGLNativeWindowType window{};
  std::vector<EGLint> attribs;
} seen;

struct Resolver : ArgResolver {
  std::vector<GLfloat> memory = {1, 2, 3, 4};
  void* pointer(const Call&, std::size_t) override { return memory.data(); }
  void* handle(ArgKind kind, uint64_t traced) override {
    return reinterpret_cast<void*>(static_cast<uintptr_t>(kind == ArgKind::Display ? traced + 1 : traced));
  }
};

TEST(TraceInvoke, PassesDecodedArgumentsAndResolvedPointers) {
  GlesDispatch gl;
  gl.glLightfv = [](GLenum light, GLenum pname, const GLfloat* p) {
    seen.light = light;
    seen.pname = pname;
    seen.params.assign(p, p + 4);
  };
  gl.glGetError = []() -> GLenum { return GL_INVALID_ENUM; };
  Resolver r;
  const Arg none = invoke(gl, make_call(CallId::glLightfv, GLenum{GL_LIGHT1}, GLenum{GL_DIFFUSE},
                                        reinterpret_cast<const GLfloat*>(0xdead)), r);
  EXPECT_EQ(none.kind, ArgKind::Void);
  EXPECT_EQ(seen.light, static_cast<GLenum>(GL_LIGHT1));
  EXPECT_EQ(seen.pname, static_cast<GLenum>(GL_DIFFUSE));
  EXPECT_EQ(seen.params, r.memory);
  const Arg err = invoke(gl, make_call(CallId::glGetError), r);
  EXPECT_EQ(err.kind, ArgKind::Enum);
  EXPECT_EQ(err.u, static_cast<uint64_t>(GL_INVALID_ENUM));
}

TEST(TraceInvoke, EglHandlesGoThroughTheResolverAndAttribListsAreRebuilt) {
  EglDispatch egl;
  egl.eglCreateWindowSurface = [](EGLDisplay dpy, EGLConfig, EGLNativeWindowType win, const EGLint* attribs) -> EGLSurface {
    seen.window = win;
    seen.attribs.clear();
    for (const EGLint* a = attribs; *a != EGL_NONE; a += 2) seen.attribs.insert(seen.attribs.end(), {a[0], a[1]});
    return dpy;  // returns the (mapped) display to show the mapping happened
  };
  const EGLint attribs[] = {EGL_RENDER_BUFFER, EGL_BACK_BUFFER, EGL_NONE};
  Resolver r;
  const Arg s = invoke(egl, make_call(CallId::eglCreateWindowSurface, reinterpret_cast<EGLDisplay>(0x10),
                                      reinterpret_cast<EGLConfig>(0x20), static_cast<EGLNativeWindowType>(0x30), attribs),
                       r);
  EXPECT_EQ(s.kind, ArgKind::Surface);
  EXPECT_EQ(s.u, 0x11u);
  EXPECT_EQ(seen.window, static_cast<EGLNativeWindowType>(0x30));
  EXPECT_EQ(seen.attribs, (std::vector<EGLint>{EGL_RENDER_BUFFER, EGL_BACK_BUFFER}));
}

TEST(TraceInvoke, MissingEntryWrongApiAndWrongArgumentsThrow) {
  GlesDispatch gl;
  EglDispatch egl;
  Resolver r;
  EXPECT_THROW(invoke(gl, make_call(CallId::glFlush), r), InvokeError);  // not loaded
  EXPECT_THROW(invoke(gl, make_call(CallId::eglGetError), r), InvokeError);
  EXPECT_THROW(invoke(egl, make_call(CallId::glFlush), r), InvokeError);
  gl.glViewport = [](GLint, GLint, GLsizei, GLsizei) {};
  Call short_call = make_call(CallId::glViewport);
  short_call.args.pop_back();
  EXPECT_THROW(invoke(gl, short_call, r), InvokeError);
  Call wrong_kind = make_call(CallId::glViewport);
  wrong_kind.args[0].kind = ArgKind::Float;
  EXPECT_THROW(invoke(gl, wrong_kind, r), InvokeError);
}

TEST(TraceLoader, ReportsTheNamesItCouldNotResolve) {
  static int flush_called = 0;
  auto resolve = [](const char* name, void*) -> void* {
    if (std::string_view(name) == "glFlush") {
      return reinterpret_cast<void*>(+[] { ++flush_called; });
    }
    return nullptr;
  };
  std::vector<std::string> missing;
  const GlesDispatch gl = load_gles(resolve, nullptr, &missing);
  ASSERT_NE(gl.glFlush, nullptr);
  gl.glFlush();
  EXPECT_EQ(flush_called, 1);
  EXPECT_EQ(dispatch_entry(gl, CallId::glFlush), reinterpret_cast<void*>(gl.glFlush));
  EXPECT_EQ(dispatch_entry(gl, CallId::eglGetError), nullptr);
  std::size_t gl_calls = 0;
  for (const CallInfo& c : all_calls()) gl_calls += !c.egl;
  EXPECT_EQ(missing.size(), gl_calls - 1);
}

}  // namespace
}  // namespace sve
