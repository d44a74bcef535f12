// The GL state machine through the dispatch table: every entry point is
// there, GL error semantics (first error sticks, invalid calls change
// nothing), queries and their conversions, object names as Mesa hands them
// out, pixel conversion of texture uploads, fixed-point forms, and the state
// dump.
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

#include "context.h"
#include "front_fixture.h"
#include "simdavid/raster.h"

namespace simdavid::testing {
namespace {

class Api : public Front {
 protected:
  // A bound, enabled 2D texture with nearest filters under GL_REPLACE, so a
  // pixel shows its texel.
  void nearest_replace_texture() {
    GLuint t = 0;
    gl.glGenTextures(1, &t);
    gl.glBindTexture(GL_TEXTURE_2D, t);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl.glEnable(GL_TEXTURE_2D);
  }
};

TEST_F(Api, DispatchHasEveryGlEntryPointIncludingAliases) {
  int count = 0;
#define SVE_GL_CALL(name, ret, params, args) \
  EXPECT_NE(gl.name, nullptr) << #name;     \
  ++count;
#define SVE_GL_ALIAS(name, ret, params, args, core) EXPECT_EQ(gl.name, gl.core) << #name;
#define SVE_EGL_CALL(name, ret, params, args)
#include "sve/call_list.inc"
#undef SVE_GL_CALL
#undef SVE_EGL_CALL
  EXPECT_GT(count, 150);
}

TEST_F(Api, TheFirstErrorSticksUntilGetErrorAndTheCallChangesNothing) {
  gl.glDepthFunc(GL_GREATER);
  gl.glDepthFunc(GL_TEXTURE_2D);  // invalid enum
  gl.glViewport(0, 0, -1, 4);     // invalid value, not recorded over the first
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint func = 0, vp[4] = {};
  gl.glGetIntegerv(GL_DEPTH_FUNC, &func);
  gl.glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(func, GL_GREATER);
  EXPECT_EQ(vp[2], 32);
}

TEST_F(Api, InvalidArgumentsGiveTheSpecsErrors) {
  struct Case {
    const char* call;
    std::function<void()> run;
    GLenum error;
  };
  GLuint tex = 0;
  const uint8_t texel[12] = {};
  const Case cases[] = {
      {"glEnable(bad cap)", [&] { gl.glEnable(GL_TEXTURE_ENV); }, GL_INVALID_ENUM},
      {"glLineWidth(0)", [&] { gl.glLineWidth(0); }, GL_INVALID_VALUE},
      {"glBlendFunc(dst as src)", [&] { gl.glBlendFunc(GL_SRC_COLOR, GL_ONE); }, GL_INVALID_ENUM},
      {"glMaterialfv(GL_FRONT)", [&] { gl.glMaterialf(GL_FRONT, GL_SHININESS, 1); }, GL_INVALID_ENUM},
      {"glMaterialf(shininess 129)", [&] { gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 129); }, GL_INVALID_VALUE},
      {"glLightf(cutoff 95)", [&] { gl.glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95); }, GL_INVALID_VALUE},
      {"glFrustumf(near 0)", [&] { gl.glFrustumf(-1, 1, -1, 1, 0, 1); }, GL_INVALID_VALUE},
      {"glVertexPointer(size 1)", [&] { gl.glVertexPointer(1, GL_FLOAT, 0, nullptr); }, GL_INVALID_VALUE},
      {"glColorPointer(GL_BYTE)", [&] { gl.glColorPointer(4, GL_BYTE, 0, nullptr); }, GL_INVALID_ENUM},
      {"glDrawArrays(bad mode)", [&] { gl.glDrawArrays(GL_TRIANGLE_FAN + 1, 0, 3); }, GL_INVALID_ENUM},
      {"glDrawArrays(count -1)", [&] { gl.glDrawArrays(GL_POINTS, 0, -1); }, GL_INVALID_VALUE},
      {"glBufferData(no buffer)", [&] { gl.glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STATIC_DRAW); },
       GL_INVALID_OPERATION},
      {"glTexImage2D(3x4)",
       [&] { gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texel); },
       GL_INVALID_VALUE},
      {"glTexImage2D(internal != format)",
       [&] { gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texel); },
       GL_INVALID_OPERATION},
      {"glTexImage2D(565 with RGBA)",
       [&] { gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, texel); },
       GL_INVALID_OPERATION},
      {"glTexSubImage2D(no level)",
       [&] {
         gl.glGenTextures(1, &tex);
         gl.glBindTexture(GL_TEXTURE_2D, tex);
         gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, texel);
       },
       GL_INVALID_OPERATION},
      {"glBindTexture(2D name as cube)", [&] { gl.glBindTexture(GL_TEXTURE_CUBE_MAP_OES, tex); }, GL_INVALID_OPERATION},
      {"glTexEnvf(COMBINE_ALPHA, DOT3_RGB)",
       [&] { gl.glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB); }, GL_INVALID_ENUM},
      {"glTexEnvf(RGB_SCALE 3)", [&] { gl.glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3); }, GL_INVALID_VALUE},
      {"glClear(bad bit)", [&] { gl.glClear(0x10); }, GL_INVALID_VALUE},
      {"glReadPixels(RGB)",
       [&] {
         uint8_t out[4];
         gl.glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, out);
       },
       GL_INVALID_OPERATION},
      {"glGetIntegerv(bad pname)",
       [&] {
         GLint v;
         gl.glGetIntegerv(GL_TEXTURE_ENV_MODE, &v);
       },
       GL_INVALID_ENUM},
      {"glPixelStorei(3)", [&] { gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 3); }, GL_INVALID_VALUE},
      {"glActiveTexture(unit 2)", [&] { gl.glActiveTexture(GL_TEXTURE2); }, GL_INVALID_ENUM},
  };
  for (const Case& c : cases) {
    ASSERT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "before " << c.call;
    c.run();
    EXPECT_EQ(gl.glGetError(), c.error) << c.call;
  }
}

TEST_F(Api, NamesAreTheLowestUnusedAndObjectsOnlyOnceBound) {
  GLuint t[3] = {};
  gl.glGenTextures(3, t);
  EXPECT_EQ(t[0], 1u);
  EXPECT_EQ(t[1], 2u);
  EXPECT_EQ(t[2], 3u);
  EXPECT_EQ(gl.glIsTexture(t[0]), GL_FALSE);
  gl.glBindTexture(GL_TEXTURE_2D, t[0]);
  EXPECT_EQ(gl.glIsTexture(t[0]), GL_TRUE);
  gl.glDeleteTextures(1, &t[1]);
  GLuint again = 0;
  gl.glGenTextures(1, &again);
  EXPECT_EQ(again, 2u);
  GLuint b[2] = {};
  gl.glGenBuffers(2, b);
  EXPECT_EQ(b[0], 1u);
  EXPECT_EQ(b[1], 2u);
  EXPECT_EQ(gl.glIsBuffer(b[0]), GL_FALSE);
  gl.glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  EXPECT_EQ(gl.glIsBuffer(b[0]), GL_TRUE);
}

TEST_F(Api, QueriesConvertAsSection612Says) {
  gl.glColor4f(1, 0.5f, 0, -1);
  GLint i[4] = {};
  gl.glGetIntegerv(GL_CURRENT_COLOR, i);
  EXPECT_EQ(i[0], INT32_MAX);
  EXPECT_EQ(i[2], 0);
  EXPECT_EQ(i[3], -INT32_MAX);
  GLboolean b[4] = {};
  gl.glGetBooleanv(GL_CURRENT_COLOR, b);
  EXPECT_EQ(b[1], GL_TRUE);
  EXPECT_EQ(b[2], GL_FALSE);
  gl.glLineWidth(2.5f);
  GLfixed x = 0;
  gl.glGetFixedv(GL_LINE_WIDTH, &x);
  EXPECT_EQ(x, 0x28000);
  GLint units = 0, max_tex = 0, depth_bits = 0;
  gl.glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  gl.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
  gl.glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
  EXPECT_EQ(units, kTexUnits);
  EXPECT_EQ(max_tex, 1 << (kMaxTextureLevels - 1));
  EXPECT_EQ(depth_bits, 24);
  gl.glEnable(GL_FOG);
  GLboolean fog = GL_FALSE;
  gl.glGetBooleanv(GL_FOG, &fog);
  EXPECT_EQ(fog, GL_TRUE);
  EXPECT_EQ(gl.glIsEnabled(GL_FOG), GL_TRUE);
}

TEST_F(Api, FixedPointFormsPassEnumsAsIntegersAndValuesAs1616) {
  gl.glFogx(GL_FOG_MODE, GL_LINEAR);
  gl.glFogx(GL_FOG_END, 0x30000);
  gl.glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  gl.glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint mode = 0, env = 0, filter = 0;
  GLfloat end = 0;
  gl.glGetIntegerv(GL_FOG_MODE, &mode);
  gl.glGetFloatv(GL_FOG_END, &end);
  gl.glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &env);
  gl.glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &filter);
  EXPECT_EQ(mode, GL_LINEAR);
  EXPECT_EQ(end, 3.0f);
  EXPECT_EQ(env, GL_DECAL);
  EXPECT_EQ(filter, GL_NEAREST);
  gl.glTranslatex(0x10000, 0, 0);
  GLfloat m[16];
  gl.glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 1.0f);
}

// Uploads convert to RGBA8 by GL's rules: packed fields widened by
// round(c * 255 / max), luminance replicated, missing alpha = 1 (REPLACE of
// table 3.16 then shows the texel, or the white fragment where it has none). Drawn with
// glDrawTexOES at the texel's size so each pixel is one texel.
TEST_F(Api, TextureUploadsConvertToRgba) {
  nearest_replace_texture();
  const GLint crop[4] = {0, 0, 2, 1};
  gl.glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
  struct Case {
    GLenum format, type;
    std::vector<uint8_t> bytes;
    std::array<uint8_t, 4> first;
  } cases[] = {
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, {0x1f, 0xf8, 0, 0}, {255, 0, 255, 255}},      // 0xf81f: r 31, g 0, b 31
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, {0x84, 0x21, 0, 0}, {34, 17, 136, 68}},  // 0x2184: 2 1 8 4
      {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, {0x01, 0xf8, 0, 0}, {255, 0, 0, 255}},  // r 31, a 1
      {GL_LUMINANCE, GL_UNSIGNED_BYTE, {77, 0}, {77, 77, 77, 255}},
      {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, {77, 9, 0, 0}, {77, 77, 77, 9}},
      {GL_ALPHA, GL_UNSIGNED_BYTE, {200, 0}, {255, 255, 255, 200}},  // REPLACE keeps the fragment's colour
  };
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const Case& c : cases) {
    gl.glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(c.format), 2, 1, 0, c.format, c.type, c.bytes.data());
    ASSERT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << c.format;
    gl.glClearColor(0, 0, 0, 0);
    gl.glClear(GL_COLOR_BUFFER_BIT);
    gl.glDrawTexiOES(0, 0, 0, 2, 1);
    EXPECT_EQ(pixel(0, 0), c.first) << "format 0x" << std::hex << c.format << " type 0x" << c.type;
  }
}

TEST_F(Api, PalettedTexturesDecodeThroughThePalette) {
  nearest_replace_texture();
  // PALETTE4_RGB8: 16 RGB entries, then 4-bit indices high nibble first.
  std::vector<uint8_t> data(16 * 3 + 1, 0);
  data[3 * 3 + 0] = 10, data[3 * 3 + 1] = 20, data[3 * 3 + 2] = 30;  // entry 3
  data[5 * 3 + 0] = 200;                                             // entry 5
  data[48] = 0x35;                                                   // texels 3, 5
  gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 2, 1, 0, static_cast<GLsizei>(data.size()),
                            data.data());
  ASSERT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const GLint crop[4] = {0, 0, 2, 1};
  gl.glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
  gl.glDrawTexiOES(0, 0, 0, 2, 1);
  EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{10, 20, 30, 255}));
  EXPECT_EQ(pixel(1, 0), (std::array<uint8_t, 4>{200, 0, 0, 255}));
  gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 2, 1, 0, 10, data.data());
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));  // too few bytes
}

TEST_F(Api, BufferObjectsFeedDraws) {
  const float xyzw[12] = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};
  const uint16_t idx[3] = {0, 1, 2};
  GLuint b[2] = {};
  gl.glGenBuffers(2, b);
  gl.glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  gl.glBufferData(GL_ARRAY_BUFFER, sizeof xyzw, xyzw, GL_STATIC_DRAW);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glVertexPointer(4, GL_FLOAT, 0, nullptr);
  gl.glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  EXPECT_EQ(device.counts().triangles_drawn, 1u);
  // Past the end of the element buffer: nothing is drawn, nothing is read.
  gl.glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(4));
  EXPECT_EQ(device.counts().triangles_drawn, 1u);
  GLint size = 0;
  gl.glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  EXPECT_EQ(size, static_cast<GLint>(sizeof xyzw));
}

TEST_F(Api, WithoutACurrentDeviceCallsDoNothing) {
  set_current_context(nullptr);
  gl.glEnable(GL_FOG);
  gl.glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(gl.glGetString(GL_VERSION), nullptr);
  device.make_current(surface);
  EXPECT_EQ(gl.glIsEnabled(GL_FOG), GL_FALSE);
}

TEST_F(Api, StateDumpIsJsonWithTheGroups) {
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT3);
  const auto j = nlohmann::json::parse(device.dump_state());
  for (const char* group : {"transform", "viewport", "lighting", "current", "arrays", "textures", "polygon", "raster"})
    EXPECT_TRUE(j.contains(group)) << group;
  EXPECT_EQ(j["lighting"]["lights"][0]["light"], 3);
  EXPECT_EQ(j["viewport"]["width"], 32);
}

}  // namespace
}  // namespace simdavid::testing
