// The call table's lookups over the generated kCallTable (call_table.cpp).
#include "sve/call.h"

#include <algorithm>
#include <array>

namespace sve {

extern const CallInfo kCallTable[kCallCount];

std::string_view kind_name(ArgKind k) {
  switch (k) {
    case ArgKind::Void: return "void";
    case ArgKind::Enum: return "enum";
    case ArgKind::Bitfield: return "bitfield";
    case ArgKind::Boolean: return "boolean";
    case ArgKind::Int: return "int";
    case ArgKind::Uint: return "uint";
    case ArgKind::Sizei: return "sizei";
    case ArgKind::Intptr: return "intptr";
    case ArgKind::Sizeiptr: return "sizeiptr";
    case ArgKind::Float: return "float";
    case ArgKind::Fixed: return "fixed";
    case ArgKind::Clampf: return "clampf";
    case ArgKind::Time: return "time";
    case ArgKind::ConstPointer: return "const pointer";
    case ArgKind::OutPointer: return "output pointer";
    case ArgKind::String: return "string";
    case ArgKind::Display: return "display";
    case ArgKind::Config: return "config";
    case ArgKind::Surface: return "surface";
    case ArgKind::Context: return "context";
    case ArgKind::ClientBuffer: return "client buffer";
    case ArgKind::Image: return "image";
    case ArgKind::Sync: return "sync";
    case ArgKind::NativeDisplay: return "native display";
    case ArgKind::NativeWindow: return "native window";
    case ArgKind::NativePixmap: return "native pixmap";
    case ArgKind::AttribList: return "attrib list";
    case ArgKind::FunctionPointer: return "function pointer";
  }
  return "?";
}

const MemoryBlock* Call::find_memory(uint64_t addr, uint64_t len) const {
  // The latest block wins: a call may record the same range twice (two
  // arrays sharing storage), the later copy is what it read.
  for (auto it = memory.rbegin(); it != memory.rend(); ++it) {
    if (it->contains(addr, len)) return &*it;
  }
  return nullptr;
}

const CallInfo& call_info(CallId id) { return kCallTable[static_cast<std::size_t>(id)]; }

std::span<const CallInfo> all_calls() { return {kCallTable, kCallCount}; }

std::optional<CallId> find_call(std::string_view name) {
  // Sorted once: gl* and egl* blocks are each sorted, the whole table is not.
  static const auto by_name = [] {
    std::array<const CallInfo*, kCallCount> v{};
    for (std::size_t i = 0; i < kCallCount; ++i) v[i] = &kCallTable[i];
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->name < b->name; });
    return v;
  }();
  auto it = std::lower_bound(by_name.begin(), by_name.end(), name,
                             [](const CallInfo* c, std::string_view n) { return c->name < n; });
  if (it == by_name.end() || (*it)->name != name) return std::nullopt;
  return (*it)->id;
}

Call make_call(CallId id) {
  const CallInfo& info = call_info(id);
  Call c;
  c.id = id;
  c.args.resize(info.params.size());
  for (std::size_t i = 0; i < info.params.size(); ++i) c.args[i].kind = info.params[i].kind;
  c.ret.kind = info.return_kind;
  return c;
}

}  // namespace sve
