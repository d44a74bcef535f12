// The driver on an in-process board (8 MiB of graphics memory) with one
// surface: what the tests that run ddi::Device on the real model share.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "ddi/device.h"
#include "links/inproc_link.h"

namespace test_common {

struct BoardDevice {
  links::InprocLink link{[] {
    host_emu::BoardParams p;
    p.gmem_bytes = 8u << 20;
    return p;
  }()};
  ddi::Device dev;
  std::string msg() const { return dev.last_error().message; }

  // Initialises the driver with `timeout_us` per wait and a width x height
  // surface; a failure fails the calling test.
  void open(uint16_t width, uint16_t height, uint32_t timeout_us) {
    ddi::DeviceParams p;
    p.timeout_us = timeout_us;
    ASSERT_EQ(dev.init(&link, p), ddi::Status::ok) << msg();
    ddi::SurfaceConfig sc;
    sc.width = width;
    sc.height = height;
    ASSERT_EQ(dev.configure_surface(sc), ddi::Status::ok) << msg();
  }
};

}  // namespace test_common
