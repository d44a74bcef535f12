// Shared set-up for the driver tests: a Device initialised on a FakeBoard.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "ddi/device.h"
#include "fake_board.h"
#include "vb_parse.h"

namespace fake {

inline ddi::DeviceParams short_timeouts() {
  ddi::DeviceParams p;
  p.timeout_us = 50'000;  // nothing in these tests may wait longer
  return p;
}

struct DriverFixture : ::testing::Test {
  FakeBoard board;
  ddi::Device dev;
  void SetUp() override { ASSERT_EQ(dev.init(&board, short_timeouts()), ddi::Status::ok) << msg(); }
  std::string msg() const { return dev.last_error().message; }
  // Everything the driver has queued, submitted and parsed.
  std::vector<ParsedVb> flush_and_parse() {
    EXPECT_EQ(dev.finish(), ddi::Status::ok) << msg();
    std::vector<ParsedVb> out;
    for (const auto& w : board.vbs) out.push_back(parse_vb(w));
    board.vbs.clear();
    return out;
  }
};

}  // namespace fake
