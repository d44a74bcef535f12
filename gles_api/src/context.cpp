// Context lifetime, the current-context pointer, and the entry points that
// talk to the frame rather than to state: glClear, glFlush, glFinish,
// glGetError (glGetString is in extensions.cpp, glReadPixels in pixels.cpp).
#include <GLES/gl.h>

#include <cstdint>
#include <cstring>
#include <new>

#include "context.h"
#include "fbo.h"
#include "geometry.h"
#include "primitives.h"
#include "setters.h"
#include "texture.h"
#include "tnl.h"

namespace gles {

namespace {
thread_local Context* g_current = nullptr;
}

Context* current_context() { return g_current; }
void set_current_context(Context* ctx) { g_current = ctx; }

Context* create_context() {
  // The allocations of a context's life: state and texture pool, T&L pools, buffer pool.
  auto* ctx = new (std::nothrow) Context();
  if (!ctx) return nullptr;
  ctx->pipeline = new (std::nothrow) Pipeline();
  if (!ctx->pipeline || !init_geometry(*ctx)) {
    release_geometry(*ctx);
    delete ctx->pipeline;
    delete ctx;
    return nullptr;
  }
  TransformState& t = ctx->transform;
  t.modelview.max_depth = kModelviewDepth;
  t.projection.max_depth = kProjectionDepth;
  for (MatrixStack& s : t.texture) s.max_depth = kTextureDepth;
  t.modelview.stack[0] = t.projection.stack[0] = Mat4::identity();
  for (MatrixStack& s : t.texture) s.stack[0] = Mat4::identity();
  // GL's initial LIGHT0 is white; the other lights start black.
  for (int i = 0; i < 4; ++i) ctx->lighting.light[0].diffuse[i] = ctx->lighting.light[0].specular[i] = 1.0f;
  init_textures(*ctx);
  ctx->derived.normal = normal_matrix(Mat4::identity());
  return ctx;
}

void destroy_context(Context* ctx) {
  if (!ctx) return;
  release_textures(*ctx);
  release_renderbuffers(*ctx);
  release_geometry(*ctx);
  delete ctx->pipeline;
  delete ctx;
}

void bind_surface(Context& ctx, ddi::Device* device, const ddi::RenderTarget& window) {
  ctx.device = device;
  ctx.window = window;
  ctx.surface_bound = window.has_color || window.has_depth;
  if (ctx.surface_bound && !ctx.viewport_initialized) {  // GL: viewport and scissor start at the first surface's size
    ctx.viewport_initialized = true;
    ctx.viewport.width = ctx.scissor.width = static_cast<GLsizei>(window.width);
    ctx.viewport.height = ctx.scissor.height = static_cast<GLsizei>(window.height);
  }
  // The device may hold another context's registers: send everything again.
  ctx.new_state = kNewAll;
}

void bind_surface(Context& ctx, ddi::Device* device, uint32_t width, uint32_t height) {
  ddi::RenderTarget window = device ? device->target() : ddi::RenderTarget{};
  window.width = static_cast<uint16_t>(width);
  window.height = static_cast<uint16_t>(height);
  window.has_color = window.has_depth = true;
  bind_surface(ctx, device, window);
}

void note_device_status(Context& ctx, ddi::Status s) {
  if (s == ddi::Status::ok) return;
  // Every failure raises a GL error (GL keeps the first until glGetError
  // reads it); the context keeps the frame's first failure for
  // eglSwapBuffers to report, which then starts the next frame clean.
  if (ctx.device_status == ddi::Status::ok) ctx.device_status = s;
  set_error(ctx, s == ddi::Status::out_of_memory ? GL_OUT_OF_MEMORY : GL_INVALID_OPERATION);
}

}  // namespace gles

extern "C" {

GL_API GLenum GL_APIENTRY glGetError(void) {
  GLES_CONTEXT_OR_RETURN(GL_NO_ERROR);
  const GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

GL_API void GL_APIENTRY glClear(GLbitfield mask) {
  GLES_CONTEXT_OR_RETURN();
  if (mask & ~static_cast<GLbitfield>(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))
    return gles::set_error(*ctx, GL_INVALID_VALUE);
  if (!ctx->device || !gles::has_draw_target(*ctx)) return;
  // The clear honours scissor and write masks, which live in the raster
  // state; it goes to the bound framebuffer object or the surface.
  if (!gles::framebuffer_ready(*ctx)) return gles::set_error(*ctx, GL_INVALID_FRAMEBUFFER_OPERATION_OES);
  gles::flush_vertices(*ctx);
  uint32_t bits = 0;
  if (mask & GL_COLOR_BUFFER_BIT) bits |= ddi::kClearColor;
  if (mask & GL_DEPTH_BUFFER_BIT) bits |= ddi::kClearDepth;
  if (mask & GL_STENCIL_BUFFER_BIT) bits |= ddi::kClearStencil;
  const float* c = ctx->color.clear;
  const uint32_t rgba = gles::rgba8888(c);
  const auto stencil = static_cast<uint8_t>(ctx->stencil.clear & 0xFF);
  gles::note_device_status(*ctx, ctx->device->clear(bits, rgba, ctx->depth.clear, stencil));
  ctx->draws_since_finish = true;
}

GL_API void GL_APIENTRY glFlush(void) {
  GLES_CONTEXT_OR_RETURN();
  gles::flush_vertices(*ctx);
}

GL_API void GL_APIENTRY glFinish(void) {
  GLES_CONTEXT_OR_RETURN();
  gles::flush_vertices(*ctx);
  if (ctx->device) gles::note_device_status(*ctx, ctx->device->finish());
  ctx->draws_since_finish = false;
}

}  // extern "C"
