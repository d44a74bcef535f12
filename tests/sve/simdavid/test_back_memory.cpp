// Graphics-memory layout and the din memory traces of a tiny known draw,
// and the operation counts of a known draw.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "back_fixture.h"

namespace simdavid::testing {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path trace_base() {
  return std::filesystem::temp_directory_path() / ("simdavid_back_din_" + std::to_string(::getpid()));
}

SurfaceDesc two_by_one() {
  SurfaceDesc d;
  d.width = 2;
  d.height = 1;
  return d;
}

class Traced : public Back {
 protected:
  Traced() : Back(two_by_one(), trace_base().string()) {}
  ~Traced() override {
    for (const char* s : {"texture", "color", "depth"}) std::filesystem::remove(trace_base().string() + "." + s + ".din");
  }
  std::string stream(const char* name) {
    raster.flush_traces();
    return read_text(trace_base().string() + "." + name + ".din");
  }
};

TEST_F(Traced, SurfaceAndTextureLevelsHaveRealAddressesFromZero) {
  // Colour at 0 (the first allocation), depth on the next 4 KiB boundary;
  // texture levels (64-byte aligned) fill the first gap that fits: here the
  // one behind the 8-byte colour buffer.
  EXPECT_EQ(raster.color_address(surface), 0u);
  EXPECT_EQ(raster.depth_address(surface), 0x1000u);
  const TextureId tex = raster.texture_create();
  raster.texture_image(tex, 0, 0, 2, 2, BaseFormat::rgba, nullptr);
  raster.texture_image(tex, 0, 1, 1, 1, BaseFormat::rgba, nullptr);
  EXPECT_EQ(raster.texture_level_address(tex, 0, 0), 0x40u);
  EXPECT_EQ(raster.texture_level_address(tex, 0, 1), 0x80u);
  raster.texture_destroy(tex);
  // A freed block is reused (first fit).
  const TextureId again = raster.texture_create();
  raster.texture_image(again, 0, 0, 2, 2, BaseFormat::rgba, nullptr);
  EXPECT_EQ(raster.texture_level_address(again, 0, 0), 0x40u);
}

TEST_F(Traced, TinyDrawWritesTheExpectedDinLinesPerStream) {
  ClearRequest clear;
  clear.color = clear.depth = true;
  raster.clear(RasterState{}, clear);
  const TextureId tex = raster.texture_create();
  const uint8_t texels[16] = {};
  raster.texture_image(tex, 0, 0, 2, 2, BaseFormat::rgba, texels);  // at 0x40
  RasterState s;
  s.depth_test = true;
  s.blend.enabled = true;
  s.units[0].enabled = true;
  s.units[0].texture = tex;
  s.units[0].min_filter = s.units[0].mag_filter = Filter::nearest;
  DrawTexRect r;
  r.x = 1;
  r.width = r.height = 1;  // pixel (1, 0)
  r.st[0] = {0.5, 0.5, 1, 1};  // s = t = 0.75: texel (1, 1) at 0x40 + 3 * 4
  raster.draw_tex(s, r);
  EXPECT_EQ(stream("texture"), "0 4c 4\n");
  // Clear: both colour words; draw: blend read and write of pixel 1 (address 4).
  EXPECT_EQ(stream("color"), "1 0 4\n1 4 4\n0 4 4\n1 4 4\n");
  EXPECT_EQ(stream("depth"), "1 1000 4\n1 1004 4\n0 1004 4\n1 1004 4\n");
  EXPECT_EQ(counts.mem_read_bytes, 12u);
  EXPECT_EQ(counts.mem_write_bytes, 24u);
}

class Counted : public Back {
 protected:
  Counted() : Back(make_desc(32, 32)) {}
};

TEST_F(Counted, KnownDrawCountsEveryStage) {
  // A 10x10 square (two triangles, 100 fragments) with alpha test, depth
  // test and bilinear texturing; then the same square behind it.
  ClearRequest clear;
  clear.color = clear.depth = true;
  raster.clear(RasterState{}, clear);
  const TextureId tex = raster.texture_create();
  std::vector<uint8_t> texels(4 * 4 * 4, 200);
  raster.texture_image(tex, 0, 0, 4, 4, BaseFormat::rgba, texels.data());
  RasterState s;
  s.depth_test = true;
  s.alpha_test = true;
  s.alpha_func = Compare::greater;
  s.alpha_ref = 0.5;
  s.units[0].enabled = true;
  s.units[0].texture = tex;
  s.units[0].min_filter = Filter::linear;
  const auto square = [&](double z, double alpha) {
    const Vertex a = vertex(2, 2, z, {1, 1, 1, alpha}), b = vertex(12, 2, z, {1, 1, 1, alpha});
    const Vertex c = vertex(12, 12, z, {1, 1, 1, alpha}), d = vertex(2, 12, z, {1, 1, 1, alpha});
    raster.triangle(s, a, b, c);
    raster.triangle(s, a, c, d);
  };
  square(0.5, 1);
  square(0.7, 1);     // hidden
  square(0.2, 0.25);  // alpha 0.25 * 200/255 fails
  EXPECT_EQ(counts.fragments, 300u);
  // Per square: the 36-pixel ring along the border and 22 more pixels within
  // 1 px of the diagonal (|i - j| <= 1, 28 pixels, 6 of them in the ring).
  EXPECT_EQ(counts.edge_fragments, 3u * 58);
  EXPECT_EQ(counts.texels, 300u * 4);
  EXPECT_EQ(counts.fragments_alpha_passed, 200u);
  EXPECT_EQ(counts.fragments_depth_passed, 100u);
  EXPECT_EQ(counts.fragments_passed, 100u);
  EXPECT_EQ(counts.z_reads, 200u);
  EXPECT_EQ(counts.z_writes, 100u);
  EXPECT_EQ(counts.color_writes, 100u);
  EXPECT_EQ(counts.color_reads, 0u);
  EXPECT_EQ(counts.triangles_zero_area, 0u);
}

TEST(CountFields, NameEveryCounterOnceInDeclarationOrder) {
  const auto fields = count_fields();
  EXPECT_EQ(fields.size() * sizeof(uint64_t), sizeof(OpCounts));
  OpCounts c;
  for (size_t i = 0; i < fields.size(); ++i) c.*fields[i].member = i + 1;
  const auto* raw = reinterpret_cast<const uint64_t*>(&c);
  for (size_t i = 0; i < fields.size(); ++i) EXPECT_EQ(raw[i], i + 1) << fields[i].name;
  EXPECT_STREQ(fields.front().name, "vertices");
}

}  // namespace
}  // namespace simdavid::testing
