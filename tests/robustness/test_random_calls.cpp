// A seeded stream of random GLES 1.1 calls through the whole stack (the
// checking link decodes every VB the driver sends). Arguments are mostly
// valid, sometimes wrong in exactly one place; each generator knows which
// error the spec names for what it generated (a small model tracks what
// that depends on: matrix mode, stack depths, texture levels), and after
// every call glGetError must report exactly that. Every 32nd failing call
// also proves, with the state probe, that it changed nothing.
//
// Knobs (environment): EMDAVID_RANDOM_CALLS (default 100000),
// EMDAVID_RANDOM_SEED (default 1). A failure prints the seed, the call
// number and the calls leading up to it, so a run can be replayed.
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "entry_points.h"
#include "stack.h"
#include "state_probe.h"

namespace robust {
namespace {

constexpr GLenum kAnyError = 0xFFFFFFFFu;  // the spec leaves the outcome to the state; not checked

uint64_t env_u64(const char* name, uint64_t fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 0);
  return end && *end == 0 ? v : fallback;
}

// The valid values of each enum parameter (GLES 1.1 common profile, plus
// nothing an issue-3 extension may add), and values that are valid enums
// somewhere else but never for these parameters.
constexpr GLenum kCaps[] = {GL_ALPHA_TEST,    GL_BLEND,         GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL, GL_CULL_FACE,
                            GL_DEPTH_TEST,    GL_DITHER,        GL_FOG,            GL_LIGHT0,         GL_LIGHT7,
                            GL_LIGHTING,      GL_LINE_SMOOTH,   GL_MULTISAMPLE,    GL_NORMALIZE,      GL_POINT_SMOOTH,
                            GL_POLYGON_OFFSET_FILL, GL_RESCALE_NORMAL, GL_SAMPLE_ALPHA_TO_COVERAGE,
                            GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                            GL_TEXTURE_2D,    GL_CLIP_PLANE0};
constexpr GLenum kClientArrays[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY};
constexpr GLenum kNotACap[] = {GL_TEXTURE_ENV, GL_FRONT, GL_NICEST, GL_UNSIGNED_BYTE, GL_MODELVIEW, GL_REPEAT, 0x9999};
constexpr GLenum kFuncs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
constexpr GLenum kNotAFunc[] = {GL_KEEP, GL_ONE, GL_TEXTURE_2D, 0x0208 /* past GL_ALWAYS */};
constexpr GLenum kStencilOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT};
constexpr GLenum kBlendSrc[] = {GL_ZERO,      GL_ONE,           GL_DST_COLOR,        GL_ONE_MINUS_DST_COLOR,
                                GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
                                GL_SRC_ALPHA_SATURATE};
constexpr GLenum kBlendDst[] = {GL_ZERO,      GL_ONE,           GL_SRC_COLOR,  GL_ONE_MINUS_SRC_COLOR,
                                GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA};
constexpr GLenum kModes[] = {GL_POINTS,    GL_LINES,          GL_LINE_LOOP,  GL_LINE_STRIP,
                             GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN};
constexpr GLenum kMinFilters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
constexpr GLenum kEnvModes[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE};
constexpr GLenum kCombineRgb[] = {GL_REPLACE,     GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                                  GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
constexpr GLenum kCombineSources[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS};
constexpr GLenum kOperandsRgb[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
constexpr GLenum kHintTargets[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                                   GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT};
constexpr GLenum kHintModes[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};

struct TexFormat {
  GLenum format, type;
  uint32_t bytes;  // per texel
};
constexpr TexFormat kTexFormats[] = {
    {GL_RGBA, GL_UNSIGNED_BYTE, 4},          {GL_RGB, GL_UNSIGNED_BYTE, 3},
    {GL_LUMINANCE, GL_UNSIGNED_BYTE, 1},     {GL_ALPHA, GL_UNSIGNED_BYTE, 1},
    {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2}, {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2},
    {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2}, {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2},
};

constexpr uint32_t kTextureNames = 12;  // names 0..11 are used
constexpr uint32_t kVertices = 48;      // indices stay below this
constexpr uint32_t kMaxTexSide = 32;    // what the stream uploads (the limit is tested in test_bad_input)

// What the expected error of a call depends on beyond its arguments.
struct Model {
  GLenum matrix_mode = GL_MODELVIEW;
  uint32_t active_unit = 0;
  uint32_t depth_modelview = 1, depth_projection = 1, depth_texture[2] = {1, 1};
  GLint max_modelview = 16, max_projection = 2, max_texture = 2;
  uint32_t bound[2] = {0, 0};  // texture name per unit
  // Level sizes each texture name holds (0 = undefined), and its format.
  struct Tex {
    uint32_t w[7] = {}, h[7] = {};
    uint32_t w0 = 0, h0 = 0;  // level-0 size of the chain
    TexFormat fmt{};
  } tex[kTextureNames];

  uint32_t& depth() {
    if (matrix_mode == GL_MODELVIEW) return depth_modelview;
    if (matrix_mode == GL_PROJECTION) return depth_projection;
    return depth_texture[active_unit];
  }
  uint32_t max_depth() const {
    if (matrix_mode == GL_MODELVIEW) return static_cast<uint32_t>(max_modelview);
    if (matrix_mode == GL_PROJECTION) return static_cast<uint32_t>(max_projection);
    return static_cast<uint32_t>(max_texture);
  }
};

class RandomCalls {
 public:
  // stack is only read, to name a driver failure behind an unexpected error.
  RandomCalls(uint64_t seed, const Stack& stack) : rng_(seed), seed_(seed), stack_(stack) {
    for (uint32_t i = 0; i < sizeof data_ / sizeof data_[0]; ++i) data_[i] = uniform(-1.5f, 1.5f);
    for (uint32_t i = 0; i < sizeof bytes_; ++i) bytes_[i] = static_cast<uint8_t>(rng_());
    for (uint32_t i = 0; i < sizeof indices_ / sizeof indices_[0]; ++i)
      indices_[i] = static_cast<uint16_t>(rng_() % kVertices);
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &model_.max_modelview);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &model_.max_projection);
    glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &model_.max_texture);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &read_format_);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &read_type_);
    glGetError();  // the read-format pair may not be answered yet: then only RGBA/UNSIGNED_BYTE reads
    probe_.discover();
    for (const GLenum e : kHeaderEnums) {
      GLfloat v[StateProbe::kMaxValues];
      glGetFloatv(e, v);
      if (glGetError() == GL_NO_ERROR) pnames_.push_back(e);
    }
  }

  // Runs n calls; returns the number of mismatches reported (at most 10).
  uint32_t run(uint64_t n) {
    for (call_ = 0; call_ < n && failures_ < 10; ++call_) {
      const GLenum want = one_call();
      const GLenum got = glGetError();
      if (want != kAnyError && got != want) fail("glGetError 0x%04X, the spec says 0x%04X", got, want);
      if (want != GL_NO_ERROR && want != kAnyError && ++errors_ % 32 == 0 && !probed_.values.empty()) {
        const std::string changed = probe_.diff(probed_, probe_.take());
        if (!changed.empty()) fail("the failing call changed %s", changed.c_str());
      }
      probed_.values.clear();
    }
    return failures_;
  }

  uint64_t errors_raised() const { return errors_; }

 private:
  // ---- randomness ----
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(rng_() % n); }
  bool chance(uint32_t one_in) { return below(one_in) == 0; }
  float uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(rng_() >> 40) / 16777216.0f; }
  template <typename T, size_t N>
  T pick(const T (&a)[N]) {
    return a[below(N)];
  }
  // A float for a parameter the spec does not validate: mostly ordinary,
  // sometimes huge, tiny, zero or non-finite.
  float wild() {
    switch (below(16)) {
      case 0: return 1e30f;
      case 1: return -1e-30f;
      case 2: return std::numeric_limits<float>::quiet_NaN();
      case 3: return std::numeric_limits<float>::infinity();
      case 4: return 0.0f;
      default: return uniform(-4, 4);
    }
  }

  // ---- bookkeeping ----
  void note(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(history_[call_ % history_.size()].data(), history_[0].size(), fmt, ap);
    va_end(ap);
  }
  void fail(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
    char what[256];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    std::string trail;
    const uint64_t first = call_ >= history_.size() - 1 ? call_ - (history_.size() - 1) : 0;
    for (uint64_t c = first; c <= call_; ++c)
      trail += "\n  #" + std::to_string(c) + " " + history_[c % history_.size()].data();
    const ddi::Status driver = stack_.ctx().device_status;
    if (driver != ddi::Status::ok)
      trail += std::string("\n  driver: ") + ddi::to_string(driver) + ": " + stack_.device().last_error().message;
    ADD_FAILURE() << "seed " << seed_ << ", call #" << call_ << ": " << what << trail;
    ++failures_;
  }
  // Before a call expected to fail, every 32nd time: what the state was.
  GLenum expect_error(GLenum e) {
    if (e != GL_NO_ERROR && (errors_ + 1) % 32 == 0) probed_ = probe_.take();
    return e;
  }

  // ---- one call ----
  GLenum one_call() {
    switch (below(24)) {
      case 0: return enable();
      case 1: return matrix();
      case 2: return matrix_stack();
      case 3: return transform();
      case 4: return fragment_funcs();
      case 5: return blend_logic();
      case 6: return masks_and_clear();
      case 7: return viewport_scissor();
      case 8: return lighting();
      case 9: return material();
      case 10: return fog();
      case 11: return current_attribute();
      case 12: return texture_object();
      case 13: return texture_image();
      case 14: return texture_parameter();
      case 15: return texture_env();
      case 16: return arrays();
      case 17:
      case 18:
      case 19: return draw();
      case 20: return query();
      case 21: return pixels();
      case 22: return points_lines();
      default: return units();
    }
  }

  GLenum enable() {
    const bool on = chance(2);
    if (chance(8)) {
      const GLenum cap = pick(kNotACap);
      note("gl%s(0x%04X) [not a cap]", on ? "Enable" : "Disable", cap);
      const GLenum e = expect_error(GL_INVALID_ENUM);
      on ? glEnable(cap) : glDisable(cap);
      return e;
    }
    if (chance(3)) {
      const GLenum a = pick(kClientArrays);
      note("gl%sClientState(0x%04X)", on ? "Enable" : "Disable", a);
      on ? glEnableClientState(a) : glDisableClientState(a);
      return GL_NO_ERROR;
    }
    const GLenum cap = pick(kCaps);
    note("gl%s(0x%04X)", on ? "Enable" : "Disable", cap);
    on ? glEnable(cap) : glDisable(cap);
    return GL_NO_ERROR;
  }

  GLenum matrix() {
    if (chance(10)) {
      note("glMatrixMode(GL_TEXTURE_2D) [invalid]");
      const GLenum e = expect_error(GL_INVALID_ENUM);
      glMatrixMode(GL_TEXTURE_2D);
      return e;
    }
    const GLenum modes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
    model_.matrix_mode = pick(modes);
    note("glMatrixMode(0x%04X)", model_.matrix_mode);
    glMatrixMode(model_.matrix_mode);
    return GL_NO_ERROR;
  }

  GLenum matrix_stack() {
    uint32_t& depth = model_.depth();
    if (chance(2)) {
      note("glPushMatrix() depth %u of %u", depth, model_.max_depth());
      if (depth == model_.max_depth()) {
        const GLenum e = expect_error(GL_STACK_OVERFLOW);
        glPushMatrix();
        return e;
      }
      glPushMatrix();
      ++depth;
      return GL_NO_ERROR;
    }
    note("glPopMatrix() depth %u", depth);
    if (depth == 1) {
      const GLenum e = expect_error(GL_STACK_UNDERFLOW);
      glPopMatrix();
      return e;
    }
    glPopMatrix();
    --depth;
    return GL_NO_ERROR;
  }

  GLenum transform() {
    switch (below(8)) {
      case 0: note("glLoadIdentity()"); glLoadIdentity(); return GL_NO_ERROR;
      case 1: {
        const float x = uniform(-1, 1), y = uniform(-1, 1), z = wild();
        note("glTranslatef(%g, %g, %g)", x, y, z);
        glTranslatef(x, y, z);
        return GL_NO_ERROR;
      }
      case 2: {
        const float a = uniform(-360, 360), x = wild(), y = uniform(-1, 1), z = uniform(-1, 1);
        note("glRotatef(%g, %g, %g, %g)", a, x, y, z);
        glRotatef(a, x, y, z);
        return GL_NO_ERROR;
      }
      case 3: {
        const float s = chance(4) ? wild() : uniform(0.5f, 2);
        note("glScalef(%g, %g, 1)", s, s);
        glScalef(s, s, 1);
        return GL_NO_ERROR;
      }
      case 4: {
        GLfloat m[16];
        for (float& v : m) v = chance(8) ? wild() : uniform(-2, 2);
        const bool load = chance(2);
        note("gl%sMatrixf({%g, ...})", load ? "Load" : "Mult", m[0]);
        load ? glLoadMatrixf(m) : glMultMatrixf(m);
        return GL_NO_ERROR;
      }
      case 5: {
        const float n = chance(6) ? -uniform(0, 1) : uniform(0.1f, 1), f = uniform(1.5f, 100);
        const bool flat = chance(8);
        note("glFrustumf(-1, %d, -1, 1, %g, %g)", flat ? -1 : 1, n, f);
        const GLenum e = expect_error(n <= 0 || flat ? GL_INVALID_VALUE : GL_NO_ERROR);
        glFrustumf(-1, flat ? -1.0f : 1.0f, -1, 1, n, f);
        return e;
      }
      case 6: {
        const bool flat = chance(8);
        note("glOrthof(-1, 1, -1, 1, %d, 1)", flat ? 1 : -1);
        const GLenum e = expect_error(flat ? GL_INVALID_VALUE : GL_NO_ERROR);
        glOrthof(-1, 1, -1, 1, flat ? 1.0f : -1.0f, 1);
        return e;
      }
      default: {
        const GLfixed x = static_cast<GLfixed>(rng_());
        note("glTranslatex(0x%08x, 0, 0)", static_cast<unsigned>(x));
        glTranslatex(x, 0, 0);
        return GL_NO_ERROR;
      }
    }
  }

  GLenum fragment_funcs() {
    const bool bad = chance(8);
    switch (below(5)) {
      case 0: {
        const GLenum f = bad ? pick(kNotAFunc) : pick(kFuncs);
        note("glDepthFunc(0x%04X)", f);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glDepthFunc(f);
        return e;
      }
      case 1: {
        const GLenum f = bad ? pick(kNotAFunc) : pick(kFuncs);
        const float ref = uniform(-0.5f, 1.5f);
        note("glAlphaFunc(0x%04X, %g)", f, ref);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glAlphaFunc(f, ref);
        return e;
      }
      case 2: {
        const GLenum f = bad ? pick(kNotAFunc) : pick(kFuncs);
        const GLint ref = static_cast<GLint>(below(600)) - 100;
        note("glStencilFunc(0x%04X, %d, 0xFF)", f, ref);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glStencilFunc(f, ref, 0xFF);
        return e;
      }
      case 3: {
        GLenum op[3] = {pick(kStencilOps), pick(kStencilOps), pick(kStencilOps)};
        if (bad) op[below(3)] = GL_NEVER;
        note("glStencilOp(0x%04X, 0x%04X, 0x%04X)", op[0], op[1], op[2]);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glStencilOp(op[0], op[1], op[2]);
        return e;
      }
      default: {
        const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
        if (chance(2)) {
          const GLenum f = bad ? GL_CW : pick(faces);
          note("glCullFace(0x%04X)", f);
          const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
          glCullFace(f);
          return e;
        }
        const GLenum winding[] = {GL_CW, GL_CCW};
        const GLenum f = bad ? GL_BACK : pick(winding);
        note("glFrontFace(0x%04X)", f);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glFrontFace(f);
        return e;
      }
    }
  }

  GLenum blend_logic() {
    const bool bad = chance(8);
    switch (below(3)) {
      case 0: {
        GLenum s = pick(kBlendSrc), d = pick(kBlendDst);
        if (bad) (chance(2) ? s : d) = GL_LESS;
        note("glBlendFunc(0x%04X, 0x%04X)", s, d);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glBlendFunc(s, d);
        return e;
      }
      case 1: {
        const GLenum op = bad ? (chance(2) ? GL_ZERO : 0x1510) : GL_CLEAR + below(16);
        note("glLogicOp(0x%04X)", op);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glLogicOp(op);
        return e;
      }
      default: {
        const GLenum m = bad ? GL_LINEAR : (chance(2) ? GL_FLAT : GL_SMOOTH);
        note("glShadeModel(0x%04X)", m);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glShadeModel(m);
        return e;
      }
    }
  }

  GLenum masks_and_clear() {
    switch (below(6)) {
      case 0: {
        const uint32_t m = below(16);
        note("glColorMask(%u, %u, %u, %u)", m & 1, (m >> 1) & 1, (m >> 2) & 1, m >> 3);
        glColorMask(m & 1, (m >> 1) & 1, (m >> 2) & 1, m >> 3);
        return GL_NO_ERROR;
      }
      case 1: note("glDepthMask"); glDepthMask(chance(2)); return GL_NO_ERROR;
      case 2: {
        const GLuint m = static_cast<GLuint>(rng_());
        note("glStencilMask(0x%08x)", m);
        glStencilMask(m);
        return GL_NO_ERROR;
      }
      case 3: {
        const float r = uniform(-1, 2), d = uniform(-1, 2);
        note("glClearColor(%g, ...) glClearDepthf(%g) glClearStencil", r, d);
        glClearColor(r, 0.5f, wild(), 1);
        glClearDepthf(d);
        glClearStencil(static_cast<GLint>(rng_()));
        return GL_NO_ERROR;
      }
      default: {
        const bool bad = chance(8);
        GLbitfield bits = (chance(2) ? GL_COLOR_BUFFER_BIT : 0) | (chance(2) ? GL_DEPTH_BUFFER_BIT : 0) |
                          (chance(2) ? GL_STENCIL_BUFFER_BIT : 0);
        if (bad) bits |= 0x1;
        note("glClear(0x%x)", bits);
        const GLenum e = expect_error(bad ? GL_INVALID_VALUE : GL_NO_ERROR);
        glClear(bits);
        return e;
      }
    }
  }

  GLenum viewport_scissor() {
    const GLint x = static_cast<GLint>(below(80)) - 20, y = static_cast<GLint>(below(80)) - 20;
    GLsizei w = static_cast<GLsizei>(below(100)), h = static_cast<GLsizei>(below(100));
    const bool bad = chance(8);
    if (bad) (chance(2) ? w : h) = -1 - static_cast<GLsizei>(below(5));
    const GLenum e = expect_error(bad ? GL_INVALID_VALUE : GL_NO_ERROR);
    switch (below(3)) {
      case 0: note("glViewport(%d, %d, %d, %d)", x, y, w, h); glViewport(x, y, w, h); break;
      case 1: note("glScissor(%d, %d, %d, %d)", x, y, w, h); glScissor(x, y, w, h); break;
      default: {
        const float n = uniform(-0.5f, 1.5f), f = uniform(-0.5f, 1.5f);
        note("glDepthRangef(%g, %g)", n, f);
        glDepthRangef(n, f);
        return GL_NO_ERROR;
      }
    }
    return e;
  }

  GLenum lighting() {
    const GLenum light = GL_LIGHT0 + below(8);
    if (chance(12)) {
      note("glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1) [no such light]");
      const GLenum e = expect_error(GL_INVALID_ENUM);
      glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1);
      return e;
    }
    switch (below(5)) {
      case 0: {
        const float x = uniform(-20, 148);
        note("glLightf(0x%04X, GL_SPOT_EXPONENT, %g)", light, x);
        const GLenum e = expect_error(x < 0 || x > 128 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glLightf(light, GL_SPOT_EXPONENT, x);
        return e;
      }
      case 1: {
        const float c = chance(4) ? 180.0f : uniform(-10, 100);
        note("glLightf(0x%04X, GL_SPOT_CUTOFF, %g)", light, c);
        const GLenum e = expect_error((c < 0 || c > 90) && c != 180 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glLightf(light, GL_SPOT_CUTOFF, c);
        return e;
      }
      case 2: {
        const GLenum att[] = {GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
        const GLenum p = pick(att);
        const float v = uniform(-0.5f, 2);
        note("glLightf(0x%04X, 0x%04X, %g)", light, p, v);
        const GLenum e = expect_error(v < 0 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glLightf(light, p, v);
        return e;
      }
      case 3: {
        const GLenum vec[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION};
        const GLenum p = pick(vec);
        const GLfloat v[4] = {wild(), uniform(-1, 1), uniform(-1, 1), chance(2) ? 0.0f : 1.0f};
        note("glLightfv(0x%04X, 0x%04X, {%g, ...})", light, p, v[0]);
        glLightfv(light, p, v);
        return GL_NO_ERROR;
      }
      default: {
        if (chance(2)) {
          const GLfloat v[4] = {uniform(0, 1), uniform(0, 1), uniform(0, 1), 1};
          note("glLightModelfv(GL_LIGHT_MODEL_AMBIENT)");
          glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
        } else {
          note("glLightModelf(GL_LIGHT_MODEL_TWO_SIDE)");
          glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, static_cast<float>(below(2)));
        }
        return GL_NO_ERROR;
      }
    }
  }

  GLenum material() {
    if (chance(10)) {
      note("glMaterialf(GL_FRONT, GL_SHININESS, 1) [ES: FRONT_AND_BACK only]");
      const GLenum e = expect_error(GL_INVALID_ENUM);
      glMaterialf(GL_FRONT, GL_SHININESS, 1);
      return e;
    }
    if (chance(3)) {
      const float s = uniform(-20, 148);
      note("glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, %g)", s);
      const GLenum e = expect_error(s < 0 || s > 128 ? GL_INVALID_VALUE : GL_NO_ERROR);
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, s);
      return e;
    }
    const GLenum vec[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
    const GLenum p = pick(vec);
    const GLfloat v[4] = {uniform(-0.5f, 1.5f), uniform(0, 1), wild(), 1};
    note("glMaterialfv(GL_FRONT_AND_BACK, 0x%04X, {%g, ...})", p, v[0]);
    glMaterialfv(GL_FRONT_AND_BACK, p, v);
    return GL_NO_ERROR;
  }

  GLenum fog() {
    switch (below(4)) {
      case 0: {
        const GLenum modes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
        const bool bad = chance(8);
        const GLenum m = bad ? GL_NEAREST : pick(modes);
        note("glFogf(GL_FOG_MODE, 0x%04X)", m);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glFogf(GL_FOG_MODE, static_cast<GLfloat>(m));
        return e;
      }
      case 1: {
        const float d = uniform(-0.5f, 3);
        note("glFogf(GL_FOG_DENSITY, %g)", d);
        const GLenum e = expect_error(d < 0 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glFogf(GL_FOG_DENSITY, d);
        return e;
      }
      case 2: {
        const GLenum p = chance(2) ? GL_FOG_START : GL_FOG_END;
        const float v = chance(8) ? wild() : uniform(-2, 10);
        note("glFogf(0x%04X, %g)", p, v);
        glFogf(p, v);
        return GL_NO_ERROR;
      }
      default: {
        const GLfloat c[4] = {uniform(-1, 2), uniform(0, 1), uniform(0, 1), 1};
        note("glFogfv(GL_FOG_COLOR, {%g, ...})", c[0]);
        glFogfv(GL_FOG_COLOR, c);
        return GL_NO_ERROR;
      }
    }
  }

  GLenum current_attribute() {
    switch (below(4)) {
      case 0: {
        const float r = chance(16) ? wild() : uniform(0, 1);
        note("glColor4f(%g, ...)", r);
        glColor4f(r, uniform(0, 1), uniform(0, 1), uniform(0, 1));
        return GL_NO_ERROR;
      }
      case 1: {
        const auto c = static_cast<GLubyte>(rng_());
        note("glColor4ub(%u, ...)", c);
        glColor4ub(c, 128, 255, 255);
        return GL_NO_ERROR;
      }
      case 2: {
        const float z = chance(16) ? wild() : uniform(-1, 1);
        note("glNormal3f(0, 1, %g)", z);
        glNormal3f(0, 1, z);
        return GL_NO_ERROR;
      }
      default: {
        const GLenum unit = GL_TEXTURE0 + below(2);
        const float s = chance(16) ? wild() : uniform(-4, 4);
        note("glMultiTexCoord4f(0x%04X, %g, 0.5, 0, 1)", unit, s);
        glMultiTexCoord4f(unit, s, 0.5f, 0, 1);
        return GL_NO_ERROR;
      }
    }
  }

  GLenum units() {
    const bool bad = chance(8);
    const uint32_t u = below(2);
    if (chance(2)) {
      note("glActiveTexture(GL_TEXTURE%u)", bad ? 2 : u);
      const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
      glActiveTexture(GL_TEXTURE0 + (bad ? 2 : u));
      if (!bad) model_.active_unit = u;
      return e;
    }
    note("glClientActiveTexture(GL_TEXTURE%u)", bad ? 2 : u);
    const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
    glClientActiveTexture(GL_TEXTURE0 + (bad ? 2 : u));
    return e;
  }

  GLenum texture_object() {
    switch (below(3)) {
      case 0: {
        const uint32_t name = below(kTextureNames);
        const bool bad = chance(12);
        note("glBindTexture(%s, %u)", bad ? "GL_TEXTURE_ENV" : "GL_TEXTURE_2D", name);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glBindTexture(bad ? GL_TEXTURE_ENV : GL_TEXTURE_2D, name);
        if (!bad) model_.bound[model_.active_unit] = name;
        return e;
      }
      case 1: {
        const uint32_t name = 1 + below(kTextureNames - 1);
        note("glDeleteTextures(1, {%u})", name);
        glDeleteTextures(1, &name);
        model_.tex[name] = {};
        for (uint32_t& b : model_.bound)
          if (b == name) b = 0;
        return GL_NO_ERROR;
      }
      default: {
        // Names from glGenTextures are outside the ones the stream binds;
        // give them back at once so the pool never fills.
        GLuint names[4] = {};
        const GLsizei n = chance(8) ? -1 : static_cast<GLsizei>(below(4));
        note("glGenTextures(%d) + glDeleteTextures", n);
        const GLenum e = expect_error(n < 0 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glGenTextures(n, names);
        if (n > 0) {
          const GLenum gen = glGetError();
          glDeleteTextures(n, names);
          return gen;
        }
        return e;
      }
    }
  }

  GLenum texture_image() {
    Model::Tex& t = model_.tex[model_.bound[model_.active_unit]];
    const TexFormat f = t.w[0] && chance(2) ? t.fmt : pick(kTexFormats);
    const uint32_t level = below(3);
    uint32_t w = 1u << below(6), h = 1u << below(6);
    if (w > kMaxTexSide) w = kMaxTexSide;
    if (h > kMaxTexSide) h = kMaxTexSide;
    GLenum format = f.format, type = f.type, internal = f.format;
    GLint border = 0;
    GLsizei gw = static_cast<GLsizei>(w);
    GLenum want = GL_NO_ERROR;
    if (chance(6)) {
      switch (below(5)) {
        case 0: gw = static_cast<GLsizei>(w + 1 + (w == 1)); want = GL_INVALID_VALUE; break;  // not a power of two
        case 1: border = 1; want = GL_INVALID_VALUE; break;
        case 2: type = GL_FLOAT; want = GL_INVALID_ENUM; break;
        case 3: internal = format == GL_RGBA ? GL_RGB : GL_RGBA; want = GL_INVALID_OPERATION; break;
        default: gw = -static_cast<GLsizei>(w); want = GL_INVALID_VALUE; break;
      }
    }
    if (exists(glTexSubImage2D) && t.w[level] && want == GL_NO_ERROR && chance(2)) {
      const bool outside = chance(6);
      const GLint x = static_cast<GLint>(below(t.w[level])), y = static_cast<GLint>(below(t.h[level]));
      const GLsizei sw = static_cast<GLsizei>(outside ? t.w[level] : t.w[level] - static_cast<uint32_t>(x));
      const GLsizei sh = static_cast<GLsizei>(t.h[level] - static_cast<uint32_t>(y));
      note("glTexSubImage2D(level %u, %d, %d, %d x %d, 0x%04X/0x%04X)%s", level, x, y, sw, sh, t.fmt.format,
           t.fmt.type, outside && x > 0 ? " [outside]" : "");
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      const GLenum e = expect_error(outside && x > 0 ? GL_INVALID_VALUE : GL_NO_ERROR);
      glTexSubImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), x, y, sw, sh, t.fmt.format, t.fmt.type, bytes_);
      return e;
    }
    note("glTexImage2D(level %u, 0x%04X, %d x %u, border %d, 0x%04X/0x%04X) on name %u", level, internal, gw, h,
         border, format, type, model_.bound[model_.active_unit]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1 << below(4));
    const GLenum e = expect_error(want);
    glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), static_cast<GLint>(internal), gw,
                 static_cast<GLsizei>(h), border, format, type, chance(8) ? nullptr : bytes_);
    if (want == GL_NO_ERROR) {
      // A level of another format or a size that does not fit the chain
      // may redefine or be refused by the implementation's chain rules; the
      // spec allows any consistent set, so only the error class is checked
      // for those and the model takes the new level as the truth.
      const GLenum got = glGetError();
      if (got != GL_NO_ERROR) fail("glTexImage2D of a valid level raised 0x%04X", got);
      // The first level specified fixes the chain's format and level-0 size
      // (docs/gles_api.md): a level that implies another chain starts a new
      // one, and the other levels are gone. The model keeps other levels
      // only when this one certainly belongs to the same chain.
      const uint32_t w0 = w << level, h0 = h << level;
      const bool same_chain = t.fmt.format == f.format && t.fmt.type == f.type && t.w0 == w0 && t.h0 == h0 &&
                              (level == 0 || (w > 1 && h > 1));
      if (!same_chain) {
        t = {};
        t.w0 = w0;
        t.h0 = h0;
      }
      t.fmt = f;
      t.w[level] = w;
      t.h[level] = h;
      return GL_NO_ERROR;
    }
    return e;
  }

  GLenum texture_parameter() {
    const bool bad = chance(8);
    switch (below(4)) {
      case 0: {
        const GLenum f = bad ? GL_REPEAT : pick(kMinFilters);
        note("glTexParameteri(MIN_FILTER, 0x%04X)", f);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(f));
        return e;
      }
      case 1: {
        const GLenum f = bad ? GL_LINEAR_MIPMAP_LINEAR : (chance(2) ? GL_NEAREST : GL_LINEAR);
        note("glTexParameteri(MAG_FILTER, 0x%04X)", f);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(f));
        return e;
      }
      case 2: {
        const GLenum p = chance(2) ? GL_TEXTURE_WRAP_S : GL_TEXTURE_WRAP_T;
        const GLenum w = bad ? GL_LINEAR : (chance(2) ? GL_REPEAT : GL_CLAMP_TO_EDGE);
        note("glTexParameterf(0x%04X, 0x%04X)", p, w);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexParameterf(GL_TEXTURE_2D, p, static_cast<GLfloat>(w));
        return e;
      }
      default: {
        note("glTexParameteri(GL_GENERATE_MIPMAP)%s", bad ? " [target TEXTURE_ENV]" : "");
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexParameteri(bad ? GL_TEXTURE_ENV : GL_TEXTURE_2D, GL_GENERATE_MIPMAP, static_cast<GLint>(below(2)));
        return e;
      }
    }
  }

  GLenum texture_env() {
    const bool bad = chance(8);
    switch (below(6)) {
      case 0: {
        const GLenum m = bad ? GL_LINEAR : pick(kEnvModes);
        note("glTexEnvi(GL_TEXTURE_ENV_MODE, 0x%04X)", m);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(m));
        return e;
      }
      case 1: {
        const GLenum c = bad ? GL_DECAL : pick(kCombineRgb);
        note("glTexEnvi(GL_COMBINE_RGB, 0x%04X)", c);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(c));
        return e;
      }
      case 2: {
        const GLenum pn = GL_SRC0_RGB + below(3) + (chance(2) ? GL_SRC0_ALPHA - GL_SRC0_RGB : 0);
        const GLenum s = bad ? GL_SRC_COLOR : pick(kCombineSources);
        note("glTexEnvi(0x%04X, 0x%04X)", pn, s);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexEnvi(GL_TEXTURE_ENV, pn, static_cast<GLint>(s));
        return e;
      }
      case 3: {
        const bool alpha = chance(2);
        const GLenum pn = (alpha ? GL_OPERAND0_ALPHA : GL_OPERAND0_RGB) + below(3);
        GLenum op = alpha ? (chance(2) ? GL_SRC_ALPHA : GL_ONE_MINUS_SRC_ALPHA) : pick(kOperandsRgb);
        if (bad) op = alpha ? GL_SRC_COLOR : GL_TEXTURE;
        note("glTexEnvi(0x%04X, 0x%04X)", pn, op);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glTexEnvi(GL_TEXTURE_ENV, pn, static_cast<GLint>(op));
        return e;
      }
      case 4: {
        const float scales[] = {1, 2, 4};
        const float s = bad ? 3.0f : pick(scales);
        const GLenum pn = chance(2) ? GL_RGB_SCALE : GL_ALPHA_SCALE;
        note("glTexEnvf(0x%04X, %g)", pn, s);
        const GLenum e = expect_error(bad ? GL_INVALID_VALUE : GL_NO_ERROR);
        glTexEnvf(GL_TEXTURE_ENV, pn, s);
        return e;
      }
      default: {
        const GLfloat c[4] = {uniform(-1, 2), uniform(0, 1), uniform(0, 1), uniform(0, 1)};
        note("glTexEnvfv(GL_TEXTURE_ENV_COLOR, {%g, ...})", c[0]);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
        return GL_NO_ERROR;
      }
    }
  }

  GLenum arrays() {
    using SizedPointer = void (*)(GLint, GLenum, GLsizei, const void*);
    struct Array {
      const char* name;
      SizedPointer set;  // nullptr: glNormalPointer (no size)
      GLint min_size, max_size, bad_size;
      GLenum types[4];
    };
    static constexpr Array kArrays[] = {
        {"glVertexPointer", glVertexPointer, 2, 4, 1, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT}},
        {"glColorPointer", glColorPointer, 4, 4, 3, {GL_UNSIGNED_BYTE, GL_FIXED, GL_FLOAT, GL_FLOAT}},
        {"glTexCoordPointer", glTexCoordPointer, 2, 4, 1, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT}},
        {"glNormalPointer", nullptr, 3, 3, 3, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT}},
    };
    const Array& a = pick(kArrays);
    const bool bad = chance(8);
    const GLsizei stride = bad && chance(3) ? -4 : static_cast<GLsizei>(4 * below(9));
    GLint size = a.min_size + static_cast<GLint>(below(static_cast<uint32_t>(a.max_size - a.min_size + 1)));
    GLenum type = pick(a.types);
    GLenum want = GL_NO_ERROR;
    if (bad && stride < 0) {
      want = GL_INVALID_VALUE;
    } else if (bad) {
      // One of the two goes wrong: a size the array never takes, or a type
      // (BYTE for colours, UNSIGNED_BYTE for the others) it does not accept.
      if (a.set && chance(2)) {
        size = a.bad_size;
        want = GL_INVALID_VALUE;
      } else {
        type = a.set == glColorPointer ? GL_BYTE : GL_UNSIGNED_BYTE;
        want = GL_INVALID_ENUM;
      }
    }
    const void* base = type == GL_FLOAT ? static_cast<const void*>(data_ + below(8))
                                        : static_cast<const void*>(bytes_ + 4 * below(8));
    note("%s(%d, 0x%04X, %d)", a.name, size, type, stride);
    const GLenum e = expect_error(want);
    if (a.set)
      a.set(size, type, stride, base);
    else
      glNormalPointer(type, stride, base);
    return e;
  }

  GLenum draw() {
    const bool bad = chance(10);
    const GLenum mode = bad && chance(2) ? 0x0007 : pick(kModes);
    const bool bad_mode = mode == 0x0007;
    GLsizei count = static_cast<GLsizei>(below(25));
    if (bad && !bad_mode) count = -1 - static_cast<GLsizei>(below(3));
    const GLenum want = !bad ? GL_NO_ERROR : bad_mode ? GL_INVALID_ENUM : GL_INVALID_VALUE;
    if (chance(2)) {
      const GLint first = static_cast<GLint>(below(kVertices - 24));
      note("glDrawArrays(0x%04X, %d, %d)", mode, first, count);
      const GLenum e = expect_error(want);
      glDrawArrays(mode, first, count);
      return e;
    }
    const bool bad_type = !bad && chance(16);
    const GLenum type = bad_type ? GL_FLOAT : chance(2) ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
    const void* idx = type == GL_UNSIGNED_BYTE ? static_cast<const void*>(index_bytes_) : indices_;
    note("glDrawElements(0x%04X, %d, 0x%04X)", mode, count, type);
    const GLenum e = expect_error(bad_type ? GL_INVALID_ENUM : want);
    glDrawElements(mode, count, type, idx);
    return e;
  }

  GLenum query() {
    GLfloat f[StateProbe::kMaxValues];
    GLint i[StateProbe::kMaxValues];
    GLboolean b[StateProbe::kMaxValues];
    const bool bad = chance(8);
    const GLenum pname = bad ? GL_TEXTURE_ENV : pnames_[below(static_cast<uint32_t>(pnames_.size()))];
    const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
    switch (below(5)) {
      case 0: note("glGetFloatv(0x%04X)", pname); glGetFloatv(pname, f); break;
      case 1: note("glGetIntegerv(0x%04X)", pname); glGetIntegerv(pname, i); break;
      case 2:
        if (!exists(glGetBooleanv)) return GL_NO_ERROR;
        note("glGetBooleanv(0x%04X)", pname);
        glGetBooleanv(pname, b);
        break;
      case 3: {
        const GLenum names[] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS};
        const GLenum n = bad ? GL_TEXTURE_ENV : pick(names);
        note("glGetString(0x%04X)", n);
        const GLubyte* s = glGetString(n);
        if ((s == nullptr) != bad) fail("glGetString(0x%04X) returned %p", n, static_cast<const void*>(s));
        break;
      }
      default: {
        const GLenum cap = bad ? GL_TEXTURE_ENV : pick(kCaps);
        note("glIsEnabled(0x%04X)", cap);
        glIsEnabled(cap);
        break;
      }
    }
    return e;
  }

  GLenum pixels() {
    switch (below(4)) {
      case 0: {
        uint32_t px[16 * 16];
        const bool bad = chance(6);
        GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
        GLenum want = GL_NO_ERROR;
        if (bad) {
          if (chance(2)) {
            format = GL_TEXTURE_2D;
            want = GL_INVALID_ENUM;
          } else {
            format = GL_ALPHA;
            type = GL_UNSIGNED_SHORT_4_4_4_4;
            want = static_cast<GLint>(format) == read_format_ && static_cast<GLint>(type) == read_type_
                       ? GL_NO_ERROR
                       : GL_INVALID_OPERATION;
          }
        }
        const GLint x = static_cast<GLint>(below(60)) - 8, y = static_cast<GLint>(below(60)) - 8;
        note("glReadPixels(%d, %d, 16, 16, 0x%04X, 0x%04X)", x, y, format, type);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        const GLenum e = expect_error(want);
        glReadPixels(x, y, 16, 16, format, type, px);
        return e;
      }
      case 1: {
        const GLint a = chance(8) ? 3 : 1 << below(4);
        const GLenum p = chance(2) ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT;
        note("glPixelStorei(0x%04X, %d)", p, a);
        const GLenum e = expect_error(a == 3 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glPixelStorei(p, a);
        return e;
      }
      case 2: note("glFlush()"); glFlush(); return GL_NO_ERROR;
      default: note("glFinish()"); glFinish(); return GL_NO_ERROR;
    }
  }

  GLenum points_lines() {
    switch (below(4)) {
      case 0: {
        if (!exists(glPointSize)) return GL_NO_ERROR;
        const float s = uniform(-2, 64);
        note("glPointSize(%g)", s);
        const GLenum e = expect_error(s <= 0 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glPointSize(s);
        return e;
      }
      case 1: {
        if (!exists(glLineWidth)) return GL_NO_ERROR;
        const float w = uniform(-2, 16);
        note("glLineWidth(%g)", w);
        const GLenum e = expect_error(w <= 0 ? GL_INVALID_VALUE : GL_NO_ERROR);
        glLineWidth(w);
        return e;
      }
      case 2: {
        if (!exists(glHint)) return GL_NO_ERROR;
        const bool bad = chance(8);
        const GLenum t = bad ? GL_TEXTURE_2D : pick(kHintTargets), m = pick(kHintModes);
        note("glHint(0x%04X, 0x%04X)", t, m);
        const GLenum e = expect_error(bad ? GL_INVALID_ENUM : GL_NO_ERROR);
        glHint(t, m);
        return e;
      }
      default: {
        if (!exists(glPolygonOffset)) return GL_NO_ERROR;
        const float f = wild(), u = uniform(-4, 4);
        note("glPolygonOffset(%g, %g)", f, u);
        glPolygonOffset(f, u);
        return GL_NO_ERROR;
      }
    }
  }

  std::mt19937_64 rng_;
  uint64_t seed_;
  const Stack& stack_;
  Model model_;
  StateProbe probe_;
  StateProbe::Snapshot probed_;
  std::vector<GLenum> pnames_;
  GLint read_format_ = 0, read_type_ = 0;
  uint64_t call_ = 0, errors_ = 0;
  uint32_t failures_ = 0;
  std::array<std::array<char, 160>, 12> history_{};
  // Client-array storage: every pointer the stream sets stays inside these
  // for indices below kVertices at any legal stride; bytes_ is also the
  // image of every upload (up to kMaxTexSide^2 RGBA texels, rows of 4-byte
  // texels need no alignment padding).
  float data_[kVertices * 16 + 64];
  alignas(4) uint8_t bytes_[std::max(kVertices * 64 + 64, kMaxTexSide * kMaxTexSide * 4)];
  uint16_t indices_[32];
  const uint8_t index_bytes_[32] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
                                    16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31};
};

TEST(RandomCalls, GlGetErrorStaysConsistentOverASeededStream) {
  const uint64_t seed = env_u64("EMDAVID_RANDOM_SEED", 1);
  const uint64_t calls = env_u64("EMDAVID_RANDOM_CALLS", 100000);
  Stack stack(64, 64);
  ASSERT_TRUE(stack.ok());
  // The stream's viewports reach from -20 to 60 + 99 (viewport_scissor());
  // clipped vertices stay inside them, not inside the 64x64 surface, and
  // the quads of points (size < 64) and wide lines reach half a size further.
  constexpr double kHalfPoint = 32;
  RecordLimits limits;
  limits.x0 = limits.y0 = -20 - kHalfPoint - Stack::kPixelSlack;
  limits.x1 = limits.y1 = 60 + 99 + kHalfPoint + Stack::kPixelSlack;
  stack.check().set_limits(limits);
  RandomCalls stream(seed, stack);
  EXPECT_EQ(stream.run(calls), 0u);
  glFinish();
  for (const std::string& v : stack.check().violations()) ADD_FAILURE() << v;
  // Driver failures surface as GL errors the stream already checked; the
  // stream's own out-of-memory (none is expected at these sizes) would too.
  EXPECT_EQ(stack.ctx().device_status, ddi::Status::ok) << stack.device().last_error().message;
  std::printf("seed %llu: %llu calls, %llu expected errors, %llu VBs and %llu vertices checked\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(calls),
              static_cast<unsigned long long>(stream.errors_raised()),
              static_cast<unsigned long long>(stack.check().counts().vbs),
              static_cast<unsigned long long>(stack.check().counts().vertices));
  EXPECT_GT(stack.check().counts().vertices, 1000u) << "the stream must actually draw";
}

}  // namespace
}  // namespace robust
