// A conformance scene: one small frame drawn through the Khronos GLES 1.1
// API only, rendered once on Mesa and once on our stack and compared with the
// tolerance stored beside it (tests are data: STYLE.md item 11).
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cmath>
#include <span>

#include "egl_session.h"
#include "png_io.h"

namespace conform {

// How far our frame may be from Mesa's. A pixel "differs" when any channel
// differs by more than channel_threshold; the frame passes when PSNR (over
// all four channels) >= min_psnr_db and at most max_fraction of the pixels
// differ. `why` says which difference between the two pipelines the
// thresholds absorb; the values live in tolerances.cpp with the argument.
struct Tolerance {
  const char* name;
  double min_psnr_db;  // INFINITY: the images must be identical
  int channel_threshold;
  double max_fraction;
  const char* why;
};

extern const Tolerance kExact;
extern const Tolerance kEdges;
extern const Tolerance kSmooth;
extern const Tolerance kPerspective;
extern const Tolerance kLit;
extern const Tolerance kTexelConvert;
extern const Tolerance kTexFiltered;
extern const Tolerance kMipmap;
extern const Tolerance kFog;
extern const Tolerance kAntialiased;
extern const Tolerance kDither;
extern const Tolerance kSkinned;
std::span<const Tolerance* const> all_tolerances();

struct Frame {
  int width;
  int height;
};

struct Scene {
  const char* name;
  const char* features;  // space-separated ids of conform_features.h
  void (*draw)(const Frame&);
  const Tolerance* tolerance = &kEdges;
  Config config = Config::kRgba8888Z24S8;
  // GL extension the draw needs. When the stack does not list it, `reference`
  // (the same picture by core GL, e.g. skinned on the CPU in float) is drawn
  // instead, and the comparison requires that our stack drew with the
  // extension: Mesa's frame is then a reference image, not a peer's.
  const char* extension = nullptr;
  void (*reference)(const Frame&) = nullptr;
  // Read-back other than glReadPixels(RGBA, UNSIGNED_BYTE), converted to RGBA8
  // rows bottom to top; false when the read itself failed.
  bool (*read)(const Frame&, Image*) = nullptr;
};

// Each scenes_*.cpp exports its table; conform_scenes.cpp joins them.
std::span<const Scene> transform_scenes();
std::span<const Scene> raster_scenes();
std::span<const Scene> lighting_scenes();
std::span<const Scene> array_scenes();
std::span<const Scene> texture_scenes();
std::span<const Scene> texenv_scenes();
std::span<const Scene> fragment_scenes();
std::span<const Scene> extension_scenes();

// A scene that cannot run (entry point missing, incomplete FBO) says why
// here; the runner records it and the comparison fails with that reason.
void scene_fail(const char* why);

}  // namespace conform
