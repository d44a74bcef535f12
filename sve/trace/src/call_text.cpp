// The text form (docs/TRACE.md, "Text form"). Enum names come from the
// generated tables (enum_names.cpp); values 0 and 1 are ambiguous in GL
// (GL_FALSE, GL_POINTS, GL_ZERO, GL_NO_ERROR) and are named only where the
// parameter's group (gen_calls.py's ENUM_GROUPS) says which.
#include "sve/call_text.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "enum_tables.h"

namespace sve {

namespace {

std::string_view lookup(const enums::EnumName* table, std::size_t n, uint32_t value) {
  const auto* end = table + n;
  const auto* it = std::lower_bound(table, end, value, [](const enums::EnumName& e, uint32_t v) { return e.value < v; });
  return it != end && it->value == value ? std::string_view(it->name) : std::string_view();
}

const char* param_group(CallId id, uint16_t param) {
  for (std::size_t i = 0; i < enums::kParamGroupsCount; ++i) {
    if (enums::kParamGroups[i].id == id && enums::kParamGroups[i].param == param) return enums::kParamGroups[i].group;
  }
  return nullptr;
}

std::string_view group_name(const char* group, uint32_t value) {
  for (std::size_t g = 0; g < enums::kGroupsCount; ++g) {
    if (std::string_view(enums::kGroups[g].group) != group) continue;
    for (std::size_t i = 0; i < enums::kGroups[g].count; ++i) {
      if (enums::kGroups[g].names[i].value == value) return enums::kGroups[g].names[i].name;
    }
  }
  return {};
}

std::string hex(uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
  return b;
}

std::string shortest(double v) {
  char b[64];
  auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c >= 0x7F) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string enum_text(const CallInfo& info, uint16_t param, uint64_t value) {
  const uint32_t v = static_cast<uint32_t>(value);
  if (value <= UINT32_MAX) {
    if (const char* g = param_group(info.id, param)) {
      std::string_view n = group_name(g, v);
      if (!n.empty()) return std::string(n);
    }
    std::string_view n = info.egl ? egl_enum_name(v) : gl_enum_name(v);
    if (!n.empty()) return std::string(n);
  }
  return hex(value);
}

std::string bitfield_text(uint64_t value) {
  if (value == 0) return "0";
  std::string out;
  uint64_t rest = value;
  for (std::size_t i = 0; i < enums::kGlBitsCount; ++i) {
    const uint32_t bit = enums::kGlBits[i].value;
    if (rest & bit) {
      if (!out.empty()) out += '|';
      out += enums::kGlBits[i].name;
      rest &= ~static_cast<uint64_t>(bit);
    }
  }
  if (rest) {
    if (!out.empty()) out += '|';
    out += hex(rest);
  }
  return out;
}

std::string pointer_text(const Call& call, uint64_t address) {
  if (address == 0) return "NULL";
  std::string out = hex(address);
  for (const auto* blocks : {&call.memory, &call.outputs}) {
    for (const MemoryBlock& m : *blocks) {
      if (m.address <= address && address - m.address < m.bytes.size()) {
        out += "[" + std::to_string(m.bytes.size() - (address - m.address)) + " bytes" +
               (blocks == &call.outputs ? " out]" : "]");
        return out;
      }
    }
  }
  return out;
}

std::string value_text(const Call& call, const CallInfo& info, uint16_t param, const Arg& a) {
  switch (a.kind) {
    case ArgKind::Void: return "";
    case ArgKind::Enum: return enum_text(info, param, a.u);
    case ArgKind::Bitfield: return bitfield_text(a.u);
    case ArgKind::Boolean:
      if (a.u <= 1) return std::string(info.egl ? (a.u ? "EGL_TRUE" : "EGL_FALSE") : (a.u ? "GL_TRUE" : "GL_FALSE"));
      return std::to_string(a.u);
    case ArgKind::Int:
      if (const char* g = param_group(info.id, param); g && std::string_view(g) == "egl" && a.i >= 0 &&
                                                       a.i <= INT32_MAX) {
        std::string_view n = egl_enum_name(static_cast<uint32_t>(a.i));
        if (!n.empty()) return std::string(n);
      }
      return std::to_string(a.i);
    case ArgKind::Sizei:
    case ArgKind::Intptr:
    case ArgKind::Sizeiptr: return std::to_string(a.i);
    case ArgKind::Uint:
    case ArgKind::Time: return std::to_string(a.u);
    case ArgKind::Float:
    case ArgKind::Clampf: {
      char b[32];
      auto r = std::to_chars(b, b + sizeof b, a.f);
      return std::string(b, r.ptr);
    }
    case ArgKind::Fixed: return "fixed(" + shortest(static_cast<double>(a.i) / 65536.0) + ")";
    case ArgKind::ConstPointer:
    case ArgKind::OutPointer: return pointer_text(call, a.u);
    case ArgKind::String: return a.null ? "NULL" : quoted(a.text);
    case ArgKind::AttribList: {
      if (a.null) return "NULL";
      std::string out = "{";
      for (std::size_t i = 0; i < a.list.size(); ++i) {
        if (i) out += ", ";
        const int64_t v = a.list[i];
        std::string_view n = (i % 2 == 0 && v >= 0 && v <= INT32_MAX) ? egl_enum_name(static_cast<uint32_t>(v)) : "";
        out += n.empty() ? std::to_string(v) : std::string(n);
      }
      return out + "}";
    }
    default:  // handles, native values, function pointers
      return a.u == 0 ? "NULL" : hex(a.u);
  }
}

void hex_dump(std::string& out, const char* label, const MemoryBlock& m, std::size_t limit) {
  out += "\n    " + std::string(label) + " " + hex(m.address) + " " + std::to_string(m.bytes.size()) + " bytes:";
  const std::size_t n = std::min(limit, m.bytes.size());
  for (std::size_t i = 0; i < n; ++i) {
    char b[4];
    std::snprintf(b, sizeof b, " %02x", m.bytes[i]);
    out += b;
  }
  if (n < m.bytes.size()) out += " ...";
}

}  // namespace

std::string_view gl_enum_name(uint32_t value) { return lookup(enums::kGl, enums::kGlCount, value); }
std::string_view egl_enum_name(uint32_t value) { return lookup(enums::kEgl, enums::kEglCount, value); }

std::string format_arg(const Call& call, std::size_t param) {
  const CallInfo& info = call_info(call.id);
  return value_text(call, info, static_cast<uint16_t>(param), call.args.at(param));
}

std::string format_call(const Call& call, const TextOptions& options) {
  const CallInfo& info = call_info(call.id);
  std::string out = "#" + std::to_string(call.index) + " ";
  if (call.thread) out += "[t" + std::to_string(call.thread) + "] ";
  out += info.name;
  out += '(';
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i) out += ", ";
    out += value_text(call, info, static_cast<uint16_t>(i), call.args[i]);
  }
  out += ')';
  if (call.ret.kind != ArgKind::Void) out += " = " + value_text(call, info, enums::kReturnParam, call.ret);
  for (const SurfaceInfo& s : call.surfaces) {
    out += " {surface " + hex(s.surface) + " " + std::to_string(s.width) + "x" + std::to_string(s.height) + "}";
  }
  if (call.frame) out += " -- frame " + std::to_string(*call.frame);
  if (options.memory) {
    for (const MemoryBlock& m : call.memory) hex_dump(out, "in", m, options.memory_limit);
    for (const MemoryBlock& m : call.outputs) hex_dump(out, "out", m, options.memory_limit);
  }
  return out;
}

}  // namespace sve
