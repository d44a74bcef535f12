// cachesim-bench: references per second of the cachesim library against
// its straightforward peer (cachesim_peer.h) on the rasterizer-shaped
// workload (cachesim_workload.h), for a fully associative LRU 32 KB cache
// of 32-byte lines (the figure issue 4 asks for). Prints JSON; medians of
// --runs runs each; exits non-zero if the two disagree on any count.
#include <algorithm>
#include <ctime>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_cli.h"
#include "cachesim/system.h"
#include "cachesim_peer.h"
#include "cachesim_workload.h"
#include "bench_stats.h"

namespace {

using cachesim::Ref;

using bench::median;

// CPU time of this thread: the machine is shared, and wall time would
// count the time other processes hold the core.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

template <class Body>
double refs_per_second(const std::vector<Ref>& refs, Body body) {
  const double t0 = thread_seconds();
  body();
  return static_cast<double>(refs.size()) / (thread_seconds() - t0);
}

void usage() {
  std::cout << "usage: cachesim-bench [--records N] [--runs K] [--seed S]\n"
               "Times the cachesim library (its LRU cache directly, and through the run-time\n"
               "policy dispatch the CLI uses) and the straightforward linear-search peer on a\n"
               "synthetic rasterizer trace of N references (default 10000000), fully\n"
               "associative LRU, 32 KiB, 32-byte lines, write-back, write-allocate. JSON on\n"
               "stdout: medians of K runs (default 5) in references per second of thread CPU time.\n";
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t records = 10'000'000, runs = 5, seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    }
    if (i + 1 >= argc || (a != "--records" && a != "--runs" && a != "--seed")) {
      std::cerr << "cachesim-bench: unknown or incomplete option '" << a << "' (--help)\n";
      return 2;
    }
    uint64_t v = 0;
    if (!bench::parse_count("cachesim-bench", a.c_str(), argv[++i], 1, UINT64_MAX, &v)) return 2;
    (a == "--records" ? records : a == "--runs" ? runs : seed) = v;
  }

  cachesim::Config config;
  config.size = 32 * 1024;
  config.line = 32;
  config.assoc = 0;
  std::cerr << "cachesim-bench: generating " << records << " references\n";
  const std::vector<Ref> refs = cachesim_bench::raster_workload(records, seed);

  std::vector<double> ours, dispatched, peer;
  cachesim::Stats ours_stats, peer_stats;
  for (uint64_t run = 0; run < runs; ++run) {
    std::cerr << "cachesim-bench: run " << run + 1 << " of " << runs << "\n";
    cachesim::LruCache cache(config);
    ours.push_back(refs_per_second(refs, [&] {
      for (const Ref& r : refs) cache.access(r.addr, cachesim::access_type(r.kind), r.size);
    }));
    cache.copy_back();
    ours_stats = cache.stats();
    cachesim::AnyCache any(config);
    dispatched.push_back(refs_per_second(refs, [&] {
      for (const Ref& r : refs) any.feed(r);
    }));
    cachesim_peer::PeerCache p(config);
    peer.push_back(refs_per_second(refs, [&] {
      for (const Ref& r : refs) p.access(r.addr, cachesim::access_type(r.kind), r.size);
    }));
    p.copy_back_all();
    peer_stats = p.stats();
  }

  const bool equal = ours_stats == peer_stats;
  nlohmann::json j;
  j["benchmark"] = "cachesim";
  j["config"] = config.describe();
  j["workload"] = "raster_workload (bench/cachesim_workload.h), seed " + std::to_string(seed);
  j["references"] = refs.size();
  j["runs"] = runs;
  j["miss_rate"] = static_cast<double>(ours_stats.total_misses()) / static_cast<double>(ours_stats.total_fetches());
  j["counts_equal"] = equal;
  j["ours_refs_per_s"] = median(ours);
  j["ours_dispatched_refs_per_s"] = median(dispatched);
  j["peer_refs_per_s"] = median(peer);
  j["ratio_ours_to_peer"] = median(ours) / median(peer);
  j["ours_runs"] = ours;
  j["peer_runs"] = peer;
  std::cout << j.dump(2) << "\n";
  if (!equal) std::cerr << "cachesim-bench: the library and the peer disagree\n";
  return equal ? 0 : 1;
}
