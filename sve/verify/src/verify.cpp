// The strategy: the test and reference targets each replay the whole trace
// once (frames as PNG + EXR, counters in replay.json); frames are compared
// pairwise by index. Only a frame beyond tolerance costs more: a binary
// search over its draw calls, each probe one snapshot replay per target.
#include "sve/verify/verify.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>

#include "sve/verify/bisect.h"
#include "sve/verify/heatmap.h"
#include "sve/verify/replay_run.h"
#include "sve/verify/report.h"

namespace sve::verify {
namespace fs = std::filesystem;
namespace {

std::string numbered(const char* prefix, uint64_t n, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%0*llu", prefix, digits, static_cast<unsigned long long>(n));
  return buf;
}

// PSNR +infinity (identical) is JSON null.
nlohmann::json db(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json pixel_json(const PixelDiff& d, int height) {
  return {{"x", d.x}, {"y", d.y}, {"gl_y", height - 1 - d.y}, {"test", d.test}, {"reference", d.reference}};
}

nlohmann::json metrics_json(const FrameMetrics& m, int height) {
  nlohmann::json j = {{"psnr_rgb", db(m.psnr_rgb)},
                      {"psnr_r", db(m.psnr_channel[0])},
                      {"psnr_g", db(m.psnr_channel[1])},
                      {"psnr_b", db(m.psnr_channel[2])},
                      {"psnr_a", db(m.psnr_channel[3])},
                      {"psnr_rgba", db(m.psnr_rgba)},
                      {"max_abs", m.max_abs},
                      {"max_abs_channel", m.max_abs_channel},
                      {"mean_abs_rgb", m.mean_abs_rgb},
                      {"frac_over_1", m.frac_over_1},
                      {"frac_over_2", m.frac_over_2},
                      {"frac_over_threshold", m.frac_over_threshold},
                      {"first_diff", m.first_diff ? pixel_json(*m.first_diff, height) : nlohmann::json(nullptr)}};
  if (m.psnr_rgb_float) j["psnr_rgb_float"] = db(*m.psnr_rgb_float);
  if (m.max_abs_float) j["max_abs_float"] = *m.max_abs_float;
  return j;
}

nlohmann::json counters_json(const CounterComparison& c) {
  nlohmann::json checks = nlohmann::json::array();
  for (const CounterCheck& k : c.checks)
    checks.push_back({{"name", k.name}, {"test", k.test}, {"reference", k.reference},
                      {"difference", static_cast<int64_t>(k.test) - static_cast<int64_t>(k.reference)},
                      {"allowed", k.judged ? nlohmann::json(k.allowed) : nlohmann::json(nullptr)}, {"ok", k.ok},
                      {"rule", k.rule}});
  return {{"ok", c.ok()}, {"checks", checks}, {"missing", c.missing}};
}

Image load_frame_file(const fs::path& png, const fs::path& exr) {
  if (png.empty() && exr.empty()) throw std::runtime_error("the replay report names no file for a frame");
  Image image = png.empty() ? load_exr(exr) : load_png(png);
  if (!png.empty() && !exr.empty() && fs::exists(exr)) image.rgba_float = load_exr(exr).rgba_float;
  return image;
}

// Heat maps of one comparison under dir/stem.{png,exr}; returns their JSON.
nlohmann::json write_heatmaps(const fs::path& dir, const std::string& stem, const Image& test, const Image& ref,
                              const FrameMetrics& m, const VerifyOptions& o) {
  fs::create_directories(dir);
  const int scale = write_heatmap_png(dir / (stem + ".png"), test, ref, o.heatmap_scale > 0 ? o.heatmap_scale : m.max_abs);
  write_heatmap_exr(dir / (stem + ".exr"), test, ref);
  return {{"png", fs::relative(dir / (stem + ".png"), o.out).string()},
          {"exr", fs::relative(dir / (stem + ".exr"), o.out).string()},
          {"scale_lsb", scale}};
}

class Bisector {
 public:
  Bisector(const VerifyOptions& o, ReplayCommand test, ReplayCommand ref) : o_(o), test_(std::move(test)), ref_(std::move(ref)) {}

  nlohmann::json run(const ReplayFrame& frame) {
    nlohmann::json j = {{"first_draw", frame.first_draw}, {"draw_count", frame.draw_count}};
    if (frame.draw_count == 0) {
      j["result"] = "the frame has no draw calls: its clears differ";
      return j;
    }
    dir_ = o_.out / "bisect" / numbered("frame_", frame.index, 4);
    const uint64_t last = frame.first_draw + frame.draw_count - 1;
    std::cerr << "sve-verify: frame " << frame.index << ": bisecting draws " << frame.first_draw << ".." << last << "\n";
    const Bisection b = bisect_draws(frame.first_draw, last, [this](uint64_t n) { return probe(n).beyond; });
    nlohmann::json probes = nlohmann::json::object();
    for (const auto& [n, beyond] : b.probes) probes[std::to_string(n)] = beyond;
    j["probes"] = probes;
    if (!b.draw) {
      j["result"] = "the colour buffer after the frame's last draw is within tolerance: the difference comes "
                    "from a call after it (a clear, copy or the swap)";
      return j;
    }
    const Probe& hit = probe(*b.draw);
    j["result"] = b.from_first ? "the first draw of the frame already differs (or the frame's clear does)"
                               : "first differing draw";
    j["draw"] = *b.draw;
    j["call_index"] = hit.snapshot.call_index;
    j["call"] = hit.snapshot.call;
    j["state"] = hit.state;
    j["metrics"] = metrics_json(hit.metrics, hit.test.height);
    // The first pixel this draw made differ (beyond the threshold now, not before it).
    const Image* prev_test = nullptr;
    const Image* prev_ref = nullptr;
    if (*b.draw > frame.first_draw) {
      const Probe& prev = probe(*b.draw - 1);
      prev_test = &prev.test;
      prev_ref = &prev.ref;
    }
    const auto pixel = first_new_difference(hit.test, hit.ref, prev_test, prev_ref, o_.tolerance.channel_threshold);
    j["first_pixel"] = pixel ? pixel_json(*pixel, hit.test.height) : nlohmann::json(nullptr);
    if (o_.heatmaps) j["heatmap"] = write_heatmaps(dir_, numbered("draw_", *b.draw, 6), hit.test, hit.ref, hit.metrics, o_);
    return j;
  }

 private:
  struct Probe {
    Image test, ref;
    FrameMetrics metrics;
    bool beyond = false;
    ReplaySnapshot snapshot;
    std::string state;
  };

  const Probe& probe(uint64_t n) {
    auto it = probes_.find(n);
    if (it != probes_.end()) return it->second;
    const std::vector<std::string> args = {"--snapshot-after-draw", std::to_string(n), "--frames", "0:0", "--exr"};
    const fs::path d = dir_ / numbered("draw_", n, 6);
    std::vector<std::string> test_args = args;
    test_args.insert(test_args.end(), o_.test_replay_args.begin(), o_.test_replay_args.end());
    // "test" and "reference", not the target names: both may be the same target.
    const ReplayResult t = run_replay(test_, d / "test", test_args);
    const ReplayResult r = run_replay(ref_, d / "reference", args);
    if (!t.snapshot || !r.snapshot)
      throw std::runtime_error("sve-replay wrote no snapshot after draw " + std::to_string(n) + " (see " + d.string() + ")");
    Probe p;
    p.test = load_frame_file(t.snapshot->png, {});
    p.ref = load_frame(r.snapshot->png);
    p.metrics = compare(p.test, p.ref, o_.tolerance.channel_threshold);
    p.beyond = !within(p.metrics, o_.tolerance);
    // The reference (simDavid) knows its state; the call text is the same trace call on both.
    p.snapshot = *r.snapshot;
    p.state = !r.snapshot->state.empty() ? r.snapshot->state : t.snapshot->state;
    std::cerr << "sve-verify:   draw " << n << ": " << (p.beyond ? "beyond" : "within") << " tolerance\n";
    return probes_.emplace(n, std::move(p)).first->second;
  }

  const VerifyOptions& o_;
  ReplayCommand test_, ref_;
  fs::path dir_;
  std::map<uint64_t, Probe> probes_;
};

}  // namespace

std::optional<PixelDiff> first_new_difference(const Image& test, const Image& ref, const Image* prev_test,
                                              const Image* prev_ref, int threshold) {
  auto beyond = [threshold](const Image& a, const Image& b, size_t i) {
    for (int c = 0; c < 4; ++c)
      if (std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > threshold) return true;
    return false;
  };
  for (int y = test.height - 1; y >= 0; --y)
    for (int x = 0; x < test.width; ++x) {
      const size_t i = (size_t(y) * size_t(test.width) + size_t(x)) * 4;
      if (!beyond(test, ref, i) || (prev_test && beyond(*prev_test, *prev_ref, i))) continue;
      PixelDiff d{x, y, {}, {}};
      std::copy_n(&test.rgba[i], 4, d.test.begin());
      std::copy_n(&ref.rgba[i], 4, d.reference.begin());
      return d;
    }
  return std::nullopt;
}

VerifyResult verify_trace(const VerifyOptions& o) {
  fs::create_directories(o.out);
  const ReplayCommand test{o.replay, o.trace, o.test_target, o.backend};
  const ReplayCommand ref{o.replay, o.trace, o.reference_target, std::nullopt};
  std::vector<std::string> args = {"--exr"};
  if (!o.frames.empty()) args.insert(args.end(), {"--frames", o.frames});

  std::vector<std::string> test_args = args;
  test_args.insert(test_args.end(), o.test_replay_args.begin(), o.test_replay_args.end());
  std::cerr << "sve-verify: replaying " << o.trace.string() << " on " << o.test_target << "\n";
  const ReplayResult t = run_replay(test, o.out / "test", test_args);
  ReplayResult r;
  if (o.reference_dir) {
    r = read_replay_report(*o.reference_dir);
  } else {
    std::cerr << "sve-verify: replaying " << o.trace.string() << " on " << o.reference_target << "\n";
    r = run_replay(ref, o.out / "reference", args);
  }
  std::map<uint64_t, const ReplayFrame*> ref_frames;
  for (const ReplayFrame& f : r.frames) ref_frames[f.index] = &f;

  VerifyResult result;
  nlohmann::json frames = nlohmann::json::array();
  Bisector bisector(o, test, ref);
  for (const ReplayFrame& tf : t.frames) {
    const auto it = ref_frames.find(tf.index);
    if (it == ref_frames.end())
      throw std::runtime_error("frame " + std::to_string(tf.index) + " was replayed on " + o.test_target +
                               " but not on " + o.reference_target);
    const ReplayFrame& rf = *it->second;
    const Image ti = load_frame_file(tf.png, {});
    const Image ri = load_frame_file(rf.png, rf.exr);
    const FrameMetrics m = compare(ti, ri, o.tolerance.channel_threshold);
    const bool ok = within(m, o.tolerance);
    const CounterComparison cc = compare_counters(tf.counters, rf.counters);
    nlohmann::json fj = {{"index", tf.index},
                         {"size", {ti.width, ti.height}},
                         {"within_tolerance", ok},
                         {"metrics", metrics_json(m, ti.height)},
                         {"counters", counters_json(cc)},
                         {"test", {{"png", fs::relative(tf.png, o.out).string()}, {"host_ms", tf.host_ms}, {"counters", tf.counters}}},
                         {"reference", {{"png", fs::relative(rf.png, o.out).string()}, {"host_ms", rf.host_ms}, {"counters", rf.counters}}}};
    if (o.heatmaps) fj["heatmap"] = write_heatmaps(o.out / "heatmaps", numbered("frame_", tf.index, 4), ti, ri, m, o);
    std::cerr << "sve-verify: frame " << tf.index << ": PSNR " << m.psnr_rgb << " dB, max " << m.max_abs << " LSB, "
              << (ok ? "within" : "BEYOND") << " tolerance '" << o.tolerance.name << "'"
              << (cc.ok() ? "" : "; counters beyond their rules") << "\n";
    if (!ok && o.bisect) fj["bisection"] = bisector.run(tf);
    result.frames_ok = result.frames_ok && ok;
    result.counters_ok = result.counters_ok && cc.ok();
    frames.push_back(std::move(fj));
  }
  if (t.frames.empty()) throw std::runtime_error(o.trace.string() + ": the replay on " + o.test_target + " wrote no frames");

  result.report = {
      {"trace", o.trace.string()},
      {"test_target", o.test_target},
      {"reference_target", o.reference_target},
      {"backend", o.backend ? nlohmann::json(*o.backend) : nlohmann::json(nullptr)},
      {"tolerance", {{"name", o.tolerance.name}, {"min_psnr_db", db(o.tolerance.min_psnr_db)},
                     {"channel_threshold", o.tolerance.channel_threshold}, {"max_fraction", o.tolerance.max_fraction},
                     {"why", o.tolerance.why}}},
      {"frames_ok", result.frames_ok},
      {"counters_ok", result.counters_ok},
      {"speed", {{"test", t.speed}, {"reference", r.speed}}},
      {"trace_error", {{"test", t.trace_error}, {"reference", r.trace_error}}},
      {"frames", frames}};
  write_file_atomic(o.out / "report.json", result.report.dump(2) + "\n");
  write_file_atomic(o.out / "report.md", render_markdown(result.report));
  return result;
}

}  // namespace sve::verify
