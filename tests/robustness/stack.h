// The whole stack in one process for robustness tests: a GLES context
// (gles_api internals, as eglMakeCurrent would set it up) over a real
// ddi::Device, over a CheckingLink, over the in-process board and the
// register-accurate model. What EGL adds (configs, swap) is not needed to
// draw and read back, and going below it is what lets the test put the
// checking link under the driver.
#pragma once

#include <GLES/gl.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "checking_link.h"
#include "context.h"
#include "ddi/device.h"
#include "links/inproc_link.h"

namespace robust {

class Stack {
 public:
  Stack(uint16_t width, uint16_t height) : width_(width), height_(height) {
    host_emu::BoardParams board;
    board.gmem_bytes = 16u << 20;  // room for a few 512x512 textures; large requests must fail cleanly
    board_link_ = std::make_unique<links::InprocLink>(board);
    check_ = std::make_unique<CheckingLink>(*board_link_);
    device_ = std::make_unique<ddi::Device>();
    ok_ = device_->init(check_.get(), ddi::DeviceParams{}) == ddi::Status::ok;
    ddi::SurfaceConfig surface;
    surface.width = width;
    surface.height = height;
    ok_ = ok_ && device_->configure_surface(surface) == ddi::Status::ok;
    ctx_ = gles::create_context();
    ok_ = ok_ && ctx_ != nullptr;
    if (!ok_) return;
    gles::set_current_context(ctx_);
    gles::bind_surface(*ctx_, device_.get(), width, height);
    allow_reach(0);
  }
  ~Stack() {
    gles::set_current_context(nullptr);
    gles::destroy_context(ctx_);
  }
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;

  // Clipping is exact to the view volume; window coordinates may overshoot
  // the viewport only by float rounding of the perspective divide.
  static constexpr double kPixelSlack = 1.0 / 64;

  bool ok() const { return ok_; }
  gles::Context& ctx() { return *ctx_; }
  const gles::Context& ctx() const { return *ctx_; }
  ddi::Device& device() { return *device_; }
  const ddi::Device& device() const { return *device_; }
  CheckingLink& check() { return *check_; }
  // Wide lines and sized points are clipped by their centre line or centre
  // (GL), then widened, so their quads may reach `reach` pixels past the
  // viewport (half the width, plus the one-pixel fringe of smoothing).
  void allow_reach(double reach) {
    RecordLimits limits;
    limits.x0 = limits.y0 = -reach - kPixelSlack;
    limits.x1 = width_ + reach + kPixelSlack;
    limits.y1 = height_ + reach + kPixelSlack;
    check_->set_limits(limits);
  }
  uint16_t width() const { return width_; }
  uint16_t height() const { return height_; }

  // The whole back buffer (RGBA8888, R in the low byte, rows bottom-up).
  std::vector<uint32_t> pixels() {
    std::vector<uint32_t> px(size_t{width_} * height_);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
  }

  // No violation of the checking link, no driver failure, no GL error left.
  void expect_clean(const char* scene) {
    for (const std::string& v : check_->violations()) ADD_FAILURE() << scene << ": " << v;
    EXPECT_EQ(ctx_->device_status, ddi::Status::ok) << scene << ": " << device_->last_error().message;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << scene;
  }

 private:
  uint16_t width_, height_;
  std::unique_ptr<links::InprocLink> board_link_;
  std::unique_ptr<CheckingLink> check_;
  std::unique_ptr<ddi::Device> device_;
  gles::Context* ctx_ = nullptr;
  bool ok_ = false;
};

}  // namespace robust
