// Tables the generated enum_names.cpp defines (from the headers' #defines and
// gen_calls.py's ENUM_GROUPS), read by call_text.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>

#include "sve/call.h"

namespace sve::enums {

struct EnumName {
  uint32_t value;
  const char* name;
};
struct EnumGroup {
  const char* group;
  const EnumName* names;
  std::size_t count;
};
inline constexpr uint16_t kReturnParam = 0xFFFF;
struct ParamGroup {
  CallId id;
  uint16_t param;  // kReturnParam: the return value
  const char* group;  // a kGroups name, or "egl": an EGLint printed as an EGL enum
};

extern const EnumName kGl[];
extern const std::size_t kGlCount;
extern const EnumName kGlBits[];
extern const std::size_t kGlBitsCount;
extern const EnumName kEgl[];
extern const std::size_t kEglCount;
extern const EnumGroup kGroups[];
extern const std::size_t kGroupsCount;
extern const ParamGroup kParamGroups[];
extern const std::size_t kParamGroupsCount;

}  // namespace sve::enums
