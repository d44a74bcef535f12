// Render targets on the fake board: which FB_*/ZB_* registers a bind
// writes, when the old target's pixels are flushed, surfaces beside the
// default one, and what a refused target or an exhausted heap reports.
#include "common.h"

namespace {

namespace em = hw::emdavid;

struct RenderTargetTest : fake::DriverFixture {
  // Register writes of the FB/ZB block since the last call.
  std::vector<uint32_t> target_writes() {
    std::vector<uint32_t> offs;
    for (const auto& e : board.events) {
      if (e.kind != fake::Event::write) continue;
      const uint32_t off = e.addr - hw::board::map::kEmdavidBase;
      if (off >= em::FB_BASE::kOffset && off <= em::ZB_FORMAT::kOffset) offs.push_back(off);
    }
    board.events.clear();
    return offs;
  }
  // A colour-only RGBA8888 target in a fresh heap block.
  ddi::RenderTarget texture_target(uint16_t w, uint16_t h, em::ColorFormat f = em::ColorFormat::RGBA8888) {
    uint32_t addr = 0;
    EXPECT_EQ(dev.texture_alloc(w * h * ddi::color_bytes(f), &addr), ddi::Status::ok) << msg();
    ddi::RenderTarget t;
    t.width = w;
    t.height = h;
    t.has_color = true;
    t.color = {addr, w * ddi::color_bytes(f), f};
    return t;
  }
};

TEST_F(RenderTargetTest, SwitchingWritesOnlyTheRegistersThatDifferAndFlushesTheOldTargetFirst) {
  const ddi::RenderTarget surface = dev.target();
  ASSERT_TRUE(surface.has_color && surface.has_depth);
  const ddi::RenderTarget tex = texture_target(64, 32);
  // Something drawn to the surface makes its pixels worth flushing.
  ASSERT_EQ(dev.clear(ddi::kClearColor, 0, 1.0f, 0), ddi::Status::ok) << msg();
  board.commands = 0;
  target_writes();
  ASSERT_EQ(dev.bind_target(tex), ddi::Status::ok) << msg();
  EXPECT_TRUE(board.commands & em::COMMAND::FLUSH.mask()) << "the surface's pixels reach memory before the switch";
  // Colour-only: ZB_BASE/ZB_STRIDE keep their values, ZB_FORMAT.ENABLE drops.
  EXPECT_EQ(target_writes(), (std::vector<uint32_t>{em::FB_BASE::kOffset, em::FB_STRIDE::kOffset,
                                                    em::FB_SIZE::kOffset, em::ZB_FORMAT::kOffset}));
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), tex.color.addr);
  EXPECT_EQ(board.reg(em::FB_SIZE::kOffset), em::FB_SIZE::WIDTH.put(64) | em::FB_SIZE::HEIGHT.put(32));
  EXPECT_EQ(em::ZB_FORMAT::ENABLE.get(board.reg(em::ZB_FORMAT::kOffset)), 0u);

  // Binding it again costs nothing; nothing drawn means no flush either.
  board.commands = 0;
  ASSERT_EQ(dev.bind_target(tex), ddi::Status::ok) << msg();
  EXPECT_TRUE(target_writes().empty());
  ASSERT_EQ(dev.bind_target(surface), ddi::Status::ok) << msg();
  EXPECT_FALSE(board.commands & em::COMMAND::FLUSH.mask()) << "nothing was drawn to the texture";
  EXPECT_EQ(target_writes(), (std::vector<uint32_t>{em::FB_BASE::kOffset, em::FB_STRIDE::kOffset,
                                                    em::FB_SIZE::kOffset, em::ZB_FORMAT::kOffset}));
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), surface.color.addr);
  EXPECT_EQ(em::ZB_FORMAT::ENABLE.get(board.reg(em::ZB_FORMAT::kOffset)), 1u);
}

TEST_F(RenderTargetTest, ADepthOnlyTargetDetachesColourAndClearsOnlyDepth) {
  ddi::RenderTarget t = dev.target();
  t.has_color = false;
  ASSERT_EQ(dev.bind_target(t), ddi::Status::ok) << msg();
  EXPECT_EQ(em::FB_FORMAT::ENABLE.get(board.reg(em::FB_FORMAT::kOffset)), 0u);
  board.commands = 0;
  ASSERT_EQ(dev.clear(ddi::kClearColor | ddi::kClearDepth, 0, 1.0f, 0), ddi::Status::ok) << msg();
  EXPECT_EQ(board.commands, em::COMMAND::CLEAR_DEPTH.mask());
  uint32_t px;
  EXPECT_EQ(dev.read_pixels(0, 0, 1, 1, &px, true), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("no colour buffer"), std::string::npos) << msg();
}

TEST_F(RenderTargetTest, RefusedTargetsNameTheOffendingValueAndChangeNothing) {
  const ddi::RenderTarget good = texture_target(16, 16);
  ASSERT_EQ(dev.bind_target(good), ddi::Status::ok) << msg();
  target_writes();
  struct Case {
    const char* what;
    ddi::RenderTarget t;
    const char* needle;
  };
  std::vector<Case> cases;
  ddi::RenderTarget t = good;
  t.color.stride = 60;  // < 16 * 4
  cases.push_back({"short stride", t, "stride 60"});
  t = good;
  t.color.addr += 2;  // not a multiple of 4
  cases.push_back({"misaligned", t, "multiples of the pixel size"});
  t = good;
  t.height = 17;  // one row past the block
  cases.push_back({"past the block", t, "not inside one allocated block"});
  t = good;
  t.width = 0;
  cases.push_back({"empty", t, "0x16"});
  t = good;
  t.has_color = false;
  cases.push_back({"no buffers", t, "neither colour nor depth"});
  t = good;
  t.has_depth = true;
  t.depth = {good.color.addr, 64, em::DepthFormat::Z24S8};
  t.depth.addr += 4;  // 16 rows of 64 bytes from here run past the block
  cases.push_back({"depth past the block", t, "depth buffer of 1024 bytes"});
  for (const Case& c : cases) {
    EXPECT_EQ(dev.bind_target(c.t), ddi::Status::invalid_argument) << c.what;
    EXPECT_NE(msg().find(c.needle), std::string::npos) << c.what << ": " << msg();
    EXPECT_TRUE(target_writes().empty()) << c.what;
    EXPECT_EQ(dev.target().color.addr, good.color.addr) << c.what;
  }
}

TEST_F(RenderTargetTest, SurfacesLiveBesideTheDefaultOneAndSwapFlipsOnlyDoubleBufferedOnes) {
  ddi::SurfaceConfig window;
  window.width = 32;
  window.height = 16;
  window.color_format = em::ColorFormat::RGB565;
  ddi::SurfaceConfig pbuffer = window;
  pbuffer.buffers = 1;
  pbuffer.depth = false;
  ddi::Surface a, b;
  ASSERT_EQ(dev.surface_create(window, &a), ddi::Status::ok) << msg();
  ASSERT_EQ(dev.surface_create(pbuffer, &b), ddi::Status::ok) << msg();
  EXPECT_NE(a.color[0], a.color[1]);
  EXPECT_EQ(b.color[0], b.color[1]);
  EXPECT_EQ(a.color_stride, 64u);
  EXPECT_EQ(dev.surface_create(window, &a), ddi::Status::invalid_argument) << "a surface is created once";

  ASSERT_EQ(dev.bind_target(a.back_target()), ddi::Status::ok) << msg();
  EXPECT_EQ(board.reg(em::FB_FORMAT::kOffset),
            em::FB_FORMAT::FORMAT.put(em::ColorFormat::RGB565) | em::FB_FORMAT::ENABLE.put(1));
  const uint32_t first = a.color[a.back];
  ASSERT_EQ(dev.swap(&a), ddi::Status::ok) << msg();
  EXPECT_EQ(a.front().addr, first);
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), a.color[a.back]) << "the bound surface renders to its other buffer";

  ASSERT_EQ(dev.bind_target(b.back_target()), ddi::Status::ok) << msg();
  ASSERT_EQ(dev.swap(&b), ddi::Status::ok) << msg();
  EXPECT_EQ(board.reg(em::FB_BASE::kOffset), b.color[0]) << "a pbuffer does not flip";
  EXPECT_EQ(b.front().addr, b.color[0]);

  const uint32_t free_before = dev.heap().free_bytes();
  ASSERT_EQ(dev.surface_destroy(&b), ddi::Status::ok) << msg();
  EXPECT_FALSE(b.allocated);
  EXPECT_EQ(dev.heap().free_bytes(), free_before + 64u * 16u);
  EXPECT_EQ(dev.draw_triangles(nullptr, 0), ddi::Status::invalid_argument) << "the destroyed target was bound";
  ASSERT_EQ(dev.surface_destroy(&a), ddi::Status::ok) << msg();
  ASSERT_EQ(dev.bind_target(dev.default_surface().back_target()), ddi::Status::ok) << msg();
}

TEST_F(RenderTargetTest, HeapExhaustionNamesTheSizesAndWhatIsLeft) {
  // 8 MiB of graphics memory hold one 640x480 default surface (3.6 MiB) and
  // then one more 1024x1024 colour buffer at most.
  ddi::SurfaceConfig big;
  big.width = 1024;
  big.height = 1024;
  ddi::Surface s;
  const uint32_t free_bytes = dev.heap().free_bytes();
  EXPECT_EQ(dev.surface_create(big, &s), ddi::Status::out_of_memory);
  EXPECT_FALSE(s.allocated);
  char want[160];
  std::snprintf(want, sizeof want, "needs 2 x 4194304 colour + 4194304 depth bytes, graphics-memory heap has %u free",
                free_bytes);
  EXPECT_NE(msg().find(want), std::string::npos) << msg();
  EXPECT_EQ(dev.heap().free_bytes(), free_bytes) << "a failed create gives back what it took";
}

}  // namespace
