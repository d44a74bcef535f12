// A current GLES context without a device: state, errors and T&L run as in
// a real draw, and the triangles T&L produces stay in the context's output
// batch (nothing flushes it without a device), where tests read them.
#pragma once

#include <GLES/gl.h>
#include <gtest/gtest.h>

#include "context.h"
#include "tnl.h"

class GlContextTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_ = gles::create_context();
    ASSERT_NE(ctx_, nullptr);
    gles::set_current_context(ctx_);
    gles::bind_surface(*ctx_, nullptr, 64, 64);
  }
  void TearDown() override {
    gles::set_current_context(nullptr);
    gles::destroy_context(ctx_);
  }
  gles::Context& ctx() { return *ctx_; }
  // Post-T&L vertices of the triangles drawn so far.
  const ddi::Vertex* out() const { return ctx_->pipeline->out; }
  uint32_t out_count() const { return ctx_->pipeline->out_count; }

  gles::Context* ctx_ = nullptr;
};
