// A current GLES context on a real driver and emulated board (in-process
// link, 8 MiB of graphics memory, a 64 x 64 surface): textures upload into
// graphics memory, where the tests read the stored texels back through the
// link, and draws render through the rasterizer model.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "context.h"
#include "ddi/device.h"
#include "links/inproc_link.h"
#include "texture.h"

class TexTest : public ::testing::Test {
 protected:
  static constexpr uint16_t kSize = 64;

  explicit TexTest(hw::emdavid::ColorFormat color = hw::emdavid::ColorFormat::RGBA8888) : color_(color) {}

  void SetUp() override {
    ASSERT_EQ(dev_.init(&link_, ddi::DeviceParams{}), ddi::Status::ok) << dev_.last_error().message;
    ddi::SurfaceConfig sc;
    sc.width = sc.height = kSize;
    sc.color_format = color_;
    ASSERT_EQ(dev_.configure_surface(sc), ddi::Status::ok) << dev_.last_error().message;
    ctx_ = gles::create_context();
    ASSERT_NE(ctx_, nullptr);
    gles::set_current_context(ctx_);
    gles::bind_surface(*ctx_, &dev_, kSize, kSize);
  }
  void TearDown() override {
    gles::set_current_context(nullptr);
    gles::destroy_context(ctx_);
  }

  gles::Context& ctx() { return *ctx_; }
  // The object bound to GL_TEXTURE_2D (or the cube map) on the active unit.
  const gles::TextureObject& bound(GLenum target = GL_TEXTURE_2D) {
    const gles::TextureUnit& u = ctx_->texture.unit[ctx_->texture.active];
    return ctx_->texture.object[target == GL_TEXTURE_2D ? u.bound : u.bound_cube];
  }
  // The stored bytes of a level, as the sampler reads them.
  std::vector<uint8_t> texels(const gles::TextureObject& t, uint32_t level, uint32_t face = 0) {
    uint32_t w = 0, h = 0;
    EXPECT_TRUE(gles::level_size(t, face, level, &w, &h));
    std::vector<uint8_t> out(w * h * hw::emdavid::texel_bytes(t.format));
    EXPECT_EQ(dev_.finish(), ddi::Status::ok);
    EXPECT_EQ(link_.burst_read(gles::level_addr(t, face, level), out.data(), static_cast<uint32_t>(out.size())),
              ddi::Status::ok);
    return out;
  }
  // Pixel (x, y) of the bound read buffer as RGBA bytes, R in the low byte.
  uint32_t pixel(GLint x, GLint y) {
    uint32_t p = 0;
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &p);
    return p;
  }
  // A quad over the whole viewport with texture coordinates (0,0)..(1,1).
  void draw_textured_quad() {
    static const GLfloat pos[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    static const GLfloat uv[] = {0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glDrawArrays(GL_TRIANGLES, 0, 6);
  }

  links::InprocLink link_{[] {
    host_emu::BoardParams p;
    p.gmem_bytes = 8u << 20;
    return p;
  }()};
  ddi::Device dev_;
  hw::emdavid::ColorFormat color_;
  gles::Context* ctx_ = nullptr;
};

constexpr uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a = 255) { return r | g << 8 | b << 16 | a << 24; }
