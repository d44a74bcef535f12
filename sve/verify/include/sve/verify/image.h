// Frames as the verification compares them: 8-bit RGBA, optionally with the
// float RGBA the frame was rounded from (simDavid's float colour buffer, read
// from an OpenEXR file). Rows run top to bottom as PNG and EXR store them; the
// replay flips GL's bottom-up rows when it writes a frame, so (x, y) here is
// the image position and GL window y is height - 1 - y.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sve::verify {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;        // width * height * 4
  std::vector<float> rgba_float;    // empty, or width * height * 4 in 0..1

  bool has_float() const { return !rgba_float.empty(); }
  size_t pixels() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

// Each throws std::runtime_error naming the file and what is wrong with it.
Image load_png(const std::filesystem::path& path);
// Float RGBA (half or float channels; missing A reads as 1). rgba is the
// float value rounded to 8 bits, so an EXR alone is a complete frame.
Image load_exr(const std::filesystem::path& path);
// A frame by extension (.png or .exr). With both "x.png" and "x.exr" present,
// load_frame("x.png") also reads the float values from "x.exr".
Image load_frame(const std::filesystem::path& path);

// Written to a temporary name beside path and renamed (atomic for readers).
void save_png(const std::filesystem::path& path, const Image& image);
// Four FLOAT channels R, G, B, A from rgba_float (or rgba / 255 without it).
void save_exr(const std::filesystem::path& path, const Image& image);

// Writes bytes to path through a temporary file and a rename; the directory
// must exist. Throws naming the file.
void write_file_atomic(const std::filesystem::path& path, const std::string& bytes);

// "path.tmp.<pid>": the temporary name write_file_atomic and the savers use.
std::filesystem::path temporary_beside(const std::filesystem::path& path);

}  // namespace sve::verify
