// Writer and reader of the post-T&L geometry trace (format in
// geometry_trace.h and docs/SIMDAVID.md). Lines:
//   D <draw> <mode>            a draw call begins
//   S <key>=<value> ...        the state words, when they changed
//   T <v> ; <v> ; <v>          a triangle, L <v> ; <v> a line, P <v> a point
//   F <frame>                  eglSwapBuffers ended frame <frame>
// where <v> = x y z inv_w r g b a s0 t0 r0 q0 s1 t1 r1 q1 fog point_size.
#include "geometry_trace.h"

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace simdavid {

namespace {

constexpr int kFieldsPerVertex = 10 + 4 * kTexUnits;
static_assert(kFieldsPerVertex == 18);

const char* enum_name(GLenum e) {
  switch (e) {
    case GL_NEVER: return "NEVER";
    case GL_LESS: return "LESS";
    case GL_EQUAL: return "EQUAL";
    case GL_LEQUAL: return "LEQUAL";
    case GL_GREATER: return "GREATER";
    case GL_NOTEQUAL: return "NOTEQUAL";
    case GL_GEQUAL: return "GEQUAL";
    case GL_ALWAYS: return "ALWAYS";
    case GL_ZERO: return "ZERO";
    case GL_ONE: return "ONE";
    case GL_SRC_COLOR: return "SRC_COLOR";
    case GL_ONE_MINUS_SRC_COLOR: return "ONE_MINUS_SRC_COLOR";
    case GL_DST_COLOR: return "DST_COLOR";
    case GL_ONE_MINUS_DST_COLOR: return "ONE_MINUS_DST_COLOR";
    case GL_SRC_ALPHA: return "SRC_ALPHA";
    case GL_ONE_MINUS_SRC_ALPHA: return "ONE_MINUS_SRC_ALPHA";
    case GL_DST_ALPHA: return "DST_ALPHA";
    case GL_ONE_MINUS_DST_ALPHA: return "ONE_MINUS_DST_ALPHA";
    case GL_SRC_ALPHA_SATURATE: return "SRC_ALPHA_SATURATE";
    case GL_FUNC_ADD_OES: return "ADD";
    case GL_FUNC_SUBTRACT_OES: return "SUBTRACT";
    case GL_FUNC_REVERSE_SUBTRACT_OES: return "REVERSE_SUBTRACT";
    case GL_NEAREST: return "NEAREST";
    case GL_LINEAR: return "LINEAR";
    case GL_NEAREST_MIPMAP_NEAREST: return "NEAREST_MIPMAP_NEAREST";
    case GL_LINEAR_MIPMAP_NEAREST: return "LINEAR_MIPMAP_NEAREST";
    case GL_NEAREST_MIPMAP_LINEAR: return "NEAREST_MIPMAP_LINEAR";
    case GL_LINEAR_MIPMAP_LINEAR: return "LINEAR_MIPMAP_LINEAR";
    case GL_REPEAT: return "REPEAT";
    case GL_CLAMP_TO_EDGE: return "CLAMP_TO_EDGE";
    case GL_MIRRORED_REPEAT_OES: return "MIRRORED_REPEAT";
    case GL_MODULATE: return "MODULATE";
    case GL_DECAL: return "DECAL";
    case GL_BLEND: return "BLEND";
    case GL_REPLACE: return "REPLACE";
    case GL_ADD: return "ADD";
    case GL_COMBINE: return "COMBINE";
    case GL_EXP: return "EXP";
    case GL_EXP2: return "EXP2";
    case GL_FRONT: return "FRONT";
    case GL_BACK: return "BACK";
    case GL_FRONT_AND_BACK: return "FRONT_AND_BACK";
    case GL_CW: return "CW";
    case GL_CCW: return "CCW";
    default: return nullptr;
  }
}

void put_enum(std::ostringstream& o, GLenum e) {
  if (const char* n = enum_name(e))
    o << n;
  else
    o << "0x" << std::hex << e << std::dec;
}

template <typename E>
void put(std::ostringstream& o, E e) {
  put_enum(o, static_cast<GLenum>(e));
}

}  // namespace

std::string state_words(const RasterState& s, GLenum cull_face, bool cull, GLenum front_face) {
  std::ostringstream o;
  o.precision(9);
  o << "shade=" << (s.flat_shading ? "flat" : "smooth") << " cull=";
  if (cull) put_enum(o, cull_face); else o << "off";
  o << " front=";
  put_enum(o, front_face);
  o << " depth=";
  if (s.depth_test) {
    put(o, s.depth_func);
    o << (s.depth_write ? ",write" : ",nowrite");
  } else {
    o << "off";
  }
  o << " alpha=";
  if (s.alpha_test) {
    put(o, s.alpha_func);
    o << ',' << s.alpha_ref;
  } else {
    o << "off";
  }
  o << " stencil=";
  if (s.stencil.enabled) {
    put(o, s.stencil.func);
    o << ',' << s.stencil.ref << ",0x" << std::hex << s.stencil.value_mask << ",0x" << s.stencil.write_mask
      << std::dec;
  } else {
    o << "off";
  }
  o << " blend=";
  if (s.blend.enabled) {
    put(o, s.blend.src_rgb);
    o << ',';
    put(o, s.blend.dst_rgb);
    o << ',';
    put(o, s.blend.equation_rgb);
  } else {
    o << "off";
  }
  o << " logic=";
  if (s.logic_op) o << "0x" << std::hex << static_cast<GLenum>(s.logic_op_mode) << std::dec; else o << "off";
  o << " mask=" << (s.color_write[0] ? 'r' : '-') << (s.color_write[1] ? 'g' : '-') << (s.color_write[2] ? 'b' : '-')
    << (s.color_write[3] ? 'a' : '-');
  o << " scissor=";
  if (s.scissor_test)
    o << s.scissor_x << ',' << s.scissor_y << ',' << s.scissor_width << ',' << s.scissor_height;
  else
    o << "off";
  o << " fog=";
  if (s.fog.enabled) {
    put(o, s.fog.mode);
    o << ',' << s.fog.density << ',' << s.fog.start << ',' << s.fog.end;
  } else {
    o << "off";
  }
  for (int u = 0; u < kTexUnits; ++u) {
    const TextureUnit& t = s.units[u];
    o << " tex" << u << '=';
    if (!t.enabled) {
      o << "off";
      continue;
    }
    o << t.texture << ',';
    put(o, t.env.mode);
    o << ',';
    put(o, t.min_filter);
    o << ',';
    put(o, t.mag_filter);
    o << ',';
    put(o, t.wrap_s);
    o << ',';
    put(o, t.wrap_t);
  }
  o << " line_width=" << s.line_width << " smooth=" << (s.point_smooth ? 'p' : '-') << (s.line_smooth ? 'l' : '-')
    << " sprite=" << (s.point_sprite ? "on" : "off");
  return o.str();
}

GeometryTrace::GeometryTrace(const std::string& path) {
  if (path.empty()) return;
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("simdavid: cannot write the geometry trace '" + path + "': " + std::strerror(errno));
  std::fputs("# simdavid geometry trace 1 (docs/SIMDAVID.md)\n"
             "# T|L|P <v> [; <v> ...], <v> = x y z inv_w r g b a s0 t0 r0 q0 s1 t1 r1 q1 fog point_size\n",
             file_);
}

GeometryTrace::~GeometryTrace() {
  if (file_) std::fclose(file_);
}

void GeometryTrace::begin_draw(uint64_t draw, const char* mode, const std::string& words) {
  if (!file_) return;
  std::fprintf(file_, "D %llu %s\n", static_cast<unsigned long long>(draw), mode);
  if (words != last_state_) {
    std::fprintf(file_, "S %s\n", words.c_str());
    last_state_ = words;
  }
}

void GeometryTrace::vertex(const Vertex& v) {
  std::fprintf(file_, " %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g", v.x, v.y, v.z, v.inv_w, v.color[0],
               v.color[1], v.color[2], v.color[3]);
  for (const auto& t : v.tex) std::fprintf(file_, " %.17g %.17g %.17g %.17g", t[0], t[1], t[2], t[3]);
  std::fprintf(file_, " %.17g %.17g", v.fog, v.point_size);
}

void GeometryTrace::triangle(const Vertex& a, const Vertex& b, const Vertex& c) {
  std::fputc('T', file_);
  vertex(a);
  std::fputs(" ;", file_);
  vertex(b);
  std::fputs(" ;", file_);
  vertex(c);
  std::fputc('\n', file_);
}

void GeometryTrace::line(const Vertex& a, const Vertex& b) {
  std::fputc('L', file_);
  vertex(a);
  std::fputs(" ;", file_);
  vertex(b);
  std::fputc('\n', file_);
}

void GeometryTrace::point(const Vertex& a) {
  std::fputc('P', file_);
  vertex(a);
  std::fputc('\n', file_);
}

void GeometryTrace::end_frame(uint64_t frame) {
  if (file_) std::fprintf(file_, "F %llu\n", static_cast<unsigned long long>(frame));
}

void GeometryTrace::flush() {
  if (file_) std::fflush(file_);
}

std::vector<GeometryRecord> parse_geometry_trace(std::istream& in) {
  std::vector<GeometryRecord> out;
  std::string line, state;
  uint64_t draw = 0, frame = 0, number = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("geometry trace line " + std::to_string(number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const char tag = line[0];
    std::istringstream f(line.substr(1));
    switch (tag) {
      case 'D':
        if (!(f >> draw)) fail("'D' needs a draw index");
        break;
      case 'S': state = line.size() > 2 ? line.substr(2) : ""; break;
      case 'F':
        if (!(f >> frame)) fail("'F' needs a frame index");
        ++frame;
        break;
      case 'T':
      case 'L':
      case 'P': {
        GeometryRecord r;
        r.kind = static_cast<GeometryRecord::Kind>(tag);
        r.vertex_count = tag == 'T' ? 3 : (tag == 'L' ? 2 : 1);
        r.draw = draw;
        r.frame = frame;
        r.state = state;
        for (int k = 0; k < r.vertex_count; ++k) {
          if (k > 0) {
            std::string sep;
            if (!(f >> sep) || sep != ";") fail("expected ';' before vertex " + std::to_string(k));
          }
          Vertex& v = r.v[k];
          double* fields[kFieldsPerVertex] = {&v.x, &v.y, &v.z, &v.inv_w, &v.color[0], &v.color[1], &v.color[2],
                                              &v.color[3], &v.tex[0][0], &v.tex[0][1], &v.tex[0][2], &v.tex[0][3],
                                              &v.tex[1][0], &v.tex[1][1], &v.tex[1][2], &v.tex[1][3], &v.fog,
                                              &v.point_size};
          for (int i = 0; i < kFieldsPerVertex; ++i)
            if (!(f >> *fields[i]))
              fail("vertex " + std::to_string(k) + " has " + std::to_string(i) + " of " +
                   std::to_string(kFieldsPerVertex) + " numbers");
        }
        std::string extra;
        if (f >> extra) fail("unexpected '" + extra + "' after the last vertex");
        out.push_back(std::move(r));
        break;
      }
      default: fail(std::string("unknown record '") + tag + "'");
    }
  }
  return out;
}

}  // namespace simdavid
