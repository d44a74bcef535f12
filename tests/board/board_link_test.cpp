// links::RemoteLink against a real emdavid-board: each step of the driver's
// handshake is one request on the wire (the point of protocol version 2),
// and a wait longer than the board takes falls back to polling registers.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "board_process.h"
#include "ddi/device.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/vb_packet.h"
#include "links/open.h"

namespace {

using board_test::BoardProcess;
using board_test::ScratchDir;
namespace bm = hw::board::map;
namespace e = hw::emdavid;

using ddi::kDoneBits;

std::unique_ptr<links::RemoteLink> open(const BoardProcess& board) {
  char err[320] = "";
  std::unique_ptr<links::RemoteLink> l(links::open_remote_link(board.backend().c_str(), err, sizeof err));
  EXPECT_TRUE(l) << err;
  return l;
}

TEST(BoardLink, EveryHandshakeStepIsOneRequestAndPostedWritesRideInTheWait) {
  ScratchDir d;
  BoardProcess board(d.path(), {"--board", "gmem=8M"});
  const std::unique_ptr<links::RemoteLink> l = open(board);
  ASSERT_TRUE(l);
  ASSERT_EQ(l->write32(bm::kEmdavidBase + e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(1)),
            ddi::Status::ok);
  ASSERT_EQ(l->flush(), ddi::Status::ok);

  const uint32_t vb[1] = {e::vb::vb_header()};
  const ddi::DeviceWait vb_done{e::INT_STATUS::VB_DONE.mask(), kDoneBits, 200000};
  ddi::DeviceState st;
  uint64_t before = l->counters().requests;
  ASSERT_EQ(l->submit_vb(0x100000, vb, 4, nullptr, &st), ddi::Status::ok) << l->last_error();
  for (uint32_t i = 1; i <= 3; ++i) {
    ASSERT_EQ(l->submit_vb(0x100000 + i * 0x1000, vb, 4, &vb_done, &st), ddi::Status::ok) << l->last_error();
    EXPECT_EQ(st.outcome, ddi::DeviceState::Outcome::idle);
  }
  EXPECT_EQ(l->counters().requests - before, 4u) << "one SUBMIT_VB per VB, the wait included";

  before = l->counters().requests;
  const uint64_t batches = l->counters().batches;
  ASSERT_EQ(l->write32(bm::kEmdavidBase + e::COMMAND::kOffset, e::COMMAND::FLUSH.put(1)), ddi::Status::ok);
  ASSERT_EQ(l->wait_idle({e::INT_STATUS::CMD_DONE.mask(), kDoneBits, 200000}, &st), ddi::Status::ok);
  EXPECT_EQ(st.outcome, ddi::DeviceState::Outcome::idle);
  EXPECT_TRUE(e::INT_STATUS::CMD_DONE.get(st.int_status));
  EXPECT_EQ(l->counters().requests - before, 1u) << "the COMMAND travelled inside the WAIT_IDLE";
  EXPECT_EQ(l->counters().batches, batches);

  uint32_t addrs[40], values[40];
  for (uint32_t i = 0; i < 40; ++i) addrs[i] = bm::kEmdavidBase + e::VB_COUNT::kOffset;
  before = l->counters().requests;
  ASSERT_EQ(l->read_multi(addrs, 40, values), ddi::Status::ok);
  EXPECT_EQ(l->counters().requests - before, 1u);
  EXPECT_EQ(values[39], 4u) << "four VBs rendered";

  // 20 s is more than one request may ask the board to wait: registers are polled.
  before = l->counters().requests;
  ASSERT_EQ(l->wait_idle({0, kDoneBits, 20000000}, &st), ddi::Status::ok);
  EXPECT_EQ(st.outcome, ddi::DeviceState::Outcome::idle);
  EXPECT_EQ(l->counters().requests - before, 2u) << "READ32 STATUS and INT_STATUS";
}

TEST(BoardLink, AFailedVbUploadRingsNothingAndNamesTheRequest) {
  ScratchDir d;
  BoardProcess board(d.path(), {"--board", "gmem=8M"});
  const std::unique_ptr<links::RemoteLink> l = open(board);
  ASSERT_TRUE(l);
  const uint32_t vb[1] = {e::vb::vb_header()};
  ddi::DeviceState st;
  EXPECT_EQ(l->submit_vb(8u << 20, vb, 4, nullptr, &st), ddi::Status::bus_error);
  const std::string why = l->last_error();
  EXPECT_NE(why.find("SUBMIT_VB addr 0x00800000 seq"), std::string::npos) << why;
  EXPECT_NE(why.find("out_of_range"), std::string::npos) << why;
  uint32_t count = 1;
  ASSERT_EQ(l->read32(bm::kEmdavidBase + e::VB_COUNT::kOffset, &count), ddi::Status::ok);
  EXPECT_EQ(count, 0u);
}

}  // namespace
