#include <string>

#include "common.h"

namespace {

using fake::FakeBoard;
namespace em = hw::emdavid;

TEST(DeviceInit, RefusesAnUnknownDeviceAndNamesTheValueRead) {
  FakeBoard board;
  board.id = 0x12340002;
  ddi::Device dev;
  EXPECT_EQ(dev.init(&board, fake::short_timeouts()), ddi::Status::unsupported);
  const std::string m = dev.last_error().message;
  EXPECT_NE(m.find("0x12340002"), std::string::npos) << m;
  EXPECT_NE(m.find("0xEDA1"), std::string::npos) << m;
}

TEST(DeviceInit, RefusesAnUnknownMajorVersionButAcceptsANewerMinor) {
  FakeBoard board;
  board.version = em::VERSION::MAJOR.put(2);
  ddi::Device dev;
  EXPECT_EQ(dev.init(&board, fake::short_timeouts()), ddi::Status::unsupported);
  EXPECT_NE(std::string(dev.last_error().message).find("major 2"), std::string::npos) << dev.last_error().message;

  FakeBoard newer;
  newer.version = em::VERSION::MAJOR.put(1) | em::VERSION::MINOR.put(7);
  ddi::Device dev2;
  EXPECT_EQ(dev2.init(&newer, fake::short_timeouts()), ddi::Status::ok) << dev2.last_error().message;
}

TEST(DeviceInit, RefusesABoardThatIsNotAnEmDavidBoard) {
  FakeBoard board;
  board.board_id = 0xDEAD0000;
  ddi::Device dev;
  EXPECT_EQ(dev.init(&board, fake::short_timeouts()), ddi::Status::unsupported);
  EXPECT_NE(std::string(dev.last_error().message).find("0xDEAD0000"), std::string::npos);
}

TEST(DeviceInit, SoftResetsEnablesInterruptsAndPlacesVbSlotsAtTheTopOfGraphicsMemory) {
  FakeBoard board(4u << 20);
  ddi::Device dev;
  ddi::DeviceParams p = fake::short_timeouts();
  p.vb_count = 3;
  ASSERT_EQ(dev.init(&board, p), ddi::Status::ok) << dev.last_error().message;
  bool reset_seen = false;
  for (const auto& e : board.events)
    if (e.kind == fake::Event::write && e.addr == fake::bm::kEmdavidBase + em::CONTROL::kOffset &&
        em::CONTROL::SOFT_RESET.get(e.value))
      reset_seen = true;
  EXPECT_TRUE(reset_seen);
  EXPECT_EQ(board.reg(em::INT_ENABLE::kOffset) & em::INT_STATUS::VB_DONE.mask(), em::INT_STATUS::VB_DONE.mask());
  EXPECT_EQ(dev.layout().gmem_bytes, 4u << 20);
  EXPECT_EQ(dev.layout().vb_area, (4u << 20) - 3 * ddi::kVbBytes);
  // The default surface does not overlap the VB area.
  EXPECT_LE(dev.default_surface().depth + dev.default_surface().depth_stride * dev.surface().height, dev.layout().vb_area);
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), dev.default_surface().color[0]);
}

TEST(DeviceInit, RejectsAPoolOfFewerThanTwoVbs) {
  FakeBoard board;
  ddi::Device dev;
  ddi::DeviceParams p;
  p.vb_count = 1;
  EXPECT_EQ(dev.init(&board, p), ddi::Status::invalid_argument);
  EXPECT_NE(std::string(dev.last_error().message).find("vb_count = 1"), std::string::npos);
}

TEST(DeviceInit, SurfaceTooLargeForGraphicsMemoryIsOutOfMemoryWithSizes) {
  FakeBoard board(8u << 20);
  ddi::Device dev;
  ASSERT_EQ(dev.init(&board, fake::short_timeouts()), ddi::Status::ok);
  ddi::SurfaceConfig big;
  big.width = 2048;
  big.height = 2048;
  EXPECT_EQ(dev.configure_surface(big), ddi::Status::out_of_memory);
  EXPECT_NE(std::string(dev.last_error().message).find("16777216"), std::string::npos) << dev.last_error().message;
}

}  // namespace
