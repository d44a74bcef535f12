// The target constructors make_target chooses from (one source file each).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "sve/target.h"

namespace sve {

// mesa and emdavid: the GLES and EGL libraries at these paths.
std::unique_ptr<Target> make_egl_target(std::string_view name, const std::string& gles_path,
                                        const std::string& egl_path);
std::unique_ptr<Target> make_simdavid_target(const TargetOptions& options);

}  // namespace sve
