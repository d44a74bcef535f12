// 8-bit RGBA PNG files, rows top to bottom as PNG stores them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace conform {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, row 0 = top
};

bool write_png(const std::string& path, const Image& img);
// False (and img untouched) when the file is missing or not a PNG.
bool read_png(const std::string& path, Image* img);

}  // namespace conform
