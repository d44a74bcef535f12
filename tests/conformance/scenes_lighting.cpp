// Lighting scenes: a tessellated sphere (or a strip seen from both sides)
// lit per vertex with each feature of the GLES 1.1 lighting model.
//
// Every lit colour stays below 1 per channel: ES 1.1 clamps colours per
// vertex after lighting (ours does), while llvmpipe interpolates the
// unclamped vertex colours and clamps per fragment, so a saturated
// highlight would compare the clamp placement, not the lighting.
#include <vector>

#include "scene_util.h"

namespace conform {
namespace {

void lit_setup(const Frame& f) {
  clear_frame(0.05f, 0.05f, 0.1f);
  perspective(f, 40, 1, 10);
  glTranslatef(0, 0, -3.2f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
}

void light_color(GLenum light, GLenum pname, float r, float g, float b) {
  const GLfloat c[] = {r, g, b, 1};
  glLightfv(light, pname, c);
}

void material(GLenum pname, float r, float g, float b, float a = 1) {
  const GLfloat c[] = {r, g, b, a};
  glMaterialfv(GL_FRONT_AND_BACK, pname, c);
}

void light_position(GLenum light, float x, float y, float z, float w) {
  const GLfloat p[] = {x, y, z, w};
  glLightfv(light, GL_POSITION, p);
}

void directional_diffuse(const Frame& f) {
  lit_setup(f);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 1, 1, 1, 0);
  material(GL_DIFFUSE, 0.9f, 0.5f, 0.2f);
  draw_sphere();
}

void specular_shininess(const Frame& f) {
  lit_setup(f);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, -1, 1, 2, 0);
  light_color(GL_LIGHT0, GL_SPECULAR, 1, 1, 1);
  material(GL_DIFFUSE, 0.2f, 0.3f, 0.5f);
  material(GL_SPECULAR, 0.45f, 0.45f, 0.45f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);
  draw_sphere(40, 28);
}

void specular_low_shininess(const Frame& f) {
  lit_setup(f);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 1, 0.5f, 1, 0);
  light_color(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.5f);
  material(GL_DIFFUSE, 0.5f, 0.1f, 0.1f);
  material(GL_SPECULAR, 0.5f, 0.5f, 0.5f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 5);
  draw_sphere();
}

void point_attenuation(const Frame& f) {
  lit_setup(f);
  glEnable(GL_LIGHT1);
  light_position(GL_LIGHT1, 0.8f, 0.3f, 1.2f, 1);  // in eye space after the translate
  light_color(GL_LIGHT1, GL_DIFFUSE, 1, 1, 0.8f);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.4f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.6f);
  material(GL_DIFFUSE, 0.8f, 0.8f, 0.8f);
  draw_sphere();
}

void spot(const Frame& f, float cutoff, float exponent) {
  lit_setup(f);
  glEnable(GL_LIGHT2);
  light_position(GL_LIGHT2, 0, 0, 2.5f, 1);
  const GLfloat dir[] = {0.15f, 0.1f, -1};
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, cutoff);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, exponent);
  light_color(GL_LIGHT2, GL_DIFFUSE, 1, 0.9f, 0.6f);
  material(GL_DIFFUSE, 0.9f, 0.9f, 0.9f);
  draw_sphere(48, 32);
}
void spot_cutoff(const Frame& f) { spot(f, 25, 2); }
void spot_exponent_128(const Frame& f) { spot(f, 90, 128); }

void eight_lights(const Frame& f) {
  lit_setup(f);
  for (int i = 0; i < 8; ++i) {
    const GLenum l = GL_LIGHT0 + static_cast<GLenum>(i);
    glEnable(l);
    const float a = 0.785398f * static_cast<float>(i);
    light_position(l, std::cos(a), std::sin(a), 0.6f, i % 2 ? 0.0f : 1.0f);
    light_color(l, GL_DIFFUSE, (i & 1) ? 0.2f : 0.04f, (i & 2) ? 0.2f : 0.04f, (i & 4) ? 0.2f : 0.04f);
    light_color(l, GL_SPECULAR, 0.06f, 0.06f, 0.06f);
    light_color(l, GL_AMBIENT, 0.02f, 0.02f, 0.02f);
  }
  material(GL_DIFFUSE, 1, 1, 1);
  material(GL_SPECULAR, 0.5f, 0.5f, 0.5f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  draw_sphere();
}

// A folded strip drawn twice: the lower copy mirrored in y, which flips
// its winding, so one copy is front-facing and the other back-facing.
// Two-sided lighting lights back faces with the flipped normal; one-sided
// lights them with the front normal as given.
void two_side(const Frame& f, bool on) {
  lit_setup(f);
  // Orthographic: lighting does not depend on the projection (ES has no
  // local viewer), and affine triangles keep colour interpolation out of it.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(-1.5f, 1.5f, -1.5f, 1.5f, -5, 5);
  glMatrixMode(GL_MODELVIEW);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, on ? 1.0f : 0.0f);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 0.3f, 0.2f, 1, 0);
  material(GL_DIFFUSE, 0.9f, 0.6f, 0.3f);  // ES 1.1 has one material for both faces
  const GLfloat v[] = {-1.2f, -1, 0.5f, -1.2f, 1, 0.5f, 0, -1, -0.5f, 0, 1, -0.5f, 1.2f, -1, 0.5f, 1.2f, 1, 0.5f};
  const GLfloat n[] = {0.6f, 0, 0.8f, 0.6f, 0, 0.8f, 0, 0, 1, 0, 0, 1, -0.6f, 0, 0.8f, -0.6f, 0, 0.8f};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v);
  glNormalPointer(GL_FLOAT, 0, n);
  glRotatef(20, 0, 1, 0);
  for (float mirror : {1.0f, -1.0f}) {
    glPushMatrix();
    glTranslatef(0, 0.55f * mirror, 0);
    glScalef(1, 0.45f * mirror, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    glPopMatrix();
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}
void two_side_on(const Frame& f) { two_side(f, true); }
void two_side_off(const Frame& f) { two_side(f, false); }

// COLOR_MATERIAL: the current colour (here per vertex) is ambient and diffuse.
void color_material(const Frame& f) {
  lit_setup(f);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 0.5f, 1, 1, 0);
  light_color(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f);
  glEnable(GL_COLOR_MATERIAL);
  std::vector<GLubyte> colors;
  for (int j = 0; j <= 16; ++j)
    for (int i = 0; i <= 24; ++i)
      colors.insert(colors.end(), {static_cast<GLubyte>(i * 8), static_cast<GLubyte>(j * 12), 128, 255});
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors.data());
  draw_sphere(24, 16);
  glDisableClientState(GL_COLOR_ARRAY);
}

void model_ambient_emission(const Frame& f) {
  lit_setup(f);
  const GLfloat ambient[] = {0.4f, 0.1f, 0.3f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 1, 0, 0.5f, 0);
  material(GL_AMBIENT, 0.8f, 1, 0.5f);
  material(GL_DIFFUSE, 0.3f, 0.3f, 0.3f);
  material(GL_EMISSION, 0.1f, 0.2f, 0);
  draw_sphere();
}

// A sphere scaled by 0.4 in the modelview: unnormalized normals shrink the
// diffuse term; NORMALIZE and RESCALE_NORMAL restore unit length.
void scaled_sphere(const Frame& f, GLenum fix) {
  lit_setup(f);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 0, 1, 1, 0);
  material(GL_DIFFUSE, 0.45f, 0.35f, 0.2f);  // doubled by the unnormalized normals: still < 1
  if (fix) glEnable(fix);
  glScalef(2.5f, 2.5f, 2.5f);
  glPushMatrix();
  glScalef(0.4f, 0.4f, 0.4f);
  glTranslatef(-0.55f, 0, 0);
  glScalef(0.5f, 0.5f, 0.5f);
  draw_sphere();
  glPopMatrix();
  glPushMatrix();
  glScalef(0.2f, 0.2f, 0.2f);
  glTranslatef(1.1f, 0, 0);
  draw_sphere();
  glPopMatrix();
}
void normalize(const Frame& f) { scaled_sphere(f, GL_NORMALIZE); }
void rescale_normal(const Frame& f) { scaled_sphere(f, GL_RESCALE_NORMAL); }
void unnormalized(const Frame& f) { scaled_sphere(f, 0); }

// The same lit sphere set up by the fixed-point entry points.
void lighting_fixed(const Frame& f) {
  lit_setup(f);
  glEnable(GL_LIGHT0);
  const GLfixed pos[] = {65536, 65536, 65536, 0};
  glLightxv(GL_LIGHT0, GL_POSITION, pos);
  const GLfixed diffuse[] = {39321, 29491, 6553, 65536};
  glMaterialxv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  const GLfixed spec[] = {19660, 19660, 19660, 65536};
  glMaterialxv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  const GLfixed white[] = {65536, 65536, 65536, 65536};
  glLightxv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, 30 << 16);
  const GLfixed ambient[] = {13107, 13107, 19660, 65536};
  glLightModelxv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glNormal3x(0, 0, 65536);
  draw_sphere();
}

void lit_flat(const Frame& f) {
  lit_setup(f);
  glShadeModel(GL_FLAT);
  glEnable(GL_LIGHT0);
  light_position(GL_LIGHT0, 1, 1, 1, 0);
  material(GL_DIFFUSE, 0.3f, 0.9f, 0.5f);
  draw_sphere(12, 8);
}

const Scene kScenes[] = {
    {.name = "light_directional", .features = "light_directional", .draw = directional_diffuse, .tolerance = &kLit},
    {.name = "light_specular_128", .features = "light_directional light_model_ambient", .draw = specular_shininess,
     .tolerance = &kLit},
    {.name = "light_specular_low", .features = "light_directional light_model_ambient",
     .draw = specular_low_shininess, .tolerance = &kLit},
    {.name = "light_point_attenuation", .features = "light_point", .draw = point_attenuation, .tolerance = &kLit},
    {.name = "light_spot_cutoff", .features = "light_spot", .draw = spot_cutoff, .tolerance = &kLit},
    {.name = "light_spot_exponent_128", .features = "light_spot", .draw = spot_exponent_128, .tolerance = &kLit},
    {.name = "light_eight", .features = "light_eight light_point light_directional", .draw = eight_lights,
     .tolerance = &kLit},
    {.name = "light_two_side", .features = "light_two_side", .draw = two_side_on, .tolerance = &kLit},
    {.name = "light_one_side_back", .features = "light_two_side", .draw = two_side_off, .tolerance = &kLit},
    {.name = "light_color_material", .features = "color_material", .draw = color_material, .tolerance = &kLit},
    {.name = "light_model_ambient", .features = "light_model_ambient", .draw = model_ambient_emission,
     .tolerance = &kLit},
    {.name = "light_normalize", .features = "normalize", .draw = normalize, .tolerance = &kLit},
    {.name = "light_rescale_normal", .features = "normalize", .draw = rescale_normal, .tolerance = &kLit},
    {.name = "light_unnormalized", .features = "normalize", .draw = unnormalized, .tolerance = &kLit},
    {.name = "light_fixed_api", .features = "light_directional light_model_ambient", .draw = lighting_fixed,
     .tolerance = &kLit},
    {.name = "light_flat_shaded", .features = "light_directional shade_model", .draw = lit_flat,
     .tolerance = &kLit},
};

}  // namespace

std::span<const Scene> lighting_scenes() { return kScenes; }

}  // namespace conform
