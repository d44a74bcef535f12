// The helpers the generated pointer_extent.cpp (gen_calls.py's POINTERS
// table) is written in: the generic formulas; which call uses which lives in
// the table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sve/dispatch_table.h"  // the GL/EGL headers: enum values, EGLConfig
#include "sve/memory_size.h"

namespace sve {

void check_pointer_param(const Call& call, std::size_t param);
bool is_client_array_call(CallId id);

inline PointerExtent input(std::size_t bytes) { return {PointerUse::Input, bytes}; }
inline PointerExtent output(std::size_t bytes) { return {PointerUse::Output, bytes}; }
// A count argument as a size (a negative count is an error the call reports).
inline std::size_t as_size(int64_t n) { return n > 0 ? static_cast<std::size_t>(n) : 0; }

// Values a vector setter or getter (glLightfv, glGetTexEnviv, ...) takes for pname.
std::size_t setter_count(uint64_t pname);
// Values glGet{Boolean,Fixed,Float,Integer}v writes for pname.
std::size_t get_count(uint64_t pname, const GlState& state);
// glDrawElements' indices: memory, or an offset into the bound element array buffer.
PointerExtent index_extent(int64_t count, uint64_t type, const GlState& state);
// A gl*Pointer array: client memory (range known at draw time) or an offset.
PointerExtent array_or_offset(const GlState& state);

// A null pointer to memory is nothing to record.
inline PointerExtent finish(const Call& call, std::size_t param, PointerExtent e) {
  if ((e.use == PointerUse::Input || e.use == PointerUse::Output) && call.args[param].u == 0) return {};
  return e;
}

}  // namespace sve
