// The post-T&L geometry trace: what the front hands the rasteriser, one text
// line per primitive after clipping and culling, with the state words that
// decide how it is rasterised, written whenever they change. The format
// (docs/SIMDAVID.md, "Geometry trace") is meant as test vectors for an RTL
// model of setup and rasterisation, so every number is printed to round-
// trip exactly (%.17g) and parse_geometry_trace reads it back.
#pragma once

#include <cstdint>
#include <cstdio>
#include <istream>
#include <string>
#include <vector>

#include "simdavid/raster.h"

namespace simdavid {

struct GeometryRecord {
  enum class Kind : char { triangle = 'T', line = 'L', point = 'P' };
  Kind kind = Kind::triangle;
  uint64_t draw = 0;  // 0-based draw call index since the device was made
  int vertex_count = 3;
  Vertex v[3];
  // The state words last written before this record (key=value ...).
  std::string state;
  uint64_t frame = 0;
};

class GeometryTrace {
 public:
  // path "" = off. Throws std::runtime_error naming the path when it cannot be opened.
  explicit GeometryTrace(const std::string& path);
  ~GeometryTrace();
  GeometryTrace(const GeometryTrace&) = delete;
  GeometryTrace& operator=(const GeometryTrace&) = delete;

  bool on() const { return file_ != nullptr; }
  // A draw call begins: its index, GL mode name and the state words.
  void begin_draw(uint64_t draw, const char* mode, const std::string& state_words);
  void triangle(const Vertex& a, const Vertex& b, const Vertex& c);
  void line(const Vertex& a, const Vertex& b);
  void point(const Vertex& a);
  void end_frame(uint64_t frame);
  void flush();

 private:
  void vertex(const Vertex& v);
  std::FILE* file_ = nullptr;
  std::string last_state_;
};

// The state words of a draw (GeometryTrace::begin_draw), from RasterState.
std::string state_words(const RasterState& s, GLenum cull_face, bool cull, GLenum front_face);

// Reads a trace back into records; throws std::runtime_error naming the line
// number and what is wrong.
std::vector<GeometryRecord> parse_geometry_trace(std::istream& in);

}  // namespace simdavid
