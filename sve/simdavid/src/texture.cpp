// Texture storage and sampling (texture.h).
#include "texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace simdavid {

namespace {

bool is_mipmap(Filter f) { return f != Filter::nearest && f != Filter::linear; }

// c / 255 for every 8-bit c: GL's exact conversion without a division per texel.
constexpr std::array<double, 256> kUnorm8 = [] {
  std::array<double, 256> t{};
  for (int c = 0; c < 256; ++c) t[c] = c / 255.0;
  return t;
}();

int log2_floor(int v) {
  int l = 0;
  while ((v >> (l + 1)) > 0) ++l;
  return l;
}

int levels_of(int width, int height) { return log2_floor(std::max(width, height)) + 1; }

// Integer floor of a texel coordinate, kept well inside int64 (and NaN to 0)
// so that REPEAT's modulo stays exact.
int64_t texel_floor(double u) {
  if (!(u == u)) return 0;
  return static_cast<int64_t>(std::floor(std::clamp(u, -0x1p40, 0x1p40)));
}

int wrap64(Wrap wrap, int64_t i, int size) {
  switch (wrap) {
    case Wrap::repeat: {
      if ((size & (size - 1)) == 0) return static_cast<int>(i & (size - 1));  // two's complement: i mod size
      const int64_t m = i % size;
      return static_cast<int>(m < 0 ? m + size : m);
    }
    case Wrap::clamp_to_edge: return static_cast<int>(std::clamp<int64_t>(i, 0, size - 1));
    case Wrap::mirrored_repeat: {
      int64_t m = i % (2 * int64_t{size});
      if (m < 0) m += 2 * int64_t{size};
      const int64_t a = m - size;
      return static_cast<int>((size - 1) - (a >= 0 ? a : -(1 + a)));
    }
  }
  return 0;
}

}  // namespace

int wrap_index(Wrap wrap, int i, int size) { return wrap64(wrap, i, size); }

double texture_lambda(int width, int height, double dsdx, double dtdx, double dsdy, double dtdy) {
  // log2 of the larger length = half the log2 of the larger squared length
  // (no hypot: the derivatives are far from overflow, and it is per fragment).
  const double ux = dsdx * width, vx = dtdx * height, uy = dsdy * width, vy = dtdy * height;
  return 0.5 * std::log2(std::max(ux * ux + vx * vx, uy * uy + vy * vy));  // log2(0) = -inf: magnification
}

TextureId TextureStore::create() {
  textures_.push_back(std::make_unique<Texture>());
  return static_cast<TextureId>(textures_.size());
}

Texture& TextureStore::get(TextureId id) {
  if (id == kNoTexture || id > textures_.size() || !textures_[id - 1])
    throw std::invalid_argument("simDavid: unknown texture " + std::to_string(id));
  return *textures_[id - 1];
}

const Texture* TextureStore::find(TextureId id) const {
  if (id == kNoTexture || id > textures_.size()) return nullptr;
  return textures_[id - 1].get();
}

void TextureStore::destroy(TextureId id) {
  Texture& tex = get(id);
  for (auto& face : tex.faces)
    for (auto& level : face)
      if (level.present()) memory_.release(level.addr);
  textures_[id - 1].reset();
}

void TextureStore::image(TextureId id, int face, int level, int width, int height, BaseFormat format,
                         const uint8_t* rgba) {
  Texture& tex = get(id);
  if (face < 0 || face >= 6 || level < 0 || level >= kMaxTextureLevels || width < 0 || height < 0 ||
      width > (1 << (kMaxTextureLevels - 1)) || height > (1 << (kMaxTextureLevels - 1)))
    throw std::invalid_argument("simDavid: texture image face " + std::to_string(face) + " level " +
                                std::to_string(level) + " size " + std::to_string(width) + "x" +
                                std::to_string(height) + " out of range");
  TexLevel& lv = tex.faces[face][level];
  if (lv.present()) memory_.release(lv.addr);
  lv = TexLevel{};
  if (face > 0) tex.cube = true;
  if (width == 0 || height == 0) return;
  const uint32_t bytes = static_cast<uint32_t>(width) * static_cast<uint32_t>(height) * 4;
  lv = TexLevel{width, height, memory_.allocate(bytes, 64), format};
  if (rgba) std::memcpy(memory_.at(lv.addr), rgba, bytes);
}

void TextureStore::sub_image(TextureId id, int face, int level, int x, int y, int width, int height,
                             const uint8_t* rgba) {
  Texture& tex = get(id);
  if (face < 0 || face >= 6 || level < 0 || level >= kMaxTextureLevels)
    throw std::invalid_argument("simDavid: texture sub-image face/level out of range");
  const TexLevel& lv = tex.faces[face][level];
  if (x < 0 || y < 0 || width < 0 || height < 0 || int64_t{x} + width > lv.width || int64_t{y} + height > lv.height)
    throw std::invalid_argument("simDavid: texture sub-image " + std::to_string(width) + "x" + std::to_string(height) +
                                " at " + std::to_string(x) + "," + std::to_string(y) + " outside level " +
                                std::to_string(level) + " (" + std::to_string(lv.width) + "x" +
                                std::to_string(lv.height) + ")");
  for (int row = 0; row < height; ++row)
    std::memcpy(memory_.at(lv.addr + (static_cast<uint32_t>(y + row) * lv.width + x) * 4),
                rgba + static_cast<size_t>(row) * width * 4, static_cast<size_t>(width) * 4);
}

void TextureStore::generate_mipmap(TextureId id) {
  Texture& tex = get(id);
  for (int f = 0; f < 6; ++f) {
    const TexLevel base = tex.faces[f][0];
    if (!base.present()) continue;
    const int levels = levels_of(base.width, base.height);
    for (int l = 1; l < levels; ++l) {
      const TexLevel src = tex.faces[f][l - 1];
      const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2);
      // The box filter averages 2x2 texels, or 2x1 / 1x2 once a side is 1.
      const int sx = src.width > 1 ? 2 : 1, sy = src.height > 1 ? 2 : 1;
      std::vector<uint8_t> out(static_cast<size_t>(w) * h * 4);
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          for (int c = 0; c < 4; ++c) {
            int sum = 0;
            for (int dy = 0; dy < sy; ++dy)
              for (int dx = 0; dx < sx; ++dx)
                sum += memory_.at(src.addr)[((j * sy + dy) * src.width + i * sx + dx) * 4 + c];
            const int n = sx * sy;
            out[(static_cast<size_t>(j) * w + i) * 4 + c] = static_cast<uint8_t>((sum + n / 2) / n);
          }
      image(id, f, l, w, h, base.format, out.data());
    }
  }
}

bool TextureStore::complete(TextureId id, Filter min_filter) const {
  const Texture* tex = find(id);
  if (!tex) return false;
  const TexLevel& base = tex->faces[0][0];
  if (!base.present()) return false;
  const int faces = tex->cube ? 6 : 1;
  for (int f = 0; f < faces; ++f) {
    const TexLevel& b = tex->faces[f][0];
    if (tex->cube && (b.width != base.width || b.height != base.height || b.width != b.height || b.format != base.format))
      return false;
    if (!is_mipmap(min_filter)) continue;
    for (int l = 1; l < levels_of(base.width, base.height); ++l) {
      const TexLevel& lv = tex->faces[f][l];
      if (lv.width != std::max(1, base.width >> l) || lv.height != std::max(1, base.height >> l) ||
          lv.format != base.format)
        return false;
    }
  }
  return true;
}

Sampler::Sampler(const TextureUnit& unit, const Texture& texture, Memory& memory, OpCounts& counts)
    : unit_(unit),
      texture_(texture),
      memory_(memory),
      counts_(counts),
      wrap_s_(texture.cube ? Wrap::clamp_to_edge : unit.wrap_s),
      wrap_t_(texture.cube ? Wrap::clamp_to_edge : unit.wrap_t) {
  const TexLevel& base = texture.faces[0][0];
  mipmapped_ = is_mipmap(unit.min_filter);
  needs_lambda_ = mipmapped_ || unit.min_filter != unit.mag_filter;
  top_level_ = mipmapped_ ? levels_of(base.width, base.height) - 1 : 0;
  mag_switch_ = unit.mag_filter == Filter::linear && (unit.min_filter == Filter::nearest_mipmap_nearest ||
                                                      unit.min_filter == Filter::nearest_mipmap_linear)
                    ? 0.5
                    : 0.0;
}

std::array<double, 4> Sampler::fetch(const TexLevel& level, int i, int j) const {
  const uint32_t addr = level.addr + (static_cast<uint32_t>(j) * static_cast<uint32_t>(level.width) + i) * 4;
  memory_.read(Stream::texture, addr, 4);
  ++counts_.texels;
  const uint8_t* p = memory_.at(addr);
  return {kUnorm8[p[0]], kUnorm8[p[1]], kUnorm8[p[2]], kUnorm8[p[3]]};
}

std::array<double, 4> Sampler::filter(const TexLevel& level, bool linear, double s, double t) const {
  const double u = s * level.width, v = t * level.height;
  if (!linear)
    return fetch(level, wrap64(wrap_s_, texel_floor(u), level.width),
                 wrap64(wrap_t_, texel_floor(v), level.height));
  const int64_t i0 = texel_floor(u - 0.5), j0 = texel_floor(v - 0.5);
  const double a = (u - 0.5) - static_cast<double>(i0), b = (v - 0.5) - static_cast<double>(j0);
  const double wa = (a == a) ? a : 0, wb = (b == b) ? b : 0;
  const int x0 = wrap64(wrap_s_, i0, level.width), x1 = wrap64(wrap_s_, i0 + 1, level.width);
  const int y0 = wrap64(wrap_t_, j0, level.height), y1 = wrap64(wrap_t_, j0 + 1, level.height);
  const auto t00 = fetch(level, x0, y0), t10 = fetch(level, x1, y0);
  const auto t01 = fetch(level, x0, y1), t11 = fetch(level, x1, y1);
  std::array<double, 4> out;
  for (int c = 0; c < 4; ++c)
    out[c] = (1 - wa) * (1 - wb) * t00[c] + wa * (1 - wb) * t10[c] + (1 - wa) * wb * t01[c] + wa * wb * t11[c];
  return out;
}

std::array<double, 4> Sampler::sample_face(int face, double s, double t, double lambda) const {
  const auto& levels = texture_.faces[face];
  if (!(lambda > mag_switch_)) return filter(levels[0], unit_.mag_filter == Filter::linear, s, t);
  switch (unit_.min_filter) {
    case Filter::nearest: return filter(levels[0], false, s, t);
    case Filter::linear: return filter(levels[0], true, s, t);
    case Filter::nearest_mipmap_nearest:
    case Filter::linear_mipmap_nearest: {
      const double d = std::ceil(lambda + 0.5) - 1;
      const int level = d >= top_level_ ? top_level_ : static_cast<int>(std::max(d, 0.0));
      return filter(levels[level], unit_.min_filter == Filter::linear_mipmap_nearest, s, t);
    }
    case Filter::nearest_mipmap_linear:
    case Filter::linear_mipmap_linear: {
      const bool linear = unit_.min_filter == Filter::linear_mipmap_linear;
      if (lambda >= top_level_) return filter(levels[top_level_], linear, s, t);
      const int d1 = static_cast<int>(std::floor(lambda));
      const double f = lambda - d1;
      const auto c1 = filter(levels[d1], linear, s, t), c2 = filter(levels[d1 + 1], linear, s, t);
      std::array<double, 4> out;
      for (int c = 0; c < 4; ++c) out[c] = (1 - f) * c1[c] + f * c2[c];
      return out;
    }
  }
  return {0, 0, 0, 0};
}

std::array<double, 4> Sampler::sample(double s, double t, double r, const TexDerivs& d) const {
  const TexLevel& base = texture_.faces[0][0];
  constexpr double kNoLambda = -std::numeric_limits<double>::infinity();
  if (!texture_.cube)
    return sample_face(0, s, t,
                       needs_lambda_ ? texture_lambda(base.width, base.height, d.dsdx, d.dtdx, d.dsdy, d.dtdy)
                                     : kNoLambda);
  // OES_texture_cube_map's face table: (sc, tc, ma) per major axis.
  const double ax = std::fabs(s), ay = std::fabs(t), az = std::fabs(r);
  int face;
  double sc, tc, ma, dscx, dtcx, dmax, dscy, dtcy, dmay;
  if (ax >= ay && ax >= az) {
    face = s >= 0 ? 0 : 1;
    const double sg = s >= 0 ? 1 : -1;
    sc = -sg * r, tc = -t, ma = ax;
    dscx = -sg * d.drdx, dtcx = -d.dtdx, dmax = sg * d.dsdx;
    dscy = -sg * d.drdy, dtcy = -d.dtdy, dmay = sg * d.dsdy;
  } else if (ay >= az) {
    face = t >= 0 ? 2 : 3;
    const double sg = t >= 0 ? 1 : -1;
    sc = s, tc = sg * r, ma = ay;
    dscx = d.dsdx, dtcx = sg * d.drdx, dmax = sg * d.dtdx;
    dscy = d.dsdy, dtcy = sg * d.drdy, dmay = sg * d.dtdy;
  } else {
    face = r >= 0 ? 4 : 5;
    const double sg = r >= 0 ? 1 : -1;
    sc = sg * s, tc = -t, ma = az;
    dscx = sg * d.dsdx, dtcx = -d.dtdx, dmax = sg * d.drdx;
    dscy = sg * d.dsdy, dtcy = -d.dtdy, dmay = sg * d.drdy;
  }
  if (ma == 0) return sample_face(face, 0.5, 0.5, kNoLambda);
  const double fs = (sc / ma + 1) / 2, ft = (tc / ma + 1) / 2;
  if (!needs_lambda_) return sample_face(face, fs, ft, kNoLambda);
  // d(sc/ma) = (dsc ma - sc dma) / ma^2, halved for the [0, 1] face coordinate.
  const double k = 0.5 / (ma * ma);
  const double lambda = texture_lambda(base.width, base.height, (dscx * ma - sc * dmax) * k, (dtcx * ma - tc * dmax) * k,
                                       (dscy * ma - sc * dmay) * k, (dtcy * ma - tc * dmay) * k);
  return sample_face(face, fs, ft, lambda);
}

}  // namespace simdavid
