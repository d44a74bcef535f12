// Scratch timing of the model on one host core (not a test: timings do not
// belong in the suite). Pre-encodes the VBs into graphics memory and measures
// the CPU time of the doorbells plus the per-frame clear and frame end:
//   - a lit 100k-vertex scene: 33.3k Gouraud triangles over 640x480, depth test;
//   - 2-pixel triangles: a mesh of 2x2-pixel quads, 100k vertices per frame;
//   - the same 2-pixel triangles scattered at random over the screen;
//   - a textured grid (bilinear, 256x256 RGBA8888) three ways: plain 2D,
//     projective (q varies: per-pixel divide by Q0) and cube map (R0).
// Usage: emdavid_span_timing [generic]   (generic = Params::specialised_spans false)
#include <time.h>

#include <cstdio>
#include <cstring>
#include <random>

#include "model_harness.h"

namespace emdavid::test {
namespace {

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

using VbList = std::vector<std::pair<uint32_t, uint32_t>>;  // (address, bytes)

VbList prepare(Harness& h, uint32_t attrs, const std::vector<V>& verts, uint32_t base) {
  VbList list;
  const uint32_t per_vb = ((e::vb::kMaxWords - 2) / (3 * e::vb::record_words(attrs))) * 3;
  uint32_t at = base;
  for (size_t first = 0; first < verts.size(); first += per_vb) {
    const size_t n = std::min<size_t>(per_vb, verts.size() - first);
    std::vector<uint32_t> vb{e::vb::vb_header(), e::vb::packet(e::Opcode::TRIANGLES, attrs, static_cast<uint32_t>(n))};
    for (size_t i = 0; i < n; ++i) encode_vertex(vb, attrs, verts[first + i]);
    std::memcpy(h.gmem() + at, vb.data(), vb.size() * 4);
    list.push_back({at, static_cast<uint32_t>(vb.size() * 4)});
    at += e::vb::kMaxBytes;
  }
  return list;
}

// Seconds per frame, best of `rounds` rounds of `frames` frames.
double seconds_per_frame(Harness& h, const VbList& vbs, int frames, int rounds = 2) {
  double best = 1e30;
  for (int r = 0; r < rounds; ++r) {
    const double t0 = cpu_seconds();
    for (int f = 0; f < frames; ++f) {
      h.command(e::COMMAND::CLEAR_COLOR.put(1) | e::COMMAND::CLEAR_DEPTH.put(1));
      for (auto [addr, bytes] : vbs) {
        h.w(e::VB_ADDR::kOffset, addr);
        h.w(e::VB_LEN::kOffset, bytes);
        h.w(e::DOORBELL::kOffset, 1);
      }
      h.command(e::COMMAND::FRAME_END.put(1));
    }
    best = std::min(best, (cpu_seconds() - t0) / frames);
  }
  return best;
}

int run(bool specialised) {
  Params params;
  params.specialised_spans = specialised;
  Harness h(64u << 20, params);
  h.target(640, 480, e::ColorFormat::RGBA8888, true);
  h.state({{e::DEPTH::kOffset, e::DEPTH::TEST_ENABLE.put(1) | e::DEPTH::FUNC.put(e::CompareFunc::LEQUAL) |
                                   e::DEPTH::WRITE.put(1)}});
  std::mt19937 rng(1);
  const char* name = specialised ? "specialised" : "generic";
  const uint32_t vb_area = 32u << 20;

  std::vector<V> lit;
  const int cells = 129;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      auto mk = [&](int a, int b) {
        V v;
        v.x = a * 640.0 / cells, v.y = b * 480.0 / cells, v.z = 0.3 + 0.4 * (rng() % 1000) / 1000.0;
        v.color = static_cast<uint32_t>(rng());
        return v;
      };
      const V a = mk(i, j), b = mk(i + 1, j), c = mk(i, j + 1), d = mk(i + 1, j + 1);
      lit.insert(lit.end(), {a, b, c, b, d, c});
    }
  lit.resize(99999);
  double t = seconds_per_frame(h, prepare(h, e::vb::kAttrColor, lit, vb_area), 10);
  std::printf("%s lit scene: %zu triangles, %.2f ms/frame, %.1f frames/s\n", name, lit.size() / 3, t * 1e3, 1 / t);

  std::vector<V> mesh, scattered;
  for (int j = 0; j < 240 && mesh.size() < 99999; ++j)
    for (int i = 0; i < 320 && mesh.size() < 99999; ++i) {
      auto mk = [&](double x, double y) {
        V v;
        v.x = x, v.y = y, v.z = 0.5, v.color = static_cast<uint32_t>(rng());
        return v;
      };
      const V a = mk(2 * i, 2 * j), b = mk(2 * i + 2, 2 * j), c = mk(2 * i, 2 * j + 2), d = mk(2 * i + 2, 2 * j + 2);
      mesh.insert(mesh.end(), {a, b, c, b, d, c});
    }
  mesh.resize(99999);
  t = seconds_per_frame(h, prepare(h, e::vb::kAttrColor, mesh, vb_area), 10);
  std::printf("%s 2-pixel triangles (mesh): %.2f M triangles/s\n", name, mesh.size() / 3 / t / 1e6);

  for (int k = 0; k < 33333; ++k) {
    V a;
    a.x = 1 + (rng() % 6380) / 10.0, a.y = 1 + (rng() % 4780) / 10.0, a.z = 0.5, a.color = static_cast<uint32_t>(rng());
    V b = a, c = a;
    b.x += 2, c.y += 2;
    scattered.insert(scattered.end(), {a, b, c});
  }
  t = seconds_per_frame(h, prepare(h, e::vb::kAttrColor, scattered, vb_area), 10);
  std::printf("%s 2-pixel triangles (scattered): %.2f M triangles/s\n", name, scattered.size() / 3 / t / 1e6);

  // Textured grid: 2D texture and cube faces share one 6 x 256x256 block.
  const uint32_t tex = h.free_base();
  for (uint32_t i = 0; i < 6u * 256 * 256; ++i) {
    const uint32_t texel = static_cast<uint32_t>(rng());
    std::memcpy(h.gmem() + tex + 4 * i, &texel, 4);
  }
  const uint32_t ctrl = e::TEX_CTRL::ENABLE.put(1) | e::TEX_CTRL::MIN_FILTER.put(e::TexMinFilter::LINEAR) |
                        e::TEX_CTRL::MAG_FILTER.put(e::TexMagFilter::LINEAR) | e::TEX_CTRL::LEVELS.put(1);
  h.state({{e::TEX_CTRL::offset(0), ctrl},
           {e::TEX_SIZE::offset(0), e::TEX_SIZE::LOG2_W.put(8) | e::TEX_SIZE::LOG2_H.put(8)},
           {e::TEX_BASE::offset(0), tex},
           {e::TEX_ENV::offset(0), e::TEX_ENV::MODE.put(e::TexEnvMode::MODULATE)}});
  for (V& v : lit) {
    v.q = 1.0 / (1.0 + v.y / 480.0);  // a floor receding upwards
    v.s0 = v.x / 160.0, v.t0 = v.y / 120.0;
  }
  const uint32_t tex_attrs = e::vb::kAttrColor | e::vb::kAttrQ | e::vb::kAttrTex0;
  t = seconds_per_frame(h, prepare(h, tex_attrs, lit, vb_area), 10);
  std::printf("%s textured grid (2D): %.2f ms/frame\n", name, t * 1e3);
  for (V& v : lit) {
    v.q0 = 1.0 + v.x / 640.0;
    v.s0 *= v.q0, v.t0 *= v.q0;
    v.q0 /= 2;  // largest |Q0| 1.0, as the driver scales it
    v.s0 /= 2, v.t0 /= 2;
  }
  t = seconds_per_frame(h, prepare(h, tex_attrs | e::vb::kAttrQ0, lit, vb_area), 10);
  std::printf("%s textured grid (projective): %.2f ms/frame\n", name, t * 1e3);
  h.state({{e::TEX_CTRL::offset(0), ctrl | e::TEX_CTRL::CUBE.put(1)}});
  for (V& v : lit) v.s0 = 1.0, v.t0 = v.y / 240.0 - 1.0, v.r0 = v.x / 320.0 - 1.0;
  t = seconds_per_frame(h, prepare(h, tex_attrs | e::vb::kAttrR0, lit, vb_area), 10);
  std::printf("%s textured grid (cube map): %.2f ms/frame\n", name, t * 1e3);
  return h.error_code() == e::ErrorCode::NONE ? 0 : 1;
}

}  // namespace
}  // namespace emdavid::test

int main(int argc, char** argv) {
  return emdavid::test::run(!(argc > 1 && std::strcmp(argv[1], "generic") == 0));
}
