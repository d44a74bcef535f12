#include "sve/verify/replay_run.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace sve::verify {
namespace fs = std::filesystem;
namespace {

std::string quoted_command(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + (a.find(' ') == std::string::npos ? a : "'" + a + "'");
  return s;
}

std::string tail_of(const fs::path& log, size_t max_bytes) {
  std::ifstream in(log, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.size() > max_bytes ? "..." + text.substr(text.size() - max_bytes) : text;
}

// The environment of this process with EMDAVID_BACKEND replaced.
std::vector<std::string> child_environment(const std::optional<std::string>& backend) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (!backend || std::strncmp(*e, "EMDAVID_BACKEND=", 16) != 0) env.emplace_back(*e);
  if (backend) env.push_back("EMDAVID_BACKEND=" + *backend);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

// Runs argv with stdout and stderr appended to log; returns the exit status
// (128 + signal for a signalled child).
int spawn_and_wait(std::vector<std::string> argv, std::vector<std::string> env, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args = pointers(argv), envp = pointers(env);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

uint64_t u64(const nlohmann::json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<uint64_t>() : 0; }

fs::path file_in(const fs::path& dir, const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? dir / j[key].get<std::string>() : fs::path{};
}

}  // namespace

ReplayResult read_replay_report(const fs::path& out_dir) {
  const fs::path path = out_dir / "replay.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": missing (did sve-replay run with --json?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not JSON: " + e.what());
  }
  ReplayResult r;
  r.dir = out_dir;
  r.speed = j.value("speed", nlohmann::json::object());
  if (j.contains("trace_error") && j["trace_error"].is_string()) r.trace_error = j["trace_error"];
  const nlohmann::json frames = j.value("frames", nlohmann::json::array());
  for (const nlohmann::json& f : frames) {
    ReplayFrame frame;
    frame.index = u64(f, "index");
    frame.png = file_in(out_dir, f, "png");
    frame.exr = file_in(out_dir, f, "exr");
    frame.first_draw = u64(f, "first_draw");
    frame.draw_count = u64(f, "draw_count");
    frame.host_ms = f.value("host_ms", 0.0);
    const nlohmann::json counters = f.value("counters", nlohmann::json::object());
    for (const auto& [name, value] : counters.items())
      if (value.is_number()) frame.counters[name] = value.get<uint64_t>();
    r.frames.push_back(std::move(frame));
  }
  if (j.contains("snapshot") && j["snapshot"].is_object()) {
    const nlohmann::json& s = j["snapshot"];
    ReplaySnapshot snap;
    snap.draw = u64(s, "draw");
    snap.frame = u64(s, "frame");
    snap.call_index = u64(s, "call_index");
    snap.call = s.value("call", "");
    if (s.contains("state") && s["state"].is_string()) snap.state = s["state"];
    snap.png = file_in(out_dir, s, "png");
    r.snapshot = std::move(snap);
  }
  return r;
}

ReplayResult run_replay(const ReplayCommand& cmd, const fs::path& out_dir, const std::vector<std::string>& args) {
  fs::create_directories(out_dir);
  std::vector<std::string> argv = {cmd.replay.string(), cmd.trace.string(), "--target", cmd.target,
                                   "--out", out_dir.string(), "--json", (out_dir / "replay.json").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path log = out_dir / "replay.log";
  const int status = spawn_and_wait(argv, child_environment(cmd.backend), log);
  if (status != 0 && status != 1) {
    throw std::runtime_error((cmd.backend ? "EMDAVID_BACKEND=" + *cmd.backend + " " : std::string()) +
                             quoted_command(argv) + ": exit status " + std::to_string(status) + "; its log (" +
                             log.string() + ") ends:\n" + tail_of(log, 1500));
  }
  ReplayResult r = read_replay_report(out_dir);
  if (status == 1 && r.trace_error.empty()) r.trace_error = "sve-replay exited with status 1: " + tail_of(log, 400);
  return r;
}

fs::path default_replay_path() {
  std::error_code ec;
  const fs::path self = fs::canonical("/proc/self/exe", ec);
  if (!ec && fs::exists(self.parent_path() / "sve-replay")) return self.parent_path() / "sve-replay";
#ifdef SVE_VERIFY_REPLAY_PATH
  if (fs::exists(SVE_VERIFY_REPLAY_PATH)) return SVE_VERIFY_REPLAY_PATH;
#endif
  return "sve-replay";
}

}  // namespace sve::verify
