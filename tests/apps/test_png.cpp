// The apps' own PNG encoder (apps/png.h) against the reference decoders:
// libpng reads back every image pixel for pixel (it checks every chunk's
// CRC-32), zlib inflates the zlib streams (checking their Adler-32), and
// Adler-32 matches its published check value.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "apps/png.h"
#include "png_reader.h"

namespace {

namespace fs = std::filesystem;
using apps::png::RowOrder;
using apps_test::PngImage;
using apps_test::Rows;

std::vector<uint8_t> noise(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(n);
  for (auto& b : v) b = static_cast<uint8_t>(rng());
  return v;
}

// A frame-like image: flat areas, gradients, hard edges.
std::vector<uint8_t> synthetic(uint32_t w, uint32_t h) {
  std::vector<uint8_t> v(static_cast<size_t>(w) * h * 4);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = &v[(static_cast<size_t>(y) * w + x) * 4];
      const bool disc = (x - w / 2.0) * (x - w / 2.0) + (y - h / 2.0) * (y - h / 2.0) < w * h / 9.0;
      p[0] = disc ? 220 : static_cast<uint8_t>(x * 255 / w);
      p[1] = disc ? 60 : static_cast<uint8_t>(y * 255 / h);
      p[2] = static_cast<uint8_t>(((x / 8) ^ (y / 8)) & 1 ? 200 : 40);
      p[3] = 255;
    }
  return v;
}

void expect_round_trip(uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) {
  const std::vector<uint8_t> file = apps::png::encode_rgba(w, h, rgba.data(), RowOrder::top_down);
  PngImage d;
  std::string why;
  ASSERT_TRUE(apps_test::decode_png(file, Rows::top_down, &d, &why)) << w << "x" << h << ": libpng: " << why;
  EXPECT_EQ(d.width, w);
  EXPECT_EQ(d.height, h);
  EXPECT_TRUE(d.rgba == rgba) << w << "x" << h << ": decoded pixels differ";
}

TEST(PngEncoder, Adler32MatchesItsCheckValueAndZlib) {
  const std::string s = "123456789";
  const std::span<const uint8_t> b(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  EXPECT_EQ(apps::png::adler32(b), 0x091E01DEu);
  // Continuing a checksum equals checksumming the concatenation.
  EXPECT_EQ(apps::png::adler32(b.subspan(4), apps::png::adler32(b.first(4))), 0x091E01DEu);
  // Adler-32's modulo reduction over a long run of 0xFF (zlib agrees).
  const std::vector<uint8_t> ff(100000, 0xFF);
  EXPECT_EQ(apps::png::adler32(ff), static_cast<uint32_t>(::adler32(1, ff.data(), static_cast<uInt>(ff.size()))));
}

TEST(PngEncoder, ZlibStreamsInflateWithZlib) {
  std::vector<std::vector<uint8_t>> inputs = {{}, {42}, noise(70000, 1), std::vector<uint8_t>(100000, 7)};
  // Matches at every distance up to the 32 KiB window and lengths past 258.
  std::vector<uint8_t> periodic = noise(32768, 2);
  for (int k = 0; k < 3; ++k) periodic.insert(periodic.end(), periodic.begin(), periodic.begin() + 32768);
  inputs.push_back(periodic);
  std::vector<uint8_t> text;
  for (int i = 0; i < 3000; ++i) {
    const std::string w = "frame " + std::to_string(i % 97) + " of scene gouraud; ";
    text.insert(text.end(), w.begin(), w.end());
  }
  inputs.push_back(text);
  for (const auto& in : inputs) {
    const std::vector<uint8_t> z = apps::png::zlib_compress(in);
    std::vector<uint8_t> out(in.size() + 1);
    uLongf out_len = static_cast<uLongf>(out.size());
    ASSERT_EQ(::uncompress(out.data(), &out_len, z.data(), static_cast<uLong>(z.size())), Z_OK) << in.size() << " bytes";
    out.resize(out_len);
    EXPECT_TRUE(out == in) << in.size() << " bytes: inflated data differ";
  }
  // Real compression: repetitive data shrinks a lot, noise grows by at most
  // the stored-block overhead.
  EXPECT_LT(apps::png::zlib_compress(text).size(), text.size() / 10);
  EXPECT_LE(apps::png::zlib_compress(inputs[2]).size(), inputs[2].size() + 2 + 5 * 2 + 4);
}

TEST(PngEncoder, LibpngDecodesEdgeSizesPixelForPixel) {
  uint32_t seed = 10;
  for (uint32_t w : {1u, 2u, 3u, 5u, 7u, 17u, 31u, 255u, 257u})
    for (uint32_t h : {1u, 2u, 3u, 9u}) {
      expect_round_trip(w, h, noise(static_cast<size_t>(w) * h * 4, seed++));
      expect_round_trip(w, h, synthetic(w, h));
    }
}

TEST(PngEncoder, LibpngDecodesFrameSizedImagesAndTheyCompress) {
  for (auto [w, h] : {std::pair{640u, 480u}, std::pair{256u, 256u}, std::pair{641u, 479u}}) {
    const std::vector<uint8_t> img = synthetic(w, h);
    expect_round_trip(w, h, img);
    EXPECT_LT(apps::png::encode_rgba(w, h, img.data(), RowOrder::top_down).size(), img.size() / 8) << w << "x" << h;
    expect_round_trip(w, h, noise(img.size(), w));
  }
}

TEST(PngEncoder, ReencodesTheReviewedGoldenFramesLosslessly) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(EMDAVID_GOLDEN_DIR)) {
    if (e.path().extension() != ".png") continue;
    PngImage golden;
    std::string why;
    ASSERT_TRUE(apps_test::read_png(e.path(), Rows::top_down, &golden, &why)) << why;
    expect_round_trip(golden.width, golden.height, golden.rgba);
    ++n;
  }
  EXPECT_GE(n, 4u) << "no golden frames under " << EMDAVID_GOLDEN_DIR;
}

TEST(PngEncoder, BottomUpRowsAreStoredTopFirst) {
  const std::vector<uint8_t> img = noise(7 * 5 * 4, 99);
  std::vector<uint8_t> flipped(img.size());
  for (uint32_t y = 0; y < 5; ++y) std::memcpy(&flipped[y * 28], &img[(4 - y) * 28], 28);
  EXPECT_EQ(apps::png::encode_rgba(7, 5, flipped.data(), RowOrder::bottom_up),
            apps::png::encode_rgba(7, 5, img.data(), RowOrder::top_down));
}

TEST(PngEncoder, SameImageGivesTheSameBytes) {
  const std::vector<uint8_t> img = synthetic(320, 240);
  EXPECT_EQ(apps::png::encode_rgba(320, 240, img.data(), RowOrder::top_down),
            apps::png::encode_rgba(320, 240, img.data(), RowOrder::top_down));
}

TEST(PngEncoder, RefusesAnEmptyImage) {
  const uint8_t px[4] = {};
  EXPECT_THROW(apps::png::encode_rgba(0, 1, px, RowOrder::top_down), std::invalid_argument);
  EXPECT_THROW(apps::png::encode_rgba(1, 0, px, RowOrder::top_down), std::invalid_argument);
}

}  // namespace
