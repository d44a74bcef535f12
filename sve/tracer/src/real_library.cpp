#include "real_library.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace sve::tracer {

bool file_id(const std::string& path, FileId* id) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  *id = {st.st_dev, st.st_ino};
  return true;
}

namespace {

std::string join(std::string_view dir, std::string_view name) {
  std::string path(dir);
  if (!path.empty() && path.back() != '/') path += '/';
  path += name;
  return path;
}

bool same_directory(std::string_view a, std::string_view b) {
  struct stat sa {}, sb {};
  return ::stat(std::string(a).c_str(), &sa) == 0 && ::stat(std::string(b).c_str(), &sb) == 0 &&
         sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::vector<std::string_view> path_entries(std::string_view list) {
  std::vector<std::string_view> out;
  while (!list.empty()) {
    const auto colon = list.find(':');
    if (colon != 0) out.push_back(list.substr(0, colon));
    list = colon == std::string_view::npos ? std::string_view{} : list.substr(colon + 1);
  }
  return out;
}

}  // namespace

std::string locate_real_library(const LibrarySearch& s) {
  FileId id;
  if (!s.override_path.empty()) {
    std::string path(s.override_path);
    if (!file_id(path, &id)) throw std::runtime_error("real library '" + path + "' (from the environment) does not exist");
    if (id == s.shim) throw std::runtime_error("real library '" + path + "' (from the environment) is the tracer shim itself");
    return path;
  }
  // Entries after the shim's directory are what the dynamic loader would
  // have searched next; when the shim came in by LD_PRELOAD its directory
  // may be absent and every entry counts. Empty entries are skipped.
  const std::vector<std::string_view> dirs = path_entries(s.ld_library_path);
  bool after_shim = std::none_of(dirs.begin(), dirs.end(), [&](std::string_view d) { return same_directory(d, s.shim_dir); });
  for (std::string_view dir : dirs) {
    if (same_directory(dir, s.shim_dir)) {
      after_shim = true;
      continue;
    }
    const std::string candidate = join(dir, s.soname);
    if (after_shim && file_id(candidate, &id) && !(id == s.shim)) return candidate;
  }
  const std::string system = join(s.system_dir, s.soname);
  if (!file_id(system, &id)) throw std::runtime_error("no real " + std::string(s.soname) + ": not on LD_LIBRARY_PATH after the shim, and '" + system + "' does not exist (set SVE_REAL_GLES / SVE_REAL_EGL)");
  if (id == s.shim) throw std::runtime_error("'" + system + "' is the tracer shim itself (set SVE_REAL_GLES / SVE_REAL_EGL)");
  return system;
}

void* open_library(const std::string& path, int flags) {
  void* handle = ::dlopen(path.c_str(), flags);
  if (!handle) {
    const char* why = ::dlerror();
    throw std::runtime_error("cannot open real library '" + path + "': " + (why ? why : "unknown dlopen error"));
  }
  return handle;
}

}  // namespace sve::tracer
