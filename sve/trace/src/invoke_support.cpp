#include "invoke_support.h"

#include <string>

namespace sve {

void check_args(const Call& call, bool egl) {
  if (static_cast<std::size_t>(call.id) >= kCallCount) {
    throw InvokeError("invoke: call #" + std::to_string(call.index) + " has no valid call id");
  }
  const CallInfo& info = call_info(call.id);
  if (info.egl != egl) throw InvokeError(invoke_wrong_api(call));
  if (call.args.size() != info.params.size()) {
    throw InvokeError("invoke: call #" + std::to_string(call.index) + " " + std::string(info.name) + " has " +
                      std::to_string(call.args.size()) + " arguments, the table " +
                      std::to_string(info.params.size()));
  }
  for (std::size_t i = 0; i < info.params.size(); ++i) {
    if (call.args[i].kind != info.params[i].kind) {
      throw InvokeError("invoke: call #" + std::to_string(call.index) + " " + std::string(info.name) +
                        " argument " + std::string(info.params[i].name) + " is a " +
                        std::string(kind_name(call.args[i].kind)) + ", the table says " +
                        std::string(kind_name(info.params[i].kind)));
    }
  }
}

std::string invoke_wrong_api(const Call& call) {
  const CallInfo& info = call_info(call.id);
  return "invoke: " + std::string(info.name) + " must be invoked through the " +
         (info.egl ? "EglDispatch" : "GlesDispatch");
}

void throw_not_loaded(const Call& call) {
  throw InvokeError("invoke: call #" + std::to_string(call.index) + " " + std::string(call_info(call.id).name) +
                    " is not loaded in the dispatch table");
}

}  // namespace sve
