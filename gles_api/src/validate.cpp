// validate(): derived state from the dirty groups only (softpipe's
// sp_state_derived.c in shape). Matrices give the MVP and normal matrix, the
// viewport the window transform, lighting its products, and the fragment
// groups the ddi::RasterState; the driver then writes only the registers
// whose value changed. Triangles already batched were built under the old
// state, so they go to the driver before the new state does.
#include "context.h"
#include "fbo.h"
#include "geometry.h"
#include "gles_api/lighting.h"
#include "hw_regs/texture_layout.h"
#include "texture.h"
#include "tnl.h"

namespace gles {

namespace em = hw::emdavid;

namespace {

em::CompareFunc compare_func(GLenum f) { return static_cast<em::CompareFunc>(f - GL_NEVER); }

em::StencilOp stencil_op(GLenum op) {
  switch (op) {
    case GL_ZERO: return em::StencilOp::ZERO;
    case GL_REPLACE: return em::StencilOp::REPLACE;
    case GL_INCR: return em::StencilOp::INCR;
    case GL_DECR: return em::StencilOp::DECR;
    case GL_INVERT: return em::StencilOp::INVERT;
    case GL_INCR_WRAP_OES: return em::StencilOp::INCR_WRAP;
    case GL_DECR_WRAP_OES: return em::StencilOp::DECR_WRAP;
    default: return em::StencilOp::KEEP;
  }
}

em::BlendFactor blend_factor(GLenum f) {
  switch (f) {
    case GL_ZERO: return em::BlendFactor::ZERO;
    case GL_ONE: return em::BlendFactor::ONE;
    case GL_SRC_COLOR: return em::BlendFactor::SRC_COLOR;
    case GL_ONE_MINUS_SRC_COLOR: return em::BlendFactor::ONE_MINUS_SRC_COLOR;
    case GL_DST_COLOR: return em::BlendFactor::DST_COLOR;
    case GL_ONE_MINUS_DST_COLOR: return em::BlendFactor::ONE_MINUS_DST_COLOR;
    case GL_SRC_ALPHA: return em::BlendFactor::SRC_ALPHA;
    case GL_ONE_MINUS_SRC_ALPHA: return em::BlendFactor::ONE_MINUS_SRC_ALPHA;
    case GL_DST_ALPHA: return em::BlendFactor::DST_ALPHA;
    case GL_ONE_MINUS_DST_ALPHA: return em::BlendFactor::ONE_MINUS_DST_ALPHA;
    default: return em::BlendFactor::SRC_ALPHA_SATURATE;
  }
}

em::BlendEquation blend_equation(GLenum e) {
  switch (e) {
    case GL_FUNC_SUBTRACT_OES: return em::BlendEquation::SUBTRACT;
    case GL_FUNC_REVERSE_SUBTRACT_OES: return em::BlendEquation::REVERSE_SUBTRACT;
    default: return em::BlendEquation::ADD;
  }
}

// clamp_unit takes NaN to 0: a NaN colour must not reach a float-to-int cast.
uint8_t unorm8(float v) { return static_cast<uint8_t>(clamp_unit(v) * 255.0f + 0.5f); }

em::CombineFunc combine_func(GLenum f) {
  switch (f) {
    case GL_REPLACE: return em::CombineFunc::REPLACE;
    case GL_ADD: return em::CombineFunc::ADD;
    case GL_ADD_SIGNED: return em::CombineFunc::ADD_SIGNED;
    case GL_INTERPOLATE: return em::CombineFunc::INTERPOLATE;
    case GL_SUBTRACT: return em::CombineFunc::SUBTRACT;
    case GL_DOT3_RGB: return em::CombineFunc::DOT3_RGB;
    case GL_DOT3_RGBA: return em::CombineFunc::DOT3_RGBA;
    default: return em::CombineFunc::MODULATE;
  }
}

em::CombineSource combine_source(GLenum s) {
  switch (s) {
    case GL_CONSTANT: return em::CombineSource::CONSTANT;
    case GL_PRIMARY_COLOR: return em::CombineSource::PRIMARY_COLOR;
    case GL_PREVIOUS: return em::CombineSource::PREVIOUS;
    case GL_TEXTURE0: return em::CombineSource::TEXTURE0;  // OES_texture_env_crossbar
    case GL_TEXTURE1: return em::CombineSource::TEXTURE1;
    default: return em::CombineSource::TEXTURE;
  }
}

em::CombineOperand combine_operand(GLenum op) {
  return static_cast<em::CombineOperand>(op - GL_SRC_COLOR);
}

uint8_t scale_log2(float s) { return s == 4.0f ? 2 : (s == 2.0f ? 1 : 0); }

em::TexEnvMode env_mode(GLenum m) {
  switch (m) {
    case GL_REPLACE: return em::TexEnvMode::REPLACE;
    case GL_DECAL: return em::TexEnvMode::DECAL;
    case GL_BLEND: return em::TexEnvMode::BLEND;
    case GL_ADD: return em::TexEnvMode::ADD;
    case GL_COMBINE: return em::TexEnvMode::COMBINE;
    default: return em::TexEnvMode::MODULATE;
  }
}

void derive_texture(Context& ctx) {
  Derived& d = ctx.derived;
  for (uint32_t u = 0; u < kTexUnits; ++u) {
    const TextureUnit& unit = ctx.texture.unit[u];
    ddi::TextureUnitState& hw = d.raster.tex[u];
    // The sampler half (object, completeness, cube map) is texture.cpp's.
    d.tex_active[u] = derive_sampler(ctx, u, &hw);
    if (!hw.enable) continue;
    const TexEnv& env = unit.env;
    hw.env_mode = env_mode(env.mode);
    hw.env_color = rgba8888(env.color);
    hw.combine_rgb.func = combine_func(env.combine_rgb);
    hw.combine_alpha.func = combine_func(env.combine_alpha);
    for (int i = 0; i < 3; ++i) {
      hw.combine_rgb.src[i] = combine_source(env.src_rgb[i]);
      hw.combine_rgb.op[i] = combine_operand(env.op_rgb[i]);
      hw.combine_alpha.src[i] = combine_source(env.src_alpha[i]);
      hw.combine_alpha.op[i] = combine_operand(env.op_alpha[i]);
    }
    hw.rgb_scale_log2 = scale_log2(env.rgb_scale);
    hw.alpha_scale_log2 = scale_log2(env.alpha_scale);
  }
}

void derive_raster(Context& ctx, uint32_t dirty) {
  ddi::RasterState& r = ctx.derived.raster;
  if (dirty & kNewPolygon) {
    r.gouraud = ctx.polygon.shade_model == GL_SMOOTH;
    // T&L culls every triangle (draw.cpp); the device must not cull the
    // triangles that points and lines are made of.
    r.cull_enable = false;
    r.cull_face = ctx.polygon.cull_face == GL_BACK    ? em::CullFace::BACK
                  : ctx.polygon.cull_face == GL_FRONT ? em::CullFace::FRONT
                                                      : em::CullFace::FRONT_AND_BACK;
    r.front_cw = ctx.polygon.front_face == GL_CW;
  }
  if (dirty & kNewDepth) {
    r.depth_test = ctx.depth.test;
    r.depth_func = compare_func(ctx.depth.func);
    r.depth_write = ctx.depth.mask;
  }
  if (dirty & kNewStencil) {
    const StencilState& s = ctx.stencil;
    r.stencil_test = s.test;
    r.stencil_func = compare_func(s.func);
    // GL clamps the reference to the stencil range [0, 2^8 - 1].
    r.stencil_ref = static_cast<uint8_t>(s.ref < 0 ? 0 : (s.ref > 255 ? 255 : s.ref));
    r.stencil_mask = static_cast<uint8_t>(s.value_mask & 0xFF);
    r.stencil_writemask = static_cast<uint8_t>(s.write_mask & 0xFF);
    r.stencil_sfail = stencil_op(s.sfail);
    r.stencil_zfail = stencil_op(s.zfail);
    r.stencil_zpass = stencil_op(s.zpass);
  }
  if (dirty & kNewColor) {
    const ColorBufferState& c = ctx.color;
    r.alpha_test = c.alpha_test;
    r.alpha_func = compare_func(c.alpha_func);
    r.alpha_ref = unorm8(c.alpha_ref);
    r.blend = c.blend;
    r.blend_src_rgb = blend_factor(c.blend_src_rgb);
    r.blend_dst_rgb = blend_factor(c.blend_dst_rgb);
    r.blend_src_alpha = blend_factor(c.blend_src_alpha);
    r.blend_dst_alpha = blend_factor(c.blend_dst_alpha);
    r.blend_eq_rgb = blend_equation(c.blend_eq_rgb);
    r.blend_eq_alpha = blend_equation(c.blend_eq_alpha);
    r.mask_r = c.mask[0];
    r.mask_g = c.mask[1];
    r.mask_b = c.mask[2];
    r.mask_a = c.mask[3];
    r.dither = c.dither;
    r.logic_op = c.logic_op;
    r.logic_op_mode = static_cast<em::LogicOp>(c.logic_op_mode - GL_CLEAR);
  }
  if (dirty & kNewFog) {
    r.fog = ctx.fog.enabled;
    r.fog_color = rgba8888(ctx.fog.color);
  }
  if (dirty & kNewScissor) {
    const ScissorState& s = ctx.scissor;
    r.scissor = s.enabled;
    // The box is kept in the registers' 13-bit range; the surface is at most
    // 2048 wide, so anything beyond it only ever meant "to the edge".
    auto lim = [](int64_t v) {
      return static_cast<uint16_t>(v < 0 ? 0 : (v > ddi::kScissorOpen ? ddi::kScissorOpen : v));
    };
    r.scissor_x0 = lim(s.x);
    r.scissor_y0 = lim(s.y);
    r.scissor_x1 = lim(static_cast<int64_t>(s.x) + s.width);
    r.scissor_y1 = lim(static_cast<int64_t>(s.y) + s.height);
  }
  if (dirty & kNewTexture) derive_texture(ctx);
}

}  // namespace

uint32_t rgba8888(const float c[4]) {
  return unorm8(c[0]) | (unorm8(c[1]) << 8) | (unorm8(c[2]) << 16) | (static_cast<uint32_t>(unorm8(c[3])) << 24);
}

void validate(Context& ctx) {
  const uint32_t dirty = ctx.new_state;
  if (!dirty) return;
  Derived& d = ctx.derived;
  if (dirty & kNewFramebuffer) derive_framebuffer(ctx);  // first: batched triangles belong to the old target
  bool rebuild = (dirty & kNewPipelineMask) != 0;
  if (dirty & (kNewModelview | kNewProjection))
    d.mvp = ctx.transform.projection.top() * ctx.transform.modelview.top();
  // RESCALE_NORMAL is a lighting enable but scales the normal matrix.
  if (dirty & (kNewModelview | kNewLighting)) {
    const bool was_degenerate = d.normal.degenerate;
    d.normal = normal_matrix(ctx.transform.modelview.top(), ctx.transform.normalize);
    if (ctx.transform.rescale_normal && !ctx.transform.normalize) rescale_normal_matrix(d.normal);
    rebuild = rebuild || was_degenerate != d.normal.degenerate;
  }
  if (dirty & kNewTextureMatrix)
    for (uint32_t u = 0; u < kTexUnits; ++u) d.tex_identity[u] = ctx.transform.texture[u].top().is_identity();
  if (dirty & kNewViewport) {
    const ViewportState& v = ctx.viewport;
    d.vp_scale[0] = 0.5f * static_cast<float>(v.width);
    d.vp_offset[0] = static_cast<float>(v.x) + d.vp_scale[0];
    d.vp_scale[1] = 0.5f * static_cast<float>(v.height);
    d.vp_offset[1] = static_cast<float>(v.y) + d.vp_scale[1];
    d.vp_scale[2] = 0.5f * (v.far_z - v.near_z);
    d.vp_offset[2] = 0.5f * (v.far_z + v.near_z);
  }
  if (dirty & kNewLighting) {
    const LightingState& l = ctx.lighting;
    setup_lighting(l.light, l.light_enabled, l.material, l.model, l.color_material, &d.lighting);
  }
  if (dirty & kNewFog) {
    const float range = ctx.fog.end - ctx.fog.start;
    // end == start has no linear ramp; the factor is then a step at end.
    d.fog_scale = range != 0.0f ? 1.0f / range : 1e30f;
    d.fog_end = ctx.fog.end;
  }
  if (dirty & kNewRasterMask) {
    flush_vertices(ctx);
    derive_raster(ctx, dirty);
    if (ctx.device) note_device_status(ctx, ctx.device->set_state(d.raster));
  }
  derive_geometry(ctx, dirty);
  if (rebuild) build_stages(ctx);
  ctx.new_state = 0;
}

}  // namespace gles
