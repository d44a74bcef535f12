// The body every exported wrapper shares: encode the C arguments into the
// session's scratch Call, record the input memory, call the real library,
// encode the result, record outputs and write. Instantiated once per entry
// point from sve/call_list.inc (entry_points.cpp); what is specific to a
// call lives in the session's hooks, keyed by CallId, not here.
#pragma once

#include <EGL/egl.h>

#include <cstdint>
#include <type_traits>

#include "session.h"

namespace sve::tracer {

// Longest attribute list recorded: a list without EGL_NONE is cut here.
inline constexpr std::size_t kMaxAttribs = 256;

template <typename T>
void encode(Arg& a, T v) {
  if constexpr (std::is_pointer_v<T>) {
    if (a.kind == ArgKind::String) {
      a.null = v == nullptr;
      a.text.assign(v ? reinterpret_cast<const char*>(v) : "");
    } else if (a.kind == ArgKind::AttribList) {
      a.null = v == nullptr;
      a.list.clear();
      if constexpr (std::is_integral_v<std::remove_cv_t<std::remove_pointer_t<T>>>) {
        for (std::size_t k = 0; v && k < kMaxAttribs; k += 2) {
          a.list.push_back(static_cast<int64_t>(v[k]));
          if (v[k] == EGL_NONE) break;
          a.list.push_back(static_cast<int64_t>(v[k + 1]));
        }
      }
    } else {
      a.u = reinterpret_cast<uintptr_t>(v);
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    a.f = v;
  } else if constexpr (std::is_signed_v<T>) {
    if (a.kind == ArgKind::Enum || a.kind == ArgKind::Bitfield || a.kind == ArgKind::Uint || a.kind == ArgKind::Boolean)
      a.u = static_cast<uint64_t>(v);
    else
      a.i = v;
  } else {
    a.u = v;
  }
}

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
  std::size_t i = 0;
  (encode(call->args[i++], args), ...);
  s.before(*call);
  if constexpr (std::is_void_v<R>) {
    real(args...);
    s.after(*call);
  } else {
    R r = real(args...);
    if constexpr (Id == CallId::eglGetProcAddress)
      r = reinterpret_cast<R>(s.proc_address(args..., reinterpret_cast<void*>(r)));
    encode(call->ret, r);
    s.after(*call);
    return r;
  }
}

}  // namespace sve::tracer
