// Every packet type, request and reply, survives encode -> parse_frame ->
// decode with every field intact, and the printer names each field.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "wire/crc32.h"
#include "wire/frame.h"
#include "wire/packets.h"

namespace {

// Encodes p with seq 0x01020304, parses the bytes back and decodes them.
template <class T>
T round_trip(const T& p, std::vector<uint8_t>* bytes, uint8_t flags = 0) {
  bytes->assign(wire::kMaxFrameBytes, 0);
  const uint32_t n = wire::encode(p, 0x01020304u, flags, bytes->data(), static_cast<uint32_t>(bytes->size()));
  EXPECT_GT(n, 0u);
  bytes->resize(n);
  wire::Frame f;
  wire::Fault why;
  EXPECT_TRUE(wire::parse_frame(bytes->data(), n, &f, &why)) << why.reason;
  EXPECT_EQ(f.seq, 0x01020304u);
  EXPECT_EQ(f.type, static_cast<uint8_t>(T::kType));
  T out;
  EXPECT_TRUE(wire::decode(f, &out, &why)) << why.reason;
  return out;
}

std::string printed(const std::vector<uint8_t>& bytes) {
  wire::Frame f;
  wire::Fault why;
  EXPECT_TRUE(wire::parse_frame(bytes.data(), static_cast<uint32_t>(bytes.size()), &f, &why));
  char line[512];
  wire::format_frame(f, line, sizeof line);
  return line;
}

TEST(Crc32, MatchesTheZlibCheckValue) {
  EXPECT_EQ(wire::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(wire::crc32("", 0), 0u);
  // In pieces equals at once, across the 8-byte fold.
  const char* text = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(wire::crc32(text + 11, std::strlen(text) - 11, wire::crc32(text, 11)), wire::crc32(text, std::strlen(text)));
  EXPECT_EQ(wire::crc32(text, std::strlen(text)), 0x414FA339u);
}

// Bit by bit, the definition: what the sliced tables must equal.
uint32_t crc32_bitwise(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return ~c;
}

TEST(Crc32, EqualsTheBitwiseDefinitionForEveryLengthAndSplit) {
  uint8_t data[101];
  for (size_t i = 0; i < sizeof data; ++i) data[i] = static_cast<uint8_t>(i * 131 + 7);
  for (size_t n = 0; n <= 100; ++n) {
    const uint32_t want = crc32_bitwise(data, n);
    ASSERT_EQ(wire::crc32(data, n), want) << "length " << n;
    for (size_t cut = 0; cut <= n; ++cut)
      ASSERT_EQ(wire::crc32(data + cut, n - cut, wire::crc32(data, cut)), want) << "length " << n << " split " << cut;
  }
}

// Runs of 64 bytes and more take the carry-less multiplication path on
// x86-64 (its four-lane loop from 128 bytes on, its 16-byte folds, the
// table for the tail): every length to 1100 at every alignment, and 1 MiB.
TEST(Crc32, EqualsTheBitwiseDefinitionOnLongRunsAtEveryAlignment) {
  std::vector<uint8_t> data((1u << 20) + 16);
  uint32_t x = 12345;
  for (uint8_t& b : data) b = static_cast<uint8_t>((x = x * 1103515245u + 12345u) >> 24);
  for (size_t offset = 0; offset < 16; ++offset)
    for (size_t n = 60; n <= 1100; n += offset + 1)
      ASSERT_EQ(wire::crc32(data.data() + offset, n), crc32_bitwise(data.data() + offset, n))
          << "length " << n << " offset " << offset;
  EXPECT_EQ(wire::crc32(data.data() + 3, 1u << 20), crc32_bitwise(data.data() + 3, 1u << 20));
  const uint32_t head = wire::crc32(data.data(), 1000);
  EXPECT_EQ(wire::crc32(data.data() + 1000, 5000, head), crc32_bitwise(data.data(), 6000));
}

TEST(Codec, HelloRoundTrips) {
  std::vector<uint8_t> b;
  wire::HelloRequest rq;
  rq.min_version = 1;
  rq.max_version = 3;
  rq.host_max_payload = 16384;
  const auto rq2 = round_trip(rq, &b);
  EXPECT_EQ(rq2.min_version, 1);
  EXPECT_EQ(rq2.max_version, 3);
  EXPECT_EQ(rq2.host_max_payload, 16384u);
  EXPECT_EQ(printed(b), "req HELLO seq 16909060 min_version=0x01 max_version=0x03 host_max_payload=16384");
  wire::HelloReply rp;
  rp.version = 1;
  rp.board_id = 0xB0A20001u;
  rp.gmem_bytes = 64u << 20;
  rp.max_payload = 16384;
  rp.flash_bytes = 1u << 20;
  std::strcpy(rp.serial, "EMU-0001");
  std::memset(rp.firmware, 'x', 32);  // exactly the field's width: no NUL on the wire
  const auto rp2 = round_trip(rp, &b);
  EXPECT_EQ(rp2.board_id, 0xB0A20001u);
  EXPECT_EQ(rp2.gmem_bytes, 64u << 20);
  EXPECT_EQ(rp2.flash_bytes, 1u << 20);
  EXPECT_STREQ(rp2.serial, "EMU-0001");
  EXPECT_EQ(std::string(rp2.firmware), std::string(32, 'x'));
  EXPECT_NE(printed(b).find("rep HELLO seq 16909060 version=0x01 board_id=0xb0a20001"), std::string::npos);
}

TEST(Codec, RegisterPacketsRoundTrip) {
  std::vector<uint8_t> b;
  EXPECT_EQ(round_trip(wire::Read32Request{.addr = 0xF0000010u}, &b).addr, 0xF0000010u);
  EXPECT_EQ(printed(b), "req READ32 seq 16909060 addr=0xf0000010");
  EXPECT_EQ(round_trip(wire::Read32Reply{.value = 0xDEADBEEFu}, &b).value, 0xDEADBEEFu);
  const auto w = round_trip(wire::Write32Request{.addr = 4, .value = 5}, &b);
  EXPECT_EQ(w.addr, 4u);
  EXPECT_EQ(w.value, 5u);
  round_trip(wire::Write32Reply{}, &b);
  EXPECT_EQ(b.size(), wire::kHeaderBytes + wire::kCrcBytes);
  EXPECT_EQ(printed(b), "rep WRITE32 seq 16909060");
}

TEST(Codec, WriteBatchCarriesEveryPairInOrder) {
  std::vector<uint8_t> pairs(wire::WriteBatchRequest::kMaxPairs * wire::WritePair::kBytes);
  for (uint32_t i = 0; i < wire::WriteBatchRequest::kMaxPairs; ++i)
    wire::WritePair{0xF0000000u + 4 * i, i * 3}.store(pairs.data() + i * wire::WritePair::kBytes);
  wire::WriteBatchRequest rq;
  rq.pairs = {pairs.data(), wire::WriteBatchRequest::kMaxPairs};
  std::vector<uint8_t> b;
  const auto got = round_trip(rq, &b);
  ASSERT_EQ(got.pairs.count, wire::WriteBatchRequest::kMaxPairs);
  EXPECT_EQ(b.size(), wire::kMaxFrameBytes);  // the largest batch fills the largest frame exactly
  for (uint32_t i = 0; i < got.pairs.count; ++i) {
    EXPECT_EQ(got.pairs.at(i).addr, 0xF0000000u + 4 * i);
    EXPECT_EQ(got.pairs.at(i).value, i * 3);
  }
  EXPECT_NE(printed(b).find("pairs=[2048] { addr=0xf0000000 value=0x00000000 }"), std::string::npos);
  EXPECT_NE(printed(b).find(" ..."), std::string::npos);
  rq.pairs.count = wire::WriteBatchRequest::kMaxPairs + 1;
  uint8_t out[wire::kMaxFrameBytes + 64];
  EXPECT_EQ(wire::encode(rq, 1, 0, out, sizeof out), 0u) << "a batch above its max must not encode";
  EXPECT_EQ(round_trip(wire::WriteBatchReply{.applied = 7}, &b).applied, 7u);
}

TEST(Codec, BurstsCarryTheirBytes) {
  std::vector<uint8_t> data(wire::BurstWriteRequest::kMaxData);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 7 + 1);
  wire::BurstWriteRequest rq;
  rq.addr = 0x00123000u;
  rq.data = {data.data(), static_cast<uint32_t>(data.size())};
  std::vector<uint8_t> b;
  const auto got = round_trip(rq, &b);
  EXPECT_EQ(got.addr, 0x00123000u);
  ASSERT_EQ(got.data.size, data.size());
  EXPECT_EQ(std::memcmp(got.data.data, data.data(), data.size()), 0);
  EXPECT_NE(printed(b).find("data=16380 bytes [01 08 0f 16 1d 24 2b 32 ...]"), std::string::npos);
  const auto rr = round_trip(wire::BurstReadRequest{.addr = 8, .bytes = 16384}, &b);
  EXPECT_EQ(rr.bytes, 16384u);
  wire::BurstReadReply rp;
  rp.data = {data.data(), 3};
  const auto rp2 = round_trip(rp, &b);
  ASSERT_EQ(rp2.data.size, 3u);
  EXPECT_EQ(rp2.data.data[2], data[2]);
  EXPECT_NE(printed(b).find("data=3 bytes [01 08 0f]"), std::string::npos);
  round_trip(wire::BurstWriteReply{}, &b);
}

TEST(Codec, WaitIrqAndResetRoundTrip) {
  std::vector<uint8_t> b;
  EXPECT_EQ(round_trip(wire::WaitIrqRequest{.timeout_us = 250000}, &b).timeout_us, 250000u);
  EXPECT_EQ(printed(b), "req WAIT_IRQ seq 16909060 timeout_us=250000");
  const auto w = round_trip(wire::WaitIrqReply{.asserted = 1, .waited_us = 12}, &b);
  EXPECT_EQ(w.asserted, 1);
  EXPECT_EQ(w.waited_us, 12u);
  round_trip(wire::ResetRequest{}, &b);
  round_trip(wire::ResetReply{}, &b);
}

TEST(Codec, WaitIdleCarriesItsPostedWritesAndTheRegistersItFound) {
  uint8_t pairs[2 * wire::WritePair::kBytes];
  wire::WritePair{0xF00F0040u, 4}.store(pairs);
  wire::WritePair{0xF00F0044u, 5}.store(pairs + wire::WritePair::kBytes);
  wire::WaitIdleRequest rq;
  rq.want_int = 4;
  rq.ack_int = 7;
  rq.timeout_us = 2000000;
  rq.pairs = {pairs, 2};
  std::vector<uint8_t> b;
  const auto got = round_trip(rq, &b);
  EXPECT_EQ(got.want_int, 4u);
  EXPECT_EQ(got.ack_int, 7u);
  EXPECT_EQ(got.timeout_us, 2000000u);
  ASSERT_EQ(got.pairs.count, 2u);
  EXPECT_EQ(got.pairs.at(1).addr, 0xF00F0044u);
  EXPECT_EQ(got.pairs.at(1).value, 5u);
  EXPECT_NE(printed(b).find("req WAIT_IDLE seq 16909060 want_int=0x00000004 ack_int=0x00000007 timeout_us=2000000"),
            std::string::npos)
      << printed(b);
  const auto rp = round_trip(wire::WaitIdleReply{.outcome = wire::WaitOutcome::device_error, .status = 0x80000009u,
                                                 .int_status = 8, .error_info = 0x40, .waited_us = 3},
                             &b);
  EXPECT_EQ(rp.outcome, wire::WaitOutcome::device_error);
  EXPECT_EQ(rp.status, 0x80000009u);
  EXPECT_EQ(rp.error_info, 0x40u);
  EXPECT_NE(printed(b).find("outcome=device_error"), std::string::npos) << printed(b);
}

TEST(Codec, SubmitVbCarriesTheVbAndTheWait) {
  std::vector<uint8_t> vb(wire::SubmitVbRequest::kMaxVb);
  for (size_t i = 0; i < vb.size(); ++i) vb[i] = static_cast<uint8_t>(i * 5);
  wire::SubmitVbRequest rq;
  rq.vb_addr = 0x3FF000u;
  rq.want_int = 1;
  rq.ack_int = 7;
  rq.timeout_us = 2000000;
  rq.wait = 1;
  rq.vb = {vb.data(), static_cast<uint32_t>(vb.size())};
  std::vector<uint8_t> b;
  const auto got = round_trip(rq, &b);
  EXPECT_EQ(got.vb_addr, 0x3FF000u);
  EXPECT_EQ(got.wait, 1);
  ASSERT_EQ(got.vb.size, vb.size());
  EXPECT_EQ(std::memcmp(got.vb.data, vb.data(), vb.size()), 0);
  const auto rp = round_trip(
      wire::SubmitVbReply{.outcome = wire::WaitOutcome::idle, .int_status = 1, .waited_us = 2, .rung = 1}, &b);
  EXPECT_EQ(rp.outcome, wire::WaitOutcome::idle);
  EXPECT_EQ(rp.rung, 1);
  // A VB above the limit does not encode; an outcome past the list does not decode.
  rq.vb.size = wire::SubmitVbRequest::kMaxVb + 4;
  uint8_t out[wire::kMaxFrameBytes];
  EXPECT_EQ(wire::encode(rq, 1, 0, out, sizeof out), 0u);
  auto bad = b;
  bad[wire::kHeaderBytes] = 3;
  wire::put_u32(bad.data() + bad.size() - wire::kCrcBytes, wire::crc32(bad.data(), static_cast<uint32_t>(bad.size()) - wire::kCrcBytes));
  wire::Frame f;
  wire::Fault why;
  ASSERT_TRUE(wire::parse_frame(bad.data(), static_cast<uint32_t>(bad.size()), &f, &why));
  wire::SubmitVbReply r;
  EXPECT_FALSE(wire::decode(f, &r, &why));
  EXPECT_NE(std::string(why.reason).find("outcome 3 is not a WaitOutcome"), std::string::npos) << why.reason;
}

TEST(Codec, ReadMultiCarriesAddressesAndValuesInOrder) {
  uint8_t addrs[3 * wire::RegAddr::kBytes], values[3 * wire::RegValue::kBytes];
  for (uint32_t i = 0; i < 3; ++i) {
    wire::RegAddr{0xF0000100u + 4 * i}.store(addrs + 4 * i);
    wire::RegValue{i * 11}.store(values + 4 * i);
  }
  wire::ReadMultiRequest rq;
  rq.addrs = {addrs, 3};
  std::vector<uint8_t> b;
  const auto got = round_trip(rq, &b);
  ASSERT_EQ(got.addrs.count, 3u);
  EXPECT_EQ(got.addrs.at(2).addr, 0xF0000108u);
  wire::ReadMultiReply rp;
  rp.values = {values, 3};
  const auto back = round_trip(rp, &b);
  ASSERT_EQ(back.values.count, 3u);
  EXPECT_EQ(back.values.at(2).value, 22u);
  rq.addrs.count = wire::ReadMultiRequest::kMaxAddrs + 1;
  uint8_t out[wire::kMaxFrameBytes];
  EXPECT_EQ(wire::encode(rq, 1, 0, out, sizeof out), 0u);
}

TEST(Codec, FlashPacketsRoundTrip) {
  std::vector<uint8_t> b;
  uint8_t slots[2 * wire::SlotInfo::kBytes];
  wire::SlotInfo s0{.offset = 0x10000, .bytes = 0x70000, .valid = 1, .boot = 1, .image_bytes = 1234,
                    .image_crc = 0xCAFEF00Du, .generation = 9};
  wire::SlotInfo s1{.offset = 0x80000, .bytes = 0x70000};
  s0.store(slots);
  s1.store(slots + wire::SlotInfo::kBytes);
  wire::FlashInfoReply fi;
  fi.flash_bytes = 1u << 20;
  fi.sector_bytes = 4096;
  fi.write_granule = 1;
  fi.slots = {slots, 2};
  const auto fi2 = round_trip(fi, &b);
  EXPECT_EQ(fi2.sector_bytes, 4096u);
  ASSERT_EQ(fi2.slots.count, 2u);
  EXPECT_EQ(fi2.slots.at(0).image_crc, 0xCAFEF00Du);
  EXPECT_EQ(fi2.slots.at(0).generation, 9u);
  EXPECT_EQ(fi2.slots.at(0).boot, 1);
  EXPECT_EQ(fi2.slots.at(1).offset, 0x80000u);
  round_trip(wire::FlashInfoRequest{}, &b);
  const auto e = round_trip(wire::FlashEraseRequest{.offset = 4096, .bytes = 8192}, &b);
  EXPECT_EQ(e.offset, 4096u);
  EXPECT_EQ(e.bytes, 8192u);
  round_trip(wire::FlashEraseReply{}, &b);
  const uint8_t img[5] = {1, 2, 3, 4, 5};
  wire::FlashWriteRequest fw;
  fw.offset = 0x10000;
  fw.data = {img, 5};
  const auto fw2 = round_trip(fw, &b);
  EXPECT_EQ(fw2.data.size, 5u);
  EXPECT_EQ(fw2.data.data[4], 5);
  EXPECT_EQ(round_trip(wire::FlashWriteReply{.crc = 0x1234u}, &b).crc, 0x1234u);
  EXPECT_EQ(round_trip(wire::FlashReadRequest{.offset = 1, .bytes = 2}, &b).bytes, 2u);
  wire::FlashReadReply fr;
  fr.data = {img, 5};
  EXPECT_EQ(round_trip(fr, &b).data.size, 5u);
  const auto a = round_trip(wire::FlashActivateRequest{.slot = 1, .image_bytes = 5, .image_crc = 7}, &b);
  EXPECT_EQ(a.slot, 1u);
  EXPECT_EQ(a.image_crc, 7u);
  EXPECT_EQ(round_trip(wire::FlashActivateReply{.generation = 10}, &b).generation, 10u);
}

TEST(Codec, ErrorReplyCarriesCodeAddressDetailAndText) {
  const char* text = "unmapped address 0xF0030000 (read32)";
  wire::ErrorReply e;
  e.code = wire::ErrorCode::bus_error;
  e.addr = 0xF0030000u;
  e.detail = static_cast<uint32_t>(wire::BusKind::unmapped);
  e.text = {reinterpret_cast<const uint8_t*>(text), static_cast<uint32_t>(std::strlen(text))};
  uint8_t out[256];
  const uint32_t n = wire::encode(e, static_cast<uint8_t>(wire::Type::read32), 812, wire::kFlagRetransmit, out, sizeof out);
  ASSERT_GT(n, 0u);
  wire::Frame f;
  wire::Fault why;
  ASSERT_TRUE(wire::parse_frame(out, n, &f, &why)) << why.reason;
  EXPECT_TRUE(f.is_reply());
  EXPECT_TRUE(f.is_error());
  EXPECT_TRUE(f.is_retransmit());
  wire::ErrorReply got;
  ASSERT_TRUE(wire::decode(f, &got, &why)) << why.reason;
  EXPECT_EQ(got.code, wire::ErrorCode::bus_error);
  EXPECT_EQ(got.addr, 0xF0030000u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(got.text.data), got.text.size), text);
  char line[512];
  wire::format_frame(f, line, sizeof line);
  EXPECT_STREQ(line, "rep ERROR(READ32) seq 812 retransmit code=bus_error addr=0xf0030000 detail=0x00000001 "
                     "text='unmapped address 0xF0030000 (read32)'");
  // The OK decoder of the same type refuses an error frame.
  wire::Read32Reply ok;
  EXPECT_FALSE(wire::decode(f, &ok, &why));
}

TEST(Codec, TypeNamesLookUpInEitherCase) {
  wire::Type t{};
  ASSERT_TRUE(wire::type_from_name("write_batch", &t));
  EXPECT_EQ(t, wire::Type::write_batch);
  ASSERT_TRUE(wire::type_from_name("FLASH_ACTIVATE", &t));
  EXPECT_EQ(t, wire::Type::flash_activate);
  EXPECT_FALSE(wire::type_from_name("read33", &t));
  EXPECT_STREQ(wire::to_string(wire::Type::burst_read), "BURST_READ");
  EXPECT_STREQ(wire::to_string(static_cast<wire::Type>(200)), "?");
}

TEST(Codec, EncodeRefusesAnOutputBufferTooSmall) {
  uint8_t out[wire::kHeaderBytes + 4 + wire::kCrcBytes];
  EXPECT_EQ(wire::encode(wire::Read32Request{.addr = 1}, 1, 0, out, sizeof out - 1), 0u);
  EXPECT_EQ(wire::encode(wire::Read32Request{.addr = 1}, 1, 0, out, sizeof out), sizeof out);
}

}  // namespace
