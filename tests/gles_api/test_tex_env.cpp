// The texture environment: every parameter in every form (enums unscaled
// and numbers in 16.16 for the x forms), the getters' conversions, the
// exact errors with state unchanged, OES_point_sprite's COORD_REPLACE, and
// OES_texture_env_crossbar through rendering (unit 1 combining unit 0's
// texture).
#include "tex_fixture.h"

namespace {

using TexEnv = TexTest;

GLint env_i(GLenum pname) {
  GLint v = -1;
  glGetTexEnviv(GL_TEXTURE_ENV, pname, &v);
  return v;
}

TEST_F(TexEnv, EveryParameterInEveryForm) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvx(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);  // enums unscaled
  glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLfloat>(GL_INTERPOLATE));
  const GLint src = GL_TEXTURE1;
  glTexEnviv(GL_TEXTURE_ENV, GL_SRC0_RGB, &src);
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvx(GL_TEXTURE_ENV, GL_RGB_SCALE, 4 << 16);  // numbers in 16.16
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
  const GLfixed color[4] = {1 << 14, 1 << 16, 2 << 16, -1};  // clamped to [0, 1] on entry
  glTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(env_i(GL_TEXTURE_ENV_MODE), GL_COMBINE);
  EXPECT_EQ(env_i(GL_COMBINE_RGB), GL_DOT3_RGBA);
  EXPECT_EQ(env_i(GL_COMBINE_ALPHA), GL_INTERPOLATE);
  EXPECT_EQ(env_i(GL_SRC0_RGB), GL_TEXTURE1);
  EXPECT_EQ(env_i(GL_SRC1_ALPHA), GL_PRIMARY_COLOR);
  EXPECT_EQ(env_i(GL_SRC2_RGB), GL_CONSTANT);  // initial
  EXPECT_EQ(env_i(GL_OPERAND2_RGB), GL_ONE_MINUS_SRC_COLOR);
  EXPECT_EQ(env_i(GL_OPERAND0_ALPHA), GL_ONE_MINUS_SRC_ALPHA);
  EXPECT_EQ(env_i(GL_RGB_SCALE), 4);
  EXPECT_EQ(env_i(GL_ALPHA_SCALE), 2);
  GLfloat c[4] = {};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  EXPECT_EQ((std::vector<GLfloat>(c, c + 4)), (std::vector<GLfloat>{0.25f, 1, 1, 0}));
  GLint ci[4] = {};
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ci);  // Mesa's FLOAT_TO_INT
  EXPECT_EQ((std::vector<GLint>(ci, ci + 4)), (std::vector<GLint>{536870911, 2147483647, 2147483647, 0}));
  GLfixed cx[4] = {};
  glGetTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, cx);
  EXPECT_EQ(cx[0], 1 << 14);
  GLfixed sx = 0;
  glGetTexEnvxv(GL_TEXTURE_ENV, GL_RGB_SCALE, &sx);
  EXPECT_EQ(sx, 4 << 16);
  glGetTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &sx);
  EXPECT_EQ(sx, GL_COMBINE);
  // The environment is per unit.
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(env_i(GL_TEXTURE_ENV_MODE), GL_MODULATE);
}

TEST_F(TexEnv, ErrorsAreExactAndChangeNothing) {
  struct Case {
    GLenum target, pname;
    GLint value;
    GLenum error;
  } cases[] = {
      {0x1234, GL_TEXTURE_ENV_MODE, GL_ADD, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, 0x1234, 1, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1, GL_INVALID_ENUM},  // the v forms only
      {GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_SRC0_RGB, GL_TEXTURE2, GL_INVALID_ENUM},  // two units
      {GL_TEXTURE_ENV, GL_SRC2_ALPHA, GL_ONE, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ZERO, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_RGB_SCALE, 3, GL_INVALID_VALUE},
      {GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0, GL_INVALID_VALUE},
      {GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, 2, GL_INVALID_VALUE},
      {GL_POINT_SPRITE_OES, GL_TEXTURE_ENV_MODE, GL_ADD, GL_INVALID_ENUM},
  };
  const gles::TexEnv before = ctx().texture.unit[0].env;
  for (const Case& c : cases) {
    glTexEnvi(c.target, c.pname, c.value);
    EXPECT_EQ(glGetError(), c.error) << std::hex << c.pname << " " << c.value;
  }
  const gles::TexEnv& after = ctx().texture.unit[0].env;
  EXPECT_EQ(after.mode, before.mode);
  EXPECT_EQ(after.combine_rgb, before.combine_rgb);
  EXPECT_EQ(after.src_rgb[0], before.src_rgb[0]);
  EXPECT_EQ(after.op_alpha[0], before.op_alpha[0]);
  EXPECT_EQ(after.rgb_scale, before.rgb_scale);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.5f);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 8448.5f);  // not a whole enum
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  GLint v = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COORD_REPLACE_OES, &v);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glGetTexEnviv(0x1234, GL_TEXTURE_ENV_MODE, &v);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
}

TEST_F(TexEnv, CoordReplaceIsPerUnitPointSpriteState) {
  glActiveTexture(GL_TEXTURE1);
  glTexEnvi(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, GL_TRUE);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_TRUE(ctx().point.coord_replace[1]);
  EXPECT_FALSE(ctx().point.coord_replace[0]);
  GLint v = 0;
  glGetTexEnviv(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, &v);
  EXPECT_EQ(v, GL_TRUE);
}

TEST_F(TexEnv, CrossbarCombinesAnotherUnitsTexture) {
  // Unit 0: a red texture, environment REPLACE; unit 1: a green texture,
  // COMBINE ADD of TEXTURE0 and TEXTURE (its own): red + green = yellow.
  const uint32_t red = rgba(255, 0, 0), green = rgba(0, 255, 0);
  GLuint tex[2] = {};
  glGenTextures(2, tex);
  for (int u = 0; u < 2; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(GL_TEXTURE_2D, tex[u]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, u ? &green : &red);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD);
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, GL_TEXTURE);
  glActiveTexture(GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  static const GLfloat pos[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(pixel(32, 32), rgba(255, 255, 0));
}

}  // namespace
