// Seeded random input never crashes the decoders (ASan/UBSan runs make a
// read past the buffer fatal): random bytes, valid frames with random
// payload lengths and flags, and every accepted frame decodes in its own
// type's decoder and prints. The libFuzzer targets in tests/fuzz go further;
// this is the fixed-seed run every build makes.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "wire/frame.h"
#include "wire/packets.h"

namespace {

template <class Request, class Reply>
bool decode_one(const wire::Frame& f, wire::Fault* why) {
  if (f.is_reply()) {
    Reply v;
    return wire::decode(f, &v, why);
  }
  Request v;
  return wire::decode(f, &v, why);
}

// Decodes f with the decoder its header names, as a board or host would.
bool decode_as_its_type(const wire::Frame& f, wire::Fault* why) {
  using namespace wire;
  if (f.is_error()) {
    ErrorReply v;
    return decode(f, &v, why);
  }
  switch (static_cast<Type>(f.type)) {
    case Type::hello: return decode_one<HelloRequest, HelloReply>(f, why);
    case Type::read32: return decode_one<Read32Request, Read32Reply>(f, why);
    case Type::write32: return decode_one<Write32Request, Write32Reply>(f, why);
    case Type::write_batch: return decode_one<WriteBatchRequest, WriteBatchReply>(f, why);
    case Type::burst_write: return decode_one<BurstWriteRequest, BurstWriteReply>(f, why);
    case Type::burst_read: return decode_one<BurstReadRequest, BurstReadReply>(f, why);
    case Type::wait_irq: return decode_one<WaitIrqRequest, WaitIrqReply>(f, why);
    case Type::reset: return decode_one<ResetRequest, ResetReply>(f, why);
    case Type::flash_info: return decode_one<FlashInfoRequest, FlashInfoReply>(f, why);
    case Type::flash_erase: return decode_one<FlashEraseRequest, FlashEraseReply>(f, why);
    case Type::flash_write: return decode_one<FlashWriteRequest, FlashWriteReply>(f, why);
    case Type::flash_read: return decode_one<FlashReadRequest, FlashReadReply>(f, why);
    case Type::flash_activate: return decode_one<FlashActivateRequest, FlashActivateReply>(f, why);
    case Type::wait_idle: return decode_one<WaitIdleRequest, WaitIdleReply>(f, why);
    case Type::submit_vb: return decode_one<SubmitVbRequest, SubmitVbReply>(f, why);
    case Type::read_multi: return decode_one<ReadMultiRequest, ReadMultiReply>(f, why);
  }
  return false;
}

TEST(RandomPackets, NeverCrashAndAcceptedFramesDecodeAsTheirType) {
  std::mt19937 rng(20261215);
  std::vector<uint8_t> b(wire::kMaxFrameBytes);
  uint32_t accepted = 0, decoded = 0;
  char line[256];
  for (int i = 0; i < 20000; ++i) {
    const uint32_t payload = rng() % 3 == 0 ? rng() % 200 : rng() % 40;
    for (uint32_t k = 0; k < wire::kHeaderBytes + payload; ++k) b[k] = static_cast<uint8_t>(rng());
    const uint8_t type = static_cast<uint8_t>(rng() % 18);
    const uint8_t flags = static_cast<uint8_t>(rng() % 8);
    // Mostly sealed frames (so the payload checks behind the CRC are
    // reached), some raw bytes, some with a byte flipped after sealing.
    uint32_t n = wire::kHeaderBytes + payload + wire::kCrcBytes;
    const uint32_t mode = rng() % 4;
    if (mode != 0) wire::seal_frame(b.data(), type, flags, rng(), payload);
    if (mode == 3) b[rng() % n] ^= static_cast<uint8_t>(1u << (rng() % 8));
    if (rng() % 8 == 0) n = rng() % (n + 1);  // truncated
    wire::Frame f;
    wire::Fault why;
    if (!wire::parse_frame(b.data(), n, &f, &why)) continue;
    ++accepted;
    wire::format_frame(f, line, sizeof line);
    const bool shape_ok = wire::check_payload(f, &why);
    const bool ok = wire::is_known_type(f.type) || f.is_error() ? decode_as_its_type(f, &why) : false;
    // check_payload and the typed decoder agree, except on enum ranges only the decoder checks.
    if (ok) {
      EXPECT_TRUE(shape_ok) << line;
    }
    decoded += ok;
  }
  EXPECT_GT(accepted, 5000u) << "the generator must reach the payload decoders";
  EXPECT_GT(decoded, 500u);
}

TEST(RandomPackets, TheStreamReaderSurvivesRandomBytes) {
  std::mt19937 rng(7);
  static wire::FrameReader r;
  r.clear();
  std::vector<uint8_t> chunk(4096);
  uint32_t frames = 0;
  for (int round = 0; round < 400; ++round) {
    for (auto& c : chunk) c = static_cast<uint8_t>(rng() % 4 == 0 ? 0x5E : rng() % 4 == 0 ? 0xDA : rng());
    if (round % 5 == 0) {
      // Now and then a real frame among the noise.
      const uint32_t at = rng() % 2048;
      wire::encode(wire::Read32Request{.addr = 0}, 77, 0, chunk.data() + at, 64);
    }
    uint32_t fed = 0;
    while (fed < chunk.size()) {
      fed += r.feed(chunk.data() + fed, static_cast<uint32_t>(chunk.size()) - fed);
      wire::Frame f;
      wire::Fault why;
      for (;;) {
        const auto res = r.next(&f, &why);
        if (res == wire::FrameReader::Result::need_more) break;
        if (res == wire::FrameReader::Result::frame) {
          ++frames;
          wire::Fault again;
          EXPECT_TRUE(wire::parse_frame(f.payload - wire::kHeaderBytes, f.frame_bytes(), &f, &again)) << again.reason;
        }
      }
    }
  }
  EXPECT_GT(frames, 40u) << "the planted frames must come out of the noise";
}

}  // namespace
