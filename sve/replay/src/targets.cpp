// make_target: the target names and their default libraries. The emdavid
// default is the build tree's own lib/ (SVE_EMDAVID_LIB_DIR, baked in by
// CMake), so a replay never picks up another copy by accident.
#include <fmt/format.h>

#include <array>

#include "targets.h"

namespace sve {

namespace {
constexpr std::string_view kMesaLibDir = "/usr/lib/x86_64-linux-gnu";
constexpr std::array<std::string_view, 3> kNames = {"mesa", "emdavid", "simdavid"};

std::string or_default(const std::string& path, std::string_view dir, std::string_view file) {
  return path.empty() ? fmt::format("{}/{}", dir, file) : path;
}
}  // namespace

std::span<const std::string_view> target_names() { return kNames; }

std::unique_ptr<Target> make_target(std::string_view name, const TargetOptions& o) {
  if (name == "mesa" || name == "emdavid") {
    const std::string_view dir = name == "mesa" ? kMesaLibDir : std::string_view(SVE_EMDAVID_LIB_DIR);
    return make_egl_target(name, or_default(o.gles_library, dir, "libGLESv1_CM.so.1"),
                           or_default(o.egl_library, dir, "libEGL.so.1"));
  }
  if (name == "simdavid") return make_simdavid_target(o);
  throw TargetError(fmt::format("unknown target '{}' (known: {})", name, fmt::join(kNames, ", ")));
}

}  // namespace sve
