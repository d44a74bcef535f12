// OES_draw_texture: glDrawTex{s,i,x,f}{,v}OES draw a window-aligned
// rectangle at (x, y) of width x height pixels, textured by every enabled
// unit through its texture's crop rectangle (GL_TEXTURE_CROP_RECT_OES,
// texels of level 0) and coloured with the current colour; no transform,
// lighting, clipping or culling, but every fragment operation applies.
// Window depth is z clamped to [0, 1] and mapped into the depth range. The
// fog distance is 0 (the extension leaves it to the implementation; there
// is no vertex to measure from).
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>

#include "context.h"
#include "fbo.h"
#include "primitives.h"
#include "setters.h"

namespace gles {

namespace {

void draw_texture(Context& ctx, float x, float y, float z, float w, float h) {
  if (!(w > 0.0f) || !(h > 0.0f)) return set_error(ctx, GL_INVALID_VALUE);
  if (!framebuffer_ready(ctx)) return set_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION_OES);
  if (!has_draw_target(ctx)) return;
  validate(ctx);
  ddi::Vertex v{};
  const float zc = clamp_unit(z);
  v.z = ctx.viewport.near_z + zc * (ctx.viewport.far_z - ctx.viewport.near_z);
  v.inv_w = 1.0f;
  for (int c = 0; c < 4; ++c) v.color[c] = clamp_unit(ctx.current.color[c]);
  v.fog = ctx.fog.mode == GL_LINEAR ? clamp_unit(ctx.derived.fog_end * ctx.derived.fog_scale) : 1.0f;
  ddi::Vertex corner[4] = {v, v, v, v};
  const float xs[4] = {x, x + w, x + w, x}, ys[4] = {y, y, y + h, y + h};
  for (int k = 0; k < 4; ++k) {
    corner[k].x = xs[k];
    corner[k].y = ys[k];
  }
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    if (!ctx.derived.tex_active[u]) continue;
    const TextureObject& t = ctx.texture.object[ctx.texture.unit[u].bound];
    const auto tw = static_cast<float>(1u << t.log2_w), th = static_cast<float>(1u << t.log2_h);
    const GLint* crop = t.crop_rect;
    const float s0 = static_cast<float>(crop[0]) / tw, s1 = static_cast<float>(crop[0] + crop[2]) / tw;
    const float t0 = static_cast<float>(crop[1]) / th, t1 = static_cast<float>(crop[1] + crop[3]) / th;
    const float s[4] = {s0, s1, s1, s0}, tt[4] = {t0, t0, t1, t1};
    for (int k = 0; k < 4; ++k) {
      corner[k].tex[u][0] = s[k];
      corner[k].tex[u][1] = tt[k];
      corner[k].tex[u][2] = 0.0f;
      corner[k].tex[u][3] = 1.0f;
    }
  }
  emit_quad(ctx, corner[0], corner[1], corner[2], corner[3]);
  ctx.draws_since_finish = true;
}

void draw_texture_ctx(float x, float y, float z, float w, float h) {
  GLES_CONTEXT_OR_RETURN();
  draw_texture(*ctx, x, y, z, w, h);
}

template <typename T>
void draw_texture_v(const T* c, float scale) {
  GLES_CONTEXT_OR_RETURN();  // before reading c: without a context the call does nothing
  draw_texture(*ctx, static_cast<float>(c[0]) * scale, static_cast<float>(c[1]) * scale,
               static_cast<float>(c[2]) * scale, static_cast<float>(c[3]) * scale, static_cast<float>(c[4]) * scale);
}

constexpr float kFixed = 1.0f / 65536.0f;

}  // namespace

}  // namespace gles

extern "C" {

GL_API void GL_APIENTRY glDrawTexsOES(GLshort x, GLshort y, GLshort z, GLshort width, GLshort height) {
  gles::draw_texture_ctx(x, y, z, width, height);
}
GL_API void GL_APIENTRY glDrawTexiOES(GLint x, GLint y, GLint z, GLint width, GLint height) {
  gles::draw_texture_ctx(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                         static_cast<float>(width), static_cast<float>(height));
}
GL_API void GL_APIENTRY glDrawTexxOES(GLfixed x, GLfixed y, GLfixed z, GLfixed width, GLfixed height) {
  gles::draw_texture_ctx(gles::fixed_to_float(x), gles::fixed_to_float(y), gles::fixed_to_float(z),
                         gles::fixed_to_float(width), gles::fixed_to_float(height));
}
GL_API void GL_APIENTRY glDrawTexfOES(GLfloat x, GLfloat y, GLfloat z, GLfloat width, GLfloat height) {
  gles::draw_texture_ctx(x, y, z, width, height);
}
GL_API void GL_APIENTRY glDrawTexsvOES(const GLshort* coords) { gles::draw_texture_v(coords, 1.0f); }
GL_API void GL_APIENTRY glDrawTexivOES(const GLint* coords) { gles::draw_texture_v(coords, 1.0f); }
GL_API void GL_APIENTRY glDrawTexxvOES(const GLfixed* coords) { gles::draw_texture_v(coords, gles::kFixed); }
GL_API void GL_APIENTRY glDrawTexfvOES(const GLfloat* coords) { gles::draw_texture_v(coords, 1.0f); }

}  // extern "C"
