// The command processor on good and bad vertex buffers: status, interrupt and
// error reporting, and robustness against random VBs and register writes.
#include <gtest/gtest.h>

#include <random>

#include "emdavid_model/vb_decoder.h"
#include "hw_regs/emdavid_regs_table.h"
#include "model_harness.h"

namespace emdavid::test {
namespace {

std::vector<uint32_t> one_triangle_vb() {
  std::vector<uint32_t> vb{e::vb::vb_header(), e::vb::packet(e::Opcode::TRIANGLES, e::vb::kAttrColor, 3)};
  encode_vertex(vb, e::vb::kAttrColor, {1, 1, 0, rgba(255, 0, 0, 255)});
  encode_vertex(vb, e::vb::kAttrColor, {7, 1, 0, rgba(255, 0, 0, 255)});
  encode_vertex(vb, e::vb::kAttrColor, {1, 7, 0, rgba(255, 0, 0, 255)});
  return vb;
}

struct ErrorCase {
  const char* what;
  e::ErrorCode code;
  uint32_t info;
};

void expect_error(Harness& h, const ErrorCase& c) {
  EXPECT_EQ(h.error_code(), c.code) << c.what;
  EXPECT_EQ(h.r(e::ERROR_INFO::kOffset), c.info) << c.what;
  EXPECT_TRUE(e::STATUS::ERROR.get(h.r(e::STATUS::kOffset))) << c.what;
  EXPECT_FALSE(e::STATUS::VB_DONE.get(h.r(e::STATUS::kOffset))) << c.what;
  EXPECT_TRUE(h.r(e::INT_STATUS::kOffset) & e::INT_STATUS::ERROR.mask()) << c.what;
  EXPECT_EQ(h.r(e::VB_COUNT::kOffset), 0u) << c.what;
  EXPECT_TRUE(h.guards_intact()) << c.what;
}

TEST(VertexBuffer, GoodVbRendersSetsVbDoneAndCountsIt) {
  Harness h;
  h.target(8, 8);
  h.w(e::INT_ENABLE::kOffset, e::INT_ENABLE::VB_DONE.mask());
  h.kick(one_triangle_vb());
  EXPECT_EQ(h.r(e::STATUS::kOffset), e::STATUS::VB_DONE.mask());
  EXPECT_EQ(h.r(e::INT_STATUS::kOffset), e::INT_STATUS::VB_DONE.mask());
  EXPECT_TRUE(h.model().irq());
  EXPECT_EQ(h.r(e::VB_COUNT::kOffset), 1u);
  EXPECT_EQ(h.pixel(2, 2), rgba(255, 0, 0, 255));
  EXPECT_EQ(h.pixel(6, 6), 0u);
  EXPECT_EQ(h.counter(e::Counter::TRIANGLES_IN), 1u);
  EXPECT_EQ(h.counter(e::Counter::TRIANGLES_DRAWN), 1u);
  EXPECT_EQ(h.counter(e::Counter::VERTICES), 3u);
  EXPECT_EQ(h.counter(e::Counter::FRAGMENTS), h.counter(e::Counter::FRAGMENTS_PASSED));
  EXPECT_GE(h.counter(e::Counter::MEM_READ_BYTES), one_triangle_vb().size() * 4);
}

TEST(VertexBuffer, StatePacketWritesVbWritableRegistersAndCountsThem) {
  Harness h;
  h.state({{e::RASTER::kOffset, 0}, {e::FOG_COLOR::kOffset, 0x12345678}});
  EXPECT_EQ(h.r(e::RASTER::kOffset), 0u);
  EXPECT_EQ(h.r(e::FOG_COLOR::kOffset), 0x12345678u);
  EXPECT_EQ(h.counter(e::Counter::STATE_WRITES), 2u);
}

TEST(VertexBuffer, EachMalformedVbSetsItsErrorCodeAndErrorInfo) {
  const uint32_t hdr = e::vb::vb_header();
  const auto tri = one_triangle_vb();
  std::vector<std::pair<std::vector<uint32_t>, ErrorCase>> cases = {
      {{0x12345678}, {"bad magic", e::ErrorCode::BAD_MAGIC, 0}},
      {{hdr, 0x40000000}, {"opcode 4", e::ErrorCode::BAD_OPCODE, 4}},
      {{hdr, e::vb::packet(e::Opcode::NOP, 0, 0), e::vb::packet(e::Opcode::TRIANGLES, 0x20, 0)},
       {"undefined attribute bit", e::ErrorCode::BAD_OPCODE, 8}},
      {{hdr, e::vb::packet(e::Opcode::STATE, 0, 1), e::ID::kOffset, 0},
       {"STATE to a bus-only register", e::ErrorCode::BAD_REGISTER, 8}},
      {{hdr, e::vb::packet(e::Opcode::STATE, 0, 2), e::RASTER::kOffset, 0, 0x102, 0},
       {"STATE to a misaligned offset", e::ErrorCode::BAD_REGISTER, 16}},
      {{hdr, e::vb::packet(e::Opcode::STATE, 0, 2), e::RASTER::kOffset, 0},
       {"STATE pairs past VB_LEN", e::ErrorCode::TRUNCATED_PACKET, 4}},
      {{hdr, e::vb::packet(e::Opcode::TRIANGLES, 0, 4)}, {"4 vertices", e::ErrorCode::BAD_VERTEX_COUNT, 4}},
      {std::vector<uint32_t>(tri.begin(), tri.end() - 1), {"record cut off", e::ErrorCode::TRUNCATED_PACKET, 4}},
  };
  for (const auto& [vb, c] : cases) {
    Harness h;
    h.target(8, 8);
    h.kick(vb);
    expect_error(h, c);
  }
}

TEST(VertexBuffer, BadLengthsAndAddressesAreRejectedBeforeAnyRead) {
  struct Setup {
    uint32_t addr, len;
    ErrorCase c;
  };
  Harness probe;
  const uint32_t top = probe.gmem_bytes();
  const Setup setups[] = {
      {0, 0, {"VB_LEN 0", e::ErrorCode::BAD_LENGTH, 0}},
      {0, 6, {"VB_LEN not a multiple of 4", e::ErrorCode::BAD_LENGTH, 6}},
      {0, 4100, {"VB_LEN past 4096", e::ErrorCode::BAD_LENGTH, 4100}},
      {2, 8, {"misaligned VB_ADDR", e::ErrorCode::VB_ADDRESS_RANGE, 2}},
      {top - 4, 8, {"VB past the end of gmem", e::ErrorCode::VB_ADDRESS_RANGE, top - 4}},
      {0xFFFFFFFC, 8, {"VB_ADDR wrapping around", e::ErrorCode::VB_ADDRESS_RANGE, 0xFFFFFFFC}},
  };
  for (const auto& s : setups) {
    Harness h;
    h.w(e::VB_ADDR::kOffset, s.addr);
    h.w(e::VB_LEN::kOffset, s.len);
    h.w(e::DOORBELL::kOffset, 1);
    expect_error(h, s.c);
  }
}

TEST(VertexBuffer, FrameBufferAndTextureRangesAreCheckedBeforeDrawing) {
  {
    Harness h(1u << 20);
    h.target(8, 8);
    h.w(e::FB_BASE::kOffset, (1u << 20) - 64);
    h.kick(one_triangle_vb());
    expect_error(h, {"colour buffer past gmem", e::ErrorCode::FB_ADDRESS_RANGE, (1u << 20) - 64});
  }
  {
    Harness h(1u << 20);
    h.target(8, 8, e::ColorFormat::RGBA8888, true);
    h.w(e::ZB_BASE::kOffset, 0xFFFFFF00u);
    h.kick(one_triangle_vb());
    expect_error(h, {"depth buffer past gmem", e::ErrorCode::FB_ADDRESS_RANGE, 0xFFFFFF00u});
  }
  {
    Harness h;
    h.target(8, 8);
    h.w(e::FB_SIZE::kOffset, 0);
    h.kick(one_triangle_vb());
    expect_error(h, {"zero-sized frame buffer", e::ErrorCode::BAD_FB_CONFIG, 0});
  }
  {
    Harness h;
    h.target(8, 8);
    h.w(e::FB_STRIDE::kOffset, 16);
    h.kick(one_triangle_vb());
    expect_error(h, {"stride below width", e::ErrorCode::BAD_FB_CONFIG, 16});
  }
  {
    Harness h(1u << 20);
    h.target(8, 8);
    h.w(e::TEX_SIZE::offset(0), e::TEX_SIZE::LOG2_W.put(8) | e::TEX_SIZE::LOG2_H.put(8));
    h.w(e::TEX_BASE::offset(0), (1u << 20) - 1024);
    h.w(e::TEX_CTRL::offset(0), e::TEX_CTRL::kReset | e::TEX_CTRL::ENABLE.put(1));
    h.kick(one_triangle_vb());
    expect_error(h, {"texture past gmem", e::ErrorCode::TEX_ADDRESS_RANGE, (1u << 20) - 1024});
  }
  {
    Harness h;
    h.target(8, 8);
    h.w(e::TEX_SIZE::offset(1), e::TEX_SIZE::LOG2_W.put(12));
    h.w(e::TEX_CTRL::offset(1), e::TEX_CTRL::kReset | e::TEX_CTRL::ENABLE.put(1));
    h.kick(one_triangle_vb());
    expect_error(h, {"texture wider than 2048", e::ErrorCode::BAD_TEX_CONFIG,
                     e::TEX_CTRL::kReset | e::TEX_CTRL::ENABLE.put(1)});
  }
}

TEST(VertexBuffer, ClearingIntStatusErrorClearsTheStickyErrorState) {
  Harness h;
  h.kick({0});
  ASSERT_EQ(h.error_code(), e::ErrorCode::BAD_MAGIC);
  h.target(8, 8);
  h.kick(one_triangle_vb());  // a later good VB does not hide the first error
  EXPECT_EQ(h.error_code(), e::ErrorCode::BAD_MAGIC);
  EXPECT_EQ(h.r(e::VB_COUNT::kOffset), 1u);
  h.w(e::INT_STATUS::kOffset, e::INT_STATUS::ERROR.mask());
  EXPECT_EQ(h.error_code(), e::ErrorCode::NONE);
  EXPECT_FALSE(e::STATUS::ERROR.get(h.r(e::STATUS::kOffset)));
}

TEST(VertexBuffer, ProcessingStopsAtTheFirstError) {
  Harness h;
  h.target(8, 8);
  std::vector<uint32_t> vb{e::vb::vb_header(), e::vb::packet(e::Opcode::STATE, 0, 2), e::RASTER::kOffset, 0,
                           e::ID::kOffset, 0};
  const auto tri = one_triangle_vb();
  vb.insert(vb.end(), tri.begin() + 1, tri.end());
  h.kick(vb);
  EXPECT_EQ(h.error_code(), e::ErrorCode::BAD_REGISTER);
  EXPECT_EQ(h.r(e::ERROR_INFO::kOffset), 16u);
  EXPECT_EQ(h.r(e::RASTER::kOffset), 0u);  // the pair before the bad one was taken
  EXPECT_EQ(h.pixel(2, 2), 0u);           // the triangle after it was not drawn
}

// Random VB contents: sometimes valid headers and packets with random payload,
// sometimes plain noise. The model must never write outside gmem (guard bytes)
// nor crash; under the sanitizer build ASan checks every access.
TEST(VertexBuffer, RandomVbContentsNeverTouchMemoryOutsideGmem) {
  std::mt19937 rng(12345);
  Harness h(1u << 20);
  for (int iter = 0; iter < 300; ++iter) {
    h.target(64 + rng() % 64, 32 + rng() % 64, rng() % 2 ? e::ColorFormat::RGB565 : e::ColorFormat::RGBA8888,
             rng() % 2, rng() % 2 ? e::DepthFormat::Z24S8 : e::DepthFormat::Z32);
    std::vector<uint32_t> vb{rng() % 8 ? e::vb::vb_header() : static_cast<uint32_t>(rng())};
    const uint32_t packets = 1 + rng() % 6;
    for (uint32_t p = 0; p < packets && vb.size() < 900; ++p) {
      switch (rng() % 4) {
        case 0: {  // STATE with mostly writable registers and random values
          const uint32_t n = 1 + rng() % 8;
          vb.push_back(e::vb::packet(e::Opcode::STATE, 0, n));
          for (uint32_t k = 0; k < n; ++k) {
            const auto& r = e::kRegisters[rng() % std::size(e::kRegisters)];
            vb.push_back(r.vb_writable || rng() % 4 == 0 ? r.offset : 0x100 + 4 * (rng() % 20));
            vb.push_back(static_cast<uint32_t>(rng()));
          }
          break;
        }
        case 1: {  // TRIANGLES with random attributes and random record words
          const uint32_t attrs = rng() % 32, n = 3 * (1 + rng() % 6);
          vb.push_back(e::vb::packet(e::Opcode::TRIANGLES, attrs, n));
          for (uint32_t k = 0; k < n * e::vb::record_words(attrs); ++k) {
            const uint32_t r = static_cast<uint32_t>(rng());
            vb.push_back(k % e::vb::record_words(attrs) < 2 && rng() % 2 ? (r % (200u << 16)) : r);
          }
          break;
        }
        case 2: vb.push_back(static_cast<uint32_t>(rng())); break;
        default: vb.push_back(e::vb::packet(e::Opcode::NOP, 0, 0)); break;
      }
    }
    if (rng() % 4 == 0) vb.resize(rng() % vb.size() + 1);
    h.kick(vb);
    h.w(e::INT_STATUS::kOffset, 0xF);
    ASSERT_TRUE(h.guards_intact()) << "iteration " << iter;
  }
}

// Random writes to random registers (valid offsets of every register, random
// values), interleaved with draws and commands.
TEST(VertexBuffer, RandomRegisterWritesNeverTouchMemoryOutsideGmem) {
  std::mt19937 rng(777);
  Harness h(1u << 20);
  const auto tri = one_triangle_vb();
  for (int iter = 0; iter < 3000; ++iter) {
    const auto& r = e::kRegisters[rng() % std::size(e::kRegisters)];
    uint32_t v = static_cast<uint32_t>(rng());
    // Keep addresses inside gmem half of the time so draws actually happen.
    if (rng() % 2 && (r.offset == e::FB_BASE::kOffset || r.offset == e::ZB_BASE::kOffset ||
                      r.offset == e::TEX_BASE::offset(0) || r.offset == e::TEX_BASE::offset(1)))
      v &= 0xFFFF0;
    if (r.offset == e::CONTROL::kOffset && rng() % 8) v &= ~e::CONTROL::SOFT_RESET.mask();
    if (r.offset == e::FB_SIZE::kOffset && rng() % 4) v &= 0x00FF00FF;  // mostly small targets: fast clears
    if (r.offset == e::VB_ADDR::kOffset || r.offset == e::VB_LEN::kOffset) continue;
    h.w(r.offset, v);
    if (iter % 10 == 0) h.kick(tri);
    ASSERT_TRUE(h.guards_intact()) << "iteration " << iter << " wrote " << r.name;
  }
}

}  // namespace
}  // namespace emdavid::test

namespace emdavid::test {
namespace {

// One textured, depth-tested square; returns the harness for inspection.
std::unique_ptr<Harness> draw_textured_square(uint32_t pipes, uint32_t setup_cycles) {
  auto h = std::make_unique<Harness>(4u << 20);
  h->target(32, 32, e::ColorFormat::RGBA8888, true);
  h->w(e::CONTROL::kOffset, e::CONTROL::ENABLE.put(1) | e::CONTROL::PIPES.put(pipes));
  h->w(e::SETUP_TIMING::kOffset, e::SETUP_TIMING::SETUP_CYCLES.put(setup_cycles) | e::SETUP_TIMING::VERTEX_CYCLES.put(4));
  const uint32_t tex = h->free_base();
  h->state({{e::TEX_CTRL::offset(0), e::TEX_CTRL::ENABLE.put(1) | e::TEX_CTRL::MIN_FILTER.put(e::TexMinFilter::NEAREST) |
                                         e::TEX_CTRL::MAG_FILTER.put(e::TexMagFilter::NEAREST) | e::TEX_CTRL::LEVELS.put(1)},
            {e::TEX_SIZE::offset(0), e::TEX_SIZE::LOG2_W.put(4) | e::TEX_SIZE::LOG2_H.put(4)},
            {e::TEX_BASE::offset(0), tex},
            {e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(e::CompareFunc::ALWAYS) |
                                    e::DEPTH::WRITE.put(1)}});
  V a{0, 0, 0.5}, b{32, 0, 0.5}, c{0, 32, 0.5}, d{32, 32, 0.5};
  b.s0 = d.s0 = 1, c.t0 = d.t0 = 1;
  h->draw(e::vb::kAttrTex0, {a, b, c, b, d, c});
  return h;
}

TEST(Counters, CountTrianglesFragmentsTexelsCacheAccessesAndBytes) {
  auto h = draw_textured_square(1, 24);
  ASSERT_EQ(h->error_code(), e::ErrorCode::NONE);
  const uint64_t frags = h->counter(e::Counter::FRAGMENTS);
  EXPECT_EQ(frags, 32u * 32u);
  EXPECT_EQ(h->counter(e::Counter::FRAGMENTS_PASSED), frags);
  EXPECT_EQ(h->counter(e::Counter::TRIANGLES_IN), 2u);
  EXPECT_EQ(h->counter(e::Counter::VERTICES), 6u);
  EXPECT_EQ(h->counter(e::Counter::STATE_WRITES), 4u);
  EXPECT_EQ(h->counter(e::Counter::TEXELS), frags);  // NEAREST: one texel per fragment
  EXPECT_EQ(h->counter(e::Counter::TCACHE_HITS) + h->counter(e::Counter::TCACHE_MISSES), frags);
  EXPECT_EQ(h->counter(e::Counter::CCACHE_HITS) + h->counter(e::Counter::CCACHE_MISSES), frags);  // writes only
  EXPECT_EQ(h->counter(e::Counter::ZCACHE_HITS) + h->counter(e::Counter::ZCACHE_MISSES), 2 * frags);  // read + write
  // 16x16 RGBA texture = 1 KiB = 32 lines of 32 bytes, each fetched once.
  EXPECT_EQ(h->counter(e::Counter::TCACHE_MISSES), 32u);
  EXPECT_GE(h->counter(e::Counter::MEM_READ_BYTES), 32u * 32u);  // texture lines at least
  EXPECT_GT(h->counter(e::Counter::STALL_CYCLES), 0u);
  EXPECT_GE(h->counter(e::Counter::CYCLES), frags + h->counter(e::Counter::STALL_CYCLES));
  h->command(e::COMMAND::FLUSH.put(1));  // dirty colour and depth lines go back
  EXPECT_EQ(h->counter(e::Counter::MEM_WRITE_BYTES), 2u * 32u * 32u * 4u);
}

TEST(Counters, MorePipesTakeFewerCyclesAndSetupCyclesAddUp) {
  const uint64_t one = draw_textured_square(1, 24)->counter(e::Counter::CYCLES);
  const uint64_t four = draw_textured_square(4, 24)->counter(e::Counter::CYCLES);
  const uint64_t slow_setup = draw_textured_square(1, 255)->counter(e::Counter::CYCLES);
  EXPECT_LT(four, one);
  EXPECT_GE(one - four, 3u * 32u * 32u / 4u - 4u);  // span work divides among the pipes
  EXPECT_GT(slow_setup, one);
}

}  // namespace
}  // namespace emdavid::test
