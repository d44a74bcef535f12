// What the generated invoke.cpp needs beyond the dispatch tables: argument
// checks and conversions from decoded Args to the C parameter types.
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "sve/invoke.h"

namespace sve {

template <typename F>
struct ParamsOf;
template <typename R, typename... A>
struct ParamsOf<R (*)(A...)> {
  using type = std::tuple<A...>;
};
template <typename F>
using params_of = typename ParamsOf<F>::type;

// Throws InvokeError when the call's args do not match its table entry or it
// is not of the API (`egl`) of the table it is invoked through.
void check_args(const Call& call, bool egl);
std::string invoke_wrong_api(const Call& call);
[[noreturn]] void throw_not_loaded(const Call& call);

template <typename Fn>
void need(Fn fn, const Call& call) {
  if (!fn) throw_not_loaded(call);
}

inline const char* string_arg(const Arg& a) { return a.null ? nullptr : a.text.c_str(); }

template <typename T>
std::vector<T> attrib_list(const Arg& a) {
  return std::vector<T>(a.list.begin(), a.list.end());
}

template <typename T>
T from_handle(void* h) {
  if constexpr (std::is_pointer_v<T>) {
    return static_cast<T>(h);
  } else {
    return static_cast<T>(reinterpret_cast<uintptr_t>(h));
  }
}

}  // namespace sve
