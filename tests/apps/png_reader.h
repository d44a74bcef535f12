// The one libpng reader of the apps tests: the reference decoder the apps'
// own PNG encoder (apps/png.h) is checked against, and the reader of the
// golden frames.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace apps_test {

struct PngImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // 8-bit RGBA, rows in the order asked for
};

enum class Rows { top_down, bottom_up };  // bottom_up: GL's order (glReadPixels)

// Decodes a PNG from memory or a file into 8-bit RGBA. False with libpng's
// message (and the file name) in *why when it does not decode.
bool decode_png(std::span<const uint8_t> file, Rows rows, PngImage* out, std::string* why);
bool read_png(const std::filesystem::path& path, Rows rows, PngImage* out, std::string* why);

}  // namespace apps_test
