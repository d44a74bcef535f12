// The emDavid rasterizer, register accurate. Its register window decodes
// every register of hw_regs/emdavid.toml; a doorbell makes the command
// processor read the vertex buffer from graphics memory and render it
// triangle by triangle (synchronously, inside the write), setting the STATUS
// and INT_STATUS bits a real part would. Functional core, timing shell: the
// pixel path computes the image, the cycle model only adds up the time it
// would take at the device clock, so the two never disagree on a pixel.
#pragma once

#include <cstdint>
#include <memory>

#include "hw_regs/emdavid_regs.h"
#include "hw_regs/mmio_device.h"

namespace emdavid {

// Fixed-point formats of the data path. Each is a parameter so that the error
// it costs can be measured against the float reference (simDavid).
struct FixedFormats {
  uint32_t subpixel_bits = hw::emdavid::kSubpixelBits;  // fraction bits of x/y in setup and edge functions, 0..8
  uint32_t color_frac_bits = 8;     // fraction bits kept below the 8-bit colour while interpolating, 0..16
  uint32_t texcoord_frac_bits = 16; // fraction bits of interpolated s/w, t/w (and of texel addressing), 8..24
  uint32_t z_bits = 32;             // depth bits compared and stored, 16..32 (Z24S8 buffers cap it at 24)
};

struct Params {
  FixedFormats formats{};
  double clock_hz = 100e6;        // device clock, Hz; the cycle counter counts it
  bool specialised_spans = true;  // pick a span routine per enabled-stage set; false runs the
                                  // generic routine (same pixels), to measure the gain
};

class Model final : public hw::MmioDevice {
 public:
  // gmem: the board's graphics memory, which the device masters directly.
  Model(uint8_t* gmem, uint32_t gmem_bytes, const Params& params = {});
  ~Model() override;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  uint32_t read32(uint32_t offset) override;
  void write32(uint32_t offset, uint32_t value) override;
  bool irq() const override;
  void reset() override;

  const Params& params() const;
  void set_formats(const FixedFormats& formats);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emdavid
