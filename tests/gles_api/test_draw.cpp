// Primitive assembly of every mode, index types, the decoding of every legal
// vertex-array type, array errors, buffer objects, user clip planes, polygon
// offset and OES_matrix_palette (against a float reference computed here:
// Mesa has no matrix palette).
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "array_types.h"
#include "gl_fixture.h"
#include "gles_api/mat4.h"
#include "mesa_pixels.h"

namespace {

class DrawTest : public GlContextTest {
 protected:
  void SetUp() override {
    GlContextTest::SetUp();
    mesa_pixels::use_case_window();  // window coordinates are the vertices' own
  }
  void reset_out() { ctx().pipeline->out_count = 0; }
  const gles::TnlStats& stats() { return ctx().pipeline->stats; }
  GLenum error() { return glGetError(); }
};

constexpr GLenum kQuads = 0x0007;       // GL_QUADS of desktop GL: not an ES mode
constexpr GLenum kStreamDraw = 0x88E0;  // GL_STREAM_DRAW: ES 2, not ES 1.1

const float kSix[12] = {2, 2, 10, 2, 10, 10, 2, 10, 20, 20, 28, 20};

TEST_F(DrawTest, EveryModeAssemblesTheGlNumberOfPrimitives) {
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  EXPECT_EQ(out_count(), 6u);
  reset_out();
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
  EXPECT_EQ(out_count(), 12u);
  reset_out();
  glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
  EXPECT_EQ(out_count(), 12u);
  glDrawArrays(GL_POINTS, 0, 6);
  EXPECT_EQ(stats().points, 6u);
  glDrawArrays(GL_LINES, 0, 6);
  EXPECT_EQ(stats().lines, 3u);
  glDrawArrays(GL_LINE_STRIP, 0, 6);
  EXPECT_EQ(stats().lines, 3u + 5u);
  glDrawArrays(GL_LINE_LOOP, 0, 6);
  EXPECT_EQ(stats().lines, 3u + 5u + 6u);
  glDrawArrays(GL_LINES, 0, 1);  // too few: nothing, no error
  EXPECT_EQ(stats().lines, 14u);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(DrawTest, InvalidModeTypeAndCountAreErrors) {
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  glDrawArrays(GL_TRIANGLE_FAN + 1, 0, 3);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glDrawArrays(GL_TRIANGLES, 0, -1);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glDrawArrays(GL_TRIANGLES, -1, 3);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  const GLubyte idx[3] = {0, 1, 2};
  glDrawElements(GL_TRIANGLES, 3, GL_BYTE, idx);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glDrawElements(kQuads, 3, GL_UNSIGNED_BYTE, idx);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(out_count(), 0u);
}

TEST_F(DrawTest, ElementIndicesOfEachTypeDrawTheSameTriangles) {
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  const GLubyte b[6] = {5, 4, 3, 0, 1, 2};
  const GLushort s[6] = {5, 4, 3, 0, 1, 2};
  const GLuint u[6] = {5, 4, 3, 0, 1, 2};
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, b);
  std::vector<ddi::Vertex> want(out(), out() + out_count());
  ASSERT_EQ(want.size(), 6u);
  EXPECT_EQ(want[0].x, 28.0f);
  for (GLenum type : {GL_UNSIGNED_SHORT, GL_UNSIGNED_INT}) {
    reset_out();
    glDrawElements(GL_TRIANGLES, 6, type, type == GL_UNSIGNED_SHORT ? static_cast<const void*>(s) : u);
    ASSERT_EQ(out_count(), 6u);
    EXPECT_EQ(std::memcmp(out(), want.data(), 6 * sizeof(ddi::Vertex)), 0);
  }
}

TEST_F(DrawTest, FlatShadingTakesTheLastVertexOfEachStripTriangle) {
  const GLubyte rgba[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba);
  glShadeModel(GL_FLAT);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ASSERT_EQ(out_count(), 6u);
  // The device colours a flat triangle with its last vertex; strips keep
  // vertex i + 2 last.
  EXPECT_EQ(out()[2].color[2], 1.0f);  // triangle 0: vertex 2 (blue)
  EXPECT_EQ(out()[5].color[0], 1.0f);  // triangle 1: vertex 3 (white)
  EXPECT_EQ(out()[5].color[1], 1.0f);
}

// Every legal vertex type and size decodes to the same window position.
TEST_F(DrawTest, VertexArraysOfEveryTypeAndSizeDecodeToTheSamePositions) {
  const array_types::Copies v({2, 3, 0, 1, 9, 3, 0, 1, 2, 11, 0, 1});
  for (int t = 0; t < 4; ++t)
    for (GLint size = 2; size <= 4; ++size) {
      reset_out();
      // stride: one 4-component element
      glVertexPointer(size, array_types::kTypes[t], 4 * array_types::kBytes[t], v.data(t));
      glDrawArrays(GL_TRIANGLES, 0, 3);
      ASSERT_EQ(out_count(), 3u) << array_types::kTypes[t] << " size " << size;
      EXPECT_EQ(out()[0].x, 2.0f);
      EXPECT_EQ(out()[0].y, 3.0f);
      EXPECT_EQ(out()[1].x, 9.0f);
      EXPECT_EQ(out()[2].y, 11.0f);
    }
}

TEST_F(DrawTest, ColourArraysOfEveryTypeDecodeNormalised) {
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  glEnableClientState(GL_COLOR_ARRAY);
  const GLubyte ub[12] = {255, 0, 51, 255, 255, 0, 51, 255, 255, 0, 51, 255};
  const GLfixed fx[12] = {65536, 0, 13107, 65536, 65536, 0, 13107, 65536, 65536, 0, 13107, 65536};
  const float fl[12] = {1, 0, 0.2f, 1, 1, 0, 0.2f, 1, 1, 0, 0.2f, 1};
  const void* data[3] = {ub, fx, fl};
  const GLenum types[3] = {GL_UNSIGNED_BYTE, GL_FIXED, GL_FLOAT};
  for (int t = 0; t < 3; ++t) {
    reset_out();
    glColorPointer(4, types[t], 0, data[t]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ASSERT_EQ(out_count(), 3u);
    EXPECT_EQ(out()[1].color[0], 1.0f);
    EXPECT_NEAR(out()[1].color[2], 0.2f, 1e-4f) << types[t];
  }
}

TEST_F(DrawTest, NormalArraysOfEveryTypeLightTheSame) {
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);  // directional from +z: diffuse = n.z
  glEnableClientState(GL_NORMAL_ARRAY);
  const GLbyte b[9] = {0, 0, 127, 0, 0, 127, 0, 0, 127};
  const GLshort s[9] = {0, 0, 32767, 0, 0, 32767, 0, 0, 32767};
  const GLfixed x[9] = {0, 0, 65536, 0, 0, 65536, 0, 0, 65536};
  const float f[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  const void* data[4] = {b, s, x, f};
  const GLenum types[4] = {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT};
  float want = -1;
  for (int t = 0; t < 4; ++t) {
    reset_out();
    glNormalPointer(types[t], 0, data[t]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ASSERT_EQ(out_count(), 3u);
    if (want < 0) want = out()[0].color[0];
    EXPECT_NEAR(out()[0].color[0], want, 1e-4f) << types[t];
  }
  EXPECT_GT(want, 0.5f);
}

TEST_F(DrawTest, InvalidArrayArgumentsAreErrorsWithTheArrayUnchanged) {
  glVertexPointer(3, GL_SHORT, 6, kSix);
  glVertexPointer(1, GL_FLOAT, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glVertexPointer(5, GL_FLOAT, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glVertexPointer(2, GL_FLOAT, -4, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glColorPointer(3, GL_FLOAT, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glColorPointer(4, GL_BYTE, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glNormalPointer(GL_UNSIGNED_BYTE, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexCoordPointer(1, GL_FLOAT, 0, kSix);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  GLint v = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
  EXPECT_EQ(v, 3);
  glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
  EXPECT_EQ(v, GL_SHORT);
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
  EXPECT_EQ(v, 6);
}

// ---- buffer objects

TEST_F(DrawTest, DrawingFromBuffersGivesWhatClientArraysGive) {
  const GLushort idx[6] = {0, 1, 2, 3, 4, 5};
  glVertexPointer(2, GL_FLOAT, 0, kSix);
  glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_SHORT, idx);
  std::vector<ddi::Vertex> want(out(), out() + out_count());
  reset_out();
  GLuint buf[2] = {};
  glGenBuffers(2, buf);
  EXPECT_FALSE(glIsBuffer(buf[0]));  // a name, not yet an object (as Mesa)
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  EXPECT_TRUE(glIsBuffer(buf[0]));
  std::vector<float> padded(4, -1.0f);  // the vertices start 16 bytes in
  padded.insert(padded.end(), kSix, kSix + 12);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(padded.size() * 4), padded.data(), GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(16));
  glBindBuffer(GL_ARRAY_BUFFER, 0);  // the array keeps the buffer it was given
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, nullptr, GL_DYNAMIC_DRAW);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof idx, idx);
  glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_SHORT, nullptr);
  ASSERT_EQ(out_count(), want.size());
  EXPECT_EQ(std::memcmp(out(), want.data(), want.size() * sizeof(ddi::Vertex)), 0);
  GLint v = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
  EXPECT_EQ(v, static_cast<GLint>(buf[0]));
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
  EXPECT_EQ(v, static_cast<GLint>(buf[1]));
  glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
  EXPECT_EQ(v, static_cast<GLint>(sizeof idx));
  glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
  EXPECT_EQ(v, GL_DYNAMIC_DRAW);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(DrawTest, DeletingABoundBufferUnbindsItEverywhere) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, sizeof kSix, kSix, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glDeleteBuffers(1, &b);
  GLint v = -1;
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
  EXPECT_EQ(v, 0);
  EXPECT_FALSE(glIsBuffer(b));
  glDrawArrays(GL_TRIANGLES, 0, 3);  // the array has no data left: nothing drawn, no crash
  EXPECT_EQ(out_count(), 0u);
}

TEST_F(DrawTest, BufferErrorsHaveTheSpecsCodesAndChangeNothing) {
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW);  // nothing bound
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_TEXTURE_2D, b);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, kStreamDraw);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr{1} << 40, nullptr, GL_STATIC_DRAW);  // absurd
  EXPECT_EQ(error(), static_cast<GLenum>(GL_OUT_OF_MEMORY));
  glBufferData(GL_ARRAY_BUFFER, gles::kBufferPoolBytes, nullptr, GL_STATIC_DRAW);  // more than is free
  EXPECT_EQ(error(), static_cast<GLenum>(GL_OUT_OF_MEMORY));
  GLint size = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  EXPECT_EQ(size, 64);
  const GLubyte data[8] = {};
  glBufferSubData(GL_ARRAY_BUFFER, 60, 8, data);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glBufferSubData(GL_ARRAY_BUFFER, -1, 4, data);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_OES, &size);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGenBuffers(-1, &b);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glDeleteBuffers(-1, &b);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
}

TEST_F(DrawTest, DrawsThatWouldReadPastABufferAreNotDrawn) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, sizeof kSix, kSix, GL_STATIC_DRAW);  // 6 vertices
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glDrawArrays(GL_TRIANGLES, 3, 6);
  EXPECT_EQ(out_count(), 0u);
  const GLubyte idx[3] = {0, 1, 200};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
  EXPECT_EQ(out_count(), 0u);
  glDrawArrays(GL_TRIANGLES, 3, 3);
  EXPECT_EQ(out_count(), 3u);
}

// ---- user clip planes

TEST_F(DrawTest, ClipPlaneIsStoredInEyeSpaceThroughTheModelviewAtSpecification) {
  glTranslatef(4, 0, 0);
  const GLfloat eq[4] = {-1, 0, 0, 10};  // x <= 10 in object space
  glClipPlanef(GL_CLIP_PLANE2, eq);
  GLfloat got[4] = {};
  glGetClipPlanef(GL_CLIP_PLANE2, got);
  // Object x = eye x - 4: -(x_eye - 4) + 10 >= 0, i.e. (-1, 0, 0, 14).
  EXPECT_FLOAT_EQ(got[0], -1.0f);
  EXPECT_FLOAT_EQ(got[3], 14.0f);
  GLfixed gx[4] = {};
  glGetClipPlanex(GL_CLIP_PLANE2, gx);
  EXPECT_EQ(gx[3], 14 << 16);
  glClipPlanef(GL_CLIP_PLANE0 + 8, eq);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  GLint n = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &n);
  EXPECT_EQ(n, 8);
}

TEST_F(DrawTest, ClipPlanesCutTrianglesLinesAndPoints) {
  glTranslatef(4, 0, 0);
  const GLfloat eq[4] = {-1, 0, 0, 10};  // object x <= 10, window x <= 14
  glClipPlanef(GL_CLIP_PLANE3, eq);
  glEnable(GL_CLIP_PLANE3);
  const float tri[6] = {0, 0, 20, 0, 0, 20};
  glVertexPointer(2, GL_FLOAT, 0, tri);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_GE(out_count(), 3u);
  float xmax = 0;
  for (uint32_t i = 0; i < out_count(); ++i) xmax = std::fmax(xmax, out()[i].x);
  EXPECT_NEAR(xmax, 14.0f, 1e-4f);
  reset_out();
  const float line[4] = {0.5f, 8.5f, 20.5f, 8.5f};
  glVertexPointer(2, GL_FLOAT, 0, line);
  glDrawArrays(GL_LINES, 0, 2);
  xmax = 0;
  for (uint32_t i = 0; i < out_count(); ++i) xmax = std::fmax(xmax, out()[i].x);
  EXPECT_LE(xmax, 15.0f);  // the cut end at x = 14, drawn to its pixel's edge
  EXPECT_GE(xmax, 14.0f);
  const float points[4] = {9.5f, 4.5f, 10.5f, 4.5f};  // window 13.5 and 14.5
  glVertexPointer(2, GL_FLOAT, 0, points);
  glDrawArrays(GL_POINTS, 0, 2);
  EXPECT_EQ(stats().points, 1u);
  glDisable(GL_CLIP_PLANE3);
  glDrawArrays(GL_POINTS, 0, 2);
  EXPECT_EQ(stats().points, 3u);
}

// ---- polygon offset

TEST_F(DrawTest, PolygonOffsetAddsFactorTimesSlopePlusUnits) {
  const float tri[9] = {0, 0, 0, 16, 0, -0.5f, 0, 16, 0};  // z_window rises 1/64 per pixel in x
  glVertexPointer(3, GL_FLOAT, 0, tri);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(out_count(), 3u);
  const float z0 = out()[0].z, z1 = out()[1].z;
  reset_out();
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2, 4);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(out_count(), 3u);
  const float dz = std::fabs(z1 - z0) / 16;
  const float units = 4 * 2.0f / 16777215.0f;
  EXPECT_NEAR(out()[0].z - z0, 2 * dz + units, 1e-6f);
  EXPECT_NEAR(out()[1].z - z1, 2 * dz + units, 1e-6f);
  reset_out();
  glDrawArrays(GL_LINES, 0, 2);  // offset applies to filled polygons only
  ASSERT_GT(out_count(), 0u);
  EXPECT_NEAR(out()[0].z, z0 + (z1 - z0) * (out()[0].x / 16), 1e-5f);
}

// ---- OES_matrix_palette

TEST_F(DrawTest, MatrixPaletteBlendsVerticesAndNormalsAsTheFloatReference) {
  using gles::Mat4;
  const Mat4 m0 = gles::translate_matrix(3, 1, 0) * gles::rotate_matrix(30, 0, 0, 1);
  const Mat4 m1 = gles::translate_matrix(-2, 4, 0) * gles::scale_matrix(2, 0.5f, 1);
  glMatrixMode(GL_MATRIX_PALETTE_OES);
  glCurrentPaletteMatrixOES(0);
  glLoadMatrixf(m0.m);
  glCurrentPaletteMatrixOES(1);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(m1.m);
  glLoadPaletteFromModelViewMatrixOES();
  glLoadIdentity();
  glEnable(GL_MATRIX_PALETTE_OES);
  const float pos[6] = {4, 5, 10, 6, 7, 12};
  const GLubyte index[6] = {0, 1, 1, 0, 1, 1};
  const float weight[6] = {0.25f, 0.75f, 1, 0, 0.5f, 0.5f};
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glEnableClientState(GL_MATRIX_INDEX_ARRAY_OES);
  glEnableClientState(GL_WEIGHT_ARRAY_OES);
  glMatrixIndexPointerOES(2, GL_UNSIGNED_BYTE, 0, index);
  glWeightPointerOES(2, GL_FLOAT, 0, weight);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(out_count(), 3u);
  const Mat4* pal[2] = {&m0, &m1};
  for (int v = 0; v < 3; ++v) {
    const float obj[4] = {pos[2 * v], pos[2 * v + 1], 0, 1};
    float want[2] = {0, 0};
    for (int u = 0; u < 2; ++u) {
      float e[4];
      gles::transform4(*pal[index[2 * v + u]], obj, e);
      want[0] += weight[2 * v + u] * e[0];
      want[1] += weight[2 * v + u] * e[1];
    }
    EXPECT_NEAR(out()[v].x, want[0], 1e-4f) << v;  // the projection maps eye x, y to window x, y
    EXPECT_NEAR(out()[v].y, want[1], 1e-4f) << v;
  }
  GLint n = 0;
  glGetIntegerv(GL_MAX_PALETTE_MATRICES_OES, &n);
  EXPECT_GE(n, 9);
  glGetIntegerv(GL_MAX_VERTEX_UNITS_OES, &n);
  EXPECT_GE(n, 3);
  glGetIntegerv(GL_CURRENT_PALETTE_MATRIX_OES, &n);
  EXPECT_EQ(n, 1);
}

TEST_F(DrawTest, MatrixPaletteLightsWithTheBlendedInverseTransposeNormals) {
  // Palette 0 rotates the normal (0, 0, 1) to (0, 1, 0) about x; palette 1 leaves it.
  // A light along +z then sees n.z = w1 (normalised: w1 / |n|).
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MATRIX_PALETTE_OES);
  glCurrentPaletteMatrixOES(0);
  glRotatef(-90, 1, 0, 0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_MATRIX_PALETTE_OES);
  const float pos[6] = {0, 0, 0, 0, 0, 0};
  const GLubyte index[6] = {0, 1, 0, 1, 0, 1};
  const GLfixed weight[6] = {0, 65536, 32768, 32768, 65536, 0};
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glEnableClientState(GL_MATRIX_INDEX_ARRAY_OES);
  glEnableClientState(GL_WEIGHT_ARRAY_OES);
  glMatrixIndexPointerOES(2, GL_UNSIGNED_BYTE, 0, index);
  glWeightPointerOES(2, GL_FIXED, 0, weight);
  gles::validate(ctx());
  gles::Batch& b = ctx().pipeline->batch;
  b.count = 3;
  for (uint32_t i = 0; i < 3; ++i) b.index[i] = b.slot[i] = i;
  ctx().pipeline->prim_vertices = 3;
  gles::run_stages(ctx());
  const gles::Record* r = ctx().pipeline->record;
  const float diffuse = r[0].win.color[0] - r[2].win.color[0];  // n.z = 1 against n.z = 0
  EXPECT_GT(diffuse, 0.5f);
  // The blended normal (0, .5, .5), normalised: n.z = sqrt(1/2).
  EXPECT_NEAR(r[1].win.color[0] - r[2].win.color[0], diffuse * std::sqrt(0.5f), 1e-4f);
}

TEST_F(DrawTest, PaletteErrorsHaveTheSpecsCodes) {
  glCurrentPaletteMatrixOES(9);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  const GLubyte idx[4] = {};
  glMatrixIndexPointerOES(4, GL_UNSIGNED_BYTE, 0, idx);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glMatrixIndexPointerOES(2, GL_UNSIGNED_SHORT, 0, idx);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glWeightPointerOES(2, GL_SHORT, 0, idx);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
  glWeightPointerOES(2, GL_FLOAT, -1, idx);
  EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
  glMatrixMode(GL_MATRIX_PALETTE_OES);
  glPushMatrix();
  EXPECT_EQ(error(), static_cast<GLenum>(GL_STACK_OVERFLOW));
}

}  // namespace

namespace {

TEST_F(DrawTest, BackFacesDrawnUnderCullingKeepTheirColourWithoutTwoSidedLighting) {
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CW);
  glCullFace(GL_FRONT);  // the counter-clockwise triangle is a back face and stays
  glColor4f(0, 1, 0, 1);
  const float ccw[6] = {4, 4, 28, 4, 16, 28};
  glVertexPointer(2, GL_FLOAT, 0, ccw);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(out_count(), 3u);
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out()[i].color[0], 0.0f);
    EXPECT_EQ(out()[i].color[1], 1.0f);
  }
  const float cw[6] = {4, 4, 16, 28, 28, 4};
  glVertexPointer(2, GL_FLOAT, 0, cw);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(out_count(), 3u);  // culled
}

}  // namespace
