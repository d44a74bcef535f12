// libFuzzer target, board side: input bytes are what a host sent down the
// socket. They go through the board's path: FrameReader (fed in uneven
// pieces), ReplyCache admission, the request decoder of the frame's type and
// the printer; and each error reply the board would send is encoded. Nothing
// may crash or read past its buffer. Run as it is and with CRCs recomputed.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "wire/frame.h"
#include "wire/packets.h"
#include "wire_fuzz_common.h"

namespace {

template <class Request>
void decode_and_answer(const wire::Frame& f) {
  Request r;
  wire::Fault why;
  static uint8_t reply[wire::kMaxFrameBytes];
  if (wire::decode(f, &r, &why)) return;
  // The error reply a board sends for it must encode and parse again.
  wire::ErrorReply e;
  e.code = why.code;
  e.detail = why.detail;
  e.text = {reinterpret_cast<const uint8_t*>(why.reason), 0};
  while (why.reason[e.text.size] && e.text.size < wire::ErrorReply::kMaxText) ++e.text.size;
  const uint32_t n = wire::encode(e, f.type, f.seq, 0, reply, sizeof reply);
  wire::Frame back;
  if (n == 0 || !wire::parse_frame(reply, n, &back, &why)) __builtin_trap();
}

void serve(const uint8_t* data, size_t size) {
  static wire::FrameReader reader;
  static wire::ReplyCache cache;
  cache.clear();
  char line[512];
  wire_fuzz::for_each_frame(reader, data, size, [&](const wire::Frame& f) {
    wire::Fault why;
    wire::format_frame(f, line, sizeof line);
    if (cache.admit(f, &why) == wire::ReplyCache::Verdict::execute) {
      // Remember the request itself as a stand-in reply: the cache must cope with any frame.
      cache.remember(f.seq, f.payload - wire::kHeaderBytes, f.frame_bytes());
    }
    switch (static_cast<wire::Type>(f.type)) {
      case wire::Type::hello: decode_and_answer<wire::HelloRequest>(f); break;
      case wire::Type::read32: decode_and_answer<wire::Read32Request>(f); break;
      case wire::Type::write32: decode_and_answer<wire::Write32Request>(f); break;
      case wire::Type::write_batch: {
        wire::WriteBatchRequest b;
        if (!wire::decode(f, &b, &why)) {
          decode_and_answer<wire::WriteBatchRequest>(f);
          break;
        }
        // Every pair is read as the board applies them, and stores back to the same bytes.
        for (uint32_t i = 0; i < b.pairs.count; ++i) {
          uint8_t again[wire::WritePair::kBytes];
          b.pairs.at(i).store(again);
          if (std::memcmp(again, b.pairs.data + i * wire::WritePair::kBytes, sizeof again) != 0) __builtin_trap();
        }
        break;
      }
      case wire::Type::burst_write: decode_and_answer<wire::BurstWriteRequest>(f); break;
      case wire::Type::burst_read: decode_and_answer<wire::BurstReadRequest>(f); break;
      case wire::Type::wait_irq: decode_and_answer<wire::WaitIrqRequest>(f); break;
      case wire::Type::reset: decode_and_answer<wire::ResetRequest>(f); break;
      case wire::Type::flash_info: decode_and_answer<wire::FlashInfoRequest>(f); break;
      case wire::Type::flash_erase: decode_and_answer<wire::FlashEraseRequest>(f); break;
      case wire::Type::flash_write: decode_and_answer<wire::FlashWriteRequest>(f); break;
      case wire::Type::flash_read: decode_and_answer<wire::FlashReadRequest>(f); break;
      case wire::Type::flash_activate: decode_and_answer<wire::FlashActivateRequest>(f); break;
      case wire::Type::wait_idle: decode_and_answer<wire::WaitIdleRequest>(f); break;
      case wire::Type::submit_vb: decode_and_answer<wire::SubmitVbRequest>(f); break;
      case wire::Type::read_multi: decode_and_answer<wire::ReadMultiRequest>(f); break;
      default:
        wire::check_payload(f, &why);
        break;
    }
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  serve(data, size);
  const std::vector<uint8_t> sealed = wire_fuzz::with_valid_crcs(data, size);
  serve(sealed.data(), sealed.size());
  return 0;
}
