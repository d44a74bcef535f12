// Error heat maps of a test frame against its reference: an OpenEXR file with
// the float absolute error per channel, and a colour-mapped PNG of the largest
// channel error per pixel (black = 0, then blue, red, yellow, white = scale).
#pragma once

#include <filesystem>

#include "sve/verify/image.h"

namespace sve::verify {

// Absolute error per channel in 0..1 (against the reference's float values
// when it has them, else its 8-bit values) in rgba_float, and the 8-bit
// difference in rgba. Sizes must match.
Image error_image(const Image& test, const Image& reference);

// The colour map with white at scale_lsb (>= 1) 8-bit steps; returns the
// scale used, which the report states beside the file.
int write_heatmap_png(const std::filesystem::path& path, const Image& test, const Image& reference, int scale_lsb);
void write_heatmap_exr(const std::filesystem::path& path, const Image& test, const Image& reference);

}  // namespace sve::verify
