// A stand-in for sve-replay with its CLI and report (sve/replay/README.md) on
// a toy "trace": a text file of frames made of rectangles, one draw each,
//   frame
//   rect X Y W H R G B A
// so that sve-verify's orchestration, bisection and report are tested
// without depending on the real replay's targets. --perturb-draw N draws
// rectangle N in inverted colours (the fault the bisection must find); the
// target "simdavid" reports a state text and edge_fragments as simDavid does.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sve/verify/image.h"

namespace fs = std::filesystem;

namespace {

struct Rect {
  int x, y, w, h;
  uint8_t rgba[4];
};

std::string numbered(const char* prefix, uint64_t n, int digits, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%0*llu%s", prefix, digits, static_cast<unsigned long long>(n), ext);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string trace, target, out, json_path, frames_text;
  std::optional<uint64_t> snapshot, perturb;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) std::exit(2);
      return argv[++i];
    };
    if (a == "--target") target = value();
    else if (a == "--out") out = value();
    else if (a == "--json") json_path = value();
    else if (a == "--frames") frames_text = value();
    else if (a == "--snapshot-after-draw") snapshot = std::stoull(value());
    else if (a == "--perturb-draw") perturb = std::stoull(value());
    else if (a == "--exr") continue;
    else if (a[0] != '-' && trace.empty()) trace = a;
    else { std::cerr << "fake_replay: unknown argument " << a << "\n"; return 2; }
  }
  uint64_t frame_begin = 0, frame_end = UINT64_MAX;
  if (!frames_text.empty()) {
    const size_t colon = frames_text.find(':');
    frame_begin = std::stoull(frames_text.substr(0, colon));
    frame_end = std::stoull(frames_text.substr(colon + 1));
  }
  std::ifstream in(trace);
  if (!in) { std::cerr << "fake_replay: cannot open " << trace << "\n"; return 2; }
  std::vector<std::vector<Rect>> scene;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "frame") scene.emplace_back();
    if (word != "rect") continue;
    Rect r{};
    int c[4];
    ls >> r.x >> r.y >> r.w >> r.h >> c[0] >> c[1] >> c[2] >> c[3];
    for (int k = 0; k < 4; ++k) r.rgba[k] = uint8_t(c[k]);
    scene.back().push_back(r);
  }
  sve::verify::Image img;
  img.width = img.height = 16;
  nlohmann::json report = {{"target", target}, {"trace", trace}, {"trace_error", nullptr},
                           {"speed", {{"frames", scene.size()}}}, {"frames", nlohmann::json::array()}};
  uint64_t draw = 0;
  for (uint64_t f = 0; f < scene.size(); ++f) {
    img.rgba.assign(16 * 16 * 4, 0);
    const uint64_t first = draw;
    uint64_t fragments = 0, edge = 0;
    for (const Rect& r : scene[f]) {
      const bool bad = perturb && *perturb == draw;
      for (int y = r.y; y < r.y + r.h; ++y)
        for (int x = r.x; x < r.x + r.w; ++x)
          for (int k = 0; k < 4; ++k) img.rgba[(size_t(y) * 16 + size_t(x)) * 4 + k] = bad ? uint8_t(255 - r.rgba[k]) : r.rgba[k];
      fragments += uint64_t(r.w) * uint64_t(r.h);
      edge += 2 * uint64_t(r.w + r.h);
      if (snapshot && *snapshot == draw) {
        const std::string png = numbered("snapshot_draw_", draw, 6, ".png");
        sve::verify::save_png(fs::path(out) / png, img);
        char state[96];
        std::snprintf(state, sizeof state, "colour %d %d %d %d", r.rgba[0], r.rgba[1], r.rgba[2], r.rgba[3]);
        report["snapshot"] = {{"draw", draw}, {"frame", f}, {"call_index", 100 + draw},
                              {"call", "rect " + std::to_string(r.x) + " " + std::to_string(r.y)}, {"png", png},
                              {"state", target == "simdavid" ? state : ""}};
        sve::verify::write_file_atomic(json_path, report.dump());
        return 0;
      }
      ++draw;
    }
    if (f < frame_begin || f >= frame_end) continue;
    const std::string png = numbered("frame_", f, 4, ".png");
    sve::verify::save_png(fs::path(out) / png, img);
    nlohmann::json counters = {{"triangles_in", 2 * scene[f].size()}, {"triangles_culled", 0},
                               {"triangles_drawn", 2 * scene[f].size()}, {"fragments", fragments},
                               {"fragments_passed", fragments}, {"texels", 0}};
    if (target == "simdavid") counters["edge_fragments"] = edge;
    report["frames"].push_back({{"index", f}, {"png", png}, {"exr", nullptr}, {"first_draw", first},
                                {"draw_count", scene[f].size()}, {"host_ms", 1.5}, {"counters", counters}});
  }
  sve::verify::write_file_atomic(json_path, report.dump());
  return 0;
}
