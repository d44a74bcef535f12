// sve-verify: emDavid against simDavid on a trace, frame by frame (README.md).
// Exit status: 0 every frame within tolerance and every counter within its
// rule; 1 some frame or counter beyond; 2 the comparison could not be made.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

#include "sve/verify/replay_run.h"
#include "sve/verify/verify.h"

int main(int argc, char** argv) {
  using namespace sve::verify;
  VerifyOptions o;
  o.replay = default_replay_path();
  std::string tolerance = default_tolerance().name, backend, reference_dir;
  bool no_bisect = false, no_heatmaps = false, ignore_counters = false, list = false;

  CLI::App app{"Replays a GLES trace on emDavid and on simDavid (sve-replay subprocesses), compares every frame "
               "(PSNR, max error, pixels off by > 1 and > 2 LSB, heat maps) and the per-frame counters, bisects "
               "each frame beyond tolerance to its first differing draw call, and writes OUT/report.json, "
               "OUT/report.md and heat maps. Exit 0: all within tolerance; 1: some frame or counter beyond; "
               "2: error.", "sve-verify"};
  app.add_option("trace", o.trace, "trace file (sve-trace format, docs/TRACE.md)")->check(CLI::ExistingFile);
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_option("--frames", o.frames, "frame range A:B (half-open, 0-based; as sve-replay --frames)");
  app.add_option("--tolerance", tolerance,
                 "a tolerance class (--list-tolerances) or psnr=DB,threshold=LSB,fraction=F")->capture_default_str();
  app.add_option("--test-target", o.test_target, "target under test")->capture_default_str();
  app.add_option("--reference-target", o.reference_target, "reference target")->capture_default_str();
  app.add_option("--backend", backend, "EMDAVID_BACKEND for the test replay, e.g. inproc:subpixel=2");
  app.add_option("--reference-dir", reference_dir,
                 "reuse a reference replay (a directory with replay.json and frames, e.g. an earlier OUT/reference)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--test-replay-arg", o.test_replay_args,
                 "an argument for every sve-replay run of the test target (repeat; e.g. --test-replay-arg=--perturb-draw "
                 "--test-replay-arg=5 to check the bisection)")->allow_extra_args(false);
  app.add_option("--replay", o.replay, "the sve-replay executable")->capture_default_str();
  app.add_option("--heatmap-scale", o.heatmap_scale, "LSB shown as white in the PNG heat maps (0: each frame's max error)")
      ->check(CLI::Range(0, 65535));
  app.add_flag("--no-bisect", no_bisect, "do not bisect frames beyond tolerance");
  app.add_flag("--no-heatmaps", no_heatmaps, "write no heat maps");
  app.add_flag("--ignore-counters", ignore_counters, "counters beyond their rules do not set exit status 1");
  app.add_flag("--list-tolerances", list, "print the tolerance classes and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (list) {
    for (const Tolerance& t : tolerance_classes())
      std::cout << t.name << ": PSNR >= " << t.min_psnr_db << " dB, <= " << t.max_fraction * 100 << "% of pixels off by > "
                << t.channel_threshold << " LSB -- " << t.why << "\n";
    return 0;
  }
  if (o.trace.empty()) {
    std::cerr << "sve-verify: a trace file is required (--help)\n";
    return 2;
  }
  try {
    o.tolerance = parse_tolerance(tolerance);
    if (!backend.empty()) o.backend = backend;
    if (!reference_dir.empty()) o.reference_dir = reference_dir;
    o.bisect = !no_bisect;
    o.heatmaps = !no_heatmaps;
    const VerifyResult r = verify_trace(o);
    std::cerr << "sve-verify: report in " << (o.out / "report.md").string() << "\n";
    return r.frames_ok && (r.counters_ok || ignore_counters) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "sve-verify: " << e.what() << "\n";
    return 2;
  }
}
