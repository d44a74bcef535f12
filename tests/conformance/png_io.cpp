#include "png_io.h"

#include <png.h>

#include <cstdio>

namespace conform {

bool write_png(const std::string& path, const Image& img) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  p.width = static_cast<png_uint_32>(img.width);
  p.height = static_cast<png_uint_32>(img.height);
  p.format = PNG_FORMAT_RGBA;
  return png_image_write_to_file(&p, path.c_str(), 0, img.rgba.data(), 0, nullptr) != 0;
}

bool read_png(const std::string& path, Image* img) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, path.c_str())) return false;
  p.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(p));
  if (!png_image_finish_read(&p, nullptr, pixels.data(), 0, nullptr)) {
    png_image_free(&p);
    return false;
  }
  img->width = static_cast<int>(p.width);
  img->height = static_cast<int>(p.height);
  img->rgba = std::move(pixels);
  return true;
}

}  // namespace conform
