// PNG through libpng's simplified API (png_image), EXR through OpenEXR's
// generic InputFile/OutputFile so half and float files read alike.
#include "sve/verify/image.h"

#include <png.h>
#include <unistd.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace sve::verify {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

uint8_t to_unorm8(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  return static_cast<uint8_t>(std::lround(v * 255.0f));
}

// Renames tmp onto path, removing tmp when the rename fails.
void commit(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    fail(path, "cannot rename the temporary file into place");
  }
}

}  // namespace

fs::path temporary_beside(const fs::path& path) {
  return fs::path(path.string() + ".tmp." + std::to_string(::getpid()));
}

void write_file_atomic(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = temporary_beside(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(path, "cannot create " + tmp.string());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) fail(path, "write failed (disk full?)");
  }
  commit(tmp, path);
}

Image load_png(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) fail(path, std::string("not a readable PNG: ") + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    png_image_free(&png);
    fail(path, std::string("damaged PNG: ") + png.message);
  }
  return image;
}

void save_png(const fs::path& path, const Image& image) {
  if (image.rgba.size() != image.pixels() * 4) fail(path, "image buffer does not match its size");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  const fs::path tmp = temporary_beside(path);
  if (!png_image_write_to_file(&png, tmp.c_str(), 0, image.rgba.data(), 0, nullptr))
    fail(path, std::string("cannot write PNG: ") + png.message);
  commit(tmp, path);
}

Image load_exr(const fs::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    Image image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    image.rgba_float.assign(image.pixels() * 4, 0.0f);
    const char* names[4] = {"R", "G", "B", "A"};
    Imf::FrameBuffer fb;
    const size_t xs = 4 * sizeof(float), ys = xs * static_cast<size_t>(image.width);
    // The slice base is offset so that the data window's origin lands on element 0.
    const ptrdiff_t origin = static_cast<ptrdiff_t>(window.min.x) + static_cast<ptrdiff_t>(window.min.y) * image.width;
    for (int c = 0; c < 4; ++c) {
      char* base = reinterpret_cast<char*>(image.rgba_float.data() + c) - origin * static_cast<ptrdiff_t>(xs);
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, base, xs, ys, 1, 1, c == 3 ? 1.0 : 0.0));
    }
    file.setFrameBuffer(fb);
    file.readPixels(window.min.y, window.max.y);
    image.rgba.resize(image.rgba_float.size());
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = to_unorm8(image.rgba_float[i]);
    return image;
  } catch (const std::exception& e) {
    fail(path, std::string("not a readable OpenEXR file: ") + e.what());
  }
}

void save_exr(const fs::path& path, const Image& image) {
  std::vector<float> values = image.rgba_float;
  if (values.empty()) {
    values.resize(image.rgba.size());
    for (size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(image.rgba[i]) / 255.0f;
  }
  if (values.size() != image.pixels() * 4) fail(path, "image buffer does not match its size");
  const fs::path tmp = temporary_beside(path);
  try {
    Imf::Header header(image.width, image.height);
    const char* names[4] = {"R", "G", "B", "A"};
    Imf::FrameBuffer fb;
    const size_t xs = 4 * sizeof(float), ys = xs * static_cast<size_t>(image.width);
    for (int c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data() + c), xs, ys));
    }
    Imf::OutputFile file(tmp.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    fail(path, std::string("cannot write OpenEXR: ") + e.what());
  }
  commit(tmp, path);
}

Image load_frame(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".exr") return load_exr(path);
  if (ext != ".png") fail(path, "unknown frame format (expected .png or .exr)");
  Image image = load_png(path);
  fs::path exr = path;
  exr.replace_extension(".exr");
  if (fs::exists(exr)) {
    Image f = load_exr(exr);
    if (f.width != image.width || f.height != image.height)
      fail(exr, "size differs from " + path.filename().string());
    image.rgba_float = std::move(f.rgba_float);
  }
  return image;
}

}  // namespace sve::verify
