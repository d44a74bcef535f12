// Per-fragment pipeline and surface words (fragment.h).
#include "fragment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "linalg.h"

namespace simdavid {

namespace {

// Round to nearest (halves up) of v in [0, 1] scaled to `bits`; the operand
// is non-negative, so truncating x + 1/2 is lround without its libm call.
uint32_t quantize(double v, int bits) {
  const double max = static_cast<double>((uint64_t{1} << bits) - 1);
  return static_cast<uint32_t>(clamp01(v) * max + 0.5);
}

template <typename T>
bool compare(Compare func, T a, T b) {
  switch (func) {
    case Compare::never: return false;
    case Compare::less: return a < b;
    case Compare::equal: return a == b;
    case Compare::lequal: return a <= b;
    case Compare::greater: return a > b;
    case Compare::notequal: return a != b;
    case Compare::gequal: return a >= b;
    case Compare::always: return true;
  }
  return true;
}

uint32_t stencil_op(StencilOp op, uint32_t s, uint32_t ref, uint32_t max) {
  switch (op) {
    case StencilOp::keep: return s;
    case StencilOp::zero: return 0;
    case StencilOp::replace: return ref;
    case StencilOp::incr: return s < max ? s + 1 : max;
    case StencilOp::decr: return s > 0 ? s - 1 : 0;
    case StencilOp::invert: return ~s & max;
    case StencilOp::incr_wrap: return (s + 1) & max;
    case StencilOp::decr_wrap: return (s - 1) & max;
  }
  return s;
}

double blend_factor(BlendFactor f, const Rgba& src, const Rgba& dst, int c) {
  switch (f) {
    case BlendFactor::zero: return 0;
    case BlendFactor::one: return 1;
    case BlendFactor::src_color: return src[c];
    case BlendFactor::one_minus_src_color: return 1 - src[c];
    case BlendFactor::dst_color: return dst[c];
    case BlendFactor::one_minus_dst_color: return 1 - dst[c];
    case BlendFactor::src_alpha: return src[3];
    case BlendFactor::one_minus_src_alpha: return 1 - src[3];
    case BlendFactor::dst_alpha: return dst[3];
    case BlendFactor::one_minus_dst_alpha: return 1 - dst[3];
    case BlendFactor::src_alpha_saturate: return c == 3 ? 1 : std::min(src[3], 1 - dst[3]);
  }
  return 1;
}

Rgba blend(const BlendState& b, const Rgba& src, const Rgba& dst) {
  Rgba out;
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const double s = src[c] * blend_factor(alpha ? b.src_alpha : b.src_rgb, src, dst, c);
    const double d = dst[c] * blend_factor(alpha ? b.dst_alpha : b.dst_rgb, src, dst, c);
    double v = s + d;
    switch (alpha ? b.equation_alpha : b.equation_rgb) {
      case BlendEquation::add: v = s + d; break;
      case BlendEquation::subtract: v = s - d; break;
      case BlendEquation::reverse_subtract: v = d - s; break;
    }
    out[c] = clamp01(v);
  }
  return out;
}

uint32_t logic_op(LogicOp op, uint32_t s, uint32_t d) {
  switch (op) {
    case LogicOp::clear: return 0;
    case LogicOp::and_: return s & d;
    case LogicOp::and_reverse: return s & ~d;
    case LogicOp::copy: return s;
    case LogicOp::and_inverted: return ~s & d;
    case LogicOp::noop: return d;
    case LogicOp::xor_: return s ^ d;
    case LogicOp::or_: return s | d;
    case LogicOp::nor: return ~(s | d);
    case LogicOp::equiv: return ~(s ^ d);
    case LogicOp::invert: return ~d;
    case LogicOp::or_reverse: return s | ~d;
    case LogicOp::copy_inverted: return ~s;
    case LogicOp::or_inverted: return ~s | d;
    case LogicOp::nand: return ~(s & d);
    case LogicOp::set: return ~0u;
  }
  return s;
}

double fog_factor(const FogState& fog, double coord) {
  const double c = std::fabs(coord);
  switch (fog.mode) {
    case FogMode::linear: return fog.end == fog.start ? 1 : clamp01((fog.end - c) / (fog.end - fog.start));
    case FogMode::exp: return clamp01(std::exp(-fog.density * c));
    case FogMode::exp2: {
      const double dc = fog.density * c;
      return clamp01(std::exp(-dc * dc));
    }
  }
  return 1;
}

}  // namespace

Surface make_surface(const SurfaceDesc& d, bool float_colour) {
  Surface s;
  s.desc = d;
  s.bits = {d.red, d.green, d.blue, d.alpha};
  const int total = d.red + d.green + d.blue + d.alpha;
  const auto bad = [&](const std::string& what) {
    return std::invalid_argument("simDavid surface " + std::to_string(d.width) + "x" + std::to_string(d.height) + ": " +
                                 what);
  };
  if (d.width == 0 || d.height == 0 || d.width > 4096 || d.height > 4096) throw bad("size must be 1..4096");
  for (int b : s.bits)
    if (b > 8) throw bad("colour channels have at most 8 bits");
  if (total > 16) {
    if (d.red != 8 || d.green != 8 || d.blue != 8 || (d.alpha != 8 && d.alpha != 0))
      throw bad("a colour word over 16 bits must be RGBA8888 or RGB888");
    s.color_bytes = 4;
    s.shift = {0, 8, 16, 24};
  } else if (total > 0) {
    s.color_bytes = 2;
    int at = 16;
    for (int c = 0; c < 4; ++c) {
      at -= s.bits[c];
      s.shift[c] = at;
    }
  }
  if (d.stencil != 0 && d.stencil != 8) throw bad("stencil must have 0 or 8 bits");
  if (d.depth != 0 && d.depth != 16 && d.depth != 24 && d.depth != 32) throw bad("depth must have 0, 16, 24 or 32 bits");
  if (d.depth + d.stencil > 32) throw bad("depth + stencil must fit 32 bits");
  if (d.depth + d.stencil > 0) {
    s.depth_bytes = d.depth + d.stencil > 16 ? 4 : 2;
    s.depth_shift = static_cast<int>(s.depth_bytes * 8) - d.depth;
  }
  s.depth_max = d.depth ? static_cast<uint32_t>((uint64_t{1} << d.depth) - 1) : 0;
  s.stencil_max = (1u << d.stencil) - 1;
  if (float_colour) s.color_float.assign(size_t{d.width} * d.height * 4, 0.0f);
  return s;
}

uint32_t Surface::pack(const Rgba& c) const {
  uint32_t word = 0;
  for (int i = 0; i < 4; ++i)
    if (bits[i]) word |= quantize(c[i], bits[i]) << shift[i];
  return word;
}

Rgba Surface::unpack(uint32_t word) const {
  Rgba c;
  for (int i = 0; i < 4; ++i) {
    const uint32_t max = (1u << bits[i]) - 1;
    c[i] = bits[i] ? static_cast<double>((word >> shift[i]) & max) / max : (i == 3 ? 1.0 : 0.0);
  }
  return c;
}

void Surface::seed_float(const Memory& m) {
  if (!has_float()) return;
  for (uint32_t pixel = 0; pixel < desc.width * desc.height; ++pixel) {
    const Rgba c = unpack(load_color(m, pixel));
    for (int k = 0; k < 4; ++k) color_float[size_t{pixel} * 4 + k] = static_cast<float>(c[k]);
  }
}

FragmentPipeline::FragmentPipeline(const RasterState& state, Surface& surface, Memory& memory,
                                   const TextureStore& textures, OpCounts& counts)
    : state_(state), surface_(surface), memory_(memory), counts_(counts) {
  for (int u = 0; u < kTexUnits; ++u) {
    const TextureUnit& unit = state.units[u];
    if (!unit.enabled || !textures.complete(unit.texture, unit.min_filter)) continue;
    samplers_[u].emplace(unit, *textures.find(unit.texture), memory, counts);
  }
  // GL 4.1.5: without a stencil buffer the stencil test is as if disabled;
  // without a depth buffer the depth test always passes and nothing is written.
  stencil_active_ = state.stencil.enabled && surface.desc.stencil > 0;
  depth_active_ = state.depth_test && surface.desc.depth > 0;
  const bool partial_mask = !(state.color_write[0] && state.color_write[1] && state.color_write[2] &&
                              state.color_write[3]);
  color_read_ = state.logic_op || state.blend.enabled || partial_mask;
}

void FragmentPipeline::fragment(const Planes& p, int x, int y, double px, double py, double coverage) {
  const double dx = px - p.ox, dy = py - p.oy;
  const double inv_w = 1 / p.w.at(dx, dy);
  Rgba primary;
  if (p.flat) {
    primary = p.flat_color;
  } else {
    for (int c = 0; c < 4; ++c) primary[c] = clamp01(p.color[c].at(dx, dy) * inv_w);
  }
  // Every unit samples first, so a crossbar source can read any unit's texel.
  std::array<Rgba, kTexUnits> texels{};
  for (int u = 0; u < kTexUnits; ++u) {
    if (!samplers_[u]) continue;
    const auto& tp = p.tex[u];
    const double q = tp[3].at(dx, dy);
    const double s = tp[0].at(dx, dy) / q, t = tp[1].at(dx, dy) / q, r = tp[2].at(dx, dy) / q;
    // d(S/Q) = (dS - (S/Q) dQ) / Q for each window axis.
    TexDerivs d;
    d.dsdx = (tp[0].a - s * tp[3].a) / q;
    d.dtdx = (tp[1].a - t * tp[3].a) / q;
    d.drdx = (tp[2].a - r * tp[3].a) / q;
    d.dsdy = (tp[0].b - s * tp[3].b) / q;
    d.dtdy = (tp[1].b - t * tp[3].b) / q;
    d.drdy = (tp[2].b - r * tp[3].b) / q;
    texels[u] = samplers_[u]->sample(s, t, r, d);
  }
  Rgba color = primary;
  for (int u = 0; u < kTexUnits; ++u)
    if (samplers_[u])
      color = apply_env(state_.units[u].env, samplers_[u]->format(), primary, color, texels[u], texels);
  if (state_.fog.enabled) {
    const double f = fog_factor(state_.fog, p.fog.at(dx, dy) * inv_w);
    for (int c = 0; c < 3; ++c) color[c] = f * color[c] + (1 - f) * state_.fog.color[c];
  }
  color[3] *= coverage;
  write(x, y, p.z.at(dx, dy), color);
}

void FragmentPipeline::write(int x, int y, double z, Rgba color) {
  if (state_.alpha_test && !compare(state_.alpha_func, color[3], state_.alpha_ref)) return;
  ++counts_.fragments_alpha_passed;
  const uint32_t pixel = static_cast<uint32_t>(y) * surface_.desc.width + static_cast<uint32_t>(x);
  const Surface& s = surface_;
  if (stencil_active_ || depth_active_) {
    const uint32_t old_word = s.load_depth(memory_, pixel);
    memory_.read(Stream::depth, s.depth_addr + pixel * s.depth_bytes, s.depth_bytes);
    ++counts_.z_reads;
    uint32_t word = old_word;
    const uint32_t stencil = old_word & s.stencil_max;
    const StencilState& st = state_.stencil;
    const uint32_t ref = static_cast<uint32_t>(std::clamp<int64_t>(st.ref, 0, s.stencil_max));
    bool pass = true;
    if (stencil_active_) {
      if (!compare(st.func, ref & st.value_mask, stencil & st.value_mask)) {
        const uint32_t next = stencil_op(st.fail, stencil, ref, s.stencil_max);
        word = (word & ~(st.write_mask & s.stencil_max)) | (next & st.write_mask & s.stencil_max);
        pass = false;
      } else {
        ++counts_.fragments_stencil_passed;
      }
    } else {
      ++counts_.fragments_stencil_passed;
    }
    if (pass) {
      const uint32_t zq = s.desc.depth ? quantize(z, s.desc.depth) : 0;
      const uint32_t stored = s.desc.depth ? (old_word >> s.depth_shift) & s.depth_max : 0;
      const bool zpass = !depth_active_ || compare(state_.depth_func, zq, stored);
      if (stencil_active_) {
        const uint32_t next = stencil_op(zpass ? st.zpass : st.zfail, stencil, ref, s.stencil_max);
        word = (word & ~(st.write_mask & s.stencil_max)) | (next & st.write_mask & s.stencil_max);
      }
      if (zpass) {
        ++counts_.fragments_depth_passed;
        if (depth_active_ && state_.depth_write)
          word = (word & ~(s.depth_max << s.depth_shift)) | (zq << s.depth_shift);
      }
      pass = zpass;
    }
    if (word != old_word) {
      s.store_depth(memory_, pixel, word);
      memory_.write(Stream::depth, s.depth_addr + pixel * s.depth_bytes, s.depth_bytes);
      ++counts_.z_writes;
    }
    if (!pass) return;
  } else {
    ++counts_.fragments_stencil_passed;
    ++counts_.fragments_depth_passed;
  }
  ++counts_.fragments_passed;
  if (s.color_bytes == 0) return;
  for (auto& c : color) c = clamp01(c);
  const uint32_t caddr = s.color_addr + pixel * s.color_bytes;
  uint32_t old_word = 0;
  if (color_read_) {
    old_word = s.load_color(memory_, pixel);
    memory_.read(Stream::color, caddr, s.color_bytes);
    ++counts_.color_reads;
  }
  // ideal feeds only the float buffer (null without one); word and stored never read it.
  float* fdst = s.has_float() ? &surface_.color_float[size_t{pixel} * 4] : nullptr;
  Rgba stored = color, ideal = color;
  uint32_t word;
  if (state_.logic_op) {
    ++counts_.logic_ops;
    word = logic_op(state_.logic_op_mode, s.pack(color), old_word);
    // The float buffer has no bits to combine: it takes the word's colour.
    if (fdst) ideal = s.unpack(word);
  } else {
    if (state_.blend.enabled) {
      ++counts_.blends;
      stored = blend(state_.blend, color, s.unpack(old_word));
      if (fdst) ideal = blend(state_.blend, color, Rgba{fdst[0], fdst[1], fdst[2], s.bits[3] ? fdst[3] : 1.0f});
    }
    word = s.pack(stored);
  }
  uint32_t mask = 0;
  for (int c = 0; c < 4; ++c)
    if (state_.color_write[c] && s.bits[c]) {
      mask |= ((1u << s.bits[c]) - 1) << s.shift[c];
      if (fdst) fdst[c] = static_cast<float>(clamp01(ideal[c]));
    }
  if (mask == 0) return;
  s.store_color(memory_, pixel, (word & mask) | (old_word & ~mask));
  memory_.write(Stream::color, caddr, s.color_bytes);
  ++counts_.color_writes;
}

}  // namespace simdavid
