// OES_framebuffer_object on the real driver: the completeness matrix
// (every status), renderbuffer storage and its queries, attachment queries,
// the errors of every entry point, and render to texture: clears and draws
// land in the texture level, which is then sampled in the window.
#include "fbo.h"
#include "tex_fixture.h"

namespace {

namespace em = hw::emdavid;

class Fbo : public TexTest {
 protected:
  void SetUp() override {
    TexTest::SetUp();
    glGenFramebuffersOES(1, &fb_);
    glBindFramebufferOES(GL_FRAMEBUFFER_OES, fb_);
  }
  GLuint renderbuffer(GLenum format, GLsizei w, GLsizei h) {
    GLuint rb = 0;
    glGenRenderbuffersOES(1, &rb);
    glBindRenderbufferOES(GL_RENDERBUFFER_OES, rb);
    glRenderbufferStorageOES(GL_RENDERBUFFER_OES, format, w, h);
    return rb;
  }
  GLuint texture(GLenum format, GLenum type, GLsizei w, GLsizei h) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), w, h, 0, format, type, nullptr);
    return t;
  }
  GLenum status() { return glCheckFramebufferStatusOES(GL_FRAMEBUFFER_OES); }
  GLuint fb_ = 0;
};

TEST_F(Fbo, CompletenessMatrix) {
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_OES);
  const GLuint color = renderbuffer(GL_RGB565_OES, 16, 16);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_RENDERBUFFER_OES, color);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES);
  const GLuint depth16 = renderbuffer(GL_DEPTH_COMPONENT16_OES, 16, 8);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, depth16);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_OES);
  const GLuint packed = renderbuffer(GL_DEPTH24_STENCIL8_OES, 16, 16);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, packed);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_STENCIL_ATTACHMENT_OES, GL_RENDERBUFFER_OES, packed);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES);
  // Separate depth and stencil images: the device has one Z24S8 word.
  const GLuint stencil = renderbuffer(GL_STENCIL_INDEX8_OES, 16, 16);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_STENCIL_ATTACHMENT_OES, GL_RENDERBUFFER_OES, stencil);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_UNSUPPORTED_OES);
  // A colour image at the depth point, a depth image at the colour point.
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_STENCIL_ATTACHMENT_OES, GL_RENDERBUFFER_OES, 0);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, color);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, 0);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_RENDERBUFFER_OES, packed);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES);
  // A renderbuffer without storage.
  GLuint empty = 0;
  glGenRenderbuffersOES(1, &empty);
  glBindRenderbufferOES(GL_RENDERBUFFER_OES, empty);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_RENDERBUFFER_OES, empty);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES);
  // Textures: luminance is not colour-renderable; RGB888 is, but not here.
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D,
                            texture(GL_LUMINANCE, GL_UNSIGNED_BYTE, 16, 16), 0);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES);
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D,
                            texture(GL_RGB, GL_UNSIGNED_BYTE, 16, 16), 0);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_UNSUPPORTED_OES);
  for (GLenum type : {GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_BYTE}) {
    glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D,
                              texture(GL_RGBA, type, 16, 16), 0);
    EXPECT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES) << std::hex << type;
  }
  GLuint undefined = 0;
  glGenTextures(1, &undefined);
  glBindTexture(GL_TEXTURE_2D, undefined);
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, undefined, 0);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_OES);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
  EXPECT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES);
}

TEST_F(Fbo, AnIncompleteFramebufferRefusesDrawsClearsAndReads) {
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetError(), GL_INVALID_FRAMEBUFFER_OPERATION_OES);
  uint32_t px = 0;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &px);
  EXPECT_EQ(glGetError(), GL_INVALID_FRAMEBUFFER_OPERATION_OES);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_FRAMEBUFFER_OPERATION_OES);
  static const GLfloat tri[] = {-1, -1, 1, -1, 0, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, tri);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(glGetError(), GL_INVALID_FRAMEBUFFER_OPERATION_OES);
}

TEST_F(Fbo, RenderToTextureThenSampleItInTheWindow) {
  const GLuint tex = texture(GL_RGBA, GL_UNSIGNED_BYTE, 16, 16);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, tex, 0);
  ASSERT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES);
  // Green everywhere, then a red right half drawn as an untextured quad.
  glViewport(0, 0, 16, 16);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat half[] = {0, -1, 1, -1, 1, 1, 0, -1, 1, 1, 0, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, half);
  glColor4f(1, 0, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(pixel(2, 2), rgba(0, 255, 0));  // ReadPixels reads the framebuffer object
  EXPECT_EQ(pixel(13, 2), rgba(255, 0, 0));
  const std::vector<uint8_t> t = texels(bound(), 0);
  EXPECT_EQ((std::vector<uint8_t>(t.begin(), t.begin() + 4)), (std::vector<uint8_t>{0, 255, 0, 255}));
  // In the window: the texture over the whole surface.
  glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
  glViewport(0, 0, kSize, kSize);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 1, 1, 1);
  glEnable(GL_TEXTURE_2D);
  draw_textured_quad();
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(pixel(8, 30), rgba(0, 255, 0));
  EXPECT_EQ(pixel(56, 30), rgba(255, 0, 0));
}

TEST_F(Fbo, RenderToACubeFaceThenMipmapIt) {
  GLuint cube = 0;
  glGenTextures(1, &cube);
  glBindTexture(GL_TEXTURE_CUBE_MAP_OES, cube);
  for (GLenum f = 0; f < 6; ++f)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES + f, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, nullptr);
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y_OES, cube, 0);
  ASSERT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES);
  GLint face = 0;
  glGetFramebufferAttachmentParameterivOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES,
                                           GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_OES, &face);
  EXPECT_EQ(face, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y_OES);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
  glGenerateMipmapOES(GL_TEXTURE_CUBE_MAP_OES);  // reads the rendered level 0 of every face
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  const gles::TextureObject& t = bound(GL_TEXTURE_CUBE_MAP_OES);
  EXPECT_EQ(t.levels_defined[3], 0xFu);  // 8x8 .. 1x1
  const std::vector<uint8_t> top = texels(t, 3, 3);  // the 1 x 1 level of -Y
  EXPECT_EQ(top[0] | top[1] << 8, 0xF800);
  EXPECT_EQ(texels(t, 0, 3)[0] | texels(t, 0, 3)[1] << 8, 0xF800);
}

TEST_F(Fbo, ASurfacelessContextDrawsClearsAndReadsItsFramebufferObject) {
  gles::bind_surface(ctx(), &dev_, ddi::RenderTarget{});  // eglMakeCurrent with EGL_NO_SURFACE
  GLint bits = -1;
  glGetIntegerv(GL_RED_BITS, &bits);
  EXPECT_EQ(bits, 0);
  const GLuint color = renderbuffer(GL_RGB565_OES, 4, 4);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_RENDERBUFFER_OES, color);
  glViewport(0, 0, 4, 4);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(pixel(1, 1), rgba(0, 0, 255));
  glGetIntegerv(GL_RED_BITS, &bits);
  EXPECT_EQ(bits, 5);
}

TEST_F(Fbo, DepthRenderbufferTakesPartInTheDepthTest) {
  const GLuint color = renderbuffer(GL_RGBA4_OES, 8, 8);
  const GLuint depth = renderbuffer(GL_DEPTH_COMPONENT24_OES, 8, 8);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_RENDERBUFFER_OES, color);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, depth);
  ASSERT_EQ(status(), GL_FRAMEBUFFER_COMPLETE_OES);
  glViewport(0, 0, 8, 8);
  glClearDepthf(0.25f);  // nearer than the quad at z = 0 (window depth 0.5)
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  static const GLfloat quad[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glColor4f(1, 0, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  EXPECT_EQ(pixel(4, 4), rgba(0, 0, 255));  // depth-tested away
  GLint bits[2] = {};
  glGetIntegerv(GL_RED_BITS, bits);
  glGetIntegerv(GL_DEPTH_BITS, bits + 1);
  EXPECT_EQ(bits[0], 4);
  EXPECT_EQ(bits[1], 24);
}

TEST_F(Fbo, RenderbufferStorageAndItsQueries) {
  renderbuffer(GL_RGB5_A1_OES, 20, 10);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  GLint v = 0;
  auto q = [&](GLenum pname) {
    glGetRenderbufferParameterivOES(GL_RENDERBUFFER_OES, pname, &v);
    return v;
  };
  EXPECT_EQ(q(GL_RENDERBUFFER_WIDTH_OES), 20);
  EXPECT_EQ(q(GL_RENDERBUFFER_HEIGHT_OES), 10);
  EXPECT_EQ(q(GL_RENDERBUFFER_INTERNAL_FORMAT_OES), GL_RGB5_A1_OES);
  EXPECT_EQ(q(GL_RENDERBUFFER_RED_SIZE_OES), 5);
  EXPECT_EQ(q(GL_RENDERBUFFER_ALPHA_SIZE_OES), 1);
  EXPECT_EQ(q(GL_RENDERBUFFER_DEPTH_SIZE_OES), 0);
  glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_DEPTH24_STENCIL8_OES, 4, 4);
  EXPECT_EQ(q(GL_RENDERBUFFER_DEPTH_SIZE_OES), 24);
  EXPECT_EQ(q(GL_RENDERBUFFER_STENCIL_SIZE_OES), 8);
  EXPECT_EQ(q(GL_RENDERBUFFER_RED_SIZE_OES), 0);
  GLint max = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE_OES, &max);
  EXPECT_EQ(max, static_cast<GLint>(em::kMaxTargetSide));
  glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_RGBA4_OES, max + 1, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_RGBA4_OES, -1, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_RGBA, 4, 4);  // not a sized renderbuffer format
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glRenderbufferStorageOES(0x1234, GL_RGBA4_OES, 4, 4);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(q(GL_RENDERBUFFER_WIDTH_OES), 4);  // unchanged by the failed calls
  glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_RGBA8_OES, 2048, 2048);  // 16 MiB: more than the board has
  EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY);
  glGetRenderbufferParameterivOES(GL_RENDERBUFFER_OES, 0x1234, &v);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glBindRenderbufferOES(GL_RENDERBUFFER_OES, 0);
  glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_RGBA4_OES, 4, 4);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glGetRenderbufferParameterivOES(GL_RENDERBUFFER_OES, GL_RENDERBUFFER_WIDTH_OES, &v);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
}

TEST_F(Fbo, AttachmentQueriesAndErrors) {
  const GLuint tex = texture(GL_RGBA, GL_UNSIGNED_BYTE, 8, 8);
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, tex, 0);
  GLint v = 0;
  auto q = [&](GLenum attachment, GLenum pname) {
    v = -1;
    glGetFramebufferAttachmentParameterivOES(GL_FRAMEBUFFER_OES, attachment, pname, &v);
    return v;
  };
  EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES), GL_TEXTURE);
  EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_OES), static_cast<GLint>(tex));
  EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_OES), 0);
  EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_OES), 0);
  EXPECT_EQ(q(GL_DEPTH_ATTACHMENT_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES), GL_NONE_OES);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  q(GL_DEPTH_ATTACHMENT_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_OES);  // nothing attached
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  q(0x1234, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  GLint binding = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING_OES, &binding);
  EXPECT_EQ(binding, static_cast<GLint>(fb_));

  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, tex, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);  // level 0 only
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES, tex, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);  // a 2D texture
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, 4242, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);  // no such texture
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, 0x1234, GL_TEXTURE_2D, tex, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, 4242);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, 0x1234, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_OES), static_cast<GLint>(tex));

  // Deleting the texture detaches it; deleting the bound framebuffer binds 0.
  glDeleteTextures(1, &tex);
  EXPECT_EQ(q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES), GL_NONE_OES);
  glDeleteFramebuffersOES(1, &fb_);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING_OES, &binding);
  EXPECT_EQ(binding, 0);
  EXPECT_FALSE(glIsFramebufferOES(fb_));
  glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, 0, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);  // framebuffer 0 has no attachments to set
  q(GL_COLOR_ATTACHMENT0_OES, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glBindFramebufferOES(0x1234, 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(glCheckFramebufferStatusOES(0x1234), 0u);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  glGenFramebuffersOES(-1, nullptr);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glDeleteRenderbuffersOES(-1, nullptr);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glBindFramebufferOES(GL_FRAMEBUFFER_OES, 12345);  // any name
  EXPECT_TRUE(glIsFramebufferOES(12345));
  GLuint names[2] = {};
  glGenFramebuffersOES(1, names);
  glGenRenderbuffersOES(1, names + 1);
  EXPECT_FALSE(glIsFramebufferOES(names[0]));  // generated, not yet bound: no object
  EXPECT_FALSE(glIsRenderbufferOES(names[1]));
  glBindRenderbufferOES(GL_RENDERBUFFER_OES, names[1]);
  EXPECT_TRUE(glIsRenderbufferOES(names[1]));
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

}  // namespace
