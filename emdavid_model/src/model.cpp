// The model's shell: bus-visible register semantics (regfile.h stores,
// this file acts), the command processor (doorbell -> VB decode -> triangles;
// COMMAND -> clears, flush, frame end), the performance counters and the
// hookup of the cache and cycle models. Everything runs synchronously inside
// write32, so BUSY is never observed set from the bus.
//
// Counters: each command accumulates its counts in a Work record; at the end
// the record, the cache statistics and the cycle-counter deltas are added to
// the 64-bit counters unless PERF_CTRL.FREEZE is set.
#include "emdavid_model/model.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

#include "cache.h"
#include "draw_state.h"
#include "emdavid_model/vb_decoder.h"
#include "fragment_ops.h"
#include "raster.h"
#include "regfile.h"
#include "span.h"
#include "timing.h"

namespace emdavid {

namespace e = hw::emdavid;

namespace {

constexpr uint32_t kCountersLo = e::counter_offset_lo(e::Counter::CYCLES);
constexpr uint32_t kCountersEnd = kCountersLo + 8 * e::kCounterCount;

struct Work {
  uint64_t triangles_in = 0, culled = 0, drawn = 0, vertices = 0, state_writes = 0;
  uint64_t read_bytes = 0, write_bytes = 0;
  SpanSinks sinks;
};

}  // namespace

struct Model::Impl {
  uint8_t* gmem;
  uint32_t gmem_bytes;
  Params params;
  RegFile regs;
  std::array<uint64_t, e::kCounterCount> counters{};
  std::array<uint32_t, e::kCounterCount> hi_latch{};
  std::array<Cache, 3> cache;  // CACHE_n_CFG order: texture, colour, depth
  CycleCounter cycles;
  uint64_t cycles_mark = 0, stall_mark = 0;

  DrawState draw;  // valid when !state_dirty
  bool state_dirty = true;
  SpanRoutine span;
  std::array<uint32_t, e::vb::kMaxWords> vb{};
  Work work;

  Impl(uint8_t* g, uint32_t bytes, const Params& p) : gmem(g), gmem_bytes(bytes), params(p) { reset(); }

  void reset() {
    regs.reset();
    counters.fill(0);
    hi_latch.fill(0);
    for (uint32_t i = 0; i < 3; ++i) cache[i].configure(CacheGeometry::decode(regs.get(e::CACHE_CFG::offset(i))));
    cycles = CycleCounter(SetupTiming::decode(regs.get(e::SETUP_TIMING::kOffset)),
                          DramTiming::decode(regs.get(e::MEM_TIMING::kOffset)),
                          e::CONTROL::PIPES.get(regs.get(e::CONTROL::kOffset)));
    cycles_mark = stall_mark = 0;
    state_dirty = true;
    work = {};
  }

  // ------------------------------------------------------------ bus side

  uint32_t read(uint32_t offset) {
    const hw::RegInfo* r = regs.info(offset);
    if (r == nullptr || r->access == hw::Access::WO) return 0;
    if (offset >= kCountersLo && offset < kCountersEnd) {
      const uint32_t c = (offset - kCountersLo) / 8;
      if ((offset & 4) == 0) {  // LO latches HI so a LO, HI pair reads one consistent value
        hi_latch[c] = static_cast<uint32_t>(counters[c] >> 32);
        return static_cast<uint32_t>(counters[c]);
      }
      return hi_latch[c];
    }
    return regs.get(offset) & r->defined_bits;
  }

  void write(uint32_t offset, uint32_t value) {
    const hw::RegInfo* r = regs.info(offset);
    if (r == nullptr || r->access == hw::Access::RO) return;
    if (r->access == hw::Access::W1C) {
      regs.clear_bits(*r, value);
      // Clearing the ERROR cause also clears the sticky error state.
      if (offset == e::INT_STATUS::kOffset && (value & e::INT_STATUS::ERROR.mask())) {
        regs.set(e::STATUS::kOffset, regs.get(e::STATUS::kOffset) &
                                         ~(e::STATUS::ERROR.mask() | e::STATUS::ERROR_CODE.mask()));
        regs.set(e::ERROR_INFO::kOffset, 0);
      }
      return;
    }
    const uint32_t acts = value & r->self_clear_bits;
    if (offset == e::CONTROL::kOffset && (acts & e::CONTROL::SOFT_RESET.mask())) {
      reset();
      return;
    }
    regs.store(*r, value);
    if (affects_drawing(offset)) state_dirty = true;
    switch (offset) {
      case e::CONTROL::kOffset: {
        const uint32_t pipes = e::CONTROL::PIPES.get(regs.get(offset));
        // The part has 1..4 pipes; another count keeps the last valid one and
        // says so, rather than inventing a count or ignoring the write.
        if (pipes >= 1 && pipes <= 4) {
          cycles.set_pipes(pipes);
        } else {
          fail({e::ErrorCode::BAD_TIMING_CONFIG, offset});
        }
        break;
      }
      case e::DOORBELL::kOffset:
        if (acts) doorbell();
        break;
      case e::COMMAND::kOffset:
        if (acts) command(acts);
        break;
      case e::PERF_CTRL::kOffset:
        if (acts & e::PERF_CTRL::CLEAR.mask()) {
          counters.fill(0);
          hi_latch.fill(0);
        }
        break;
      case e::MEM_TIMING::kOffset: {
        const DramTiming d = DramTiming::decode(regs.get(offset));
        if (d.check().empty()) {
          cycles.set_dram(d);
        } else {
          fail({e::ErrorCode::BAD_TIMING_CONFIG, offset});
        }
        break;
      }
      case e::SETUP_TIMING::kOffset: cycles.set_setup(SetupTiming::decode(regs.get(offset))); break;
      default:
        for (uint32_t i = 0; i < 3; ++i) {
          if (offset != e::CACHE_CFG::offset(i)) continue;
          // An unsupported geometry leaves the cache model as it was and
          // raises BAD_TIMING_CONFIG (the register reads back what was written).
          const CacheGeometry g = CacheGeometry::decode(regs.get(offset));
          if (g.check().empty()) {
            cache[i].configure(g);
          } else {
            fail({e::ErrorCode::BAD_TIMING_CONFIG, offset});
          }
        }
        break;
    }
  }

  // Registers the derived DrawState does not read (the command processor
  // reads them directly); writing them must not force a re-derivation, since
  // the driver writes VB_ADDR/VB_LEN/DOORBELL for every VB.
  static bool affects_drawing(uint32_t offset) {
    switch (offset) {
      case e::VB_ADDR::kOffset:
      case e::VB_LEN::kOffset:
      case e::DOORBELL::kOffset:
      case e::INT_ENABLE::kOffset:
      case e::COMMAND::kOffset:
      case e::PERF_CTRL::kOffset:
      case e::CLEAR_COLOR::kOffset:
      case e::CLEAR_DEPTH::kOffset:
      case e::CLEAR_STENCIL::kOffset:
      case e::MEM_TIMING::kOffset:
      case e::SETUP_TIMING::kOffset: return false;
      default: return true;
    }
  }

  // ------------------------------------------------------------ status

  void set_status(uint32_t set_bits, uint32_t clear_bits) {
    regs.set(e::STATUS::kOffset, (regs.get(e::STATUS::kOffset) & ~clear_bits) | set_bits);
  }
  void raise(uint32_t int_bits) { regs.set(e::INT_STATUS::kOffset, regs.get(e::INT_STATUS::kOffset) | int_bits); }

  void fail(const VbResult& r) {
    // Sticky: the first error stays until the driver clears INT_STATUS.ERROR.
    if (!e::STATUS::ERROR.get(regs.get(e::STATUS::kOffset))) {
      set_status(e::STATUS::ERROR.mask() | e::STATUS::ERROR_CODE.put(r.code), 0);
      regs.set(e::ERROR_INFO::kOffset, r.info);
    }
    raise(e::INT_STATUS::ERROR.mask());
  }

  // ------------------------------------------------------------ command processor

  void doorbell() {
    if (!e::CONTROL::ENABLE.get(regs.get(e::CONTROL::kOffset))) return;
    set_status(e::STATUS::BUSY.mask(), e::STATUS::VB_DONE.mask());
    const VbResult r = run_vb();
    set_status(0, e::STATUS::BUSY.mask());
    if (r.ok()) {
      set_status(e::STATUS::VB_DONE.mask(), 0);
      raise(e::INT_STATUS::VB_DONE.mask());
      regs.set(e::VB_COUNT::kOffset, regs.get(e::VB_COUNT::kOffset) + 1);
    } else {
      fail(r);
    }
    commit_counters();
  }

  VbResult run_vb() {
    const uint32_t addr = regs.get(e::VB_ADDR::kOffset), len = regs.get(e::VB_LEN::kOffset);
    if (len < 4 || len % 4 != 0 || len > e::vb::kMaxBytes) return {ErrorCode::BAD_LENGTH, len};
    if (addr % 4 != 0 || uint64_t{addr} + len > gmem_bytes) return {ErrorCode::VB_ADDRESS_RANGE, addr};
    std::memcpy(vb.data(), gmem + addr, len);
    work.read_bytes += len;
    return decode_vb(vb.data(), len / 4, *this);
  }

  // decode_vb visitor
  VbResult state(uint32_t, uint32_t reg, uint32_t value) {
    regs.store(*regs.info(reg), value);
    ++work.state_writes;
    state_dirty = true;
    return {};
  }
  void nop(uint32_t) {}
  void end(uint32_t) {}

  VbResult triangles(uint32_t, uint32_t attrs, const uint32_t* rec, uint32_t vertices) {
    if (state_dirty) {
      const VbResult r = decode_draw_state(regs, gmem, gmem_bytes, params.formats, true, draw);
      if (!r.ok()) return r;
      span.select(draw, params.specialised_spans);
      state_dirty = false;
    }
    const uint32_t words = e::vb::record_words(attrs);
    const uint32_t needed = needed_attrs(draw, attrs);
    SpanSinks& sinks = bind_sinks();
    Triangle tri;
    for (uint32_t v = 0; v + 3 <= vertices; v += 3) {
      const SetupVertex sv[3] = {decode_vertex(draw, attrs, needed, rec + v * words),
                                 decode_vertex(draw, attrs, needed, rec + (v + 1) * words),
                                 decode_vertex(draw, attrs, needed, rec + (v + 2) * words)};
      ++work.triangles_in;
      work.vertices += 3;
      cycles.begin_triangle(3);
      switch (setup_triangle(draw, sv, needed, tri)) {
        case SetupResult::culled: ++work.culled; break;
        case SetupResult::clipped: break;
        case SetupResult::drawn:
          ++work.drawn;
          span.draw(draw, tri, sinks);
          break;
      }
    }
    return {};
  }

  SpanSinks& bind_sinks() {
    work.sinks.texture = {&cache[0], &cycles};
    work.sinks.color = {&cache[1], &cycles};
    work.sinks.depth = {&cache[2], &cycles};
    work.sinks.cycles = &cycles;
    return work.sinks;
  }

  void command(uint32_t bits) {
    set_status(e::STATUS::BUSY.mask(), 0);
    const uint32_t clears =
        bits & (e::COMMAND::CLEAR_COLOR.mask() | e::COMMAND::CLEAR_DEPTH.mask() | e::COMMAND::CLEAR_STENCIL.mask());
    bool ok = true;
    if (clears) {
      DrawState st;
      const VbResult r = decode_draw_state(regs, gmem, gmem_bytes, params.formats, false, st);
      if (r.ok()) {
        clear(st, bits);
      } else {
        fail(r);
        ok = false;
      }
    }
    if (ok && (bits & (e::COMMAND::FLUSH.mask() | e::COMMAND::FRAME_END.mask()))) flush();
    if (ok && (clears || (bits & e::COMMAND::FLUSH.mask()))) raise(e::INT_STATUS::CMD_DONE.mask());
    if (ok && (bits & e::COMMAND::FRAME_END.mask())) {
      regs.set(e::FRAME_COUNT::kOffset, regs.get(e::FRAME_COUNT::kOffset) + 1);
      set_status(e::STATUS::FRAME_DONE.mask(), 0);
      raise(e::INT_STATUS::FRAME_DONE.mask());
    }
    set_status(0, e::STATUS::BUSY.mask());
    commit_counters();
  }

  // glClear semantics: the scissor rectangle and the colour, depth and
  // stencil write masks apply; dither applies to the 16-bit formats as for
  // fragments. A target without a colour buffer clears no colour.
  void clear(const DrawState& st, uint32_t bits) {
    const bool color = bits & e::COMMAND::CLEAR_COLOR.mask();
    const bool depth = st.depth_attached && (bits & e::COMMAND::CLEAR_DEPTH.mask()) &&
                       e::DEPTH::WRITE.get(regs.get(e::DEPTH::kOffset));
    const bool stencil = st.depth_attached && st.key.z24 && (bits & e::COMMAND::CLEAR_STENCIL.mask());
    const Rgba8 cc = unpack_rgba8888(regs.get(e::CLEAR_COLOR::kOffset));
    const uint32_t zq = regs.get(e::CLEAR_DEPTH::kOffset) >> (32 - st.z_bits);
    const uint32_t zword = st.key.z24 ? (zq << (24 - st.z_bits)) << 8 : zq << (32 - st.z_bits);
    const uint32_t sval = regs.get(e::CLEAR_STENCIL::kOffset) & 0xFF;
    const uint32_t swm = e::STENCIL::WRITEMASK.get(regs.get(e::STENCIL::kOffset));
    // Which bits of the depth/stencil word this clear replaces.
    const uint32_t zmask = (depth ? (st.key.z24 ? 0xFFFFFF00u : 0xFFFFFFFFu) : 0) | (stencil ? swm : 0);
    const uint32_t bpp = pixel_bytes(st.key.format);
    const bool color_words = color && st.color_attached;
    uint64_t bytes = 0;
    for (int32_t y = st.clip_y0; y < st.clip_y1; ++y) {
      for (int32_t x = st.clip_x0; x < st.clip_x1; ++x) {
        if (color_words) {
          uint8_t* p = gmem + st.fb_base + static_cast<uint32_t>(y) * st.fb_stride + static_cast<uint32_t>(x) * bpp;
          const uint32_t px = pack_pixel(st.key.format, cc,
                                         dither_threshold(st.key.dither, static_cast<uint32_t>(x), static_cast<uint32_t>(y)));
          if (bpp == 2) {
            uint16_t old;
            std::memcpy(&old, p, 2);
            const uint16_t v = static_cast<uint16_t>((px & st.write_mask) | (old & ~st.write_mask));
            std::memcpy(p, &v, 2);
          } else {
            uint32_t old;
            std::memcpy(&old, p, 4);
            const uint32_t v = (px & st.write_mask) | (old & ~st.write_mask);
            std::memcpy(p, &v, 4);
          }
          bytes += bpp;
        }
        if (zmask) {
          uint8_t* p = gmem + st.zb_base + static_cast<uint32_t>(y) * st.zb_stride + static_cast<uint32_t>(x) * 4;
          uint32_t old;
          std::memcpy(&old, p, 4);
          const uint32_t v = ((zword | sval) & zmask) | (old & ~zmask);
          std::memcpy(p, &v, 4);
          bytes += 4;
        }
      }
    }
    work.write_bytes += bytes;
    // A clear streams its bytes at the DRAM bandwidth after the pipe drains.
    const uint32_t bpc = cycles.dram().bytes_per_cycle;  // the timing in force, never a rejected write
    cycles.serial((bytes + bpc - 1) / bpc);
  }

  void flush() {
    for (Cache& c : cache) cycles.serial(0, c.flush());
  }

  void commit_counters() {
    const bool frozen = e::PERF_CTRL::FREEZE.get(regs.get(e::PERF_CTRL::kOffset)) != 0;
    const uint64_t now = cycles.cycles(), stall = cycles.stall_cycles();
    if (!frozen) {
      auto add = [&](e::Counter c, uint64_t v) { counters[static_cast<uint32_t>(c)] += v; };
      add(e::Counter::CYCLES, now - cycles_mark);
      add(e::Counter::STALL_CYCLES, stall - stall_mark);
      add(e::Counter::TRIANGLES_IN, work.triangles_in);
      add(e::Counter::TRIANGLES_CULLED, work.culled);
      add(e::Counter::TRIANGLES_DRAWN, work.drawn);
      add(e::Counter::FRAGMENTS, work.sinks.fragments);
      add(e::Counter::FRAGMENTS_PASSED, work.sinks.passed);
      add(e::Counter::TEXELS, work.sinks.texels);
      add(e::Counter::VERTICES, work.vertices);
      add(e::Counter::STATE_WRITES, work.state_writes);
      const e::Counter hits[3] = {e::Counter::TCACHE_HITS, e::Counter::CCACHE_HITS, e::Counter::ZCACHE_HITS};
      const e::Counter misses[3] = {e::Counter::TCACHE_MISSES, e::Counter::CCACHE_MISSES, e::Counter::ZCACHE_MISSES};
      uint64_t rd = work.read_bytes, wr = work.write_bytes;
      for (uint32_t i = 0; i < 3; ++i) {
        const CacheStats& s = cache[i].stats();
        add(hits[i], s.hits);
        add(misses[i], s.misses);
        rd += s.read_bytes;
        wr += s.write_bytes;
      }
      add(e::Counter::MEM_READ_BYTES, rd);
      add(e::Counter::MEM_WRITE_BYTES, wr);
    }
    for (Cache& c : cache) c.clear_stats();
    cycles_mark = now;
    stall_mark = stall;
    work = {};
  }
};

Model::Model(uint8_t* gmem, uint32_t gmem_bytes, const Params& params)
    : impl_(std::make_unique<Impl>(gmem, gmem_bytes, params)) {
  set_formats(params.formats);
}
Model::~Model() = default;

uint32_t Model::read32(uint32_t offset) { return impl_->read(offset); }
void Model::write32(uint32_t offset, uint32_t value) { impl_->write(offset, value); }
bool Model::irq() const {
  return (impl_->regs.get(e::INT_STATUS::kOffset) & impl_->regs.get(e::INT_ENABLE::kOffset)) != 0;
}
void Model::reset() { impl_->reset(); }
const Params& Model::params() const { return impl_->params; }
void Model::set_formats(const FixedFormats& f) {
  const auto check = [](const char* name, uint32_t v, uint32_t lo, uint32_t hi) {
    if (v < lo || v > hi)
      throw std::invalid_argument(std::string("emdavid::FixedFormats::") + name + " = " + std::to_string(v) +
                                  ", supported " + std::to_string(lo) + ".." + std::to_string(hi));
  };
  check("subpixel_bits", f.subpixel_bits, 0, 8);
  check("color_frac_bits", f.color_frac_bits, 0, 16);
  check("texcoord_frac_bits", f.texcoord_frac_bits, 8, 24);
  check("z_bits", f.z_bits, 16, 32);
  impl_->params.formats = f;
  impl_->state_dirty = true;
}

}  // namespace emdavid
