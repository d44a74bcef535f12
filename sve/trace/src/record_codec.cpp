#include "record_codec.h"

#include <string>

#include "sve/trace_format.h"

namespace sve::codec {

using format::RecordType;

namespace {

void put_memory(std::vector<uint8_t>& out, RecordType type, uint64_t address, const uint8_t* bytes, std::size_t n) {
  io::put_u8(out, static_cast<uint8_t>(type));
  io::put_varint(out, address);
  io::put_varint(out, n);
  io::put_bytes(out, bytes, n);
}

void put_arg(std::vector<uint8_t>& out, const Arg& a) {
  switch (a.kind) {
    case ArgKind::Void:
      return;
    case ArgKind::Int:
    case ArgKind::Sizei:
    case ArgKind::Intptr:
    case ArgKind::Sizeiptr:
    case ArgKind::Fixed:
      io::put_zigzag(out, a.i);
      return;
    case ArgKind::Float:
    case ArgKind::Clampf:
      io::put_f32(out, a.f);
      return;
    case ArgKind::String:
      // length + 1; 0 marks a null pointer
      io::put_varint(out, a.null ? 0 : a.text.size() + 1);
      io::put_bytes(out, a.text.data(), a.null ? 0 : a.text.size());
      return;
    case ArgKind::AttribList:
      io::put_varint(out, a.null ? 0 : a.list.size() + 1);
      if (!a.null) {
        for (int64_t v : a.list) io::put_zigzag(out, v);
      }
      return;
    default:  // enums, bitfields, booleans, unsigned, time, pointers, handles
      io::put_varint(out, a.u);
      return;
  }
}

Arg get_arg(io::ByteReader& in, ArgKind kind) {
  Arg a;
  a.kind = kind;
  switch (kind) {
    case ArgKind::Void:
      break;
    case ArgKind::Int:
    case ArgKind::Sizei:
    case ArgKind::Intptr:
    case ArgKind::Sizeiptr:
    case ArgKind::Fixed:
      a.i = in.zigzag();
      break;
    case ArgKind::Float:
    case ArgKind::Clampf:
      a.f = in.f32();
      break;
    case ArgKind::String: {
      const uint64_t n = in.varint();
      a.null = n == 0;
      if (n) {
        const uint8_t* p = in.bytes(n - 1, "string");
        a.text.assign(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n - 1));
      }
      break;
    }
    case ArgKind::AttribList: {
      const std::size_t at = in.pos();
      const uint64_t n = in.varint();
      a.null = n == 0;
      // Each entry takes at least one byte: a count beyond what is left is
      // corrupt, and is refused before anything is reserved for it.
      if (n > 0 && n - 1 > in.left()) throw io::DecodeError("attrib list count runs past the end", at);
      for (uint64_t k = 1; k < n; ++k) a.list.push_back(in.zigzag());
      break;
    }
    default:
      a.u = in.varint();
      break;
  }
  return a;
}

}  // namespace

void encode_call(std::vector<uint8_t>& out, const Call& call, std::span<const MemoryRef> inputs,
                 std::span<const MemoryRef> outputs) {
  for (const MemoryBlock& m : call.memory) put_memory(out, RecordType::Memory, m.address, m.bytes.data(), m.bytes.size());
  for (const MemoryRef& m : inputs) put_memory(out, RecordType::Memory, m.address, m.bytes.data(), m.bytes.size());
  io::put_u8(out, static_cast<uint8_t>(RecordType::Call));
  io::put_varint(out, static_cast<uint64_t>(call.id));
  io::put_varint(out, call.thread);
  for (const Arg& a : call.args) put_arg(out, a);
  put_arg(out, call.ret);
  for (const MemoryBlock& m : call.outputs) put_memory(out, RecordType::Output, m.address, m.bytes.data(), m.bytes.size());
  for (const MemoryRef& m : outputs) put_memory(out, RecordType::Output, m.address, m.bytes.data(), m.bytes.size());
  for (const SurfaceInfo& s : call.surfaces) {
    io::put_u8(out, static_cast<uint8_t>(RecordType::Surface));
    io::put_varint(out, s.surface);
    io::put_varint(out, s.width);
    io::put_varint(out, s.height);
    io::put_varint(out, s.config_attribs.size());
    for (int32_t v : s.config_attribs) io::put_zigzag(out, v);
  }
  if (call.frame) {
    io::put_u8(out, static_cast<uint8_t>(RecordType::Frame));
    io::put_varint(out, *call.frame);
  }
}

namespace {

MemoryBlock get_memory(io::ByteReader& in, BufferPool& pool) {
  MemoryBlock m;
  m.address = in.varint();
  const uint64_t n = in.varint();
  const uint8_t* p = in.bytes(n, "memory block");
  // The smallest buffer that holds n bytes, else the largest (it grows):
  // blocks of a frame come back in another order than the next frame asks
  // for them, and a mismatched buffer would be reallocated at every draw.
  if (!pool.empty()) {
    auto pick = pool.begin();
    for (auto it = pool.begin(); it != pool.end(); ++it) {
      const bool fits = it->capacity() >= n, pick_fits = pick->capacity() >= n;
      if (fits ? !pick_fits || it->capacity() < pick->capacity() : !pick_fits && it->capacity() > pick->capacity())
        pick = it;
    }
    m.bytes = std::move(*pick);
    *pick = std::move(pool.back());
    pool.pop_back();
  }
  m.bytes.assign(p, p + n);
  return m;
}

uint32_t get_u32_varint(io::ByteReader& in, const char* what) {
  const std::size_t at = in.pos();
  const uint64_t v = in.varint();
  if (v > UINT32_MAX) throw io::DecodeError(std::string(what) + " " + std::to_string(v) + " exceeds 32 bits", at);
  return static_cast<uint32_t>(v);
}

}  // namespace

void decode_records(std::span<const uint8_t> payload, const std::vector<CallId>& ids, uint64_t first_index,
                    std::deque<Call>& out, BufferPool& pool) {
  io::ByteReader in(payload.data(), payload.size());
  std::vector<MemoryBlock> pending;  // inputs of the next call
  Call* last = nullptr;              // the call Output/Surface/Frame records belong to
  while (!in.done()) {
    const std::size_t at = in.pos();
    const uint8_t type = in.u8();
    switch (static_cast<RecordType>(type)) {
      case RecordType::Memory:
        pending.push_back(get_memory(in, pool));
        last = nullptr;
        break;
      case RecordType::Call: {
        const uint64_t wire = in.varint();
        if (wire >= ids.size()) {
          throw io::DecodeError("call id " + std::to_string(wire) + " is not in the trace's call table (" +
                                    std::to_string(ids.size()) + " names)",
                                at);
        }
        Call c = make_call(ids[static_cast<std::size_t>(wire)]);
        c.index = first_index + out.size();
        c.thread = get_u32_varint(in, "thread");
        for (Arg& a : c.args) a = get_arg(in, a.kind);
        c.ret = get_arg(in, c.ret.kind);
        c.memory = std::move(pending);
        pending.clear();
        out.push_back(std::move(c));
        last = &out.back();
        break;
      }
      case RecordType::Output:
      case RecordType::Surface:
      case RecordType::Frame: {
        if (!last) throw io::DecodeError("record type " + std::to_string(type) + " follows no call", at);
        if (type == static_cast<uint8_t>(RecordType::Output)) {
          last->outputs.push_back(get_memory(in, pool));
        } else if (type == static_cast<uint8_t>(RecordType::Surface)) {
          SurfaceInfo s;
          s.surface = in.varint();
          s.width = get_u32_varint(in, "surface width");
          s.height = get_u32_varint(in, "surface height");
          const std::size_t n_at = in.pos();
          const uint64_t n = in.varint();
          if (n > in.left()) throw io::DecodeError("surface attribute count runs past the end", n_at);
          for (uint64_t k = 0; k < n; ++k) {
            const std::size_t v_at = in.pos();
            const int64_t v = in.zigzag();
            if (v < INT32_MIN || v > INT32_MAX) throw io::DecodeError("surface attribute exceeds 32 bits", v_at);
            s.config_attribs.push_back(static_cast<int32_t>(v));
          }
          last->surfaces.push_back(std::move(s));
        } else {
          last->frame = in.varint();
        }
        break;
      }
      default:
        throw io::DecodeError("unknown record type " + std::to_string(type), at);
    }
  }
  if (!pending.empty()) throw io::DecodeError("memory records at the end of the chunk belong to no call", in.pos());
}

std::vector<uint8_t> encode_call_names() {
  std::vector<uint8_t> out;
  io::put_varint(out, kCallCount);
  for (const CallInfo& c : all_calls()) {
    io::put_varint(out, c.name.size());
    io::put_bytes(out, c.name.data(), c.name.size());
  }
  return out;
}

std::vector<CallId> decode_call_names(std::span<const uint8_t> payload) {
  io::ByteReader in(payload.data(), payload.size());
  const uint64_t n = in.varint();
  if (n > in.left()) throw io::DecodeError("call name count runs past the end", 0);
  std::vector<CallId> ids;
  for (uint64_t k = 0; k < n; ++k) {
    const std::size_t at = in.pos();
    const uint64_t len = in.varint();
    const uint8_t* p = in.bytes(len, "call name");
    const std::string_view name(reinterpret_cast<const char*>(p), static_cast<std::size_t>(len));
    const auto id = find_call(name);
    if (!id) throw io::DecodeError("call '" + std::string(name) + "' is not known to this build", at);
    ids.push_back(*id);
  }
  if (!in.done()) throw io::DecodeError("bytes after the call names", in.pos());
  return ids;
}

std::vector<uint8_t> encode_stats(const std::vector<uint64_t>& counts) {
  std::vector<uint8_t> out;
  std::size_t used = 0;
  for (uint64_t c : counts) used += c != 0;
  io::put_varint(out, used);
  for (std::size_t id = 0; id < counts.size(); ++id) {
    if (!counts[id]) continue;
    io::put_varint(out, id);
    io::put_varint(out, counts[id]);
  }
  return out;
}

std::vector<std::pair<CallId, uint64_t>> decode_stats(std::span<const uint8_t> payload, const std::vector<CallId>& ids) {
  io::ByteReader in(payload.data(), payload.size());
  const uint64_t n = in.varint();
  if (n > in.left()) throw io::DecodeError("stats count runs past the end", 0);
  std::vector<std::pair<CallId, uint64_t>> out;
  for (uint64_t k = 0; k < n; ++k) {
    const std::size_t at = in.pos();
    const uint64_t wire = in.varint();
    if (wire >= ids.size()) throw io::DecodeError("stats name call id " + std::to_string(wire) + ", which the call table lacks", at);
    out.emplace_back(ids[static_cast<std::size_t>(wire)], in.varint());
  }
  if (!in.done()) throw io::DecodeError("bytes after the stats", in.pos());
  return out;
}

}  // namespace sve::codec
