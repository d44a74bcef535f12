// emdavid-bench-peer: the same GLES 1.1 scenes on our stack and on Mesa's
// softpipe and llvmpipe (LP_NUM_THREADS=1), in one command. Each scene runs
// in a fresh emdavid-bench-peer-runner process per library and run, the
// libraries chosen by the environment only: ours through LD_LIBRARY_PATH=
// our build's lib/ (in-process emulated board), Mesa's from the system with
// GALLIUM_DRIVER and EGL_PLATFORM=surfaceless. Runs alternate between the
// libraries so that a noisy minute on the shared host hits all of them.
//
// Per scene and library: the median over runs of the median frame time;
// for ours also the emulated time at the device clock. Ratios are
// ours / peer (below 1: ours is faster). JSON on stdout (progress on
// stderr), written atomically to --out as well.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_cli.h"
#include "peer_scenes.h"
#include "bench_stats.h"

extern char** environ;

namespace {

using nlohmann::json;

struct Peer {
  std::string name;
  std::string renderer_contains;  // GL_RENDERER must say which library answered
};

struct Options {
  int runs = 3;
  unsigned frames = 5, warmup = 1;
  std::string size = "640x480";
  std::vector<std::string> scenes, peers = {"emdavid", "softpipe", "llvmpipe"};
  std::string runner = EMDAVID_PEER_RUNNER, lib_dir = EMDAVID_PEER_LIB_DIR, out;
};

const std::map<std::string, Peer> kPeers = {
    {"emdavid", {"emdavid", "emDavid"}},
    {"softpipe", {"softpipe", "softpipe"}},
    {"llvmpipe", {"llvmpipe", "llvmpipe"}},
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

const char* kUsage =
    "usage: emdavid-bench-peer [--runs N] [--frames N] [--warmup N] [--size WxH]\n"
    "                          [--scenes a,b,...] [--peers emdavid,softpipe,llvmpipe]\n"
    "                          [--runner PATH] [--lib-dir DIR] [--out FILE]\n"
    "Runs each scene in its own process per library and run; prints JSON.\n";

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (i + 1 >= argc) return false;
    const std::string v = argv[++i];
    uint64_t n = 0;
    if (a == "--runs" || a == "--frames" || a == "--warmup") {
      if (!bench::parse_count("emdavid-bench-peer", a.c_str(), v.c_str(), a == "--warmup" ? 0 : 1, INT32_MAX, &n))
        std::exit(2);
    }
    if (a == "--runs") o->runs = static_cast<int>(n);
    else if (a == "--frames") o->frames = static_cast<unsigned>(n);
    else if (a == "--warmup") o->warmup = static_cast<unsigned>(n);
    else if (a == "--size") o->size = v;
    else if (a == "--scenes") o->scenes = split(v);
    else if (a == "--peers") o->peers = split(v);
    else if (a == "--runner") o->runner = v;
    else if (a == "--lib-dir") o->lib_dir = v;
    else if (a == "--out") o->out = v;
    else return false;
  }
  for (const std::string& p : o->peers)
    if (!kPeers.count(p)) return false;
  if (o->scenes.empty())
    for (std::string_view s : bench::kPeerScenes) o->scenes.emplace_back(s);
  return true;
}

// The environment of one runner: ours through LD_LIBRARY_PATH, Mesa with
// the driver named and a single llvmpipe thread (the stack we compare with
// is single-threaded).
std::vector<std::string> peer_environment(const Options& o, const std::string& peer) {
  const char* drop[] = {"LD_LIBRARY_PATH=", "GALLIUM_DRIVER=", "LP_NUM_THREADS=", "EGL_PLATFORM=",
                        "LIBGL_ALWAYS_SOFTWARE="};
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    bool keep = true;
    for (const char* d : drop) keep = keep && std::strncmp(*e, d, std::strlen(d)) != 0;
    if (keep) env.emplace_back(*e);
  }
  if (peer == "emdavid") {
    env.push_back("LD_LIBRARY_PATH=" + o.lib_dir);
  } else {
    env.push_back("GALLIUM_DRIVER=" + peer);
    env.push_back("LP_NUM_THREADS=1");
    env.push_back("EGL_PLATFORM=surfaceless");
    env.push_back("LIBGL_ALWAYS_SOFTWARE=1");
  }
  return env;
}

// Runs the runner with argv/env; its stdout, or an error text in *err.
std::string run_child(const std::vector<std::string>& args, const std::vector<std::string>& env, std::string* err) {
  int fd[2];
  if (pipe(fd) != 0) {
    *err = "pipe failed";
    return {};
  }
  std::vector<char*> av, ev;
  for (const std::string& a : args) av.push_back(const_cast<char*>(a.c_str()));
  av.push_back(nullptr);
  for (const std::string& e : env) ev.push_back(const_cast<char*>(e.c_str()));
  ev.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fd[1], STDOUT_FILENO);
    close(fd[0]);
    close(fd[1]);
    execve(av[0], av.data(), ev.data());
    std::perror("execve");
    _exit(127);
  }
  close(fd[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    *err = "runner failed (status " + std::to_string(status) + ")";
  return out;
}

using bench::median;

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << text;
  std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    std::cerr << kUsage;
    return 2;
  }
  struct Samples {
    std::string renderer, error;
    std::vector<double> run_ms, run_emulated_ms;
  };
  std::map<std::string, std::map<std::string, Samples>> samples;  // scene -> peer
  for (int run = 0; run < o.runs; ++run)
    for (const std::string& scene : o.scenes)
      for (const std::string& peer : o.peers) {
        Samples& s = samples[scene][peer];
        if (!s.error.empty()) continue;
        std::cerr << "run " << run + 1 << "/" << o.runs << ": " << scene << " on " << peer << "\n";
        std::string err;
        const std::string text = run_child({o.runner, "--scene", scene, "--size", o.size, "--frames",
                                            std::to_string(o.frames), "--warmup", std::to_string(o.warmup)},
                                           peer_environment(o, peer), &err);
        const json r = json::parse(text, nullptr, false);
        if (err.empty() && (r.is_discarded() || !r.contains("host_ms"))) err = "runner printed no result";
        if (err.empty() && r["renderer"].get<std::string>().find(kPeers.at(peer).renderer_contains) == std::string::npos)
          err = "wrong library answered: GL_RENDERER '" + r["renderer"].get<std::string>() + "'";
        if (!err.empty()) {
          s.error = err;
          std::cerr << "  " << err << "\n";
          continue;
        }
        s.renderer = r["renderer"];
        s.run_ms.push_back(median(r["host_ms"].get<std::vector<double>>()));
        if (r.contains("device_cycles")) {
          std::vector<double> ms;
          for (double c : r["device_cycles"].get<std::vector<double>>()) ms.push_back(1e3 * c / r["clock_hz"].get<double>());
          s.run_emulated_ms.push_back(median(ms));
        }
      }

  json out;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  out["date"] = date;
  out["command"] = command;
  out["host"] = {{"cpu", cpu_model()}, {"online_cpus", sysconf(_SC_NPROCESSORS_ONLN)}};
  out["config"] = {{"runs", o.runs}, {"frames", o.frames}, {"warmup", o.warmup}, {"size", o.size},
                   {"lib_dir", o.lib_dir}};
  out["scenes"] = json::array();
  for (const std::string& scene : o.scenes) {
    json sj = {{"scene", scene}, {"peers", json::object()}, {"ratios", json::object()}};
    std::map<std::string, double> host;
    double emulated = 0;
    for (const std::string& peer : o.peers) {
      const Samples& s = samples[scene][peer];
      json pj = {{"renderer", s.renderer}, {"run_median_ms", s.run_ms}};
      if (!s.error.empty()) pj["error"] = s.error;
      if (!s.run_ms.empty()) pj["host_ms"] = host[peer] = median(s.run_ms);
      if (!s.run_emulated_ms.empty()) pj["emulated_ms"] = emulated = median(s.run_emulated_ms);
      sj["peers"][peer] = pj;
    }
    if (host.count("emdavid"))
      for (const auto& [peer, ms] : host) {
        if (peer == "emdavid" || ms <= 0) continue;
        sj["ratios"]["host_ours_over_" + peer] = host["emdavid"] / ms;
        if (emulated > 0) sj["ratios"]["emulated_ours_over_" + peer] = emulated / ms;
      }
    out["scenes"].push_back(sj);
  }
  const std::string text = out.dump(2) + "\n";
  std::cout << text;
  if (!o.out.empty()) write_atomically(o.out, text);
  return 0;
}
