// conform-api: the API-semantics half of the differential suite. Runs query
// and error cases through whatever libGLESv1_CM.so.1 / libEGL.so.1 the
// dynamic linker finds and prints one `case<TAB>answer` line per case; the
// Mesa run and ours are diffed by `conform-compare api`.
//
// Cases come in groups (the table at the end); each group runs in its own
// child process on a fresh context, so one crash costs one group. A GL
// case's answer always ends with the GL error the call left, and error
// cases also print the state the failing call must not have changed.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdio>
#include <cstring>
#include <string>

#include "egl_session.h"
#include "gl_ext.h"

namespace conform {
namespace {

FILE* g_out = stdout;
const char* g_group = "";

void emit(const char* name, const std::string& answer) {
  std::fprintf(g_out, "%s.%s\t%s\n", g_group, name, answer.c_str());
}

std::string hex(unsigned v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04x", v);
  return b;
}

std::string err_suffix() { return " err=" + hex(glGetError()); }

// Values print with 5 significant digits: both stacks compute matrices and
// lights in float, in different orders, so the last bits may differ.
std::string floats(const GLfloat* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    char b[24];
    std::snprintf(b, sizeof b, "%s%.5g", i ? "," : "", static_cast<double>(v[i]) == 0 ? 0.0 : double(v[i]));
    s += b;
  }
  return s;
}

std::string ints(const GLint* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

// glGetIntegerv / glGetFloatv / glGetBooleanv of `pname`, n values. Unused
// slots are pre-filled with a marker, so writing too many values shows.
void get_i(const char* name, GLenum pname, int n) {
  GLint v[17];
  for (GLint& x : v) x = -12345;
  glGetIntegerv(pname, v);
  emit(name, "i=" + ints(v, n + 1) + err_suffix());
}
void get_f(const char* name, GLenum pname, int n) {
  GLfloat v[17];
  for (GLfloat& x : v) x = -12345.0f;
  glGetFloatv(pname, v);
  emit(name, "f=" + floats(v, n + 1) + err_suffix());
}
void get_b(const char* name, GLenum pname, int n) {
  GLboolean v[17];
  std::memset(v, 7, sizeof v);
  glGetBooleanv(pname, v);
  GLint as_int[17];
  for (int i = 0; i < 17; ++i) as_int[i] = v[i];
  emit(name, "b=" + ints(as_int, n + 1) + err_suffix());
}
void is_enabled(const char* name, GLenum cap) {
  const GLboolean e = glIsEnabled(cap);
  emit(name, "enabled=" + std::to_string(int(e)) + err_suffix());
}
// The error an invalid call left, then the state it must not have changed.
void error_case(const char* name, GLenum state_pname, int n) {
  const GLenum e = glGetError();
  GLfloat v[16] = {};
  glGetFloatv(state_pname, v);
  emit(name, "err=" + hex(e) + " state=" + floats(v, n) + err_suffix());
}
void error_only(const char* name) { emit(name, "err=" + hex(glGetError())); }

#define PNAME(p, n) {#p, p, n}
struct Pname {
  const char* name;
  GLenum pname;
  int count;
};

// Every glGet pname of the GLES 1.1 common profile (table 6.x of the spec)
// with its value count, queried as float (exact for every type the spec has)
// and, for enums and integers, as int.
const Pname kPnames[] = {
    PNAME(GL_ACTIVE_TEXTURE, 1), PNAME(GL_ALPHA_TEST_FUNC, 1), PNAME(GL_ALPHA_TEST_REF, 1),
    PNAME(GL_ARRAY_BUFFER_BINDING, 1), PNAME(GL_BLEND_DST, 1), PNAME(GL_BLEND_SRC, 1),
    PNAME(GL_CLIENT_ACTIVE_TEXTURE, 1), PNAME(GL_COLOR_ARRAY_BUFFER_BINDING, 1), PNAME(GL_COLOR_ARRAY_SIZE, 1),
    PNAME(GL_COLOR_ARRAY_STRIDE, 1), PNAME(GL_COLOR_ARRAY_TYPE, 1), PNAME(GL_COLOR_CLEAR_VALUE, 4),
    PNAME(GL_COLOR_WRITEMASK, 4), PNAME(GL_CULL_FACE_MODE, 1), PNAME(GL_CURRENT_COLOR, 4),
    PNAME(GL_CURRENT_NORMAL, 3), PNAME(GL_CURRENT_TEXTURE_COORDS, 4), PNAME(GL_DEPTH_CLEAR_VALUE, 1),
    PNAME(GL_DEPTH_FUNC, 1), PNAME(GL_DEPTH_RANGE, 2), PNAME(GL_DEPTH_WRITEMASK, 1),
    PNAME(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1), PNAME(GL_FOG_COLOR, 4), PNAME(GL_FOG_DENSITY, 1),
    PNAME(GL_FOG_END, 1), PNAME(GL_FOG_HINT, 1), PNAME(GL_FOG_MODE, 1), PNAME(GL_FOG_START, 1),
    PNAME(GL_FRONT_FACE, 1), PNAME(GL_GENERATE_MIPMAP_HINT, 1), PNAME(GL_LIGHT_MODEL_AMBIENT, 4),
    PNAME(GL_LIGHT_MODEL_TWO_SIDE, 1), PNAME(GL_LINE_SMOOTH_HINT, 1), PNAME(GL_LINE_WIDTH, 1),
    PNAME(GL_LOGIC_OP_MODE, 1), PNAME(GL_MATRIX_MODE, 1), PNAME(GL_MODELVIEW_MATRIX, 16),
    PNAME(GL_MODELVIEW_STACK_DEPTH, 1), PNAME(GL_NORMAL_ARRAY_BUFFER_BINDING, 1), PNAME(GL_NORMAL_ARRAY_STRIDE, 1),
    PNAME(GL_NORMAL_ARRAY_TYPE, 1), PNAME(GL_PACK_ALIGNMENT, 1), PNAME(GL_PERSPECTIVE_CORRECTION_HINT, 1),
    PNAME(GL_POINT_DISTANCE_ATTENUATION, 3), PNAME(GL_POINT_FADE_THRESHOLD_SIZE, 1), PNAME(GL_POINT_SIZE, 1),
    PNAME(GL_POINT_SIZE_MAX, 1), PNAME(GL_POINT_SIZE_MIN, 1), PNAME(GL_POINT_SMOOTH_HINT, 1),
    PNAME(GL_POLYGON_OFFSET_FACTOR, 1), PNAME(GL_POLYGON_OFFSET_UNITS, 1), PNAME(GL_PROJECTION_MATRIX, 16),
    PNAME(GL_PROJECTION_STACK_DEPTH, 1), PNAME(GL_SAMPLE_COVERAGE_INVERT, 1), PNAME(GL_SAMPLE_COVERAGE_VALUE, 1),
    PNAME(GL_SCISSOR_BOX, 4), PNAME(GL_SHADE_MODEL, 1), PNAME(GL_STENCIL_CLEAR_VALUE, 1),
    PNAME(GL_STENCIL_FAIL, 1), PNAME(GL_STENCIL_FUNC, 1), PNAME(GL_STENCIL_PASS_DEPTH_FAIL, 1),
    PNAME(GL_STENCIL_PASS_DEPTH_PASS, 1), PNAME(GL_STENCIL_REF, 1), PNAME(GL_STENCIL_VALUE_MASK, 1),
    PNAME(GL_STENCIL_WRITEMASK, 1), PNAME(GL_TEXTURE_BINDING_2D, 1), PNAME(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1),
    PNAME(GL_TEXTURE_COORD_ARRAY_SIZE, 1), PNAME(GL_TEXTURE_COORD_ARRAY_STRIDE, 1),
    PNAME(GL_TEXTURE_COORD_ARRAY_TYPE, 1), PNAME(GL_TEXTURE_MATRIX, 16), PNAME(GL_TEXTURE_STACK_DEPTH, 1),
    PNAME(GL_UNPACK_ALIGNMENT, 1), PNAME(GL_VERTEX_ARRAY_BUFFER_BINDING, 1), PNAME(GL_VERTEX_ARRAY_SIZE, 1),
    PNAME(GL_VERTEX_ARRAY_STRIDE, 1), PNAME(GL_VERTEX_ARRAY_TYPE, 1), PNAME(GL_VIEWPORT, 4),
    // implementation limits and framebuffer sizes
    PNAME(GL_ALIASED_LINE_WIDTH_RANGE, 2), PNAME(GL_ALIASED_POINT_SIZE_RANGE, 2), PNAME(GL_SMOOTH_LINE_WIDTH_RANGE, 2),
    PNAME(GL_SMOOTH_POINT_SIZE_RANGE, 2), PNAME(GL_MAX_CLIP_PLANES, 1), PNAME(GL_MAX_LIGHTS, 1),
    PNAME(GL_MAX_MODELVIEW_STACK_DEPTH, 1), PNAME(GL_MAX_PROJECTION_STACK_DEPTH, 1),
    PNAME(GL_MAX_TEXTURE_STACK_DEPTH, 1), PNAME(GL_MAX_TEXTURE_SIZE, 1), PNAME(GL_MAX_TEXTURE_UNITS, 1),
    PNAME(GL_MAX_VIEWPORT_DIMS, 2), PNAME(GL_SUBPIXEL_BITS, 1), PNAME(GL_RED_BITS, 1), PNAME(GL_GREEN_BITS, 1),
    PNAME(GL_BLUE_BITS, 1), PNAME(GL_ALPHA_BITS, 1), PNAME(GL_DEPTH_BITS, 1), PNAME(GL_STENCIL_BITS, 1),
    PNAME(GL_SAMPLE_BUFFERS, 1), PNAME(GL_SAMPLES, 1), PNAME(GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1),
    PNAME(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, 1), PNAME(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, 1),
    // extensions
    PNAME(GL_POINT_SIZE_ARRAY_TYPE_OES, 1), PNAME(GL_POINT_SIZE_ARRAY_STRIDE_OES, 1),
    PNAME(GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES, 1), PNAME(GL_BLEND_EQUATION_RGB_OES, 1),
    PNAME(GL_BLEND_EQUATION_ALPHA_OES, 1), PNAME(GL_BLEND_SRC_RGB_OES, 1), PNAME(GL_BLEND_DST_RGB_OES, 1),
    PNAME(GL_BLEND_SRC_ALPHA_OES, 1), PNAME(GL_BLEND_DST_ALPHA_OES, 1), PNAME(GL_FRAMEBUFFER_BINDING_OES, 1),
    PNAME(GL_RENDERBUFFER_BINDING_OES, 1), PNAME(GL_MAX_RENDERBUFFER_SIZE_OES, 1),
    PNAME(GL_TEXTURE_BINDING_CUBE_MAP_OES, 1), PNAME(GL_MAX_CUBE_MAP_TEXTURE_SIZE_OES, 1),
    PNAME(GL_MAX_PALETTE_MATRICES_OES, 1), PNAME(GL_MAX_VERTEX_UNITS_OES, 1),
};

// Every enable of the common profile and of the extensions in issue 3.
const Pname kCaps[] = {
    PNAME(GL_ALPHA_TEST, 1), PNAME(GL_BLEND, 1), PNAME(GL_COLOR_LOGIC_OP, 1), PNAME(GL_CLIP_PLANE0, 1),
    PNAME(GL_COLOR_MATERIAL, 1), PNAME(GL_CULL_FACE, 1), PNAME(GL_DEPTH_TEST, 1), PNAME(GL_DITHER, 1),
    PNAME(GL_FOG, 1), PNAME(GL_LIGHT0, 1), PNAME(GL_LIGHT7, 1), PNAME(GL_LIGHTING, 1), PNAME(GL_LINE_SMOOTH, 1),
    PNAME(GL_MULTISAMPLE, 1), PNAME(GL_NORMALIZE, 1), PNAME(GL_POINT_SMOOTH, 1), PNAME(GL_POLYGON_OFFSET_FILL, 1),
    PNAME(GL_RESCALE_NORMAL, 1), PNAME(GL_SAMPLE_ALPHA_TO_COVERAGE, 1), PNAME(GL_SAMPLE_ALPHA_TO_ONE, 1),
    PNAME(GL_SAMPLE_COVERAGE, 1), PNAME(GL_SCISSOR_TEST, 1), PNAME(GL_STENCIL_TEST, 1), PNAME(GL_TEXTURE_2D, 1),
    PNAME(GL_VERTEX_ARRAY, 1), PNAME(GL_NORMAL_ARRAY, 1), PNAME(GL_COLOR_ARRAY, 1), PNAME(GL_TEXTURE_COORD_ARRAY, 1),
    PNAME(GL_POINT_SPRITE_OES, 1), PNAME(GL_POINT_SIZE_ARRAY_OES, 1), PNAME(GL_TEXTURE_CUBE_MAP_OES, 1),
    PNAME(GL_TEXTURE_GEN_STR_OES, 1), PNAME(GL_MATRIX_PALETTE_OES, 1),
};

void query_all(const char* prefix) {
  for (const Pname& p : kPnames) {
    const std::string n = std::string(prefix) + p.name;
    get_f((n + ".f").c_str(), p.pname, p.count);
    // Matrices only as float: Mesa maps matrix entries to integers like
    // colours (1.0 -> 2^31 - 1), against the spec's rounding (6.1.2);
    // matrix_as_integer pins ours.
    if (p.count != 16) get_i((n + ".i").c_str(), p.pname, p.count);
  }
  for (const Pname& c : kCaps) {
    const std::string n = std::string(prefix) + c.name;
    is_enabled(n.c_str(), c.pname);
    get_b((n + ".b").c_str(), c.pname, 1);  // an enable is also a boolean query
  }
}

void group_initial_state() {
  query_all("");
  get_i("matrix_as_integer", GL_MODELVIEW_MATRIX, 16);
}

// Every settable state of the pname table set away from its default, then
// everything queried again.
// Each set-up call's error is a case too, so a call one stack rejects is
// named, not only noticed at the end.
std::string step_name(const char* call) {
  std::string n = "step.";
  for (const char* c = call; *c; ++c) {
    const bool word = std::isalnum(static_cast<unsigned char>(*c)) || *c == '_';
    if (word)
      n += *c;
    else if (n.back() != '_')
      n += '_';
  }
  while (n.back() == '_') n.pop_back();
  return n;
}

#define SET_STEP(call)                   \
  do {                                   \
    call;                                \
    error_only(step_name(#call).c_str()); \
  } while (0)

void group_set_state() {
  SET_STEP(glActiveTexture(GL_TEXTURE1));
  SET_STEP(glClientActiveTexture(GL_TEXTURE1));
  SET_STEP(glAlphaFunc(GL_GEQUAL, 0.25f));
  SET_STEP(glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  SET_STEP(glClearColor(0.25f, 0.5f, 0.75f, 1.5f));
  SET_STEP(glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE));
  SET_STEP(glCullFace(GL_FRONT));
  SET_STEP(glColor4f(0.1f, 0.2f, 0.3f, 0.4f));
  SET_STEP(glNormal3f(0.5f, -1.0f, 2.0f));
  SET_STEP(glMultiTexCoord4f(GL_TEXTURE1, 1, 2, 3, 4));
  SET_STEP(glClearDepthf(0.75f));
  SET_STEP(glDepthFunc(GL_GEQUAL));
  SET_STEP(glDepthRangef(0.25f, 0.5f));
  SET_STEP(glDepthMask(GL_FALSE));
  const GLfloat fog_color[] = {0.5f, 0.25f, 1, 0};
  SET_STEP(glFogfv(GL_FOG_COLOR, fog_color));
  SET_STEP(glFogf(GL_FOG_DENSITY, 0.5f));
  SET_STEP(glFogf(GL_FOG_START, 2));
  SET_STEP(glFogf(GL_FOG_END, 20));
  SET_STEP(glFogf(GL_FOG_MODE, GL_EXP2));
  SET_STEP(glHint(GL_FOG_HINT, GL_NICEST));
  SET_STEP(glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST));
  SET_STEP(glHint(GL_LINE_SMOOTH_HINT, GL_NICEST));
  SET_STEP(glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST));
  SET_STEP(glHint(GL_POINT_SMOOTH_HINT, GL_NICEST));
  SET_STEP(glFrontFace(GL_CW));
  const GLfloat ambient[] = {0.3f, 0.2f, 0.1f, 1};
  SET_STEP(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient));
  SET_STEP(glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1));
  SET_STEP(glLineWidth(3));
  SET_STEP(glLogicOp(GL_XOR));
  SET_STEP(glMatrixMode(GL_TEXTURE));
  SET_STEP(glPushMatrix());
  SET_STEP(glTranslatef(1, 2, 3));
  SET_STEP(glMatrixMode(GL_PROJECTION));
  SET_STEP(glPushMatrix());
  SET_STEP(glFrustumf(-1, 1, -1, 1, 1, 10));
  SET_STEP(glMatrixMode(GL_MODELVIEW));
  SET_STEP(glPushMatrix());
  SET_STEP(glPushMatrix());
  SET_STEP(glRotatef(90, 0, 0, 1));
  SET_STEP(glScalef(2, 3, 4));
  SET_STEP(glPixelStorei(GL_PACK_ALIGNMENT, 2));
  SET_STEP(glPixelStorei(GL_UNPACK_ALIGNMENT, 8));
  const GLfloat atten[] = {1, 0.5f, 0.25f};
  SET_STEP(glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten));
  SET_STEP(glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 2));
  SET_STEP(glPointParameterf(GL_POINT_SIZE_MIN, 2));
  SET_STEP(glPointParameterf(GL_POINT_SIZE_MAX, 8));
  SET_STEP(glPointSize(4));
  SET_STEP(glPolygonOffset(1.5f, 2));
  SET_STEP(glSampleCoverage(0.5f, GL_TRUE));
  SET_STEP(glScissor(1, 2, 30, 40));
  SET_STEP(glShadeModel(GL_FLAT));
  SET_STEP(glClearStencil(3));
  SET_STEP(glStencilFunc(GL_LEQUAL, 5, 0x0f));
  SET_STEP(glStencilOp(GL_INCR, GL_DECR, GL_INVERT));
  SET_STEP(glStencilMask(0x3c));
  GLuint tex = 0;
  SET_STEP(glGenTextures(1, &tex));
  SET_STEP(glBindTexture(GL_TEXTURE_2D, tex));
  GLuint buf = 0;
  SET_STEP(glGenBuffers(1, &buf));
  SET_STEP(glBindBuffer(GL_ARRAY_BUFFER, buf));
  SET_STEP(glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW));
  SET_STEP(glVertexPointer(4, GL_SHORT, 16, nullptr));
  SET_STEP(glColorPointer(4, GL_UNSIGNED_BYTE, 8, nullptr));
  SET_STEP(glNormalPointer(GL_BYTE, 4, nullptr));
  SET_STEP(glTexCoordPointer(3, GL_FIXED, 12, nullptr));
  SET_STEP(glBindBuffer(GL_ARRAY_BUFFER, 0));
  SET_STEP(glViewport(3, 4, 50, 60));
  // Server caps by glEnable, client arrays by glEnableClientState (Mesa also
  // takes arrays in glEnable; ES 1.1 does not list them there).
  const GLenum client[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                           GL_POINT_SIZE_ARRAY_OES};
  for (const Pname& c : kCaps) {
    if (c.pname == GL_DITHER || c.pname == GL_MULTISAMPLE ||
        (c.pname == GL_MATRIX_PALETTE_OES && !has_extension("GL_OES_matrix_palette")))
      continue;
    const bool is_client = std::find(std::begin(client), std::end(client), c.pname) != std::end(client);
    if (is_client)
      glEnableClientState(c.pname);
    else
      glEnable(c.pname);
    error_only((std::string("enable.") + c.name).c_str());
  }
  SET_STEP(glDisable(GL_DITHER));
  query_all("after.");
}

struct ErrorCall {
  const char* name;
  void (*call)();
  GLenum state;  // a pname of what the call must have left unchanged
  int count;
};

constexpr GLenum kBadEnum = 0x0DE0;  // GL_TEXTURE_1D: a desktop-GL enum, invalid everywhere in ES 1.1

// Each invalid call class of the spec (section 2.5 and each command's error
// list): the error it must raise and the state it must leave alone.
const ErrorCall kErrorCalls[] = {
    // GL_INVALID_ENUM
    {"enum.enable", [] { glEnable(kBadEnum); }, GL_DEPTH_FUNC, 1},
    {"enum.disable", [] { glDisable(kBadEnum); }, GL_DEPTH_FUNC, 1},
    {"enum.is_enabled", [] { glIsEnabled(kBadEnum); }, GL_DEPTH_FUNC, 1},
    {"enum.enable_client_state", [] { glEnableClientState(GL_DEPTH_TEST); }, GL_VERTEX_ARRAY_SIZE, 1},
    {"enum.matrix_mode", [] { glMatrixMode(kBadEnum); }, GL_MATRIX_MODE, 1},
    {"enum.depth_func", [] { glDepthFunc(GL_ADD); }, GL_DEPTH_FUNC, 1},
    {"enum.alpha_func", [] { glAlphaFunc(GL_ADD, 0.5f); }, GL_ALPHA_TEST_FUNC, 1},
    {"enum.blend_src", [] { glBlendFunc(GL_SRC_COLOR, GL_ZERO); }, GL_BLEND_SRC, 1},
    {"enum.blend_dst", [] { glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); }, GL_BLEND_DST, 1},
    {"enum.cull_face", [] { glCullFace(GL_CW); }, GL_CULL_FACE_MODE, 1},
    {"enum.front_face", [] { glFrontFace(GL_FRONT); }, GL_FRONT_FACE, 1},
    {"enum.shade_model", [] { glShadeModel(GL_LINES); }, GL_SHADE_MODEL, 1},
    {"enum.logic_op", [] { glLogicOp(GL_ZERO); }, GL_LOGIC_OP_MODE, 1},
    {"enum.stencil_func", [] { glStencilFunc(GL_KEEP, 1, 1); }, GL_STENCIL_FUNC, 1},
    {"enum.stencil_op", [] { glStencilOp(GL_KEEP, GL_NEVER, GL_KEEP); }, GL_STENCIL_PASS_DEPTH_FAIL, 1},
    {"enum.hint_target", [] { glHint(kBadEnum, GL_NICEST); }, GL_FOG_HINT, 1},
    {"enum.hint_mode", [] { glHint(GL_FOG_HINT, GL_ZERO); }, GL_FOG_HINT, 1},
    {"enum.fog_pname", [] { glFogf(kBadEnum, 1); }, GL_FOG_MODE, 1},
    {"enum.fog_mode", [] { glFogf(GL_FOG_MODE, GL_ADD); }, GL_FOG_MODE, 1},
    {"enum.light_name", [] { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1); }, GL_MATRIX_MODE, 1},
    {"enum.light_pname", [] { glLightf(GL_LIGHT0, GL_SHININESS, 1); }, GL_MATRIX_MODE, 1},
    {"enum.light_model_pname", [] { glLightModelf(GL_SHININESS, 1); }, GL_LIGHT_MODEL_TWO_SIDE, 1},
    {"enum.material_face", [] { glMaterialf(GL_FRONT, GL_SHININESS, 1); }, GL_MATRIX_MODE, 1},
    {"enum.material_pname", [] { glMaterialf(GL_FRONT_AND_BACK, GL_SPOT_EXPONENT, 1); }, GL_MATRIX_MODE, 1},
    {"enum.tex_parameter_target", [] { glTexParameteri(kBadEnum, GL_TEXTURE_MIN_FILTER, GL_NEAREST); },
     GL_TEXTURE_BINDING_2D, 1},
    {"enum.tex_parameter_pname", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_NEAREST); },
     GL_TEXTURE_BINDING_2D, 1},
    {"enum.tex_parameter_value", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); },
     GL_TEXTURE_BINDING_2D, 1},
    {"enum.tex_env_target", [] { glTexEnvi(kBadEnum, GL_TEXTURE_ENV_MODE, GL_REPLACE); }, GL_ACTIVE_TEXTURE, 1},
    {"enum.tex_env_mode", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_NEAREST); }, GL_ACTIVE_TEXTURE, 1},
    {"enum.tex_image_target", [] { glTexImage2D(kBadEnum, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); },
     GL_TEXTURE_BINDING_2D, 1},
    {"enum.tex_image_format", [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_DEPTH_TEST, GL_UNSIGNED_BYTE, nullptr); },
     GL_TEXTURE_BINDING_2D, 1},
    {"enum.tex_image_type", [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, nullptr); },
     GL_TEXTURE_BINDING_2D, 1},
    {"enum.bind_texture", [] { glBindTexture(kBadEnum, 1); }, GL_TEXTURE_BINDING_2D, 1},
    {"enum.active_texture", [] { glActiveTexture(GL_TEXTURE0 + 200); }, GL_ACTIVE_TEXTURE, 1},
    {"enum.active_texture_beyond_units", [] {
       GLint units = 0;
       glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
       glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(units));
     }, GL_ACTIVE_TEXTURE, 1},
    {"enum.client_active_texture", [] { glClientActiveTexture(GL_TEXTURE0 + 32); }, GL_CLIENT_ACTIVE_TEXTURE, 1},
    {"enum.pixel_store", [] { glPixelStorei(kBadEnum, 4); }, GL_UNPACK_ALIGNMENT, 1},
    {"enum.vertex_pointer_type", [] { glVertexPointer(3, GL_UNSIGNED_BYTE, 0, nullptr); }, GL_VERTEX_ARRAY_TYPE, 1},
    {"enum.color_pointer_type", [] { glColorPointer(4, GL_SHORT, 0, nullptr); }, GL_COLOR_ARRAY_TYPE, 1},
    {"enum.normal_pointer_type", [] { glNormalPointer(GL_UNSIGNED_BYTE, 0, nullptr); }, GL_NORMAL_ARRAY_TYPE, 1},
    {"enum.texcoord_pointer_type", [] { glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, nullptr); },
     GL_TEXTURE_COORD_ARRAY_TYPE, 1},
    {"enum.draw_arrays_mode", [] { glDrawArrays(0x0007 /* GL_QUADS */, 0, 0); }, GL_MATRIX_MODE, 1},
    {"enum.draw_elements_type", [] { glDrawElements(GL_TRIANGLES, 0, GL_BYTE, nullptr); }, GL_MATRIX_MODE, 1},
    {"enum.get", [] {
       GLint v[16];
       glGetIntegerv(kBadEnum, v);
     }, GL_MATRIX_MODE, 1},
    {"enum.get_string", [] { glGetString(kBadEnum); }, GL_MATRIX_MODE, 1},
    {"enum.read_pixels_format", [] {
       GLubyte p[16];
       glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, p);
     }, GL_PACK_ALIGNMENT, 1},
    {"enum.bind_buffer", [] { glBindBuffer(kBadEnum, 1); }, GL_ARRAY_BUFFER_BINDING, 1},
    {"enum.buffer_usage", [] {
       GLuint b = 0;
       glGenBuffers(1, &b);
       glBindBuffer(GL_ARRAY_BUFFER, b);
       glBufferData(GL_ARRAY_BUFFER, 4, nullptr, 0x88E0 /* GL_STREAM_DRAW: not in ES 1.1 */);
     }, GL_MATRIX_MODE, 1},
    {"enum.point_parameter", [] { glPointParameterf(GL_POINT_SIZE, 1); }, GL_POINT_SIZE_MIN, 1},
    {"enum.clip_plane", [] {
       const GLfloat eq[4] = {1, 0, 0, 0};
       glClipPlanef(GL_CLIP_PLANE0 + 32, eq);
     }, GL_MATRIX_MODE, 1},
    // GL_INVALID_VALUE
    {"value.viewport", [] { glViewport(0, 0, -1, 4); }, GL_VIEWPORT, 4},
    {"value.scissor", [] { glScissor(0, 0, 4, -1); }, GL_SCISSOR_BOX, 4},
    {"value.clear_mask", [] { glClear(0x00000001); }, GL_MATRIX_MODE, 1},
    {"value.draw_arrays_count", [] { glDrawArrays(GL_TRIANGLES, 0, -1); }, GL_MATRIX_MODE, 1},
    {"value.draw_elements_count", [] { glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_SHORT, nullptr); },
     GL_MATRIX_MODE, 1},
    {"value.line_width", [] { glLineWidth(0); }, GL_LINE_WIDTH, 1},
    {"value.point_size", [] { glPointSize(-1); }, GL_POINT_SIZE, 1},
    {"value.point_size_min", [] { glPointParameterf(GL_POINT_SIZE_MIN, -1); }, GL_POINT_SIZE_MIN, 1},
    {"value.point_fade", [] { glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1); }, GL_POINT_FADE_THRESHOLD_SIZE, 1},
    {"value.fog_density", [] { glFogf(GL_FOG_DENSITY, -1); }, GL_FOG_DENSITY, 1},
    {"value.spot_exponent", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129); }, GL_MATRIX_MODE, 1},
    {"value.spot_cutoff", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100); }, GL_MATRIX_MODE, 1},
    {"value.attenuation", [] { glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1); }, GL_MATRIX_MODE, 1},
    {"value.shininess", [] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 129); }, GL_MATRIX_MODE, 1},
    {"value.vertex_pointer_size", [] { glVertexPointer(1, GL_FLOAT, 0, nullptr); }, GL_VERTEX_ARRAY_SIZE, 1},
    {"value.color_pointer_size", [] { glColorPointer(3, GL_FLOAT, 0, nullptr); }, GL_COLOR_ARRAY_SIZE, 1},
    {"value.pointer_stride", [] { glVertexPointer(3, GL_FLOAT, -4, nullptr); }, GL_VERTEX_ARRAY_STRIDE, 1},
    {"value.pixel_store", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 3); }, GL_UNPACK_ALIGNMENT, 1},
    {"value.gen_textures", [] {
       GLuint t[1];
       glGenTextures(-1, t);
     }, GL_TEXTURE_BINDING_2D, 1},
    {"value.delete_textures", [] { glDeleteTextures(-1, nullptr); }, GL_TEXTURE_BINDING_2D, 1},
    {"value.tex_image_level", [] { glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); },
     GL_TEXTURE_BINDING_2D, 1},
    {"value.tex_image_border", [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); },
     GL_TEXTURE_BINDING_2D, 1},
    {"value.tex_image_size", [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); },
     GL_TEXTURE_BINDING_2D, 1},
    {"value.tex_image_too_large", [] {
       glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
     }, GL_TEXTURE_BINDING_2D, 1},
    {"value.read_pixels_size", [] {
       GLubyte p[16];
       glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
     }, GL_PACK_ALIGNMENT, 1},
    {"value.buffer_data_size", [] {
       GLuint b = 0;
       glGenBuffers(1, &b);
       glBindBuffer(GL_ARRAY_BUFFER, b);
       glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW);
     }, GL_MATRIX_MODE, 1},
    {"value.buffer_subdata_range", [] {
       GLuint b = 0;
       glGenBuffers(1, &b);
       glBindBuffer(GL_ARRAY_BUFFER, b);
       glBufferData(GL_ARRAY_BUFFER, 8, nullptr, GL_STATIC_DRAW);
       const GLubyte d[8] = {};
       glGetError();
       glBufferSubData(GL_ARRAY_BUFFER, 4, 8, d);
     }, GL_MATRIX_MODE, 1},
    // GL_INVALID_OPERATION
    {"operation.tex_image_format_mismatch", [] {
       glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
     }, GL_TEXTURE_BINDING_2D, 1},
    {"operation.tex_image_type_mismatch", [] {
       glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, nullptr);
     }, GL_TEXTURE_BINDING_2D, 1},
    {"operation.tex_subimage_undefined", [] {
       GLuint t = 0;
       glGenTextures(1, &t);
       glBindTexture(GL_TEXTURE_2D, t);
       const GLubyte p[4] = {};
       glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
     }, GL_MATRIX_MODE, 1},
    {"operation.tex_subimage_outside", [] {
       const GLubyte p[16] = {};
       glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
       glGetError();
       glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, p);
     }, GL_MATRIX_MODE, 1},
    {"operation.read_pixels_type", [] {
       GLubyte p[16];
       glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, p);
     }, GL_PACK_ALIGNMENT, 1},
};

// Stack overflow and underflow of every matrix stack: the error, and a depth
// that did not move.
void group_stacks() {
  const struct {
    const char* name;
    GLenum mode, depth, max;
  } stacks[] = {{"modelview", GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH},
                {"projection", GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH},
                {"texture", GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH}};
  // Depths print relative to the maximum, which is the implementation's
  // choice (and listed as such); the behaviour at the limit is not.
  auto depth_case = [](const std::string& name, GLenum depth, GLint max) {
    const GLenum e = glGetError();
    GLint d = -1;
    glGetIntegerv(depth, &d);
    emit(name.c_str(), "err=" + hex(e) + " depth=" + (d == max ? std::string("max") : std::to_string(d)) +
                           err_suffix());
  };
  for (const auto& s : stacks) {
    GLint max = 0;
    glGetIntegerv(s.max, &max);
    glMatrixMode(s.mode);
    glPopMatrix();
    depth_case(std::string(s.name) + ".underflow", s.depth, max);
    for (GLint i = 1; i < max; ++i) glPushMatrix();
    depth_case(std::string(s.name) + ".fill_to_max", s.depth, max);
    glTranslatef(1, 2, 3);
    glPushMatrix();
    depth_case(std::string(s.name) + ".overflow", s.depth, max);
    // The overflowing push must not have touched the top matrix either.
    get_f((std::string(s.name) + ".top_after_overflow").c_str(),
          s.mode == GL_MODELVIEW ? GL_MODELVIEW_MATRIX : s.mode == GL_PROJECTION ? GL_PROJECTION_MATRIX
                                                                                 : GL_TEXTURE_MATRIX, 16);
  }
  // Texture stacks are per unit.
  glActiveTexture(GL_TEXTURE1);
  get_i("texture_unit1_depth", GL_TEXTURE_STACK_DEPTH, 1);
}

void group_errors() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  for (const ErrorCall& c : kErrorCalls) {
    glGetError();
    c.call();
    error_case(c.name, c.state, c.count);
    // A call one stack accepts must not move the next cases' baseline.
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t);
  }
  // Only the first error is kept until glGetError reads it.
  glDepthFunc(GL_ADD);
  glViewport(0, 0, -1, -1);
  const GLenum first = glGetError();
  const GLenum second = glGetError();
  emit("sticky_first", "err=" + hex(first) + " then=" + hex(second));
}

// Valid calls that change nothing leave no error and the state as it was.
void group_noop() {
  glDisable(GL_BLEND);
  glDisable(GL_BLEND);
  glDepthFunc(GL_LESS);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDeleteTextures(0, nullptr);
  const GLuint zero = 0, unused = 777;
  glDeleteTextures(1, &zero);
  glDeleteTextures(1, &unused);
  glDeleteBuffers(1, &unused);
  glDrawArrays(GL_TRIANGLES, 0, 0);
  glFlush();
  glFinish();
  error_case("redundant_and_empty", GL_DEPTH_FUNC, 1);
  is_enabled("blend_after", GL_BLEND);
  emit("is_texture_unused", std::to_string(int(glIsTexture(unused))) + err_suffix());
  emit("is_buffer_zero", std::to_string(int(glIsBuffer(0))) + err_suffix());
}

void group_strings() {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  emit("version_prefix", std::string(version ? version : "(null)").substr(0, 16) + err_suffix());
  for (const char* e : {"GL_OES_read_format", "GL_OES_query_matrix", "GL_OES_matrix_get", "GL_OES_point_sprite",
                        "GL_OES_point_size_array", "GL_OES_draw_texture", "GL_OES_framebuffer_object",
                        "GL_OES_texture_env_crossbar", "GL_OES_blend_subtract", "GL_OES_blend_func_separate",
                        "GL_OES_blend_equation_separate", "GL_OES_stencil_wrap", "GL_OES_texture_cube_map",
                        "GL_OES_compressed_ETC1_RGB8_texture", "GL_OES_packed_depth_stencil",
                        "GL_OES_element_index_uint", "GL_OES_matrix_palette", "GL_OES_compressed_paletted_texture",
                        "GL_OES_fixed_point", "GL_OES_single_precision"})
    emit(e, std::string("listed=") + (has_extension(e) ? "1" : "0"));
  // Every entry point an extension we list needs must be fetchable.
  const struct {
    const char* ext;
    const void* fn;
    const char* fn_name;
  } fns[] = {{"GL_OES_draw_texture", reinterpret_cast<const void*>(ext.glDrawTexiOES), "glDrawTexiOES"},
             {"GL_OES_framebuffer_object", reinterpret_cast<const void*>(ext.glGenFramebuffersOES), "glGenFramebuffersOES"},
             {"GL_OES_blend_subtract", reinterpret_cast<const void*>(ext.glBlendEquationOES), "glBlendEquationOES"},
             {"GL_OES_blend_func_separate", reinterpret_cast<const void*>(ext.glBlendFuncSeparateOES), "glBlendFuncSeparateOES"},
             {"GL_OES_query_matrix", reinterpret_cast<const void*>(ext.glQueryMatrixxOES), "glQueryMatrixxOES"},
             {"GL_OES_texture_cube_map", reinterpret_cast<const void*>(ext.glTexGeniOES), "glTexGeniOES"}};
  for (const auto& f : fns)
    emit((std::string("proc.") + f.fn_name).c_str(),
         std::string("usable=") + (!has_extension(f.ext) || f.fn ? "1" : "0"));
  for (GLenum n : {GL_VENDOR, GL_RENDERER, GL_EXTENSIONS})
    emit(("non_null." + hex(n)).c_str(), std::string(glGetString(n) ? "1" : "0") + err_suffix());
}

// glIs* of generated, bound and unused names.
void group_names() {
  GLuint t = 0;
  glGenTextures(1, &t);
  emit("is_texture_generated_unbound", std::to_string(int(glIsTexture(t))) + err_suffix());
  glBindTexture(GL_TEXTURE_2D, t);
  emit("is_texture_bound", std::to_string(int(glIsTexture(t))) + err_suffix());
  GLuint b = 0;
  glGenBuffers(1, &b);
  emit("is_buffer_generated_unbound", std::to_string(int(glIsBuffer(b))) + err_suffix());
  glBindBuffer(GL_ARRAY_BUFFER, b);
  emit("is_buffer_bound", std::to_string(int(glIsBuffer(b))) + err_suffix());
}

void group_texture_queries() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
                   GL_GENERATE_MIPMAP}) {
    GLint v = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, p, &v);
    emit(("tex_parameter." + hex(p)).c_str(), std::to_string(v) + err_suffix());
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2);
  const GLfloat env_color[4] = {0.25f, 0.5f, 0.75f, 1};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  for (GLenum p : {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SRC0_RGB, GL_SRC1_RGB, GL_SRC2_RGB,
                   GL_OPERAND0_RGB, GL_OPERAND2_RGB, GL_SRC0_ALPHA, GL_OPERAND0_ALPHA, GL_RGB_SCALE, GL_ALPHA_SCALE}) {
    GLfloat v = -1;
    glGetTexEnvfv(GL_TEXTURE_ENV, p, &v);
    emit(("tex_env." + hex(p)).c_str(), floats(&v, 1) + err_suffix());
  }
  GLfloat c[4] = {};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  emit("tex_env.color", floats(c, 4) + err_suffix());
}

void group_buffer_queries() {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 48, nullptr, GL_DYNAMIC_DRAW);
  for (GLenum p : {GL_BUFFER_SIZE, GL_BUFFER_USAGE}) {
    GLint v = -1;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, p, &v);
    emit(("buffer_parameter." + hex(p)).c_str(), std::to_string(v) + err_suffix());
  }
  static const GLfloat verts[3] = {};
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glVertexPointer(3, GL_FLOAT, 0, verts);
  void* p = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  emit("pointer_round_trip", std::string(p == verts ? "same" : "different") + err_suffix());
}

void group_lighting_queries() {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 1, 0);
  const GLfloat pos[4] = {1, 0, 0, 1}, dir[3] = {0, 0, -1};
  glLightfv(GL_LIGHT2, GL_POSITION, pos);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 128);
  glLightx(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 1 << 15);
  for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                   GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION}) {
    GLfloat v[4] = {-9, -9, -9, -9};
    glGetLightfv(GL_LIGHT2, p, v);
    emit(("light2." + hex(p)).c_str(), floats(v, 4) + err_suffix());
    glGetLightfv(GL_LIGHT0, p, v);
    emit(("light0." + hex(p)).c_str(), floats(v, 4) + err_suffix());
  }
  const GLfloat spec[4] = {0.5f, 0.25f, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
    GLfloat v[4] = {-9, -9, -9, -9};
    glGetMaterialfv(GL_FRONT, p, v);
    emit(("material." + hex(p)).c_str(), floats(v, 4) + err_suffix());
  }
}

// The fixed-point entry points and queries: set by x, read back by f and x.
void group_fixed() {
  glClearColorx(1 << 15, 1 << 14, 1 << 16, 3 << 16);  // alpha 3.0 clamps to 1
  get_f("clear_color_x", GL_COLOR_CLEAR_VALUE, 4);
  glAlphaFuncx(GL_LESS, 1 << 15);
  get_f("alpha_ref_x", GL_ALPHA_TEST_REF, 1);
  glLineWidthx(5 << 15);
  get_f("line_width_x", GL_LINE_WIDTH, 1);
  glPointSizex(3 << 16);
  get_f("point_size_x", GL_POINT_SIZE, 1);
  glDepthRangex(1 << 14, 3 << 14);
  get_f("depth_range_x", GL_DEPTH_RANGE, 2);
  glFogx(GL_FOG_MODE, GL_LINEAR);
  glFogx(GL_FOG_END, 10 << 16);
  get_f("fog_end_x", GL_FOG_END, 1);
  get_i("fog_mode_x", GL_FOG_MODE, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatex(1 << 16, 2 << 16, 3 << 16);
  glRotatex(90 << 16, 0, 0, 1 << 16);
  glScalex(2 << 16, 2 << 16, 2 << 16);
  get_f("modelview_x", GL_MODELVIEW_MATRIX, 16);
  GLfixed fx[16] = {};
  glGetFixedv(GL_MODELVIEW_MATRIX, fx);
  GLint as_int[16];
  for (int i = 0; i < 16; ++i) as_int[i] = fx[i];
  emit("get_fixed_modelview", ints(as_int, 16) + err_suffix());
  glGetFixedv(GL_DEPTH_RANGE, fx);
  emit("get_fixed_depth_range", ints(fx, 2) + err_suffix());
  if (ext.glQueryMatrixxOES) {
    GLfixed mantissa[16];
    GLint exponent[16];
    const GLbitfield status = ext.glQueryMatrixxOES(mantissa, exponent);
    // The mantissa/exponent split is the implementation's choice; the value is not.
    GLfloat value[16];
    for (int i = 0; i < 16; ++i) value[i] = std::ldexp(static_cast<float>(mantissa[i]) / 65536.0f, exponent[i]);
    emit("query_matrix_x", "status=" + std::to_string(status) + " m=" + floats(value, 16) + err_suffix());
  }
  // OES_matrix_get: the bits of the float matrix, exactly.
  GLint bits[16] = {};
  GLfloat matrix[16] = {};
  glGetFloatv(GL_MODELVIEW_MATRIX, matrix);
  glGetIntegerv(GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, bits);
  const GLenum e = glGetError();
  emit("matrix_float_as_int_bits",
       e ? "err=" + hex(e) : std::string(std::memcmp(bits, matrix, sizeof bits) == 0 ? "same_bits" : "different"));
}

void group_fbo() {
  if (!ext.glGenFramebuffersOES) {
    emit("available", "0");
    return;
  }
  GLuint fb = 0, rb = 0, tex = 0;
  ext.glGenFramebuffersOES(1, &fb);
  ext.glBindFramebufferOES(GL_FRAMEBUFFER_OES, fb);
  emit("status_empty", hex(ext.glCheckFramebufferStatusOES(GL_FRAMEBUFFER_OES)) + err_suffix());
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  ext.glFramebufferTexture2DOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES, GL_TEXTURE_2D, tex, 0);
  emit("status_color_texture", hex(ext.glCheckFramebufferStatusOES(GL_FRAMEBUFFER_OES)) + err_suffix());
  ext.glGenRenderbuffersOES(1, &rb);
  ext.glBindRenderbufferOES(GL_RENDERBUFFER_OES, rb);
  ext.glRenderbufferStorageOES(GL_RENDERBUFFER_OES, GL_DEPTH24_STENCIL8_OES, 32, 32);
  ext.glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_DEPTH_ATTACHMENT_OES, GL_RENDERBUFFER_OES, rb);
  ext.glFramebufferRenderbufferOES(GL_FRAMEBUFFER_OES, GL_STENCIL_ATTACHMENT_OES, GL_RENDERBUFFER_OES, rb);
  emit("status_packed_depth_stencil", hex(ext.glCheckFramebufferStatusOES(GL_FRAMEBUFFER_OES)) + err_suffix());
  for (GLenum p : {GL_RENDERBUFFER_WIDTH_OES, GL_RENDERBUFFER_HEIGHT_OES, GL_RENDERBUFFER_INTERNAL_FORMAT_OES,
                   GL_RENDERBUFFER_DEPTH_SIZE_OES, GL_RENDERBUFFER_STENCIL_SIZE_OES}) {
    GLint v = -1;
    ext.glGetRenderbufferParameterivOES(GL_RENDERBUFFER_OES, p, &v);
    emit(("renderbuffer." + hex(p)).c_str(), std::to_string(v) + err_suffix());
  }
  GLint type = -1, name = -1;
  ext.glGetFramebufferAttachmentParameterivOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES,
                                               GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_OES, &type);
  ext.glGetFramebufferAttachmentParameterivOES(GL_FRAMEBUFFER_OES, GL_COLOR_ATTACHMENT0_OES,
                                               GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_OES, &name);
  emit("attachment0", "type=" + hex(static_cast<unsigned>(type)) + " same_name=" + std::to_string(name == GLint(tex)) +
                          err_suffix());
  get_i("binding", GL_FRAMEBUFFER_BINDING_OES, 1);
  emit("is_framebuffer", std::to_string(int(ext.glIsFramebufferOES(fb))) + err_suffix());
  ext.glBindFramebufferOES(GL_FRAMEBUFFER_OES, 0);
  ext.glDeleteFramebuffersOES(1, &fb);
  emit("is_framebuffer_deleted", std::to_string(int(ext.glIsFramebufferOES(fb))) + err_suffix());
  ext.glBindFramebufferOES(kBadEnum, 0);
  error_only("bind_bad_target");
}

void group_compressed_formats() {
  GLint n = 0;
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
  GLint formats[64] = {};
  if (n > 0 && n <= 64) glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, formats);
  // Which of the formats the issue requires are listed (others are the
  // implementation's business: Mesa also lists S3TC).
  for (GLenum f : {GL_PALETTE4_RGB8_OES, GL_PALETTE4_RGBA8_OES, GL_PALETTE4_R5_G6_B5_OES, GL_PALETTE4_RGBA4_OES,
                   GL_PALETTE4_RGB5_A1_OES, GL_PALETTE8_RGB8_OES, GL_PALETTE8_RGBA8_OES, GL_PALETTE8_R5_G6_B5_OES,
                   GL_PALETTE8_RGBA4_OES, GL_PALETTE8_RGB5_A1_OES, GL_ETC1_RGB8_OES}) {
    bool listed = false;
    for (GLint i = 0; i < n && i < 64; ++i) listed = listed || formats[i] == GLint(f);
    emit(("listed." + hex(f)).c_str(), listed ? "1" : "0");
  }
  // Compressed sub-images of paletted textures are INVALID_OPERATION.
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  GLubyte data[16 * 4 + 8] = {};
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGBA8_OES, 4, 4, 0, sizeof data, data);
  error_only("paletted_upload");
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_PALETTE4_RGBA8_OES, 8, data);
  error_only("paletted_subimage");
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGBA8_OES, 4, 4, 0, 7, data);
  error_only("paletted_bad_size");
}

// EGL answers: errors of each class, config attributes, surfaces, contexts.
void emit_egl(const char* name, EGLBoolean ok) {
  emit(name, "ok=" + std::to_string(int(ok)) + " egl_err=" + hex(static_cast<unsigned>(eglGetError())));
}

void group_egl() {
  emit_egl("initialize_bad_display", eglInitialize(reinterpret_cast<EGLDisplay>(0x1234), nullptr, nullptr));
  const EGLDisplay d = open_display();
  emit("display_opened", d != EGL_NO_DISPLAY ? "1" : "0");
  if (d == EGL_NO_DISPLAY) return;
  EGLint major = 0, minor = 0;
  emit_egl("initialize_again", eglInitialize(d, &major, &minor));
  emit("version_at_least_1_4", std::to_string(major > 1 || (major == 1 && minor >= 4)));
  const char* apis = eglQueryString(d, EGL_CLIENT_APIS);
  emit("client_apis_has_es", std::string(apis && std::strstr(apis, "OpenGL_ES") ? "1" : "0"));
  const char* exts = eglQueryString(d, EGL_EXTENSIONS);
  emit("has_surfaceless_context", std::string(exts && std::strstr(exts, "EGL_KHR_surfaceless_context") ? "1" : "0"));
  emit_egl("query_string_bad_name", eglQueryString(d, 0x1234) != nullptr);
  for (Config c : {Config::kRgba8888Z24S8, Config::kRgba8888, Config::kRgb565Z24S8, Config::kRgb565}) {
    const EGLConfig cfg = find_config(d, c);
    std::string a = cfg ? "found" : "missing";
    if (cfg)
      for (EGLint attr : {EGL_BUFFER_SIZE, EGL_RED_SIZE, EGL_ALPHA_SIZE, EGL_DEPTH_SIZE, EGL_STENCIL_SIZE,
                          EGL_SAMPLES, EGL_SAMPLE_BUFFERS}) {
        EGLint v = -1;
        eglGetConfigAttrib(d, cfg, attr, &v);
        a += " " + std::to_string(v);
      }
    emit((std::string("config.") + config_name(c)).c_str(), a);
  }
  const EGLConfig cfg = find_config(d, Config::kRgba8888Z24S8);
  EGLint v = 0;
  emit_egl("config_attrib_bad", eglGetConfigAttrib(d, cfg, 0x1234, &v));
  EGLint count = -1;
  const EGLint bad_attribs[] = {0x1234, 1, EGL_NONE};
  emit_egl("choose_bad_attrib", eglChooseConfig(d, bad_attribs, nullptr, 0, &count));
  emit_egl("get_configs_null_count", eglGetConfigs(d, nullptr, 0, nullptr));
  const EGLint pb[] = {EGL_WIDTH, 40, EGL_HEIGHT, 24, EGL_NONE};
  const EGLSurface s = eglCreatePbufferSurface(d, cfg, pb);
  emit_egl("pbuffer_created", s != EGL_NO_SURFACE);
  EGLint w = 0, h = 0;
  eglQuerySurface(d, s, EGL_WIDTH, &w);
  eglQuerySurface(d, s, EGL_HEIGHT, &h);
  emit("pbuffer_size", std::to_string(w) + "x" + std::to_string(h));
  const EGLint bad_pb[] = {EGL_WIDTH, -1, EGL_HEIGHT, 24, EGL_NONE};
  emit_egl("pbuffer_negative", eglCreatePbufferSurface(d, cfg, bad_pb) != EGL_NO_SURFACE);
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint es1[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  const EGLint bad_ctx[] = {0x1234, 1, EGL_NONE};
  emit_egl("context_bad_attrib", eglCreateContext(d, cfg, EGL_NO_CONTEXT, bad_ctx) != EGL_NO_CONTEXT);
  const EGLContext ctx = eglCreateContext(d, cfg, EGL_NO_CONTEXT, es1);
  emit_egl("context_created", ctx != EGL_NO_CONTEXT);
  emit_egl("make_current_bad_surface",
           eglMakeCurrent(d, reinterpret_cast<EGLSurface>(0x4321), reinterpret_cast<EGLSurface>(0x4321), ctx));
  emit_egl("make_current_surfaceless", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx));
  emit_egl("make_current", eglMakeCurrent(d, s, s, ctx));
  emit("current_context_is_ours", std::to_string(eglGetCurrentContext() == ctx));
  emit("current_draw_surface", std::to_string(eglGetCurrentSurface(EGL_DRAW) == s));
  emit_egl("swap_interval", eglSwapInterval(d, 0));
  emit_egl("swap_pbuffer", eglSwapBuffers(d, s));
  emit_egl("destroy_surface_bad", eglDestroySurface(d, reinterpret_cast<EGLSurface>(0x4321)));
  emit("proc_null_for_unknown", std::to_string(eglGetProcAddress("glNotAFunctionOES") == nullptr));
  emit_egl("release", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  emit_egl("destroy_context", eglDestroyContext(d, ctx));
  emit_egl("destroy_surface", eglDestroySurface(d, s));
  emit_egl("terminate", eglTerminate(d));
  emit_egl("choose_after_terminate", eglChooseConfig(d, nullptr, nullptr, 0, &count));
}

struct Group {
  const char* name;
  const char* features;  // space-separated ids of conform_features.h
  void (*run)();
  bool needs_context;
};

const Group kGroups[] = {
    {"initial", "queries oes_read_format", group_initial_state, true},
    {"set", "queries hints sample_coverage", group_set_state, true},
    {"stack", "matrix_stack errors", group_stacks, true},
    {"error", "errors", group_errors, true},
    {"noop", "errors hints", group_noop, true},
    {"strings", "queries", group_strings, true},
    {"names", "queries", group_names, true},
    {"textures", "queries tex_params tex_env", group_texture_queries, true},
    {"buffers", "queries buffer_objects", group_buffer_queries, true},
    {"lighting", "queries light_spot light_point", group_lighting_queries, true},
    {"fixed", "queries transform oes_query_matrix oes_matrix_get", group_fixed, true},
    {"fbo", "oes_fbo oes_packed_depth_stencil", group_fbo, true},
    {"compressed", "tex_paletted oes_etc1 errors", group_compressed_formats, true},
    {"egl", "egl_display egl_configs egl_pbuffer egl_surfaceless egl_context egl_misc", group_egl, false},
};

// In the child: one group on a fresh context, answers to `path`.
int run_group(const Group& g, const std::string& path) {
  g_out = std::fopen(path.c_str(), "w");
  if (!g_out) return 1;
  setvbuf(g_out, nullptr, _IOLBF, 0);  // a crash keeps the answers before it
  g_group = g.name;
  EglSession s;
  if (g.needs_context) {
    if (!open_session(Config::kRgba8888Z24S8, 64, 64, &s)) return 1;
    load_ext_functions();
    glGetError();
  }
  g.run();
  std::fclose(g_out);
  return 0;
}

}  // namespace
}  // namespace conform

int main(int argc, char** argv) {
  using namespace conform;
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    for (const Group& g : kGroups) std::printf("%s\t%s\n", g.name, g.features);
    return 0;
  }
  if (argc != 3 || std::strcmp(argv[1], "--out") != 0) {
    std::fprintf(stderr, "usage: conform-api --out FILE | --list\n");
    return 2;
  }
  const std::string out = argv[2];
  FILE* all = std::fopen(out.c_str(), "w");
  if (!all) return 2;
  for (const Group& g : kGroups) {
    const std::string part = out + "." + g.name;
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) _exit(run_group(g, part));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    // Whatever the group answered before a crash still counts; the cases
    // after it are missing and conform-compare reports them.
    if (FILE* in = std::fopen(part.c_str(), "r")) {
      char line[4096];
      while (std::fgets(line, sizeof line, in)) std::fputs(line, all);
      std::fclose(in);
      std::remove(part.c_str());
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      std::fprintf(stderr, "conform-api: group %s did not finish (status 0x%x)\n", g.name, status);
  }
  std::fclose(all);
  return 0;
}
