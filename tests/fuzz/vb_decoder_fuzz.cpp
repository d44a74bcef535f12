// Fuzz target: the input bytes are a vertex buffer. They go once through the
// bare decoder (with a visitor that only counts) and once through a Model
// with a small graphics memory whose draw state the first STATE packets may
// change, so the command processor, setup and span stages all see hostile
// input. The model must not crash, hang, or touch memory outside gmem (ASan
// in sanitizer builds; guard bytes checked here in every build).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "emdavid_model/model.h"
#include "emdavid_model/vb_decoder.h"

namespace {

namespace e = hw::emdavid;

struct CountingVisitor {
  uint32_t packets = 0;
  uint32_t checksum = 0;  // of every record word handed out, so each one is read
  emdavid::VbResult state(uint32_t, uint32_t, uint32_t) { return ++packets, emdavid::VbResult{}; }
  emdavid::VbResult triangles(uint32_t, uint32_t attrs, const uint32_t* rec, uint32_t vertices) {
    // Touch every record word the decoder hands out: they must all lie in the VB.
    for (uint32_t i = 0; i < vertices * e::vb::record_words(attrs); ++i) checksum += rec[i];
    ++packets;
    return {};
  }
  void nop(uint32_t) { ++packets; }
  void end(uint32_t) { ++packets; }
};

constexpr uint32_t kGmem = 256u << 10;
constexpr uint32_t kGuard = 256;
constexpr uint8_t kGuardByte = 0x5C;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > e::vb::kMaxBytes) size = e::vb::kMaxBytes;
  // memcpy with a null pointer is undefined even for 0 bytes (libFuzzer
  // passes one for the empty input).
  std::vector<uint32_t> words((size + 3) / 4 + 1, 0);
  if (size != 0) std::memcpy(words.data(), data, size);
  CountingVisitor counter;
  (void)emdavid::decode_vb(words.data(), static_cast<uint32_t>(size / 4), counter);

  static std::vector<uint8_t> mem(kGmem + 2 * kGuard);
  std::memset(mem.data(), kGuardByte, mem.size());
  uint8_t* gmem = mem.data() + kGuard;
  std::memset(gmem, 0, kGmem);
  emdavid::Model model(gmem, kGmem);
  // A 64x64 RGBA target with a Z24S8 buffer; textures may point anywhere.
  model.write32(e::FB_STRIDE::kOffset, 64 * 4);
  model.write32(e::FB_SIZE::kOffset, e::FB_SIZE::WIDTH.put(64) | e::FB_SIZE::HEIGHT.put(64));
  model.write32(e::ZB_BASE::kOffset, 64 * 64 * 4);
  model.write32(e::ZB_STRIDE::kOffset, 64 * 4);
  model.write32(e::ZB_FORMAT::kOffset, e::ZB_FORMAT::ENABLE.put(1) | e::ZB_FORMAT::FORMAT.put(e::DepthFormat::Z24S8));
  const uint32_t vb_at = kGmem - e::vb::kMaxBytes;
  if (size != 0) std::memcpy(gmem + vb_at, data, size);
  model.write32(e::VB_ADDR::kOffset, vb_at);
  model.write32(e::VB_LEN::kOffset, static_cast<uint32_t>(size));
  model.write32(e::DOORBELL::kOffset, 1);
  model.write32(e::COMMAND::kOffset, e::COMMAND::CLEAR_COLOR.put(1) | e::COMMAND::FRAME_END.put(1));
  for (uint32_t i = 0; i < kGuard; ++i)
    if (mem[i] != kGuardByte || mem[kGuard + kGmem + i] != kGuardByte) std::abort();
  return 0;
}
