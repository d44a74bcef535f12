// libpng's simplified API (png_image) behind png_reader.h.
#include "png_reader.h"

#include <png.h>

#include <cstring>

namespace apps_test {

namespace {

// Finishes a begun read: a negative row stride makes libpng fill the buffer
// bottom-up.
bool finish(png_image* im, Rows rows, PngImage* out, std::string* why) {
  im->format = PNG_FORMAT_RGBA;
  out->width = im->width;
  out->height = im->height;
  out->rgba.assign(PNG_IMAGE_SIZE(*im), 0);
  const auto stride = static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(*im));
  if (!png_image_finish_read(im, nullptr, out->rgba.data(), rows == Rows::bottom_up ? -stride : stride, nullptr)) {
    *why = im->message;
    return false;
  }
  return true;
}

png_image begun() {
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  return im;
}

}  // namespace

bool decode_png(std::span<const uint8_t> file, Rows rows, PngImage* out, std::string* why) {
  png_image im = begun();
  if (!png_image_begin_read_from_memory(&im, file.data(), file.size())) {
    *why = im.message;
    return false;
  }
  return finish(&im, rows, out, why);
}

bool read_png(const std::filesystem::path& path, Rows rows, PngImage* out, std::string* why) {
  png_image im = begun();
  const bool ok = png_image_begin_read_from_file(&im, path.c_str()) && finish(&im, rows, out, why);
  if (!ok) *why = path.string() + ": " + im.message;
  return ok;
}

}  // namespace apps_test
