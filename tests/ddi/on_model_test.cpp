// The driver on the real model (in-process board): render to a texture and
// sample it, the 16-bit frame-buffer formats, projective texturing divided
// per pixel, and cube maps, each against a float reference of what GL asks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "board_device.h"
#include "ddi/device.h"
#include "hw_regs/texture_layout.h"

namespace {

namespace em = hw::emdavid;

constexpr uint16_t kW = 64, kH = 64;

ddi::Vertex vertex(float x, float y, float inv_w = 1.0f) {
  ddi::Vertex v{};
  v.x = x;
  v.y = y;
  v.z = 0.5f;
  v.inv_w = inv_w;
  for (float& c : v.color) c = 1.0f;
  v.fog = 1.0f;
  for (auto& t : v.tex) t[3] = 1.0f;
  return v;
}

uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a = 255) { return r | g << 8 | b << 16 | a << 24; }

struct OnModel : ::testing::Test, test_common::BoardDevice {
  void SetUp() override { open(kW, kH, 2'000'000); }

  uint32_t upload(const void* texels, uint32_t bytes) {
    uint32_t addr = 0;
    EXPECT_EQ(dev.texture_alloc(bytes, &addr), ddi::Status::ok) << msg();
    EXPECT_EQ(dev.texture_upload(addr, texels, bytes), ddi::Status::ok) << msg();
    return addr;
  }

  // Unit 0 samples `format` at `base`, nearest, clamped, replacing the colour.
  static ddi::RasterState textured(uint32_t base, em::TexFormat format, uint8_t log2_w, uint8_t log2_h) {
    ddi::RasterState s;
    ddi::TextureUnitState& t = s.tex[0];
    t.enable = true;
    t.base = base;
    t.format = format;
    t.log2_w = log2_w;
    t.log2_h = log2_h;
    t.wrap_s = t.wrap_t = em::TexWrap::CLAMP_TO_EDGE;
    t.min_filter = em::TexMinFilter::NEAREST;
    t.mag_filter = em::TexMagFilter::NEAREST;
    t.env_mode = em::TexEnvMode::REPLACE;
    return s;
  }

  // Two triangles covering [0, w) x [0, h); tex(x, y) gives each corner's (s, t, r, q).
  template <class Tex>
  void quad(float w, float h, Tex tex, float inv_w[4] = nullptr) {
    const float cx[4] = {0, w, w, 0}, cy[4] = {0, 0, h, h};
    ddi::Vertex c[4];
    for (int i = 0; i < 4; ++i) {
      c[i] = vertex(cx[i], cy[i], inv_w ? inv_w[i] : 1.0f);
      const std::array<float, 4> t = tex(cx[i], cy[i]);
      for (int k = 0; k < 4; ++k) c[i].tex[0][k] = t[k];
    }
    const ddi::Vertex tris[6] = {c[0], c[1], c[2], c[0], c[2], c[3]};
    ASSERT_EQ(dev.draw_triangles(tris, 6), ddi::Status::ok) << msg();
  }

  std::vector<uint32_t> read_surface() {
    std::vector<uint32_t> img(kW * kH);
    EXPECT_EQ(dev.read_pixels(0, 0, kW, kH, img.data(), true), ddi::Status::ok) << msg();
    return img;
  }
};

// Each 16-bit format renders to a texture level, and sampling that level
// gives back exactly the pixels the target holds: same words, same order.
TEST_F(OnModel, RenderToTextureThenSampleGivesBackTheTargetsPixels) {
  const em::ColorFormat formats[] = {em::ColorFormat::RGBA8888, em::ColorFormat::RGB565, em::ColorFormat::RGBA4444,
                                     em::ColorFormat::RGBA5551};
  const em::TexFormat as_texture[] = {em::TexFormat::RGBA8888, em::TexFormat::RGB565, em::TexFormat::RGBA4444,
                                      em::TexFormat::RGBA5551};
  for (int f = 0; f < 4; ++f) {
    SCOPED_TRACE(static_cast<int>(f));
    const ddi::RenderTarget surface = dev.target();
    // A 32x32 texture with two levels; render into level 1 (16x16).
    const uint32_t bytes = em::texture_bytes(as_texture[f], 5, 5, 2);
    uint32_t base = 0;
    ASSERT_EQ(dev.texture_alloc(bytes, &base), ddi::Status::ok) << msg();
    ddi::RenderTarget level1;
    level1.width = level1.height = 16;
    level1.has_color = true;
    level1.color = {base + em::level_offset(as_texture[f], 5, 5, 1), 16 * ddi::color_bytes(formats[f]), formats[f]};
    ASSERT_EQ(dev.bind_target(level1), ddi::Status::ok) << msg();
    ddi::RasterState plain;
    plain.dither = false;
    ASSERT_EQ(dev.set_state(plain), ddi::Status::ok) << msg();
    ASSERT_EQ(dev.clear(ddi::kClearColor, rgba(0, 0, 255, 255), 1, 0), ddi::Status::ok) << msg();
    // A Gouraud triangle over half of the level: many distinct colours.
    ddi::Vertex tri[3] = {vertex(0, 0), vertex(16, 0), vertex(0, 16)};
    tri[0].color[1] = 0, tri[1].color[0] = 0.3f, tri[2].color[3] = 0.25f;
    ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
    std::vector<uint32_t> target(16 * 16);
    ASSERT_EQ(dev.read_pixels(0, 0, 16, 16, target.data(), true), ddi::Status::ok) << msg();
    EXPECT_EQ(target[15 * 16 + 15], rgba(0, 0, 255, 255)) << "outside the triangle: the clear colour";
    EXPECT_NE(target[0], target[15 * 16 + 15]);

    // Sample level 1 on the surface, texel for pixel (LOD is not asked: the
    // state stores only level 1's chain start, so point TEX_BASE at it).
    ASSERT_EQ(dev.bind_target(surface), ddi::Status::ok) << msg();
    ddi::RasterState s = textured(level1.color.addr, as_texture[f], 4, 4);
    s.dither = false;
    ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
    quad(16, 16, [](float x, float y) { return std::array<float, 4>{x / 16, y / 16, 0, 1}; });
    std::vector<uint32_t> sampled(16 * 16);
    ASSERT_EQ(dev.read_pixels(0, 0, 16, 16, sampled.data(), true), ddi::Status::ok) << msg();
    EXPECT_EQ(sampled, target);
    dev.texture_free(base);
  }
}

TEST_F(OnModel, SixteenBitTargetsQuantiseClearsAndBlendsAsTheirTexelFormats) {
  struct Case {
    em::ColorFormat format;
    uint16_t cleared;  // clear colour (255, 128, 0, 128) without dither
    uint16_t blended;  // after adding (0, 0, 255, 255) with blend ONE, ONE
  };
  // 4444: 255 -> 15, 128 -> (128 * 15 + 127) / 255 = 8; 5551: 128 -> 16 of 31, alpha 128 -> 1.
  const Case cases[] = {{em::ColorFormat::RGBA4444, 0xF808, 0xF8FF}, {em::ColorFormat::RGBA5551, 0xFC01, 0xFC3F},
                        {em::ColorFormat::RGB565, 0xFC00, 0xFC1F}};
  for (const Case& c : cases) {
    SCOPED_TRACE(static_cast<int>(c.format));
    ddi::SurfaceConfig sc;
    sc.width = sc.height = 8;
    sc.color_format = c.format;
    ASSERT_EQ(dev.configure_surface(sc), ddi::Status::ok) << msg();
    ddi::RasterState s;
    s.dither = false;
    ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
    ASSERT_EQ(dev.clear(ddi::kClearColor, rgba(255, 128, 0, 128), 1, 0), ddi::Status::ok) << msg();
    ASSERT_EQ(dev.finish(), ddi::Status::ok) << msg();
    uint16_t word = 0;
    const ddi::RenderTarget t = dev.target();
    uint32_t px = 0;  // read_pixels flushes the colour cache to memory
    ASSERT_EQ(dev.read_pixels(2, 3, 1, 1, &px, true), ddi::Status::ok) << msg();
    ASSERT_EQ(link.burst_read(t.color.addr + 3 * t.color.stride + 2 * 2, &word, 2), ddi::Status::ok);
    EXPECT_EQ(word, c.cleared);

    s.blend = true;
    s.blend_src_rgb = s.blend_dst_rgb = s.blend_src_alpha = s.blend_dst_alpha = em::BlendFactor::ONE;
    ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
    ddi::Vertex tri[3] = {vertex(0, 0), vertex(16, 0), vertex(0, 16)};
    for (auto& v : tri) v.color[0] = v.color[1] = 0;
    ASSERT_EQ(dev.draw_triangles(tri, 3), ddi::Status::ok) << msg();
    ASSERT_EQ(dev.read_pixels(2, 3, 1, 1, &px, true), ddi::Status::ok) << msg();
    ASSERT_EQ(link.burst_read(t.color.addr + 3 * t.color.stride + 2 * 2, &word, 2), ddi::Status::ok);
    EXPECT_EQ(word, c.blended) << "the destination was read back in its own format";

    // Dither spreads a mid value over neighbouring codes in a 4x4 pattern.
    s.blend = false;
    s.dither = true;
    ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
    ASSERT_EQ(dev.clear(ddi::kClearColor, rgba(100, 100, 100, 100), 1, 0), ddi::Status::ok) << msg();
    std::vector<uint32_t> img(64);
    ASSERT_EQ(dev.read_pixels(0, 0, 8, 8, img.data(), true), ddi::Status::ok) << msg();
    uint32_t lo = 255, hi = 0;
    for (uint32_t p : img) lo = std::min(lo, p & 0xFF), hi = std::max(hi, p & 0xFF);
    EXPECT_LT(lo, 100u);
    EXPECT_GT(hi, 100u);
  }
}

// Per-pixel projective division: s/q and t/q of interpolated (s, t, q),
// against a float reference, and visibly unlike dividing at the vertices.
TEST_F(OnModel, ProjectiveTexturingDividesPerPixelAsTheFloatReference) {
  // 16x16 texels, each a distinct colour: R = 16 * x, G = 16 * y.
  std::vector<uint32_t> texels(256);
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x) texels[y * 16 + x] = rgba(16 * x, 16 * y, 0);
  const uint32_t base = upload(texels.data(), 1024);
  ASSERT_EQ(dev.set_state(textured(base, em::TexFormat::RGBA8888, 4, 4)), ddi::Status::ok) << msg();
  // (s, t, q) linear in window space and 1/w per corner: the projector's
  // q grows to the right and up.
  const auto tex = [](float x, float y) {
    const float q = 1.0f + x / 32.0f + y / 64.0f;
    return std::array<float, 4>{x / 64.0f * q, y / 64.0f * q, 0, q};
  };
  float inv_w[4] = {1.0f, 0.5f, 0.25f, 0.8f};
  quad(kW, kH, tex, inv_w);
  const std::vector<uint32_t> img = read_surface();

  // Reference: perspective-correct interpolation of (s, t, q) by 1/w, then
  // s/q, t/q, then the texel whose square holds it.
  const float cx[4] = {0, kW, kW, 0}, cy[4] = {0, 0, kH, kH};
  const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
  uint32_t checked = 0, mismatched = 0, unlike_vertex_divide = 0;
  for (uint32_t py = 0; py < kH; ++py)
    for (uint32_t px = 0; px < kW; ++px) {
      const double x = px + 0.5, y = py + 0.5;
      for (const auto& t : tri) {
        const double x0 = cx[t[0]], y0 = cy[t[0]], x1 = cx[t[1]], y1 = cy[t[1]], x2 = cx[t[2]], y2 = cy[t[2]];
        const double d = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
        const double b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / d;
        const double b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / d;
        const double b0 = 1 - b1 - b2;
        if (b0 < 0 || b1 < 0 || b2 < 0) continue;
        const double b[3] = {b0, b1, b2};
        double s = 0, tt = 0, q = 0, iw = 0, sv = 0, tv = 0;
        for (int k = 0; k < 3; ++k) {
          const auto c = tex(cx[t[k]], cy[t[k]]);
          const double w = inv_w[t[k]];
          s += b[k] * c[0] * w, tt += b[k] * c[1] * w, q += b[k] * c[3] * w, iw += b[k] * w;
          sv += b[k] * c[0] / c[3] * w, tv += b[k] * c[1] / c[3] * w;
        }
        const double u = s / q * 16, v = tt / q * 16;
        // Skip pixels within fixed-point error of a texel edge.
        if (std::fabs(u - std::round(u)) < 0.02 || std::fabs(v - std::round(v)) < 0.02) break;
        const uint32_t want = rgba(16 * std::min(15u, static_cast<uint32_t>(u)), 16 * std::min(15u, static_cast<uint32_t>(v)), 0);
        ++checked;
        mismatched += img[py * kW + px] != want;
        const uint32_t per_vertex = rgba(16 * std::min(15u, static_cast<uint32_t>(sv / iw * 16)),
                                         16 * std::min(15u, static_cast<uint32_t>(tv / iw * 16)), 0);
        unlike_vertex_divide += per_vertex != want;
        break;
      }
    }
  EXPECT_GT(checked, 3000u);
  EXPECT_EQ(mismatched, 0u);
  EXPECT_GT(unlike_vertex_divide, 200u) << "the scene must tell per-pixel from per-vertex division";
}

// Cube map: faces of 4x4 texels, texel (face, x, y) = (40 * face, 60 * x,
// 60 * y); each pixel's direction is linear over the screen, so the float
// reference is the GL table at the pixel centre.
TEST_F(OnModel, CubeMapPicksTheFaceAndTexelOfTheGlTablePerPixel) {
  const uint32_t face_bytes = em::texture_bytes(em::TexFormat::RGBA8888, 2, 2, 1);
  std::vector<uint32_t> texels(em::cube_texture_bytes(em::TexFormat::RGBA8888, 2, 1) / 4);
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x)
        texels[(em::face_offset(em::TexFormat::RGBA8888, 2, 1, f) / 4) + y * 4 + x] = rgba(40 * f, 60 * x, 60 * y);
  ASSERT_EQ(face_bytes * 6, texels.size() * 4);
  const uint32_t base = upload(texels.data(), static_cast<uint32_t>(texels.size() * 4));
  ddi::RasterState s = textured(base, em::TexFormat::RGBA8888, 2, 2);
  s.tex[0].cube = true;
  s.tex[0].wrap_s = em::TexWrap::REPEAT;  // ignored: faces clamp
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();

  for (const float major : {1.0f, -1.0f}) {
    SCOPED_TRACE(major);
    // d(x, y) = (major, 3 (y / H) - 1.5, 3 (x / W) - 1.5): +-X in the
    // middle, +-Y above and below, +-Z left and right.
    const auto dir = [&](double x, double y) {
      return std::array<double, 3>{major, 3 * y / kH - 1.5, 3 * x / kW - 1.5};
    };
    float inv_w[4] = {1.0f, 0.5f, 0.3f, 0.9f};  // perspective must not bend the direction
    quad(kW, kH, [&](float x, float y) {
      const auto d = dir(x, y);
      return std::array<float, 4>{static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2]), 1};
    }, inv_w);
    const std::vector<uint32_t> img = read_surface();
    uint32_t checked = 0, mismatched = 0, faces_seen = 0;
    for (uint32_t py = 0; py < kH; ++py)
      for (uint32_t px = 0; px < kW; ++px) {
        // With 1/w varying, the interpolated direction is the perspective-
        // correct one, which for a direction linear in window space under
        // non-affine 1/w is not d(x, y) itself: reconstruct it exactly.
        const double x = px + 0.5, y = py + 0.5;
        const float cx[4] = {0, kW, kW, 0}, cy[4] = {0, 0, kH, kH};
        const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
        std::array<double, 3> r{};
        bool inside = false;
        for (const auto& t : tri) {
          const double x0 = cx[t[0]], y0 = cy[t[0]], x1 = cx[t[1]], y1 = cy[t[1]], x2 = cx[t[2]], y2 = cy[t[2]];
          const double d = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
          const double b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / d;
          const double b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / d;
          const double b[3] = {1 - b1 - b2, b1, b2};
          if (b[0] < 0 || b1 < 0 || b2 < 0) continue;
          for (int k = 0; k < 3; ++k) {
            const auto dk = dir(cx[t[k]], cy[t[k]]);
            for (int c = 0; c < 3; ++c) r[c] += b[k] * dk[c] * inv_w[t[k]];
          }
          inside = true;
          break;
        }
        if (!inside) continue;
        const double ax = std::fabs(r[0]), ay = std::fabs(r[1]), az = std::fabs(r[2]);
        uint32_t face;
        double sc, tc, ma;
        if (ax >= ay && ax >= az) {
          face = r[0] >= 0 ? 0 : 1, sc = r[0] >= 0 ? -r[2] : r[2], tc = -r[1], ma = ax;
        } else if (ay >= az) {
          face = r[1] >= 0 ? 2 : 3, sc = r[0], tc = r[1] >= 0 ? r[2] : -r[2], ma = ay;
        } else {
          face = r[2] >= 0 ? 4 : 5, sc = r[2] >= 0 ? r[0] : -r[0], tc = -r[1], ma = az;
        }
        const double u = (sc / ma + 1) / 2 * 4, v = (tc / ma + 1) / 2 * 4;
        const double second = ax >= ay && ax >= az ? std::max(ay, az) : ay >= az ? std::max(ax, az) : std::max(ax, ay);
        if (ma - second < 1e-3 * ma || std::fabs(u - std::round(u)) < 0.01 || std::fabs(v - std::round(v)) < 0.01)
          continue;  // within fixed-point error of a face or texel edge
        const auto texel = [](double c) { return std::min(3u, static_cast<uint32_t>(std::max(0.0, c))); };
        const uint32_t want = rgba(40 * face, 60 * texel(u), 60 * texel(v));
        ++checked;
        mismatched += img[py * kW + px] != want;
        faces_seen |= 1u << face;
      }
    EXPECT_GT(checked, 3000u);
    EXPECT_EQ(mismatched, 0u);
    EXPECT_EQ(faces_seen, major > 0 ? 0x3Du : 0x3Eu) << "X of the sign plus both Y and both Z faces";
  }
}

// Cube-map LOD comes from the selected face's coordinates: the whole +X
// face (16x16) over 4x4 pixels is 4 texels per pixel, LOD 2, level 2; over
// 64x64 pixels it is magnified, level 0. Each level has its own colour.
TEST_F(OnModel, CubeMapLodFollowsTheFaceCoordinatesDerivatives) {
  const em::TexFormat f = em::TexFormat::RGBA8888;
  const uint32_t levels = 5;
  std::vector<uint32_t> texels(em::cube_texture_bytes(f, 4, levels) / 4, 0);
  for (uint32_t face = 0; face < 6; ++face)
    for (uint32_t l = 0; l < levels; ++l) {
      const uint32_t at = (em::face_offset(f, 4, levels, face) + em::level_offset(f, 4, 4, l)) / 4;
      for (uint32_t i = 0; i < (256u >> (2 * l)); ++i) texels[at + i] = rgba(50 * l, 10 * face, 200);
    }
  const uint32_t base = upload(texels.data(), static_cast<uint32_t>(texels.size() * 4));
  ddi::RasterState s = textured(base, f, 4, 4);
  s.tex[0].cube = true;
  s.tex[0].levels = levels;
  s.tex[0].min_filter = em::TexMinFilter::NEAREST_MIPMAP_NEAREST;
  ASSERT_EQ(dev.set_state(s), ddi::Status::ok) << msg();
  for (const float side : {4.0f, 64.0f}) {
    SCOPED_TRACE(side);
    ASSERT_EQ(dev.clear(ddi::kClearColor, 0, 1, 0), ddi::Status::ok) << msg();
    // Direction (1, y', z') with y', z' across [-0.99, 0.99]: the +X face edge to edge.
    quad(side, side, [&](float x, float y) {
      return std::array<float, 4>{1.0f, 0.99f * (2 * y / side - 1), 0.99f * (2 * x / side - 1), 1};
    });
    const std::vector<uint32_t> img = read_surface();
    const uint32_t level = side < 8 ? 2 : 0;
    EXPECT_EQ(img[1 * kW + 1], rgba(50 * level, 0, 200));
    EXPECT_EQ(img[2 * kW + 2], rgba(50 * level, 0, 200));
  }
}

TEST_F(OnModel, ANonSquareCubeMapIsRefusedBeforeItReachesTheDevice) {
  ddi::RasterState s = textured(0, em::TexFormat::RGBA8888, 3, 2);
  s.tex[0].cube = true;
  EXPECT_EQ(dev.set_state(s), ddi::Status::invalid_argument);
  EXPECT_NE(msg().find("cube map"), std::string::npos) << msg();
}

}  // namespace
