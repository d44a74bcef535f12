// The body every exported wrapper shares: encode the C arguments into the
// session's scratch Call, record the input memory, call the real library,
// encode the result, record outputs and write. Instantiated once per entry
// point from sve/call_list.inc (entry_points.cpp); what is specific to a
// call lives in the session's hooks, keyed by CallId, not here.
#pragma once

#include <cstdint>
#include <type_traits>

#include "session.h"

namespace sve::tracer {

template <CallId Id, auto Member, typename... A>
auto traced(A... args) {
  Session& s = Session::instance();
  const auto real = s.real(Member);
  using R = decltype(real(args...));
  if (!real) {
    s.missing(Id);
    if constexpr (!std::is_void_v<R>) return R{};
    else return;
  }
  Call* call = s.begin(Id);
  if (!call) return real(args...);
  std::size_t i = 0;  // each C value encoded by its table kind (sve::to_arg)
  ((call->args[i] = to_arg(call->args[i].kind, args), ++i), ...);
  s.before(*call);
  if constexpr (std::is_void_v<R>) {
    real(args...);
    s.after(*call);
  } else {
    R r = real(args...);
    if constexpr (Id == CallId::eglGetProcAddress)
      r = reinterpret_cast<R>(s.proc_address(args..., reinterpret_cast<void*>(r)));
    call->ret = to_arg(call->ret.kind, r);
    s.after(*call);
    return r;
  }
}

}  // namespace sve::tracer
