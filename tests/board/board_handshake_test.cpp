// The board-side handshake requests of protocol version 2 (WAIT_IDLE,
// SUBMIT_VB) against a real emdavid-board, by a hand-driven client: one
// request uploads a VB, waits for the one in flight and rings; a bad VB
// address rings nothing; a device error or a timeout is reported with the
// registers and rings nothing; a retransmitted SUBMIT_VB rings once; a host
// of another protocol version gets a bad_version answer, not silence.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "board_process.h"
#include "ddi/device.h"
#include "hw_regs/board_regs.h"
#include "hw_regs/emdavid_regs.h"
#include "hw_regs/vb_packet.h"
#include "raw_client.h"
#include "wire/crc32.h"

namespace {

using board_test::BoardProcess;
using board_test::RawClient;
using board_test::Received;
using board_test::ScratchDir;
namespace bm = hw::board::map;
namespace e = hw::emdavid;

using ddi::kDoneBits;
constexpr uint32_t kSlot0 = 0x100000, kSlot1 = 0x101000;

template <class Reply>
Reply ok_reply(RawClient& c, uint32_t seq) {
  const Received r = c.receive();
  EXPECT_EQ(r.what, Received::What::frame);
  EXPECT_EQ(r.frame.seq, seq);
  EXPECT_FALSE(r.frame.is_error());
  Reply out;
  wire::Fault why;
  EXPECT_TRUE(wire::decode(r.frame, &out, &why)) << why.reason;
  return out;
}

uint32_t read_reg(RawClient& c, uint32_t offset) {
  wire::Read32Request rq;
  rq.addr = bm::kEmdavidBase + offset;
  return ok_reply<wire::Read32Reply>(c, c.send(rq)).value;
}

// HELLO, then the device enabled as ddi::Device::init leaves it.
void open_device(RawClient& c) {
  ASSERT_EQ(c.hello().what, Received::What::frame);
  uint8_t pairs[2 * wire::WritePair::kBytes];
  wire::WritePair{bm::kEmdavidBase + e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(1)}.store(
      pairs);
  wire::WritePair{bm::kEmdavidBase + e::INT_ENABLE::kOffset, kDoneBits | e::INT_STATUS::ERROR.mask()}.store(
      pairs + wire::WritePair::kBytes);
  wire::WriteBatchRequest b;
  b.pairs = {pairs, 2};
  ok_reply<wire::WriteBatchReply>(c, c.send(b));
}

wire::SubmitVbRequest submit(uint32_t addr, const uint32_t* vb, uint32_t words, bool wait) {
  wire::SubmitVbRequest rq;
  rq.vb_addr = addr;
  rq.wait = wait ? 1 : 0;
  rq.want_int = e::INT_STATUS::VB_DONE.mask();
  rq.ack_int = kDoneBits;
  rq.timeout_us = 200000;
  rq.vb = {reinterpret_cast<const uint8_t*>(vb), words * 4};
  return rq;
}

const uint32_t kEmptyVb[1] = {e::vb::vb_header()};

// A board with 8 MB of graphics memory (plus args) and a client on it.
struct Session {
  explicit Session(std::vector<std::string> args = {})
      : board(d.path(), with_gmem(std::move(args))), c(board.socket_path()) {}
  static std::vector<std::string> with_gmem(std::vector<std::string> args) {
    args.insert(args.begin(), {"--board", "gmem=8M"});
    return args;
  }
  ScratchDir d;
  BoardProcess board;
  RawClient c;
};

// The next frame, which must be an error reply; its text copied out.
struct ErrorSeen {
  wire::ErrorCode code = wire::ErrorCode::internal;
  uint32_t detail = 0;
  std::string text;
};
ErrorSeen error_reply(RawClient& c) {
  const Received r = c.receive();
  EXPECT_EQ(r.what, Received::What::frame);
  EXPECT_TRUE(r.frame.is_error());
  wire::ErrorReply err;
  wire::Fault why;
  if (!wire::decode(r.frame, &err, &why)) {
    ADD_FAILURE() << why.reason;
    return {};
  }
  return {err.code, err.detail, std::string(reinterpret_cast<const char*>(err.text.data), err.text.size)};
}

TEST(BoardHandshake, SubmitVbUploadsWaitsForTheVbInFlightAndRingsInOneRequest) {
  Session t;
  RawClient& c = t.c;
  open_device(c);
  const auto first = ok_reply<wire::SubmitVbReply>(c, c.send(submit(kSlot0, kEmptyVb, 1, false)));
  EXPECT_EQ(first.outcome, wire::WaitOutcome::idle);
  EXPECT_EQ(first.rung, 1);
  const auto second = ok_reply<wire::SubmitVbReply>(c, c.send(submit(kSlot1, kEmptyVb, 1, true)));
  EXPECT_EQ(second.outcome, wire::WaitOutcome::idle);
  EXPECT_EQ(second.rung, 1);
  EXPECT_TRUE(e::INT_STATUS::VB_DONE.get(second.int_status)) << "the wait saw the first VB done";
  EXPECT_EQ(read_reg(c, e::VB_COUNT::kOffset), 2u);
  EXPECT_EQ(read_reg(c, e::VB_ADDR::kOffset), kSlot1);
  EXPECT_EQ(read_reg(c, e::VB_LEN::kOffset), 4u);
}

TEST(BoardHandshake, SubmitVbToAnAddressPastGraphicsMemoryIsABusErrorAndRingsNothing) {
  Session t;
  RawClient& c = t.c;
  open_device(c);
  c.send(submit(8u << 20, kEmptyVb, 1, false));
  const ErrorSeen err = error_reply(c);
  EXPECT_EQ(err.code, wire::ErrorCode::bus_error);
  EXPECT_EQ(err.detail, static_cast<uint32_t>(wire::BusKind::out_of_range));
  EXPECT_NE(err.text.find("VB upload"), std::string::npos) << err.text;
  EXPECT_EQ(read_reg(c, e::VB_COUNT::kOffset), 0u);
}

TEST(BoardHandshake, ADeviceErrorEndsTheWaitWithTheRegistersAndTheNextVbIsNotRung) {
  Session t;
  RawClient& c = t.c;
  open_device(c);
  const uint32_t bad_vb[1] = {0xDEADBEEF};  // no VB magic: the device stops with BAD_MAGIC
  ok_reply<wire::SubmitVbReply>(c, c.send(submit(kSlot0, bad_vb, 1, false)));
  const auto r = ok_reply<wire::SubmitVbReply>(c, c.send(submit(kSlot1, kEmptyVb, 1, true)));
  EXPECT_EQ(r.outcome, wire::WaitOutcome::device_error);
  EXPECT_EQ(r.rung, 0);
  EXPECT_TRUE(e::STATUS::ERROR.get(r.status));
  EXPECT_EQ(e::STATUS::ERROR_CODE.get(r.status), e::ErrorCode::BAD_MAGIC);
  EXPECT_EQ(read_reg(c, e::VB_ADDR::kOffset), kSlot0) << "the second VB was never rung";
}

TEST(BoardHandshake, WaitIdleAppliesItsWritesThenWaitsAndAcknowledges) {
  Session t;
  RawClient& c = t.c;
  open_device(c);
  uint8_t pair[wire::WritePair::kBytes];
  wire::WritePair{bm::kEmdavidBase + e::COMMAND::kOffset, e::COMMAND::FLUSH.put(1)}.store(pair);
  wire::WaitIdleRequest rq;
  rq.want_int = e::INT_STATUS::CMD_DONE.mask();
  rq.ack_int = kDoneBits;
  rq.timeout_us = 200000;
  rq.pairs = {pair, 1};
  const auto r = ok_reply<wire::WaitIdleReply>(c, c.send(rq));
  EXPECT_EQ(r.outcome, wire::WaitOutcome::idle);
  EXPECT_TRUE(e::INT_STATUS::CMD_DONE.get(r.int_status));
  EXPECT_EQ(read_reg(c, e::INT_STATUS::kOffset) & kDoneBits, 0u) << "the done bits seen were acknowledged";
}

TEST(BoardHandshake, WaitIdleTimesOutAfterItsTimeoutNamingTheRegisters) {
  Session t;
  RawClient& c = t.c;
  open_device(c);
  wire::WaitIdleRequest rq;
  rq.want_int = e::INT_STATUS::FRAME_DONE.mask();  // no frame ended: never set
  rq.ack_int = kDoneBits;
  rq.timeout_us = 30000;
  const auto r = ok_reply<wire::WaitIdleReply>(c, c.send(rq));
  EXPECT_EQ(r.outcome, wire::WaitOutcome::timeout);
  EXPECT_GE(r.waited_us, 30000u);
  EXPECT_FALSE(e::STATUS::BUSY.get(r.status));
  rq.timeout_us = 0;
  c.send(rq);
  const ErrorSeen refused = error_reply(c);
  EXPECT_EQ(refused.code, wire::ErrorCode::bad_field) << "timeout_us 0 is outside 1..10 s";
  EXPECT_NE(refused.text.find("timeout_us 0 outside 1..10000000"), std::string::npos) << refused.text;
}

TEST(BoardHandshake, RetransmittedSubmitVbIsAnsweredFromTheCacheAndRingsOnce) {
  Session t({"--faults", "drop@op=submit_vb,at=1"});
  RawClient& c = t.c;
  open_device(c);
  const wire::SubmitVbRequest rq = submit(kSlot0, kEmptyVb, 1, false);
  const uint32_t seq = c.send(rq);
  EXPECT_EQ(c.receive(300).what, Received::What::timeout);  // the reply was dropped
  c.send_with_seq(rq, seq, wire::kFlagRetransmit);
  EXPECT_EQ(ok_reply<wire::SubmitVbReply>(c, seq).rung, 1);
  EXPECT_EQ(read_reg(c, e::VB_COUNT::kOffset), 1u) << "the VB was rendered once";
  EXPECT_NE(t.board.log().find("answered from the reply cache"), std::string::npos) << t.board.log();
}

TEST(BoardHandshake, AHostOfAnotherProtocolVersionGetsBadVersionNamingBoth) {
  Session t;
  RawClient& c = t.c;
  wire::HelloRequest h;
  h.min_version = 1;
  h.max_version = 1;
  h.host_max_payload = wire::kMaxPayload;
  uint8_t buf[wire::kMaxFrameBytes];
  const uint32_t n = wire::encode(h, 7, 0, buf, sizeof buf);
  buf[2] = 1;  // as a version-1 host frames it
  wire::put_u32(buf + n - wire::kCrcBytes, wire::crc32(buf, n - wire::kCrcBytes));
  c.send_bytes(buf, n);
  const ErrorSeen err = error_reply(c);  // a HELLO of another version must be answered
  EXPECT_EQ(err.code, wire::ErrorCode::bad_version);
  EXPECT_EQ(err.detail, wire::kVersion);
  EXPECT_EQ(err.text, "board speaks protocol version " + std::to_string(wire::kVersion) + " only; host offers 1..1");
}

}  // namespace
