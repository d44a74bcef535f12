// Which real libGLESv1_CM.so.1 / libEGL.so.1 stands behind the shim, and
// opening it. The shim must never end up calling itself, so candidates are
// compared with the shim's own files by device and inode (a symlink or a
// second path to the same file is still the shim).
#pragma once

#include <string>
#include <string_view>
#include <sys/types.h>

namespace sve::tracer {

// Identity of a file independent of the path it was reached by.
struct FileId {
  dev_t device = 0;
  ino_t inode = 0;
  bool operator==(const FileId&) const = default;
};

// Fills *id and returns true when `path` names an existing file (symlinks followed).
bool file_id(const std::string& path, FileId* id);

struct LibrarySearch {
  std::string_view soname;           // "libGLESv1_CM.so.1"
  std::string_view override_path;    // SVE_REAL_GLES / SVE_REAL_EGL, empty if unset
  std::string_view ld_library_path;  // $LD_LIBRARY_PATH as the process saw it
  std::string_view shim_dir;         // directory of the shim's own file
  FileId shim;                       // the shim's file of this soname
  std::string_view system_dir;       // Debian's multiarch directory (Mesa)
};

// The path to dlopen, following the order the shim documents (README.md):
// the override if set; else the first `soname` on LD_LIBRARY_PATH after the
// shim's own directory (the whole path when the shim's directory is not on
// it, as with LD_PRELOAD) that is not the shim; else system_dir. Throws
// std::runtime_error naming the variable or path when the choice is the shim
// itself or does not exist.
std::string locate_real_library(const LibrarySearch& search);

// dlopen(path) or throw std::runtime_error with dlerror()'s text.
void* open_library(const std::string& path, int flags);

}  // namespace sve::tracer
