// emdavid-demo: runs every demo scene (scenes/catalog.h) through the whole
// stack (GLES -> ddi -> link -> board -> emdavid model, in-process unless EMDAVID_BACKEND
// says otherwise) and writes
//   OUT/<scene>/frame_NNNN.png   every frame
//   OUT/<scene>/stats.json       per-frame figures (host time, counters)
//   OUT/summary.json             per scene: medians and per-frame means
//   OUT/summary.txt              the same as a table
// all written atomically. Progress goes to stderr.
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/common.h"
#include "bench_stats.h"
#include "scenes/catalog.h"

namespace {

namespace fs = std::filesystem;

double rate(uint64_t hits, uint64_t misses) {
  return hits + misses ? static_cast<double>(hits) / static_cast<double>(hits + misses) : 0.0;
}

// Per-scene figures of summary.json: host time as a median (robust against a
// stray slow frame), device and driver counters as per-frame means.
nlohmann::json summarize(const apps::SceneRun& run) {
  std::vector<double> host, cycles;
  uint64_t sum[EGL_EMDAVID_MAX_COUNTERS] = {};
  uint64_t sent = 0, saved = 0, dropped = 0, vbs = 0, transformed = 0, refs = 0, tnl_culled = 0;
  double clock_hz = 0;
  for (const apps::FrameRecord& f : run.frames) {
    host.push_back(f.host_ms);
    cycles.push_back(static_cast<double>(f.stats.counters[EGL_EMDAVID_COUNTER_CYCLES]));
    for (uint32_t i = 0; i < f.stats.counter_count; ++i) sum[i] += f.stats.counters[i];
    sent += f.stats.state_writes;
    saved += f.stats.state_writes_saved;
    dropped += f.stats.dropped_triangles;
    vbs += f.stats.vbs_submitted;
    transformed += f.stats.vertices_transformed;
    refs += f.stats.vertex_references;
    tnl_culled += f.stats.triangles_culled;
    clock_hz = f.stats.clock_hz;
  }
  const double n = run.frames.empty() ? 1.0 : static_cast<double>(run.frames.size());
  auto mean = [&](int c) { return static_cast<double>(sum[c]) / n; };
  const double host_ms = bench::median(host), cyc = bench::median(cycles);
  return {
      {"scene", run.scene},
      {"width", run.width},
      {"height", run.height},
      {"frames", run.frames.size()},
      {"host_ms_per_frame_median", host_ms},
      {"host_fps", host_ms > 0 ? 1000.0 / host_ms : 0.0},
      {"clock_hz", clock_hz},
      {"emulated_cycles_per_frame_median", cyc},
      {"emulated_fps", cyc > 0 ? clock_hz / cyc : 0.0},
      {"triangles_culled_by_tnl_per_frame", static_cast<double>(tnl_culled) / n},
      {"triangles_in_per_frame", mean(EGL_EMDAVID_COUNTER_TRIANGLES_IN)},
      {"triangles_culled_by_device_per_frame", mean(EGL_EMDAVID_COUNTER_TRIANGLES_CULLED)},
      {"triangles_drawn_per_frame", mean(EGL_EMDAVID_COUNTER_TRIANGLES_DRAWN)},
      {"fragments_per_frame", mean(EGL_EMDAVID_COUNTER_FRAGMENTS)},
      {"fragments_passed_per_frame", mean(EGL_EMDAVID_COUNTER_FRAGMENTS_PASSED)},
      {"texels_per_frame", mean(EGL_EMDAVID_COUNTER_TEXELS)},
      {"cache_hit_rate",
       {{"texture", rate(sum[EGL_EMDAVID_COUNTER_TCACHE_HITS], sum[EGL_EMDAVID_COUNTER_TCACHE_MISSES])},
        {"color", rate(sum[EGL_EMDAVID_COUNTER_CCACHE_HITS], sum[EGL_EMDAVID_COUNTER_CCACHE_MISSES])},
        {"depth", rate(sum[EGL_EMDAVID_COUNTER_ZCACHE_HITS], sum[EGL_EMDAVID_COUNTER_ZCACHE_MISSES])}}},
      {"register_writes_sent", sent},
      {"register_writes_saved", saved},
      {"vbs_submitted", vbs},
      {"dropped_triangles", dropped},
      {"vertices_transformed", transformed},
      {"vertex_references", refs},
  };
}

std::string table(const nlohmann::json& scenes) {
  std::ostringstream o;
  char line[320];
  std::snprintf(line, sizeof line, "%-12s %9s %6s %9s %8s %12s %8s %10s %10s %10s %6s %6s %6s %9s %9s\n", "scene",
                "size", "frames", "host ms", "host fps", "cycles", "emu fps", "triangles", "fragments", "texels",
                "tex%", "col%", "z%", "regs sent", "saved");
  o << line;
  for (const auto& s : scenes) {
    const std::string size = std::to_string(s["width"].get<uint32_t>()) + "x" + std::to_string(s["height"].get<uint32_t>());
    std::snprintf(line, sizeof line,
                  "%-12s %9s %6zu %9.2f %8.1f %12.0f %8.1f %10.0f %10.0f %10.0f %6.1f %6.1f %6.1f %9llu %9llu\n",
                  s["scene"].get<std::string>().c_str(), size.c_str(), s["frames"].get<size_t>(),
                  s["host_ms_per_frame_median"].get<double>(), s["host_fps"].get<double>(),
                  s["emulated_cycles_per_frame_median"].get<double>(), s["emulated_fps"].get<double>(),
                  s["triangles_in_per_frame"].get<double>(), s["fragments_per_frame"].get<double>(),
                  s["texels_per_frame"].get<double>(), 100 * s["cache_hit_rate"]["texture"].get<double>(),
                  100 * s["cache_hit_rate"]["color"].get<double>(), 100 * s["cache_hit_rate"]["depth"].get<double>(),
                  static_cast<unsigned long long>(s["register_writes_sent"].get<uint64_t>()),
                  static_cast<unsigned long long>(s["register_writes_saved"].get<uint64_t>()));
    o << line;
  }
  o << "\nhost ms: median wall time of draw + glFinish + eglSwapBuffers (readback and PNG excluded);\n"
       "cycles: median emulated device cycles per frame; emu fps at the device clock;\n"
       "triangles/fragments/texels: per-frame means; cache %: hit rates over all frames;\n"
       "regs sent/saved: state-register words written / skipped by dirty tracking, all frames.\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options opt;
  // Enough frames that the medians in the summary are not the warm-up frame's
  // (texture uploads, first-touch of graphics memory); about 3 s in all.
  opt.frames = 30;
  try {
    apps::parse_options(argc, argv, &opt);
  } catch (const std::invalid_argument& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 2;
  }
  if (opt.help) {
    std::cout << apps::usage(argv[0],
                             "Runs the demo scenes (flat_shaded, gouraud, textured, envmap, teapot, flight,\n"
                             "lit_mesh) through the whole emDavid stack; writes OUT/<scene>/frame_NNNN.png,\n"
                             "OUT/<scene>/stats.json, OUT/summary.json and OUT/summary.txt.",
                             opt);
    return 0;
  }
  try {
    fs::create_directories(opt.out);
    apps::EglSession egl;
    nlohmann::json summary = nlohmann::json::array();
    const auto names = scenes::demo_names();
    for (size_t i = 0; i < names.size(); ++i) {
      const std::string name(names[i]);
      auto scene = scenes::make_demo(name);
      const fs::path dir = opt.out / name;
      const apps::SceneRun run = apps::run_scene(*scene, opt, egl, dir, [&](uint32_t f) {
        std::cerr << "\r[" << i + 1 << "/" << names.size() << "] " << name << ": frame " << f + 1 << "/"
                  << opt.frames << std::flush;
      });
      std::cerr << "\n";
      fs::create_directories(dir);
      apps::write_text(dir / "stats.json", apps::run_json(run));
      summary.push_back(summarize(run));
    }
    apps::write_text(opt.out / "summary.json", nlohmann::json{{"scenes", summary}}.dump(2) + "\n");
    const std::string txt = table(summary);
    apps::write_text(opt.out / "summary.txt", txt);
    std::cerr << txt;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "\n" << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
}
