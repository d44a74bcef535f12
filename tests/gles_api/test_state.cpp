// GL errors leave state unchanged; setters mark only what changed; the T&L
// stage list follows the enables; the vertex cache transforms each shared
// vertex once.
#include <cmath>
#include <vector>

#include "gl_fixture.h"

namespace {

class StateTest : public GlContextTest {
 protected:
  // Validated, nothing dirty: what a setter marks afterwards is its own doing.
  void settle() {
    gles::validate(ctx());
    ASSERT_EQ(ctx().new_state, 0u);
  }
  GLenum error() { return glGetError(); }
};

TEST_F(StateTest, InvalidEnableCapIsInvalidEnumAndMarksNothing) {
  settle();
  glEnable(0x1234);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(ctx().new_state, 0u);
  EXPECT_EQ(glIsEnabled(0x1234), GL_FALSE);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(StateTest, EnumsPassedAsOutOfRangeFloatsAreInvalidEnumNotUndefinedCasts) {
  glFogf(GL_FOG_MODE, -1.0f);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glFogf(GL_FOG_MODE, 1e30f);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glFogf(GL_FOG_MODE, static_cast<float>(GL_EXP) + 0.5f);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, -3.0f);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, -1.0f);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glFogf(GL_FOG_MODE, static_cast<float>(GL_LINEAR));
  EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(StateTest, InvalidDepthFuncKeepsTheOldFunc) {
  glDepthFunc(GL_LEQUAL);
  glDepthFunc(GL_ALWAYS + 1);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(ctx().depth.func, static_cast<GLenum>(GL_LEQUAL));
}

TEST_F(StateTest, StencilOpWithOneBadArgumentChangesNone) {
  glStencilOp(GL_REPLACE, GL_INCR, 0x9999);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(ctx().stencil.sfail, static_cast<GLenum>(GL_KEEP));
  EXPECT_EQ(ctx().stencil.zfail, static_cast<GLenum>(GL_KEEP));
}

TEST_F(StateTest, BlendFactorsValidPerSide) {
  glBlendFunc(GL_SRC_ALPHA, GL_SRC_ALPHA_SATURATE);  // saturate is source-only
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(ctx().color.blend_src_rgb, static_cast<GLenum>(GL_ONE));
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(ctx().color.blend_dst_rgb, static_cast<GLenum>(GL_ONE_MINUS_SRC_ALPHA));
}

TEST_F(StateTest, LightAndMaterialRangesAreInvalidValue) {
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(ctx().lighting.light[0].spot_cutoff, 180.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128.5f);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(ctx().lighting.material.shininess, 0.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);  // ES 1.1: FRONT_AND_BACK only
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(StateTest, FirstErrorIsKeptUntilRead) {
  glViewport(0, 0, -1, 1);
  glMatrixMode(0x4242);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(ctx().viewport.width, 64);
  EXPECT_EQ(ctx().transform.matrix_mode, static_cast<GLenum>(GL_MODELVIEW));
}

TEST_F(StateTest, SetterWithUnchangedValueMarksNothing) {
  settle();
  glDepthFunc(GL_LESS);  // the initial value
  glShadeModel(GL_SMOOTH);
  glDisable(GL_FOG);
  EXPECT_EQ(ctx().new_state, 0u);
  glDepthFunc(GL_LEQUAL);
  EXPECT_EQ(ctx().new_state, static_cast<uint32_t>(gles::kNewDepth));
}

TEST_F(StateTest, ValidateBuildsRasterStateOnlyFromDirtyGroups) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GEQUAL);
  glStencilFunc(GL_EQUAL, 3, 0x0F);
  gles::validate(ctx());
  const ddi::RasterState& r = ctx().derived.raster;
  EXPECT_TRUE(r.depth_test);
  EXPECT_EQ(r.depth_func, hw::emdavid::CompareFunc::GEQUAL);
  EXPECT_EQ(r.stencil_func, hw::emdavid::CompareFunc::EQUAL);
  EXPECT_EQ(r.stencil_ref, 3);
  EXPECT_EQ(r.stencil_mask, 0x0F);
}

TEST_F(StateTest, TexImageRejectsBadSizesFormatsAndMismatch) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  std::vector<uint8_t> px(64 * 64 * 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 48, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());  // not a power of two
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());  // internal != format
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px.data());  // 565 is RGB only
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());  // border
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, 0x1234, GL_UNSIGNED_BYTE, px.data());
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(ctx().texture.object[ctx().texture.unit[0].bound].levels_defined[0], 0u);  // bound is a pool slot
}

TEST_F(StateTest, TexEnvAndParameterValidateEnums) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(ctx().texture.unit[0].env.mode, static_cast<GLenum>(GL_MODULATE));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);  // DOT3 is colour-only
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);  // alpha operands are alpha forms
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(StateTest, StageListFollowsTheEnables) {
  auto has = [&](const char* name) {
    gles::validate(ctx());
    for (uint32_t i = 0; i < ctx().stage_count; ++i)
      if (std::string(ctx().stage_names[i]) == name) return true;
    return false;
  };
  EXPECT_TRUE(has("color"));
  EXPECT_FALSE(has("lighting"));
  EXPECT_FALSE(has("fog"));
  glEnable(GL_LIGHTING);
  glEnable(GL_FOG);
  EXPECT_TRUE(has("lighting"));
  EXPECT_TRUE(has("fog"));
  EXPECT_FALSE(has("color"));
  // A texture unit's stage runs only when the unit has a complete texture.
  glEnable(GL_TEXTURE_2D);
  EXPECT_FALSE(has("texcoord0"));
}

TEST_F(StateTest, DrawElementsTransformsEachSharedVertexOnce) {
  // A 40 x 40 grid of quads: 1681 vertices, 3200 triangles, 9600 references.
  const uint32_t n = 40;
  std::vector<float> pos;
  for (uint32_t y = 0; y <= n; ++y)
    for (uint32_t x = 0; x <= n; ++x) pos.insert(pos.end(), {x / 40.0f - 0.5f, y / 40.0f - 0.5f, 0});
  std::vector<GLushort> idx;
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x) {
      const auto a = static_cast<GLushort>(y * (n + 1) + x);
      const auto c = static_cast<GLushort>(a + n + 1);
      idx.insert(idx.end(), {a, static_cast<GLushort>(a + 1), c, c, static_cast<GLushort>(a + 1),
                             static_cast<GLushort>(c + 1)});
    }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_SHORT, idx.data());
  const gles::TnlStats& s = ctx().pipeline->stats;
  EXPECT_EQ(s.vertex_references, idx.size());
  EXPECT_EQ(s.vertices_transformed, (n + 1) * (n + 1));
}

TEST_F(StateTest, VertexCacheCollisionsStillGiveEveryTriangleItsOwnVertices) {
  // Triangle t uses vertices t, t + 4096, t + 8192: all three map to the same
  // cache slot, so every triangle needs two overflow slots and the 64 run
  // out every 32 triangles, finishing chunks early.
  const uint32_t tris = 200, verts = 8192 + tris;
  std::vector<float> pos(3 * verts);
  for (uint32_t v = 0; v < verts; ++v) {
    pos[3 * v] = static_cast<float>(v % 97) / 97.0f - 0.5f;
    pos[3 * v + 1] = static_cast<float>(v / 97) / 97.0f - 0.5f;
    pos[3 * v + 2] = 0;
  }
  std::vector<GLushort> idx;
  for (uint32_t t = 0; t < tris; ++t)
    idx.insert(idx.end(), {static_cast<GLushort>(t), static_cast<GLushort>(t + 4096), static_cast<GLushort>(t + 8192)});
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_SHORT, idx.data());
  ASSERT_EQ(out_count(), 3 * tris);
  // Window x of vertex v on the 64-pixel viewport (ortho identity projection).
  for (uint32_t k = 0; k < 3 * tris; ++k) {
    const uint32_t v = idx[k];
    EXPECT_FLOAT_EQ(out()[k].x, (pos[3 * v] + 1) * 32) << "vertex " << k << " = index " << v;
    EXPECT_FLOAT_EQ(out()[k].y, (pos[3 * v + 1] + 1) * 32) << "vertex " << k << " = index " << v;
  }
}

TEST_F(StateTest, FogFactorPerVertexFromEyeDistance) {
  glMatrixMode(GL_PROJECTION);
  glOrthof(-4, 4, -4, 4, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  const float tri[9] = {0, 0, -3, 1, 0, -2, 0, 1, -2};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, tri);
  glEnable(GL_FOG);
  struct Case {
    GLenum mode;
    float want0, want1;  // factor at |z| = 3 and |z| = 2
  } cases[] = {
      {GL_LINEAR, (5.0f - 3) / 4, (5.0f - 2) / 4},            // start 1, end 5
      {GL_EXP, std::exp(-0.5f * 3), std::exp(-0.5f * 2)},     // density 0.5
      {GL_EXP2, std::exp(-2.25f), std::exp(-1.0f)},
  };
  glFogf(GL_FOG_START, 1);
  glFogf(GL_FOG_END, 5);
  glFogf(GL_FOG_DENSITY, 0.5f);
  for (const Case& c : cases) {
    glFogf(GL_FOG_MODE, static_cast<GLfloat>(c.mode));
    ctx().pipeline->out_count = 0;
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ASSERT_EQ(out_count(), 3u);
    EXPECT_NEAR(out()[0].fog, c.want0, 1e-6f) << "mode 0x" << std::hex << c.mode;
    EXPECT_NEAR(out()[1].fog, c.want1, 1e-6f) << "mode 0x" << std::hex << c.mode;
  }
  glFogf(GL_FOG_MODE, static_cast<GLfloat>(GL_LINEAR + 1));
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glFogf(GL_FOG_DENSITY, -1);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(ctx().fog.density, 0.5f);
}

TEST_F(StateTest, FlatShadingOfClippedTriangleUsesTheProvokingColor) {
  glMatrixMode(GL_PROJECTION);
  glFrustumf(-1, 1, -1, 1, 1, 10);
  glShadeModel(GL_FLAT);
  const float pos[9] = {0, 0, -0.5f, -1, -1, -5, 1, -1, -5};  // vertex 0 is in front of the near plane
  const float col[12] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos);
  glColorPointer(4, GL_FLOAT, 0, col);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_GE(out_count(), 3u);
  for (uint32_t i = 0; i < out_count(); ++i) {
    EXPECT_EQ(out()[i].color[0], 0.0f);
    EXPECT_EQ(out()[i].color[2], 1.0f);  // the last vertex's blue
  }
}

}  // namespace
