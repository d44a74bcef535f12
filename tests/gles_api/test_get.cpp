// glGet* through the query and cap tables: the tables are consistent, every
// row answers in all four types with exactly its count, the conversions
// follow GLES 1.1 section 6.1.2 (and Mesa 22.3 where it chooses: linear
// colour mapping, truncated fixed point, saturation), the initial state is
// that of the spec's state tables, and the typed getters (glGetLight*,
// glGetMaterial*, glGetPointerv, glGetString) answer and fail as specified.
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "query.h"

namespace {

class GetTest : public GlContextTest {
 protected:
  std::vector<GLint> ints(GLenum pname, size_t n) {
    std::vector<GLint> v(n, 0x5A5A5A5A);
    glGetIntegerv(pname, v.data());
    return v;
  }
  std::vector<GLfloat> floats(GLenum pname, size_t n) {
    std::vector<GLfloat> v(n, -7.0f);
    glGetFloatv(pname, v.data());
    return v;
  }
  std::vector<GLfixed> fixeds(GLenum pname, size_t n) {
    std::vector<GLfixed> v(n, 0x5A5A5A5A);
    glGetFixedv(pname, v.data());
    return v;
  }
  std::vector<GLboolean> bools(GLenum pname, size_t n) {
    std::vector<GLboolean> v(n, 0x5A);
    glGetBooleanv(pname, v.data());
    return v;
  }
  GLenum error() { return glGetError(); }
};

constexpr GLenum kNoError = GL_NO_ERROR;

TEST_F(GetTest, NoPnameAppearsTwiceAmongRowsAndCaps) {
  std::set<GLenum> seen;
  const gles::QueryRows q = gles::query_rows();
  for (size_t i = 0; i < q.count; ++i) EXPECT_TRUE(seen.insert(q.rows[i].pname).second) << std::hex << q.rows[i].pname;
  const gles::CapRows caps = gles::cap_rows();
  for (size_t i = 0; i < caps.count; ++i)
    EXPECT_TRUE(seen.insert(caps.rows[i].cap).second) << std::hex << caps.rows[i].cap;
}

// A sentinel after the row's count must survive every type: a getter that
// writes more than the row says would overrun the caller's array.
TEST_F(GetTest, EveryRowWritesExactlyItsCountInEveryType) {
  const gles::QueryRows q = gles::query_rows();
  for (size_t r = 0; r < q.count; ++r) {
    const gles::QueryRow& row = q.rows[r];
    ASSERT_GE(row.count, 1u);
    ASSERT_LE(row.count, gles::kMaxQueryValues);
    const std::vector<GLint> i = ints(row.pname, row.count + 1u);
    const std::vector<GLfloat> f = floats(row.pname, row.count + 1u);
    const std::vector<GLfixed> x = fixeds(row.pname, row.count + 1u);
    const std::vector<GLboolean> b = bools(row.pname, row.count + 1u);
    EXPECT_EQ(error(), kNoError) << std::hex << row.pname;
    EXPECT_EQ(i[row.count], 0x5A5A5A5A) << std::hex << row.pname;
    EXPECT_EQ(f[row.count], -7.0f) << std::hex << row.pname;
    EXPECT_EQ(x[row.count], 0x5A5A5A5A) << std::hex << row.pname;
    EXPECT_EQ(b[row.count], 0x5A) << std::hex << row.pname;
    for (uint32_t k = 0; k < row.count; ++k) EXPECT_TRUE(b[k] == GL_TRUE || b[k] == GL_FALSE);
  }
}

TEST_F(GetTest, UnknownPnameIsInvalidEnumAndWritesNothing) {
  EXPECT_EQ(ints(0x7777, 1)[0], 0x5A5A5A5A);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(fixeds(GL_LIGHT0 + 8, 1)[0], 0x5A5A5A5A);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(GetTest, ColoursMapLinearlyToIntegersAsMesaDoes) {
  glClearColor(0.5f, 1.0f, 0.25f, 0.0f);
  // (2^31 - 1) * c, truncated: Mesa answers 1073741823 2147483647 536870911 0.
  EXPECT_EQ(ints(GL_COLOR_CLEAR_VALUE, 4), (std::vector<GLint>{1073741823, 2147483647, 536870911, 0}));
  EXPECT_EQ(fixeds(GL_COLOR_CLEAR_VALUE, 4), (std::vector<GLfixed>{32768, 65536, 16384, 0}));
  EXPECT_EQ(bools(GL_COLOR_CLEAR_VALUE, 4), (std::vector<GLboolean>{1, 1, 1, 0}));
  glNormal3f(0.5f, -1.0f, 0.0f);
  EXPECT_EQ(ints(GL_CURRENT_NORMAL, 3), (std::vector<GLint>{1073741823, -2147483647, 0}));
  glDepthRangef(0.25f, 1.0f);
  EXPECT_EQ(ints(GL_DEPTH_RANGE, 2), (std::vector<GLint>{536870911, 2147483647}));
  glAlphaFunc(GL_LESS, 0.5f);
  EXPECT_EQ(ints(GL_ALPHA_TEST_REF, 1)[0], 1073741823);
}

TEST_F(GetTest, OutOfRangeColoursSaturateInsteadOfWrapping) {
  glColor4f(2.0f, -3.0f, 0.0f, 1.0f);  // the current colour is not clamped
  EXPECT_EQ(ints(GL_CURRENT_COLOR, 4), (std::vector<GLint>{2147483647, INT32_MIN, 0, 2147483647}));
  EXPECT_EQ(floats(GL_CURRENT_COLOR, 4), (std::vector<GLfloat>{2.0f, -3.0f, 0.0f, 1.0f}));
}

TEST_F(GetTest, FloatsRoundToTheNearestIntegerHalfAwayFromZero) {
  glFogf(GL_FOG_START, 2.5f);
  glFogf(GL_FOG_END, -2.5f);
  EXPECT_EQ(ints(GL_FOG_START, 1)[0], 3);
  EXPECT_EQ(ints(GL_FOG_END, 1)[0], -3);
  glFogf(GL_FOG_START, 1e30f);
  EXPECT_EQ(ints(GL_FOG_START, 1)[0], INT32_MAX);
  glScalef(2.4f, -1.5f, 1.0f);  // matrices are plain floats (not colours): rounded
  const std::vector<GLint> m = ints(GL_MODELVIEW_MATRIX, 16);
  EXPECT_EQ(m[0], 2);
  EXPECT_EQ(m[5], -2);
  EXPECT_EQ(m[15], 1);
}

TEST_F(GetTest, FixedPointTruncatesAndSaturates) {
  glFogf(GL_FOG_START, 0.1f);
  EXPECT_EQ(fixeds(GL_FOG_START, 1)[0], 6553);  // 6553.6, truncated as Mesa does
  glFogf(GL_FOG_START, -0.1f);
  EXPECT_EQ(fixeds(GL_FOG_START, 1)[0], -6553);
  glFogf(GL_FOG_START, 1e9f);
  EXPECT_EQ(fixeds(GL_FOG_START, 1)[0], INT32_MAX);
  glFogf(GL_FOG_START, -1e9f);
  EXPECT_EQ(fixeds(GL_FOG_START, 1)[0], INT32_MIN);
  glScalef(40000.0f, 1.0f, 1.0f);
  EXPECT_EQ(fixeds(GL_MODELVIEW_MATRIX, 16)[0], INT32_MAX);
  // Integers and enums are scaled by 2^16 (Mesa's INT_TO_FIXED), and saturate.
  EXPECT_EQ(fixeds(GL_MAX_TEXTURE_SIZE, 1)[0], static_cast<GLfixed>(gles::kMaxTexSize << 16));
  EXPECT_EQ(fixeds(GL_DEPTH_FUNC, 1)[0], static_cast<GLfixed>(GL_LESS << 16));
  EXPECT_EQ(fixeds(GL_BLEND_EQUATION_OES, 1)[0], INT32_MAX);  // 0x8006 << 16 does not fit
  glEnable(GL_DEPTH_TEST);
  EXPECT_EQ(fixeds(GL_DEPTH_TEST, 1)[0], 0x10000);  // a boolean is 1.0
}

TEST_F(GetTest, IntegersAndBooleansAreExactAsFloats) {
  EXPECT_EQ(floats(GL_DEPTH_FUNC, 1)[0], static_cast<float>(GL_LESS));
  EXPECT_EQ(floats(GL_MAX_MODELVIEW_STACK_DEPTH, 1)[0], 16.0f);
  EXPECT_EQ(floats(GL_DEPTH_WRITEMASK, 1)[0], 1.0f);
  glDepthMask(GL_FALSE);
  EXPECT_EQ(floats(GL_DEPTH_WRITEMASK, 1)[0], 0.0f);
  EXPECT_EQ(ints(GL_DEPTH_WRITEMASK, 1)[0], 0);
}

TEST_F(GetTest, StencilMasksStartAtEightOnesAndSaturateAsMesaReportsThem) {
  EXPECT_EQ(ints(GL_STENCIL_VALUE_MASK, 1)[0], 255);
  EXPECT_EQ(ints(GL_STENCIL_WRITEMASK, 1)[0], 255);
  glStencilMask(0xFFFFFFFFu);
  EXPECT_EQ(ints(GL_STENCIL_WRITEMASK, 1)[0], INT32_MAX);
  glStencilMask(0x0Fu);
  EXPECT_EQ(ints(GL_STENCIL_WRITEMASK, 1)[0], 15);
}

TEST_F(GetTest, StencilReferenceIsReportedClampedToTheStencilRange) {
  glStencilFunc(GL_LESS, -5, 0xFF);
  EXPECT_EQ(ints(GL_STENCIL_REF, 1)[0], 0);
  // The fixture's window has the default Z24S8 buffer: 8 stencil bits.
  glStencilFunc(GL_LESS, 1000, 0xFF);
  EXPECT_EQ(ints(GL_STENCIL_BITS, 1)[0], 8);
  EXPECT_EQ(ints(GL_STENCIL_REF, 1)[0], 255);
  EXPECT_EQ(ctx().stencil.ref, 1000);  // kept as given, clamped where it is used
}

TEST_F(GetTest, InitialStateIsThatOfTheSpecTables) {
  struct Want {
    GLenum pname;
    std::vector<GLfloat> v;
  };
  const Want wants[] = {
      {GL_CURRENT_COLOR, {1, 1, 1, 1}},
      {GL_CURRENT_NORMAL, {0, 0, 1}},
      {GL_CURRENT_TEXTURE_COORDS, {0, 0, 0, 1}},
      {GL_MATRIX_MODE, {GL_MODELVIEW}},
      {GL_MODELVIEW_STACK_DEPTH, {1}},
      {GL_VIEWPORT, {0, 0, 64, 64}},
      {GL_DEPTH_RANGE, {0, 1}},
      {GL_FOG_MODE, {GL_EXP}},
      {GL_FOG_DENSITY, {1}},
      {GL_FOG_START, {0}},
      {GL_FOG_END, {1}},
      {GL_FOG_COLOR, {0, 0, 0, 0}},
      {GL_SHADE_MODEL, {GL_SMOOTH}},
      {GL_LIGHT_MODEL_AMBIENT, {0.2f, 0.2f, 0.2f, 1}},
      {GL_LIGHT_MODEL_TWO_SIDE, {0}},
      {GL_CULL_FACE_MODE, {GL_BACK}},
      {GL_FRONT_FACE, {GL_CCW}},
      {GL_POLYGON_OFFSET_FACTOR, {0}},
      {GL_POLYGON_OFFSET_UNITS, {0}},
      {GL_SAMPLE_COVERAGE_VALUE, {1}},
      {GL_SAMPLE_COVERAGE_INVERT, {0}},
      {GL_SCISSOR_BOX, {0, 0, 64, 64}},
      {GL_ALPHA_TEST_FUNC, {GL_ALWAYS}},
      {GL_ALPHA_TEST_REF, {0}},
      {GL_STENCIL_FUNC, {GL_ALWAYS}},
      {GL_STENCIL_REF, {0}},
      {GL_STENCIL_FAIL, {GL_KEEP}},
      {GL_STENCIL_PASS_DEPTH_FAIL, {GL_KEEP}},
      {GL_STENCIL_PASS_DEPTH_PASS, {GL_KEEP}},
      {GL_DEPTH_FUNC, {GL_LESS}},
      {GL_BLEND_SRC, {GL_ONE}},
      {GL_BLEND_DST, {GL_ZERO}},
      {GL_BLEND_SRC_ALPHA_OES, {GL_ONE}},
      {GL_BLEND_DST_ALPHA_OES, {GL_ZERO}},
      {GL_BLEND_EQUATION_OES, {GL_FUNC_ADD_OES}},
      {GL_BLEND_EQUATION_ALPHA_OES, {GL_FUNC_ADD_OES}},
      {GL_LOGIC_OP_MODE, {GL_COPY}},
      {GL_COLOR_WRITEMASK, {1, 1, 1, 1}},
      {GL_DEPTH_WRITEMASK, {1}},
      {GL_COLOR_CLEAR_VALUE, {0, 0, 0, 0}},
      {GL_DEPTH_CLEAR_VALUE, {1}},
      {GL_STENCIL_CLEAR_VALUE, {0}},
      {GL_UNPACK_ALIGNMENT, {4}},
      {GL_PACK_ALIGNMENT, {4}},
      {GL_PERSPECTIVE_CORRECTION_HINT, {GL_DONT_CARE}},
      {GL_POINT_SMOOTH_HINT, {GL_DONT_CARE}},
      {GL_LINE_SMOOTH_HINT, {GL_DONT_CARE}},
      {GL_FOG_HINT, {GL_DONT_CARE}},
      {GL_GENERATE_MIPMAP_HINT, {GL_DONT_CARE}},
      {GL_ACTIVE_TEXTURE, {GL_TEXTURE0}},
      {GL_CLIENT_ACTIVE_TEXTURE, {GL_TEXTURE0}},
      {GL_VERTEX_ARRAY_SIZE, {4}},
      {GL_VERTEX_ARRAY_TYPE, {GL_FLOAT}},
      {GL_COLOR_ARRAY_SIZE, {4}},
      {GL_TEXTURE_COORD_ARRAY_SIZE, {4}},
      {GL_NORMAL_ARRAY_TYPE, {GL_FLOAT}},
      {GL_SAMPLE_BUFFERS, {0}},
      {GL_MAX_LIGHTS, {8}},
      {GL_SUBPIXEL_BITS, {4}},  // the device's setup precision at reset
      {GL_MAX_TEXTURE_UNITS, {2}},
      {GL_MAX_MODELVIEW_STACK_DEPTH, {16}},
      {GL_MAX_PROJECTION_STACK_DEPTH, {4}},
      {GL_MAX_TEXTURE_STACK_DEPTH, {4}},
      // Enables: all off but DITHER and MULTISAMPLE.
      {GL_DITHER, {1}},
      {GL_MULTISAMPLE, {1}},
      {GL_LIGHTING, {0}},
      {GL_BLEND, {0}},
      {GL_DEPTH_TEST, {0}},
      {GL_VERTEX_ARRAY, {0}},
  };
  for (const Want& w : wants) EXPECT_EQ(floats(w.pname, w.v.size()), w.v) << "pname 0x" << std::hex << w.pname;
  EXPECT_EQ(error(), kNoError);
}

TEST_F(GetTest, EveryCapAnswersGetAndIsEnabledInEveryType) {
  const gles::CapRows caps = gles::cap_rows();
  for (size_t i = 0; i < caps.count; ++i) {
    const GLenum cap = caps.rows[i].cap;
    if (caps.rows[i].client) glEnableClientState(cap);
    else glEnable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_TRUE) << std::hex << cap;
    EXPECT_EQ(bools(cap, 1)[0], GL_TRUE) << std::hex << cap;
    EXPECT_EQ(ints(cap, 1)[0], 1) << std::hex << cap;
    EXPECT_EQ(floats(cap, 1)[0], 1.0f) << std::hex << cap;
    EXPECT_EQ(fixeds(cap, 1)[0], 0x10000) << std::hex << cap;
    if (caps.rows[i].client) glDisableClientState(cap);
    else glDisable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE) << std::hex << cap;
    EXPECT_EQ(ints(cap, 1)[0], 0) << std::hex << cap;
    EXPECT_EQ(error(), kNoError) << std::hex << cap;
  }
}

TEST_F(GetTest, ClientCapsAreForEnableClientStateOnlyAndServerCapsForEnableOnly) {
  glEnable(GL_VERTEX_ARRAY);  // Mesa accepts this; the spec does not
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_FALSE(ctx().array.vertex.enabled);
  glEnableClientState(GL_DEPTH_TEST);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_FALSE(ctx().depth.test);
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
  EXPECT_EQ(error(), kNoError);
}

TEST_F(GetTest, TextureCoordinateArrayCapFollowsTheClientActiveUnit) {
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  EXPECT_TRUE(ctx().array.texcoord[1].enabled);
  EXPECT_FALSE(ctx().array.texcoord[0].enabled);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_TRUE);
  glClientActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_FALSE);
}

TEST_F(GetTest, MatrixGetReturnsTheBitsOfTheFloatMatrix) {
  glRotatef(30, 1, 2, 3);
  glTranslatef(0.1f, -7, 1e-20f);
  const std::vector<GLfloat> f = floats(GL_MODELVIEW_MATRIX, 16);
  const std::vector<GLint> bits = ints(GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, 16);
  for (int i = 0; i < 16; ++i) {
    GLint want = 0;
    std::memcpy(&want, &f[i], sizeof want);
    EXPECT_EQ(bits[i], want) << i;
  }
  glMatrixMode(GL_PROJECTION);
  glScalef(-0.5f, 1, 1);
  EXPECT_EQ(ints(GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES, 16)[0], static_cast<GLint>(0xBF000000u));
  glMatrixMode(GL_TEXTURE);
  glActiveTexture(GL_TEXTURE1);
  glScalef(2, 1, 1);
  EXPECT_EQ(ints(GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES, 16)[0], 0x40000000);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(ints(GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES, 16)[0], 0x3F800000);
}

TEST_F(GetTest, BlendQueriesFollowTheSeparateFunctionsAndEquations) {
  glBlendFuncSeparateOES(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  glBlendEquationSeparateOES(GL_FUNC_SUBTRACT_OES, GL_FUNC_REVERSE_SUBTRACT_OES);
  EXPECT_EQ(ints(GL_BLEND_SRC, 1)[0], GL_SRC_ALPHA);
  EXPECT_EQ(ints(GL_BLEND_SRC_RGB_OES, 1)[0], GL_SRC_ALPHA);
  EXPECT_EQ(ints(GL_BLEND_DST_RGB_OES, 1)[0], GL_ONE_MINUS_SRC_ALPHA);
  EXPECT_EQ(ints(GL_BLEND_SRC_ALPHA_OES, 1)[0], GL_ONE);
  EXPECT_EQ(ints(GL_BLEND_DST_ALPHA_OES, 1)[0], GL_ZERO);
  EXPECT_EQ(ints(GL_BLEND_EQUATION_RGB_OES, 1)[0], GL_FUNC_SUBTRACT_OES);
  EXPECT_EQ(ints(GL_BLEND_EQUATION_ALPHA_OES, 1)[0], GL_FUNC_REVERSE_SUBTRACT_OES);
  EXPECT_EQ(error(), kNoError);
}

TEST_F(GetTest, LightQueriesReturnEyeSpaceValues) {
  glTranslatef(0, 0, -5);
  const GLfloat pos[4] = {1, 2, 3, 1};
  glLightfv(GL_LIGHT2, GL_POSITION, pos);
  GLfloat p[4] = {};
  glGetLightfv(GL_LIGHT2, GL_POSITION, p);
  EXPECT_EQ(std::vector<GLfloat>(p, p + 4), (std::vector<GLfloat>{1, 2, -2, 1}));
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 0.1f);
  GLfixed x = 0;
  glGetLightxv(GL_LIGHT2, GL_SPOT_EXPONENT, &x);
  EXPECT_EQ(x, 6553);
  GLfloat d[4] = {0, 0, 0, -9};
  glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d);
  EXPECT_EQ(std::vector<GLfloat>(d, d + 4), (std::vector<GLfloat>{0, 0, -1, -9}));  // three values
  GLfloat c[4] = {};
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, c);  // LIGHT0 starts white, the others black
  EXPECT_EQ(c[0], 1.0f);
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, c);
  EXPECT_EQ(c[0], 0.0f);
  EXPECT_EQ(error(), kNoError);
  glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, c);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetLightfv(GL_LIGHT0, GL_SHININESS, c);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(GetTest, MaterialQueriesNameOneFaceAndNotAmbientAndDiffuse) {
  const GLfloat red[4] = {1, 0, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  GLfloat v[4] = {};
  glGetMaterialfv(GL_BACK, GL_AMBIENT, v);
  EXPECT_EQ(std::vector<GLfloat>(v, v + 4), std::vector<GLfloat>(red, red + 4));
  GLfixed x[4] = {};
  glGetMaterialxv(GL_FRONT, GL_DIFFUSE, x);
  EXPECT_EQ(x[0], 0x10000);
  EXPECT_EQ(error(), kNoError);
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, v);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(GetTest, PointervReturnsTheArrayPointers) {
  static const GLfloat data[8] = {};
  glVertexPointer(2, GL_FLOAT, 0, data);
  glClientActiveTexture(GL_TEXTURE1);
  glTexCoordPointer(2, GL_FLOAT, 0, data + 2);
  void* p = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, data);
  glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
  EXPECT_EQ(p, data + 2);
  EXPECT_EQ(error(), kNoError);
  glGetPointerv(GL_VERTEX_ARRAY, &p);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(GetTest, StringsNameTheProfileAndListOnlyWholeExtensionNames) {
  const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  EXPECT_EQ(version.rfind("OpenGL ES-CM 1.1", 0), 0u);
  EXPECT_NE(glGetString(GL_VENDOR), nullptr);
  EXPECT_NE(glGetString(GL_RENDERER), nullptr);
  const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  std::set<std::string> names;
  size_t at = 0;
  while (at < ext.size()) {
    const size_t end = ext.find(' ', at);
    const std::string name = ext.substr(at, end == std::string::npos ? std::string::npos : end - at);
    EXPECT_EQ(name.rfind("GL_", 0), 0u) << "'" << name << "' in '" << ext << "'";
    EXPECT_TRUE(names.insert(name).second) << name;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  EXPECT_EQ(error(), kNoError);
  EXPECT_EQ(glGetString(GL_EXTENSIONS + 1), nullptr);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(GetWithoutContext, CallsAreIgnoredAndReportNothing) {
  gles::set_current_context(nullptr);
  GLint v = 42;
  glGetIntegerv(GL_VIEWPORT, &v);
  EXPECT_EQ(v, 42);
  EXPECT_EQ(glGetString(GL_VERSION), nullptr);
  EXPECT_EQ(glIsEnabled(GL_BLEND), GL_FALSE);
  EXPECT_EQ(glGetError(), kNoError);
}

}  // namespace
