// Image error of a frame under test (emDavid) against a reference frame
// (simDavid), in 8-bit steps (LSB), and the tolerance a frame must meet.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>

#include "sve/verify/image.h"

namespace sve::verify {

struct PixelDiff {
  int x = 0, y = 0;                 // image position (row 0 = top); GL window y = height - 1 - y
  std::array<uint8_t, 4> test{}, reference{};
};

struct FrameMetrics {
  // PSNR in dB over the 8-bit values; +infinity when identical.
  double psnr_rgb = 0;
  std::array<double, 4> psnr_channel{};  // R, G, B, A
  double psnr_rgba = 0;                  // over all four channels (the tolerance uses this one)
  int max_abs = 0;                       // largest channel difference, LSB
  std::array<int, 4> max_abs_channel{};
  double mean_abs_rgb = 0;               // mean channel difference over R, G, B, LSB
  double frac_over_1 = 0;                // pixels with some channel off by > 1 LSB
  double frac_over_2 = 0;                //                                  > 2 LSB
  double frac_over_threshold = 0;        // > the tolerance's channel threshold
  // Against the reference's float values when it has them (simDavid's float
  // colour buffer): the error of the 8-bit test frame before any rounding
  // of the reference, in LSB (x 255).
  std::optional<double> psnr_rgb_float;
  std::optional<double> max_abs_float;
  std::optional<PixelDiff> first_diff;   // first pixel beyond the threshold, bottom row first (GL order)
};

// A frame passes when psnr_rgba >= min_psnr_db and at most max_fraction of
// its pixels have a channel off by more than channel_threshold: the same
// shape as the conformance suite's classes (tests/conformance/scene.h).
struct Tolerance {
  std::string name;
  double min_psnr_db = 0;  // +infinity: identical images
  int channel_threshold = 0;
  double max_fraction = 0;
  std::string why;
};

// The classes sve-verify accepts by name, each with its argument.
std::span<const Tolerance> tolerance_classes();
// "CLASS" or "psnr=30,threshold=2,fraction=0.01" (any subset; the rest from
// the default class). Throws std::invalid_argument naming the bad part.
Tolerance parse_tolerance(const std::string& spec);
const Tolerance& default_tolerance();

// Throws std::invalid_argument when the sizes differ.
FrameMetrics compare(const Image& test, const Image& reference, int channel_threshold);
bool within(const FrameMetrics& m, const Tolerance& t);

// The first pixel (GL order) beyond the threshold in test/ref that was not
// beyond it in prev_test/prev_ref (the images before a draw; null: none).
std::optional<PixelDiff> first_new_difference(const Image& test, const Image& ref, const Image* prev_test,
                                              const Image* prev_ref, int threshold);

// PSNR of a mean squared error over 8-bit values (+infinity for 0).
double psnr_from_mse(double mse);

}  // namespace sve::verify
