// OES_texture_cube_map on the real driver: the face a direction selects,
// seen through rendering; NORMAL_MAP and REFLECTION_MAP texgen; cube
// completeness (six square faces of one size) and the binding/enable
// errors; glTexGen*OES in every form.
#include "tex_fixture.h"

namespace {

constexpr uint32_t kFaceColor[6] = {rgba(255, 0, 0), rgba(0, 255, 0),   rgba(0, 0, 255),
                                    rgba(255, 255, 0), rgba(0, 255, 255), rgba(255, 0, 255)};

class Cube : public TexTest {
 protected:
  void SetUp() override {
    TexTest::SetUp();
    glGenTextures(1, &cube_);
    glBindTexture(GL_TEXTURE_CUBE_MAP_OES, cube_);
    for (GLenum f = 0; f < 6; ++f) {
      uint32_t face[4 * 4];
      for (uint32_t& t : face) t = kFaceColor[f];
      glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES + f, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP_OES, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP_OES);
  }
  // A quad over the viewport whose every vertex has texture coordinate dir.
  uint32_t draw_direction(float s, float t, float r) {
    static const GLfloat pos[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    GLfloat str[6 * 3];
    for (int v = 0; v < 6; ++v) {
      str[v * 3] = s;
      str[v * 3 + 1] = t;
      str[v * 3 + 2] = r;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glTexCoordPointer(3, GL_FLOAT, 0, str);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    return pixel(32, 32);
  }
  GLuint cube_ = 0;
};

TEST_F(Cube, TheMajorAxisOfTheDirectionPicksTheFace) {
  EXPECT_EQ(draw_direction(1, 0.2f, -0.3f), kFaceColor[0]);
  EXPECT_EQ(draw_direction(-1, 0.2f, 0.3f), kFaceColor[1]);
  EXPECT_EQ(draw_direction(0.1f, 2, 0.3f), kFaceColor[2]);
  EXPECT_EQ(draw_direction(0.1f, -2, 0.3f), kFaceColor[3]);
  EXPECT_EQ(draw_direction(0.1f, 0.2f, 3), kFaceColor[4]);
  EXPECT_EQ(draw_direction(0.1f, 0.2f, -3), kFaceColor[5]);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(Cube, TheCubeMapHidesTheUnitsTwoDTexture) {
  const uint32_t white = rgba(255, 255, 255);
  GLuint flat = 0;
  glGenTextures(1, &flat);
  glBindTexture(GL_TEXTURE_2D, flat);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, &white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  EXPECT_EQ(draw_direction(0, 0, 1), kFaceColor[4]);
  glDisable(GL_TEXTURE_CUBE_MAP_OES);
  EXPECT_EQ(draw_direction(0, 0, 1), white);
}

TEST_F(Cube, NormalMapTexgenUsesTheEyeSpaceNormal) {
  glEnable(GL_TEXTURE_GEN_STR_OES);
  glTexGeniOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, GL_NORMAL_MAP_OES);
  glNormal3f(0, -1, 0);
  EXPECT_EQ(draw_direction(1, 0, 0), kFaceColor[3]);  // the array's coordinates are ignored
  glMatrixMode(GL_MODELVIEW);
  glRotatef(90, 0, 0, 1);  // the normal turns with the modelview: -Y -> +X
  EXPECT_EQ(draw_direction(0, 0, 1), kFaceColor[0]);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(Cube, ReflectionMapTexgenReflectsTheViewDirection) {
  glEnable(GL_TEXTURE_GEN_STR_OES);
  glTexGenfOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, static_cast<GLfloat>(GL_REFLECTION_MAP_OES));
  // A quad at z = -2 in eye space facing the eye: the view direction
  // (0, 0, -1) reflects about (0, 0, 1) into (0, 0, 1), the +Z face.
  glMatrixMode(GL_PROJECTION);
  glFrustumf(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -2);
  glNormal3f(0, 0, 1);
  EXPECT_EQ(draw_direction(0, 0, 0), kFaceColor[4]);
  // Tilted 45 degrees about y, the centre reflects sideways onto an X face.
  glRotatef(-45, 0, 1, 0);
  const uint32_t side = draw_direction(0, 0, 0);
  EXPECT_TRUE(side == kFaceColor[0] || side == kFaceColor[1]) << std::hex << side;
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(Cube, AMissingOrMismatchedFaceMakesTheCubeIncomplete) {
  gles::validate(ctx());
  EXPECT_TRUE(ctx().derived.tex_active[0]);
  EXPECT_TRUE(ctx().derived.raster.tex[0].cube);
  // Another size on one face restarts the chain: the other faces are gone.
  const uint32_t big[8 * 8] = {};
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z_OES, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);
  gles::validate(ctx());
  EXPECT_FALSE(ctx().derived.tex_active[0]);
  GLint v = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP_OES, &v);
  EXPECT_EQ(v, static_cast<GLint>(cube_));
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE_OES, &v);
  EXPECT_EQ(v, static_cast<GLint>(gles::kMaxTexSize));
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_CUBE_MAP_OES));
  glBindTexture(GL_TEXTURE_2D, cube_);  // a cube map cannot become 2D
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_OES, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);  // not a face
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
}

TEST_F(Cube, TexGenFormsAndErrors) {
  GLint i = 0;
  glGetTexGenivOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, &i);
  EXPECT_EQ(i, GL_REFLECTION_MAP_OES);  // the initial mode
  const GLfixed x = GL_NORMAL_MAP_OES;  // enums are not scaled in the fixed form
  glTexGenxvOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, &x);
  GLfloat f = 0;
  glGetTexGenfvOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, &f);
  EXPECT_EQ(f, static_cast<GLfloat>(GL_NORMAL_MAP_OES));
  GLfixed gx = 0;
  glGetTexGenxvOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, &gx);
  EXPECT_EQ(gx, GL_NORMAL_MAP_OES);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glTexGeniOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, 0x2400 /* GL_EYE_LINEAR, not ES */);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexGeniOES(0x2000 /* GL_S */, GL_TEXTURE_GEN_MODE_OES, GL_NORMAL_MAP_OES);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glTexGeniOES(GL_TEXTURE_GEN_STR_OES, 0x1234, GL_NORMAL_MAP_OES);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glGetTexGenivOES(GL_TEXTURE_GEN_STR_OES, 0x1234, &i);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glGetTexGenivOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE_OES, &i);
  EXPECT_EQ(i, GL_NORMAL_MAP_OES);  // unchanged by the failed calls
}

}  // namespace
