// What lines.cpp decides beyond the triangles it sends, for tests: whether
// llvmpipe's aliased line covers a pixel, evaluated directly at the pixel's
// centre, against which the pieces the line is sent as are checked.
#pragma once

#include <cstdint>

namespace gles {

// Pixel (x, y) of GL's window (row 0 at the bottom) inside the aliased
// line from window position (ax, ay) to (bx, by) of the given width.
bool llvmpipe_line_covers(float ax, float ay, float bx, float by, float width, int32_t x, int32_t y);

}  // namespace gles
