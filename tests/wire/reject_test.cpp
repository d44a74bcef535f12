// Every way a frame or payload can be malformed is refused, with the
// ErrorCode a board sends back for it and a reason naming the field; the
// board-side sequence rules (HELLO first, next or same number) hold.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "wire/crc32.h"
#include "wire/frame.h"
#include "wire/packets.h"

namespace {

// A frame of any type/flags/payload with a correct CRC (then tampered with by the test).
std::vector<uint8_t> raw_frame(uint8_t type, uint8_t flags, uint32_t seq, std::vector<uint8_t> payload) {
  std::vector<uint8_t> b(wire::kHeaderBytes + payload.size() + wire::kCrcBytes);
  if (!payload.empty()) std::memcpy(b.data() + wire::kHeaderBytes, payload.data(), payload.size());
  wire::seal_frame(b.data(), type, flags, seq, static_cast<uint32_t>(payload.size()));
  return b;
}

void reseal_crc(std::vector<uint8_t>& b) {
  const uint32_t body = static_cast<uint32_t>(b.size()) - wire::kCrcBytes;
  wire::put_u32(b.data() + body, wire::crc32(b.data(), body));
}

wire::Fault parse_fails(const std::vector<uint8_t>& b) {
  wire::Frame f;
  wire::Fault why;
  EXPECT_FALSE(wire::parse_frame(b.data(), static_cast<uint32_t>(b.size()), &f, &why));
  return why;
}

wire::Frame parsed(const std::vector<uint8_t>& b) {
  wire::Frame f;
  wire::Fault why;
  EXPECT_TRUE(wire::parse_frame(b.data(), static_cast<uint32_t>(b.size()), &f, &why)) << why.reason;
  return f;
}

const uint8_t kRead32 = static_cast<uint8_t>(wire::Type::read32);

TEST(ParseFrame, RejectsAFrameShorterThanHeaderAndCrc) {
  const std::vector<uint8_t> b(15, 0);
  const wire::Fault why = parse_fails(b);
  EXPECT_EQ(why.code, wire::ErrorCode::bad_length);
  EXPECT_STREQ(why.reason, "15 bytes, shorter than an empty frame (16)");
}

TEST(ParseFrame, RejectsBadMagic) {
  auto b = raw_frame(kRead32, 0, 1, {0, 0, 0, 0});
  b[0] ^= 1;
  reseal_crc(b);
  EXPECT_STREQ(parse_fails(b).reason, "magic 0xda5f != 0xda5e");
}

TEST(ParseFrame, RejectsAnotherVersionWithItsOwn) {
  auto b = raw_frame(kRead32, 0, 1, {0, 0, 0, 0});
  b[2] = wire::kVersion + 1;
  reseal_crc(b);
  const wire::Fault why = parse_fails(b);
  EXPECT_EQ(why.code, wire::ErrorCode::bad_version);
  EXPECT_EQ(why.detail, wire::kVersion);
  EXPECT_EQ(std::string(why.reason),
            "version " + std::to_string(wire::kVersion + 1) + ", this end speaks " + std::to_string(wire::kVersion));
}

TEST(ParseFrame, AcceptsAHelloOfAnyVersionSoItCanBeAnsweredWithBadVersion) {
  for (const uint8_t version : {uint8_t{1}, uint8_t{wire::kVersion + 1}}) {
    auto b = raw_frame(static_cast<uint8_t>(wire::Type::hello), 0, 1, {1, 1, 0, 0, 0, 0x40, 0, 0});
    b[2] = version;
    reseal_crc(b);
    wire::Frame f;
    wire::Fault why;
    ASSERT_TRUE(wire::parse_frame(b.data(), static_cast<uint32_t>(b.size()), &f, &why)) << why.reason;
    EXPECT_EQ(f.version, version);
  }
}

TEST(ParseFrame, RejectsUnknownFlagBitsAndANonZeroReservedByte) {
  auto b = raw_frame(kRead32, 0x80, 1, {0, 0, 0, 0});
  EXPECT_STREQ(parse_fails(b).reason, "unknown flag bits 0x80");
  b = raw_frame(kRead32, 0, 1, {0, 0, 0, 0});
  b[5] = 3;
  reseal_crc(b);
  const wire::Fault why = parse_fails(b);
  EXPECT_EQ(why.code, wire::ErrorCode::bad_field);
  EXPECT_EQ(why.offset, 5u);
}

TEST(ParseFrame, RejectsALengthAboveTheMaximumOrDisagreeingWithTheBytes) {
  std::vector<uint8_t> big(wire::kMaxPayload + 1, 0);
  auto b = raw_frame(kRead32, 0, 1, big);
  wire::put_u16(b.data() + 6, static_cast<uint16_t>(wire::kMaxPayload + 1));
  reseal_crc(b);
  wire::Fault why = parse_fails(b);
  EXPECT_EQ(why.code, wire::ErrorCode::bad_length);
  EXPECT_STREQ(why.reason, "payload length 16385 above the maximum 16384");
  b = raw_frame(kRead32, 0, 1, {0, 0, 0, 0});
  b.push_back(0);  // one byte more than the header says
  EXPECT_STREQ(parse_fails(b).reason, "21 bytes for a frame announcing a 4-byte payload");
  b.resize(b.size() - 2);  // truncated
  EXPECT_STREQ(parse_fails(b).reason, "19 bytes for a frame announcing a 4-byte payload");
}

TEST(ParseFrame, RejectsEveryFlippedBitThroughTheCrc) {
  const auto good = raw_frame(kRead32, 0, 7, {1, 2, 3, 4});
  for (size_t bit = 0; bit < good.size() * 8; ++bit) {
    auto b = good;
    b[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    wire::Frame f;
    wire::Fault why;
    EXPECT_FALSE(wire::parse_frame(b.data(), static_cast<uint32_t>(b.size()), &f, &why)) << "bit " << bit;
  }
  auto b = good;
  b[13] ^= 0x40;  // a payload bit: only the CRC can tell
  const wire::Fault why = parse_fails(b);
  EXPECT_EQ(why.code, wire::ErrorCode::bad_crc);
  EXPECT_EQ(why.detail, wire::crc32(b.data(), 16));
  EXPECT_NE(std::string(why.reason).find("computed over 16 bytes"), std::string::npos);
}

TEST(Decode, RejectsAWrongTypeDirectionOrErrorFrame) {
  const auto b = raw_frame(kRead32, 0, 1, {0, 0, 0, 0});
  wire::Fault why;
  wire::Write32Request w;
  EXPECT_FALSE(wire::decode(parsed(b), &w, &why));
  EXPECT_STREQ(why.reason, "type 2 is not WRITE32");
  wire::Read32Reply r;
  EXPECT_FALSE(wire::decode(parsed(b), &r, &why));
  EXPECT_STREQ(why.reason, "request frame where a READ32 reply was expected");
  const auto e = raw_frame(kRead32, wire::kFlagReply | wire::kFlagError, 1, std::vector<uint8_t>(12, 0));
  EXPECT_FALSE(wire::decode(parsed(e), &r, &why));
  EXPECT_STREQ(why.reason, "error reply where a READ32 reply was expected");
  wire::ErrorReply er;
  EXPECT_FALSE(wire::decode(parsed(b), &er, &why));
  EXPECT_STREQ(why.reason, "flags 0x00 are not an error reply");
}

TEST(Decode, RejectsAFixedPayloadOfTheWrongLength) {
  wire::Fault why;
  wire::Read32Request r;
  EXPECT_FALSE(wire::decode(parsed(raw_frame(kRead32, 0, 1, {0, 0, 0})), &r, &why));
  EXPECT_EQ(why.code, wire::ErrorCode::bad_length);
  EXPECT_EQ(why.detail, 3u);
  EXPECT_STREQ(why.reason, "payload length 3 != 4 for READ32 request");
  wire::ResetRequest z;
  EXPECT_FALSE(wire::decode(parsed(raw_frame(static_cast<uint8_t>(wire::Type::reset), 0, 1, {0})), &z, &why));
  EXPECT_STREQ(why.reason, "payload length 1 != 0 for RESET request");
}

TEST(Decode, RejectsAVariablePartThatIsNotWholeRecordsOrTooLong) {
  wire::Fault why;
  wire::WriteBatchRequest wb;
  const uint8_t batch = static_cast<uint8_t>(wire::Type::write_batch);
  EXPECT_FALSE(wire::decode(parsed(raw_frame(batch, 0, 1, std::vector<uint8_t>(12, 0))), &wb, &why));
  EXPECT_STREQ(why.reason, "payload length 12 not 0 + k*8 (k <= 2048) for WRITE_BATCH request");
  EXPECT_TRUE(wire::decode(parsed(raw_frame(batch, 0, 1, std::vector<uint8_t>(16, 0))), &wb, &why)) << why.reason;
  EXPECT_EQ(wb.pairs.count, 2u);
  // An error reply's text is bounded (120 bytes) below the frame maximum.
  wire::ErrorReply er;
  std::vector<uint8_t> p(12 + 121, 'a');
  wire::put_u16(p.data(), static_cast<uint16_t>(wire::ErrorCode::internal));
  EXPECT_FALSE(wire::decode(parsed(raw_frame(kRead32, wire::kFlagReply | wire::kFlagError, 1, p)), &er, &why));
  EXPECT_STREQ(why.reason, "payload length 133 not 12 + k*1 (k <= 120) for error reply");
  // FLASH_INFO lists at most 8 slots.
  wire::FlashInfoReply fi;
  std::vector<uint8_t> slots(12 + 9 * wire::SlotInfo::kBytes, 0);
  EXPECT_FALSE(wire::decode(
      parsed(raw_frame(static_cast<uint8_t>(wire::Type::flash_info), wire::kFlagReply, 1, slots)), &fi, &why));
  EXPECT_EQ(why.code, wire::ErrorCode::bad_length);
}

TEST(Decode, RejectsAnErrorCodeOutsideTheList) {
  wire::ErrorReply er;
  wire::Fault why;
  for (uint16_t code : {uint16_t{0}, uint16_t{13}, uint16_t{0xFFFF}}) {
    std::vector<uint8_t> p(12, 0);
    wire::put_u16(p.data(), code);
    EXPECT_FALSE(wire::decode(parsed(raw_frame(kRead32, wire::kFlagReply | wire::kFlagError, 1, p)), &er, &why));
    EXPECT_EQ(why.code, wire::ErrorCode::bad_field);
    EXPECT_EQ(why.offset, wire::kHeaderBytes);
    EXPECT_NE(std::string(why.reason).find("is not a ErrorCode"), std::string::npos) << why.reason;
  }
}

TEST(CheckPayload, NamesAnUnknownType) {
  wire::Fault why;
  EXPECT_FALSE(wire::check_payload(parsed(raw_frame(99, 0, 1, {})), &why));
  EXPECT_EQ(why.code, wire::ErrorCode::unknown_type);
  EXPECT_EQ(why.detail, 99u);
  EXPECT_STREQ(why.reason, "unknown type 99");
  EXPECT_TRUE(wire::check_payload(parsed(raw_frame(kRead32, 0, 1, {0, 0, 0, 0})), &why));
  char line[128];
  wire::format_frame(parsed(raw_frame(99, 0, 1, {})), line, sizeof line);
  EXPECT_STREQ(line, "req type99 seq 1");
  wire::format_frame(parsed(raw_frame(kRead32, 0, 1, {0})), line, sizeof line);
  EXPECT_STREQ(line, "req READ32 seq 1 <malformed: payload length 1 != 4 for READ32 request>");
}

// ---------------------------------------------------------------- reply cache

std::vector<uint8_t> request(wire::Type t, uint32_t seq) {
  std::vector<uint8_t> b(wire::kMaxFrameBytes);
  uint32_t n = 0;
  if (t == wire::Type::hello) n = wire::encode(wire::HelloRequest{.min_version = 1, .max_version = 1}, seq, 0, b.data(), b.size());
  else n = wire::encode(wire::Read32Request{.addr = 0}, seq, 0, b.data(), b.size());
  b.resize(n);
  return b;
}

std::vector<uint8_t> reply_to(wire::Type t, uint32_t seq) {
  std::vector<uint8_t> b(wire::kMaxFrameBytes);
  uint32_t n = 0;
  if (t == wire::Type::hello) n = wire::encode(wire::HelloReply{.version = 1}, seq, 0, b.data(), b.size());
  else n = wire::encode(wire::Read32Reply{.value = seq * 10}, seq, 0, b.data(), b.size());
  b.resize(n);
  return b;
}

TEST(ReplyCache, RequiresHelloFirst) {
  static wire::ReplyCache cache;
  cache.clear();
  wire::Fault why;
  EXPECT_EQ(cache.admit(parsed(request(wire::Type::read32, 5)), &why), wire::ReplyCache::Verdict::reject);
  EXPECT_EQ(why.code, wire::ErrorCode::hello_required);
  EXPECT_STREQ(why.reason, "READ32 before HELLO");
  EXPECT_EQ(cache.admit(parsed(request(wire::Type::hello, 5)), &why), wire::ReplyCache::Verdict::execute);
}

TEST(ReplyCache, ExecutesTheNextNumberReplaysTheLastAndRejectsOthers) {
  static wire::ReplyCache cache;
  cache.clear();
  wire::Fault why;
  ASSERT_EQ(cache.admit(parsed(request(wire::Type::hello, 100)), &why), wire::ReplyCache::Verdict::execute);
  auto hello_reply = reply_to(wire::Type::hello, 100);
  cache.remember(100, hello_reply.data(), static_cast<uint32_t>(hello_reply.size()));
  ASSERT_EQ(cache.admit(parsed(request(wire::Type::read32, 101)), &why), wire::ReplyCache::Verdict::execute);
  auto r = reply_to(wire::Type::read32, 101);
  cache.remember(101, r.data(), static_cast<uint32_t>(r.size()));
  // The same number again: the cached reply, flagged as a retransmission, CRC valid.
  EXPECT_EQ(cache.admit(parsed(request(wire::Type::read32, 101)), &why), wire::ReplyCache::Verdict::replay);
  uint32_t n = 0;
  const uint8_t* replay = cache.replay(&n);
  ASSERT_EQ(n, r.size());
  wire::Frame f;
  ASSERT_TRUE(wire::parse_frame(replay, n, &f, &why)) << why.reason;
  EXPECT_TRUE(f.is_retransmit());
  wire::Read32Reply value;
  ASSERT_TRUE(wire::decode(f, &value, &why));
  EXPECT_EQ(value.value, 1010u);
  // An old number (a duplicated request from before) or a jump ahead: rejected, never executed.
  for (uint32_t seq : {100u, 99u, 103u}) {
    EXPECT_EQ(cache.admit(parsed(request(wire::Type::read32, seq)), &why), wire::ReplyCache::Verdict::reject);
    EXPECT_EQ(why.code, wire::ErrorCode::seq_out_of_order);
    EXPECT_EQ(why.detail, 102u);
  }
  EXPECT_EQ(cache.admit(parsed(request(wire::Type::read32, 102)), &why), wire::ReplyCache::Verdict::execute);
  // A new HELLO re-opens with any number.
  EXPECT_EQ(cache.admit(parsed(request(wire::Type::hello, 7)), &why), wire::ReplyCache::Verdict::execute);
}

TEST(ReplyCache, SequenceNumbersWrap) {
  static wire::ReplyCache cache;
  cache.clear();
  wire::Fault why;
  auto h = reply_to(wire::Type::hello, 0xFFFFFFFFu);
  ASSERT_EQ(cache.admit(parsed(request(wire::Type::hello, 0xFFFFFFFFu)), &why), wire::ReplyCache::Verdict::execute);
  cache.remember(0xFFFFFFFFu, h.data(), static_cast<uint32_t>(h.size()));
  EXPECT_EQ(cache.admit(parsed(request(wire::Type::read32, 0)), &why), wire::ReplyCache::Verdict::execute);
}

}  // namespace
