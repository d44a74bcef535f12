// OES_framebuffer_object as the rest of gles_api sees it: where draws,
// clears, ReadPixels and CopyTex* go.
#pragma once

#include <cstdint>

#include "context.h"

namespace gles {

// Brings the device's render target up to date (validate()) and says
// whether it may be drawn to or read: false when the bound framebuffer is
// not complete. Draws, clears and reads raise
// GL_INVALID_FRAMEBUFFER_OPERATION_OES and do nothing then.
bool framebuffer_ready(Context& ctx);

// validate()'s part for kNewFramebuffer: completeness of the bound
// framebuffer and Device::bind_target of it or of the window surface.
void derive_framebuffer(Context& ctx);

// Bits per channel of the draw target (GL_RED_BITS ... GL_STENCIL_BITS):
// the window surface's, or those of the bound framebuffer's attachments.
struct FramebufferBits {
  GLint r, g, b, a, depth, stencil;
};
FramebufferBits framebuffer_bits(const Context& ctx);

// A texture slot is being deleted: detach it from every framebuffer.
void texture_deleted(Context& ctx, uint32_t slot);

// Frees every renderbuffer's storage (destroy_context).
void release_renderbuffers(Context& ctx);

}  // namespace gles
