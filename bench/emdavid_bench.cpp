// emdavid-bench: host speed of the emulated stack beside the emulated 100 MHz
// figures, as JSON on stdout (and atomically into --out).
//
// Sections:
//   triangles  1,000,000 two-fragment triangles through the driver into the
//              in-process board (ddi::Device + InprocLink + model): the
//              rasterizer's triangle rate, host vs emulated 100 MHz part.
//   scenes     each demo scene at 640x480 through the whole stack (GLES ->
//              ddi -> board): host frames/s vs emulated frames/s at 100 MHz,
//              once with specialised span routines and once with the generic
//              routine, so the gain of leaving out unused stages is measured.
// Every figure is the median of --runs runs (the machines are shared).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_cli.h"
#include "bench_scenes.h"
#include "ddi/device.h"
#include "links/open.h"
#include "bench_stats.h"

namespace {

using json = nlohmann::json;
namespace em = hw::emdavid;

using bench::median;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

[[noreturn]] void die(const char* what, const ddi::Device& dev) {
  std::fprintf(stderr, "emdavid-bench: %s failed: %s\n", what, dev.last_error().message);
  std::exit(1);
}

// Triangles of 0.8 px^2 covering exactly two pixel centres each, laid in
// 2x1-pixel cells across the target, layer after layer. Flat colour, no depth,
// no texture: the shortest span routine, so the figure is the triangle rate.
json bench_triangles(uint32_t triangles, int runs) {
  constexpr uint16_t kW = 640, kH = 480;
  constexpr uint32_t kBatch = 3 * 1000;
  std::vector<ddi::Vertex> verts(kBatch);
  std::vector<double> host_tps, emu_cycles, frags_per_tri;
  for (int run = 0; run < runs; ++run) {
    char err[256];
    ddi::Link* link = links::open_link("inproc", err, sizeof err);
    if (!link) {
      std::fprintf(stderr, "emdavid-bench: %s\n", err);
      std::exit(1);
    }
    auto dev = std::make_unique<ddi::Device>();
    if (dev->init(link, ddi::DeviceParams{}) != ddi::Status::ok) die("init", *dev);
    ddi::SurfaceConfig sc;
    sc.width = kW;
    sc.height = kH;
    sc.depth = false;
    if (dev->configure_surface(sc) != ddi::Status::ok) die("configure_surface", *dev);
    ddi::RasterState st;
    st.gouraud = false;
    if (dev->set_state(st) != ddi::Status::ok) die("set_state", *dev);
    if (dev->reset_counters() != ddi::Status::ok) die("reset_counters", *dev);

    const auto t0 = std::chrono::steady_clock::now();
    uint32_t cell = 0;
    for (uint32_t done = 0; done < triangles;) {
      const uint32_t n = std::min(kBatch / 3, triangles - done);
      for (uint32_t i = 0; i < n; ++i, ++cell) {
        const uint32_t c = cell % ((kW / 2) * kH);
        const float x = static_cast<float>((c % (kW / 2)) * 2), y = static_cast<float>(c / (kW / 2));
        const float xy[3][2] = {{x, y + 0.2f}, {x + 2.0f, y + 0.2f}, {x + 1.0f, y + 1.0f}};
        for (int k = 0; k < 3; ++k) {
          ddi::Vertex& v = verts[3 * i + k];
          v = ddi::Vertex{};
          v.x = xy[k][0];
          v.y = xy[k][1];
          v.z = 0.5f;
          v.inv_w = 1.0f;
          v.color[0] = static_cast<float>(cell & 255) / 255.0f;
          v.color[1] = 0.5f;
          v.color[2] = 1.0f;
          v.color[3] = 1.0f;
          v.fog = 1.0f;
        }
      }
      if (dev->draw_triangles(verts.data(), 3 * n) != ddi::Status::ok) die("draw_triangles", *dev);
      done += n;
    }
    if (dev->end_frame() != ddi::Status::ok) die("end_frame", *dev);
    const double host_s = seconds_since(t0);
    ddi::DeviceCounters c{};
    if (dev->read_counters(&c) != ddi::Status::ok) die("read_counters", *dev);
    host_tps.push_back(triangles / host_s);
    emu_cycles.push_back(static_cast<double>(c[em::Counter::CYCLES]));
    frags_per_tri.push_back(static_cast<double>(c[em::Counter::FRAGMENTS]) /
                            static_cast<double>(std::max<uint64_t>(1, c[em::Counter::TRIANGLES_DRAWN])));
    dev.reset();
    links::close_link(link);
  }
  const double cycles = median(emu_cycles);
  return json{{"triangles", triangles},
              {"fragments_per_triangle", median(frags_per_tri)},
              {"host_triangles_per_s", median(host_tps)},
              {"emulated_cycles", cycles},
              {"emulated_triangles_per_s_at_100MHz", cycles > 0 ? triangles * 100e6 / cycles : 0.0},
              {"spec_triangles_per_s_at_100MHz", 4e6},
              {"runs", runs}};
}

void write_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      std::fprintf(stderr, "emdavid-bench: cannot write %s\n", tmp.c_str());
      std::exit(1);
    }
  }
  fs::rename(tmp, p);
}

void usage(FILE* f) {
  std::fprintf(f,
               "usage: emdavid-bench [--section all|triangles|scenes] [--runs N] [--frames N]\n"
               "                     [--triangles N] [--out FILE]\n"
               "Host speed of the emulated stack beside the emulated 100 MHz figures, as JSON.\n"
               "  --section   what to run (default all)\n"
               "  --runs      repetitions; every figure is their median (default 5)\n"
               "  --frames    frames per scene run after 2 warm-up frames (default 30)\n"
               "  --triangles triangles of the triangle-rate section (default 1000000)\n"
               "  --out       also write the JSON to FILE (atomically)\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string section = "all", out;
  int runs = 5, frames = 30;
  uint32_t triangles = 1000000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "emdavid-bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--section") {
      section = value();
    } else if (a == "--runs" || a == "--frames" || a == "--triangles") {
      uint64_t v = 0;
      if (!bench::parse_count("emdavid-bench", a.c_str(), value(), 1, a == "--triangles" ? UINT32_MAX : INT32_MAX, &v))
        return 2;
      if (a == "--runs") runs = static_cast<int>(v);
      else if (a == "--frames") frames = static_cast<int>(v);
      else triangles = static_cast<uint32_t>(v);
    } else if (a == "--out") {
      out = value();
    } else {
      std::fprintf(stderr, "emdavid-bench: unknown option %s\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  if (runs < 1 || frames < 1 || triangles < 1 ||
      (section != "all" && section != "triangles" && section != "scenes")) {
    std::fprintf(stderr, "emdavid-bench: runs, frames and triangles must be >= 1 and section all|triangles|scenes\n");
    return 2;
  }
  json result{{"benchmark", "emdavid-bench"}, {"size", "640x480"}, {"host_cores_used", 1}};
  if (section == "all" || section == "triangles") {
    std::fprintf(stderr, "emdavid-bench: triangle rate, %u triangles x %d runs\n", triangles, runs);
    result["triangle_rate"] = bench_triangles(triangles, runs);
  }
  if (section == "all" || section == "scenes") {
    result["scenes"] = bench_scenes(640, 480, frames, runs);
  }
  const std::string text = result.dump(2) + "\n";
  std::fputs(text.c_str(), stdout);
  if (!out.empty()) write_atomic(out, text);
  return 0;
}
