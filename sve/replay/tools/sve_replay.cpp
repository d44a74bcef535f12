// sve-replay: plays a trace on one target and writes a frame at each
// eglSwapBuffers (PNG, optionally float OpenEXR), a snapshot after a chosen
// draw, and its own speed (stderr always, JSON with --json). The option
// meanings are those of sve/replay.h; file names and the JSON shape are what
// sve-verify reads (sve/replay/README.md).
//
// Exit status: 0 done; 1 the trace is damaged (its intact prefix was
// replayed and written; the reader's error names the byte offset); 2 bad
// usage, an unreadable trace or a target that cannot do what it needs.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "sve/replay.h"
#include "sve/trace_format.h"
#include "sve/verify/image.h"

namespace fs = std::filesystem;

namespace {

// GL's bottom-up rows into the top-down rows of an image file.
sve::verify::Image to_image(const sve::Frame& f) {
  sve::verify::Image img;
  img.width = f.width;
  img.height = f.height;
  const size_t row = size_t(f.width) * 4;
  img.rgba.resize(f.rgba8.size());
  for (int y = 0; y < f.height; ++y)
    std::copy_n(f.rgba8.data() + size_t(f.height - 1 - y) * row, row, img.rgba.data() + size_t(y) * row);
  if (!f.rgba_float.empty()) {
    img.rgba_float.resize(f.rgba_float.size());
    for (int y = 0; y < f.height; ++y)
      std::copy_n(f.rgba_float.data() + size_t(f.height - 1 - y) * row, row, img.rgba_float.data() + size_t(y) * row);
  }
  return img;
}

nlohmann::json counters_json(std::span<const sve::Counter> counters) {
  nlohmann::json j = nlohmann::json::object();
  for (const sve::Counter& c : counters) j[std::string(c.name)] = c.value;
  return j;
}

// Writes what the replay hands out into the output directory and keeps the
// per-frame records for the JSON report.
class FileSink final : public sve::FrameSink {
 public:
  FileSink(fs::path out, bool png, bool exr, bool print_counts)
      : out_(std::move(out)), png_(png), exr_(exr), print_counts_(print_counts) {}

  void frame(const FrameInfo& info, const sve::Frame& f, std::span<const sve::Counter> counters) override {
    const std::string stem = fmt::format("frame_{:04}", info.index);
    const auto [png, exr] = write(stem, f);
    frames_.push_back({{"index", info.index},
                       {"png", png},
                       {"exr", exr},
                       {"first_draw", info.first_draw},
                       {"draw_count", info.draw_count},
                       {"host_ms", info.host_ms},
                       {"counters", counters_json(counters)}});
    if (print_counts_) {
      std::printf("frame %llu:", static_cast<unsigned long long>(info.index));
      for (const sve::Counter& c : counters)
        std::printf(" %.*s=%llu", int(c.name.size()), c.name.data(), static_cast<unsigned long long>(c.value));
      std::printf("\n");
    }
  }

  void snapshot(const SnapshotInfo& info, const sve::Frame& f, std::string_view state) override {
    const auto [png, exr] = write(fmt::format("snapshot_draw_{:06}", info.draw), f);
    snapshot_ = {{"draw", info.draw},     {"frame", info.frame}, {"call_index", info.call_index},
                 {"call", info.call},     {"png", png},          {"exr", exr},
                 {"state", state.empty() ? nlohmann::json(nullptr) : nlohmann::json(std::string(state))}};
  }

  const nlohmann::json& frames() const { return frames_; }
  const nlohmann::json& snapshot_json() const { return snapshot_; }

 private:
  // The file names written (JSON null where not written).
  std::pair<nlohmann::json, nlohmann::json> write(const std::string& stem, const sve::Frame& f) {
    nlohmann::json png = nullptr, exr = nullptr;
    if (!png_ && !exr_) return {png, exr};
    const sve::verify::Image img = to_image(f);
    if (png_) {
      sve::verify::save_png(out_ / (stem + ".png"), img);
      png = stem + ".png";
    }
    if (exr_) {
      sve::verify::save_exr(out_ / (stem + ".exr"), img);
      exr = stem + ".exr";
    }
    return {png, exr};
  }

  fs::path out_;
  bool png_, exr_, print_counts_;
  nlohmann::json frames_ = nlohmann::json::array();
  nlohmann::json snapshot_ = nullptr;
};

struct Cli {
  std::string trace, target, out = "out/replay", frames, draws, json;
  std::optional<uint64_t> snapshot, perturb;
  bool exr = false, png = true, counts = false, quiet = false;
  sve::TargetOptions target_options;
};

int run(const Cli& cli) {
  sve::ReplayOptions options;
  if (!cli.frames.empty()) options.frames = sve::parse_range(cli.frames);
  if (!cli.draws.empty()) options.draws = sve::parse_range(cli.draws);
  options.snapshot_after_draw = cli.snapshot;
  options.perturb_draw = cli.perturb;
  options.progress_seconds = cli.quiet ? 0 : 2.0;
  fs::create_directories(cli.out);
  // simDavid's float colour buffer is read only for EXR files (frames and snapshots).
  sve::TargetOptions target_options = cli.target_options;
  target_options.float_colour = cli.exr;
  std::unique_ptr<sve::Target> target = sve::make_target(cli.target, target_options);
  FileSink sink(cli.out, cli.png, cli.exr, cli.counts);
  const sve::ReplayStats s = sve::replay(cli.trace, *target, options, sink);

  std::fprintf(stderr,
               "sve-replay: %s: %llu frames (%llu written), %llu draws (%llu skipped), %llu primitives in %.3f s: "
               "%.2f frames/s, %.0f primitives/s (CPU %.3f s)\n",
               cli.target.c_str(), static_cast<unsigned long long>(s.frames),
               static_cast<unsigned long long>(s.frames_written), static_cast<unsigned long long>(s.draws),
               static_cast<unsigned long long>(s.draws_skipped), static_cast<unsigned long long>(s.primitives),
               s.wall_seconds, s.frames_per_second(), s.primitives_per_second(), s.cpu_seconds);
  if (s.calls_unsupported)
    std::fprintf(stderr, "sve-replay: %llu calls not replayed (the target lacks them or they have no replay meaning)\n",
                 static_cast<unsigned long long>(s.calls_unsupported));
  if (s.memory_missing)
    std::fprintf(stderr, "sve-replay: warning: %llu pointers without recorded memory (replayed on zeros)\n",
                 static_cast<unsigned long long>(s.memory_missing));
  if (s.names_differ)
    std::fprintf(stderr, "sve-replay: warning: %llu glGen* calls returned other names than traced\n",
                 static_cast<unsigned long long>(s.names_differ));
  if (!s.trace_error.empty()) std::fprintf(stderr, "sve-replay: error: %s\n", s.trace_error.c_str());

  if (!cli.json.empty()) {
    const nlohmann::json j = {
        {"target", cli.target},
        {"trace", cli.trace},
        {"out", cli.out},
        {"speed",
         {{"calls", s.calls},
          {"frames", s.frames},
          {"draws", s.draws},
          {"primitives", s.primitives},
          {"wall_s", s.wall_seconds},
          {"cpu_s", s.cpu_seconds},
          {"frames_per_s", s.frames_per_second()},
          {"primitives_per_s", s.primitives_per_second()}}},
        {"draws_skipped", s.draws_skipped},
        {"calls_unsupported", s.calls_unsupported},
        {"memory_missing", s.memory_missing},
        {"names_differ", s.names_differ},
        {"frames", sink.frames()},
        {"snapshot", sink.snapshot_json()},
        {"trace_error", s.trace_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.trace_error)}};
    sve::verify::write_file_atomic(cli.json, j.dump(2) + "\n");
  }
  return s.trace_error.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli;
  CLI::App app{"Plays an SVE trace on one GLES 1.1 implementation and writes a frame at each eglSwapBuffers "
               "(frame_NNNN.png/.exr), reporting its own speed. Frames and draws are numbered from 0 over the "
               "whole trace; ranges are half-open: A:B, A:, :B or N.",
               "sve-replay"};
  app.add_option("trace", cli.trace, "trace file (sve_trace format)")->required()->check(CLI::ExistingFile);
  std::vector<std::string> names;
  for (std::string_view n : sve::target_names()) names.emplace_back(n);
  app.add_option("--target", cli.target, "implementation to replay on")->required()->check(CLI::IsMember(names));
  app.add_option("--out", cli.out, "directory for frames and snapshots (created)")->capture_default_str();
  app.add_option("--frames", cli.frames, "frames to write (all calls still run)");
  app.add_option("--draws", cli.draws, "draw calls to execute (others skipped; state calls still run)");
  app.add_option("--snapshot-after-draw", cli.snapshot,
                 "write snapshot_draw_NNNNNN.png right after draw N (JSON: the call and the GL state there), then stop");
  app.add_flag("--exr", cli.exr, "also write float RGBA OpenEXR frames (simdavid: its float colour buffer)");
  app.add_flag("--png,!--no-png", cli.png, "write PNG frames (default on)");
  app.add_option("--json", cli.json, "write the run's report (speed, frames, counters) as JSON");
  app.add_option("--geometry-trace", cli.target_options.geometry_trace, "simdavid: post-T&L geometry trace file");
  app.add_option("--memory-trace", cli.target_options.memory_trace, "simdavid: Dinero IV din memory trace file");
  app.add_flag("--counts", cli.counts, "print each written frame's counters on stdout");
  app.add_option("--perturb-draw", cli.perturb, "test aid: skip draw N (a replay that differs in one draw)");
  app.add_option("--gles-lib", cli.target_options.gles_library, "mesa/emdavid: libGLESv1_CM.so.1 to load");
  app.add_option("--egl-lib", cli.target_options.egl_library, "mesa/emdavid: libEGL.so.1 to load");
  app.add_flag("--quiet", cli.quiet, "no progress lines");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run(cli);
  } catch (const sve::TraceError& e) {  // a damaged header: nothing to replay
    std::fprintf(stderr, "sve-replay: %s: %s (byte offset %llu)\n", cli.trace.c_str(), e.what(),
                 static_cast<unsigned long long>(e.offset));
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sve-replay: %s\n", e.what());
    return 2;
  }
}
