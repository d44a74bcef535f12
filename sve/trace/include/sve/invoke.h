// Calls a dispatch-table function with a decoded Call's arguments. Plain
// values are passed as decoded; pointer and handle arguments go through an
// ArgResolver the replay supplies (traced addresses mean nothing in the
// replaying process). Generated per entry point (invoke.cpp from gen_calls.py),
// so a replay needs no per-function code except what it treats specially.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "sve/call.h"
#include "sve/dispatch.h"

namespace sve {

class ArgResolver {
 public:
  virtual ~ArgResolver() = default;
  // A live pointer for pointer argument `param` of `call` (ConstPointer or
  // OutPointer): recorded memory, a scratch buffer, or a buffer offset passed
  // through unchanged. nullptr passes a null pointer.
  virtual void* pointer(const Call& call, std::size_t param) = 0;
  // The live object for a traced EGL handle / native value (kind says which).
  // Default: the traced value unchanged.
  virtual void* handle(ArgKind /*kind*/, uint64_t traced) { return reinterpret_cast<void*>(static_cast<uintptr_t>(traced)); }
};

// The table has no function for the call (not loaded), or the call's
// arguments do not match its table entry (wrong count or kind).
struct InvokeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Invoke `call` through `gl` (gl* calls) or `egl` (egl* calls). Returns the
// live return value encoded like a traced one (handles as their live value,
// strings copied, function pointers as address). Throws InvokeError
// when the entry is missing or the args do not fit.
Arg invoke(const GlesDispatch& gl, const Call& call, ArgResolver& resolver);
Arg invoke(const EglDispatch& egl, const Call& call, ArgResolver& resolver);

}  // namespace sve
