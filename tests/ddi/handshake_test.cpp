#include <chrono>

#include "common.h"

namespace {

namespace em = hw::emdavid;
using fake::Behaviour;
using fake::DriverFixture;
using fake::Event;

ddi::Vertex vertex(float x, float y) {
  ddi::Vertex v{};
  v.x = x;
  v.y = y;
  v.z = 0.5f;
  v.inv_w = 1.0f;
  v.fog = 1.0f;
  return v;
}

struct HandshakeTest : DriverFixture {
  void draw(int triangles) {
    std::vector<ddi::Vertex> v;
    for (int i = 0; i < triangles; ++i) {
      v.push_back(vertex(0, 0));
      v.push_back(vertex(10, 0));
      v.push_back(vertex(0, 10));
    }
    ASSERT_EQ(dev.draw_triangles(v.data(), static_cast<uint32_t>(v.size())), ddi::Status::ok) << msg();
  }
  static bool is_write(const Event& e, uint32_t off) {
    return e.kind == Event::write && e.addr == fake::bm::kEmdavidBase + off;
  }
};

TEST_F(HandshakeTest, ASlowDeviceCompletesAndTheDriverWaitsForIt) {
  board.behaviour = Behaviour::slow;
  board.slow_us = 10'000;
  draw(1);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(dev.finish(), ddi::Status::ok) << msg();
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::microseconds(board.slow_us));
  EXPECT_FALSE(board.busy());
  // The VB_DONE it consumed is cleared again (W1C).
  EXPECT_EQ(board.reg(em::INT_STATUS::kOffset) & em::INT_STATUS::VB_DONE.mask(), 0u);
}

TEST_F(HandshakeTest, AStuckDeviceTimesOutWithinTheTimeoutAndTheMessageNamesStatus) {
  board.behaviour = Behaviour::stuck;
  draw(1);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(dev.finish(), ddi::Status::timeout);
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(took, std::chrono::microseconds(50'000));
  EXPECT_LT(took, std::chrono::microseconds(50'000 + 100'000));
  const std::string m = msg();
  EXPECT_NE(m.find("VB 0 (slot 0"), std::string::npos) << m;
  EXPECT_NE(m.find("not done after 50000 us"), std::string::npos) << m;
  EXPECT_NE(m.find("STATUS=0x00000001 (BUSY)"), std::string::npos) << m;
  EXPECT_EQ(dev.last_error().status, ddi::Status::timeout);
  EXPECT_EQ(dev.last_error().status_reg, em::STATUS::BUSY.mask());
}

TEST_F(HandshakeTest, AStuckClearTimesOutToo) {
  board.behaviour = Behaviour::stuck;
  EXPECT_EQ(dev.clear(ddi::kClearColor, 0, 1.0f, 0), ddi::Status::timeout);
  EXPECT_NE(msg().find("clear not done"), std::string::npos) << msg();
}

TEST_F(HandshakeTest, ADeviceErrorIsReportedWithItsCodeAndErrorInfoAndTheDriverRecovers) {
  ddi::RasterState s;
  s.depth_test = true;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok);
  draw(1);
  board.behaviour = Behaviour::error;
  board.error_code = em::ErrorCode::BAD_REGISTER;
  board.error_info = 24;
  EXPECT_EQ(dev.finish(), ddi::Status::device_error);
  const std::string m = msg();
  EXPECT_NE(m.find("device error BAD_REGISTER at VB byte 24"), std::string::npos) << m;
  EXPECT_NE(m.find("ERROR_INFO=0x18"), std::string::npos) << m;
  EXPECT_EQ(dev.last_error().error_info, 24u);
  EXPECT_EQ(em::STATUS::ERROR_CODE.get(dev.last_error().status_reg), em::ErrorCode::BAD_REGISTER);
  // The error was acknowledged, and the next VB resends the whole state
  // because the device may hold only part of it.
  EXPECT_EQ(board.reg(em::STATUS::kOffset) & em::STATUS::ERROR.mask(), 0u);
  board.behaviour = Behaviour::instant;
  board.vbs.clear();
  draw(1);
  const auto vbs = flush_and_parse();
  ASSERT_EQ(vbs.size(), 1u);
  EXPECT_EQ(vbs[0].state.size(), 13u + 7u * ddi::kTexUnits);
}

TEST_F(HandshakeTest, TheNextVbIsUploadedWhileThePreviousOneIsStillRendering) {
  board.behaviour = Behaviour::slow;
  board.slow_us = 20'000;
  draw(120);  // more than one 4 KB VB: the first one is rung while filling
  ASSERT_EQ(dev.finish(), ddi::Status::ok) << msg();
  ASSERT_GE(board.vbs.size(), 2u);
  // Per doorbell: which slot it rang and whether the next VB's upload
  // happened while the device was still busy with it.
  std::vector<uint32_t> rung_addr;
  uint32_t vb_addr = 0;
  bool overlapped = false;
  for (size_t i = 0; i < board.events.size(); ++i) {
    const Event& e = board.events[i];
    if (is_write(e, em::VB_ADDR::kOffset)) vb_addr = e.value;
    if (is_write(e, em::DOORBELL::kOffset)) {
      // Never ring while the previous VB is still in flight.
      EXPECT_FALSE(e.device_busy) << "doorbell " << rung_addr.size() << " rung while BUSY";
      rung_addr.push_back(vb_addr);
    }
    if (e.kind == Event::burst_write && !rung_addr.empty() && e.device_busy) {
      EXPECT_NE(e.addr, rung_addr.back()) << "upload into the slot the device is reading";
      overlapped = true;
    }
  }
  EXPECT_TRUE(overlapped);
  ASSERT_GE(rung_addr.size(), 2u);
  EXPECT_EQ(rung_addr[1] - rung_addr[0], ddi::kVbBytes);
}

TEST_F(HandshakeTest, ClearWritesClearValuesAndCommandBitsAfterPendingWork) {
  draw(1);
  ASSERT_EQ(dev.clear(ddi::kClearColor | ddi::kClearDepth | ddi::kClearStencil, 0x11223344, 1.0f, 7),
            ddi::Status::ok)
      << msg();
  EXPECT_EQ(board.vbs.size(), 1u) << "the queued triangle is rendered before the clear";
  EXPECT_EQ(board.reg(em::CLEAR_COLOR::kOffset), 0x11223344u);
  EXPECT_EQ(board.reg(em::CLEAR_DEPTH::kOffset), 0xFFFFFFFFu);
  EXPECT_EQ(board.reg(em::CLEAR_STENCIL::kOffset), 7u);
  EXPECT_EQ(board.commands, em::COMMAND::CLEAR_COLOR.mask() | em::COMMAND::CLEAR_DEPTH.mask() |
                                em::COMMAND::CLEAR_STENCIL.mask());
  EXPECT_EQ(board.reg(em::INT_STATUS::kOffset), 0u);
  EXPECT_EQ(dev.clear(ddi::kClearDepth, 0, 2.0f, 0), ddi::Status::invalid_argument);
}

TEST_F(HandshakeTest, EndFrameWaitsForFrameDoneAndSwapsTheColourBuffers) {
  const uint32_t first = board.reg(em::FB_BASE::kOffset);
  EXPECT_EQ(first, dev.default_surface().color[0]);
  draw(1);
  ASSERT_EQ(dev.end_frame(), ddi::Status::ok) << msg();
  EXPECT_TRUE(board.commands & em::COMMAND::FRAME_END.mask());
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), dev.default_surface().color[1]);
  ASSERT_EQ(dev.end_frame(), ddi::Status::ok) << msg();
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), first);
  EXPECT_EQ(dev.stats().frames, 2u);
}

TEST_F(HandshakeTest, ALinkFailureDuringUploadIsABusErrorNamingTheVbAndTheLinksText) {
  draw(1);
  board.refuse_bursts = true;
  EXPECT_EQ(dev.finish(), ddi::Status::bus_error);
  EXPECT_NE(msg().find("upload of VB 0"), std::string::npos) << msg();
  EXPECT_NE(msg().find("fake bus error at"), std::string::npos) << msg();
  EXPECT_TRUE(board.vbs.empty()) << "no doorbell for a VB that did not arrive";
}

TEST_F(HandshakeTest, CountersAreReadLoThenHiAndCombined) {
  // The fake keeps counter words as plain registers.
  const uint32_t lo = em::counter_offset_lo(em::Counter::FRAGMENTS);
  ASSERT_EQ(board.write32(fake::bm::kEmdavidBase + lo, 0x89ABCDEF), ddi::Status::ok);
  ASSERT_EQ(board.write32(fake::bm::kEmdavidBase + lo + 4, 0x1), ddi::Status::ok);
  board.events.clear();
  ddi::DeviceCounters c{};
  ASSERT_EQ(dev.read_counters(&c), ddi::Status::ok);
  EXPECT_EQ(c[em::Counter::FRAGMENTS], 0x189ABCDEFull);
  EXPECT_EQ(c[em::Counter::CYCLES], 0u);
  ASSERT_GE(board.events.size(), 2u);
  EXPECT_EQ(board.events[0].addr, fake::bm::kEmdavidBase + em::counter_offset_lo(em::Counter::CYCLES));
  EXPECT_EQ(board.events[1].addr, fake::bm::kEmdavidBase + em::counter_offset_lo(em::Counter::CYCLES) + 4);
  ASSERT_EQ(dev.reset_counters(), ddi::Status::ok);
  EXPECT_EQ(em::PERF_CTRL::CLEAR.get(board.reg(em::PERF_CTRL::kOffset)), 1u);
}

}  // namespace
