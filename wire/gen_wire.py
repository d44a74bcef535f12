#!/usr/bin/env python3
"""Wire-protocol generator: wire/packets.toml in, three views out.

  wire/packets.h    constants, enums, payload structs, encode/decode/format
                    declarations (firmware style: no heap, no exceptions)
  packets.cpp       the encoders, decoders and payload printer
  WIRE.md           the reference page (docs/WIRE.md)

The generator is the only place that knows the description's schema, and it
refuses a description the two ends could read differently: duplicate names or
codes, a variable field that is not last, a payload whose largest size
exceeds max_payload, unknown field types, records or enums.
"""
import argparse
import os
import sys
import tempfile
import tomllib

FIXED = {"u8": 1, "u16": 2, "u32": 4}
CTYPE = {"u8": "uint8_t", "u16": "uint16_t", "u32": "uint32_t"}


class DescriptionError(Exception):
    pass


def fail(where, msg):
    raise DescriptionError(f"{where}: {msg}")


def camel(name):
    return "".join(w.capitalize() for w in name.lower().split("_"))


def snake(name):
    return name.lower()


def summary(doc):
    """The first clause of a doc line, for one-line tables and comments."""
    return doc.split(". ")[0].split("; ")[0].split(": ")[0].rstrip(".")


def field_bytes(f, records):
    t = f["type"]
    if t in FIXED:
        return FIXED[t]
    if t == "str":
        return f["bytes"]
    return 0


def check_fields(where, fields, records, enums, allow_variable=True):
    names = set()
    for i, f in enumerate(fields):
        fw = f"{where}.{f.get('name', '?')}"
        for k in ("name", "type", "doc"):
            if k not in f:
                fail(fw, f"has no '{k}'")
        if f["name"] in names:
            fail(fw, "duplicate field name")
        names.add(f["name"])
        t = f["type"]
        if t in ("bytes", "array"):
            if not allow_variable:
                fail(fw, "a record cannot hold a variable field")
            if i != len(fields) - 1:
                fail(fw, "a variable field must be the last one")
            if "max" not in f or f["max"] < 1:
                fail(fw, "a variable field needs max >= 1")
            if t == "array" and f.get("record") not in records:
                fail(fw, f"unknown record {f.get('record')}")
        elif t == "str":
            if f.get("bytes", 0) < 1:
                fail(fw, "a str needs bytes >= 1")
        elif t not in FIXED:
            fail(fw, f"unknown type {t}")
        if "enum" in f and f["enum"] not in enums:
            fail(fw, f"unknown enum {f['enum']}")


def layout(fields, records):
    """(fixed bytes, variable field or None, largest payload)."""
    fixed = 0
    var = None
    for f in fields:
        if f["type"] in ("bytes", "array"):
            var = f
        else:
            fixed += field_bytes(f, records)
    most = fixed
    if var is not None:
        unit = 1 if var["type"] == "bytes" else records[var["record"]]["bytes"]
        most += unit * var["max"]
    return fixed, var, most


def load(path):
    with open(path, "rb") as fh:
        d = tomllib.load(fh)
    fr = d.get("frame")
    if not fr:
        fail(path, "has no [frame]")
    for k in ("magic", "version", "max_payload", "header_bytes", "crc_bytes", "doc"):
        if k not in fr:
            fail("frame", f"has no '{k}'")
    if fr["header_bytes"] != 12 or fr["crc_bytes"] != 4:
        fail("frame", "the framing code (wire/src/frame.cpp) implements a 12-byte header and a 4-byte CRC")
    enums = {}
    for e in d.get("enum", []):
        if e["name"] in enums:
            fail(f"enum {e['name']}", "defined twice")
        seen = set()
        for v in e["values"]:
            if v["name"] in seen:
                fail(f"enum {e['name']}.{v['name']}", "duplicate value")
            seen.add(v["name"])
        enums[e["name"]] = e
    records = {}
    for r in d.get("record", []):
        check_fields(f"record {r['name']}", r["fields"], records, enums, allow_variable=False)
        r["bytes"] = sum(field_bytes(f, records) for f in r["fields"])
        records[r["name"]] = r
    flags = d.get("flag", [])
    bits = set()
    for fl in flags:
        if fl["bit"] in bits or not 0 <= fl["bit"] < 8:
            fail(f"flag {fl['name']}", f"bit {fl['bit']} reused or outside the flags byte")
        bits.add(fl["bit"])
    for need in ("reply", "error", "retransmit"):
        if need not in {fl["name"] for fl in flags}:
            fail("flag", f"the framing code needs a '{need}' flag")
    err = d.get("error")
    if not err:
        fail(path, "has no [error]")
    check_fields("error", err["fields"], records, enums)
    codes, names = set(), set()
    for p in d.get("packet", []):
        w = f"packet {p.get('name', '?')}"
        for k in ("name", "code", "doc", "request", "reply"):
            if k not in p:
                fail(w, f"has no '{k}'")
        if p["name"] in names or p["code"] in codes:
            fail(w, "name or code used twice")
        if not 1 <= p["code"] <= 255:
            fail(w, "code outside 1..255")
        names.add(p["name"])
        codes.add(p["code"])
        for side in ("request", "reply"):
            check_fields(f"{w}.{side}", p[side], records, enums)
            if layout(p[side], records)[2] > fr["max_payload"]:
                fail(f"{w}.{side}", f"largest payload {layout(p[side], records)[2]} exceeds max_payload {fr['max_payload']}")
    if layout(err["fields"], records)[2] > fr["max_payload"]:
        fail("error", "largest payload exceeds max_payload")
    return d, enums, records


# --------------------------------------------------------------------------
# C++


def struct_members(fields, records):
    out = []
    for f in fields:
        t = f["type"]
        if t in FIXED:
            ctype = f["enum"] if "enum" in f else CTYPE[t]
            init = f"{f['enum']}{{}}" if "enum" in f else "0"
            out.append(f"  {ctype} {f['name']} = {init};  // {f['doc']}")
        elif t == "str":
            out.append(f"  char {f['name']}[{f['bytes'] + 1}] = {{}};  // {f['doc']} (NUL-terminated here, {f['bytes']} bytes on the wire)")
        elif t == "bytes":
            out.append(f"  static constexpr uint32_t kMax{camel(f['name'])} = {f['max']};")
            out.append(f"  Bytes {f['name']};  // {f['doc']}")
        else:
            out.append(f"  static constexpr uint32_t kMax{camel(f['name'])} = {f['max']};")
            out.append(f"  Array<{f['record']}> {f['name']};  // {f['doc']}")
    return out


def fixed_fields(fields):
    """(field, byte offset) of each fixed-size field, in wire order."""
    off = 0
    for f in fields:
        if f["type"] in ("bytes", "array"):
            continue
        yield f, off
        off += field_bytes(f, None)


def getter(t, base, off):
    return {"u8": f"{base}[{off}]", "u16": f"get_u16({base} + {off})", "u32": f"get_u32({base} + {off})"}[t]


def store_code(fields, base, obj):
    """Statements writing the fixed fields of obj at base (a uint8_t*)."""
    out = []
    for f, off in fixed_fields(fields):
        v = f"{obj}.{f['name']}"
        if f["type"] == "u8":
            out.append(f"{base}[{off}] = static_cast<uint8_t>({v});")
        elif f["type"] == "str":
            out.append(f"put_str({base} + {off}, {v}, {f['bytes']});")
        else:
            ctype = CTYPE[f["type"]]
            out.append(f"put_{f['type']}({base} + {off}, static_cast<{ctype}>({v}));")
    return out


def load_code(fields, base, obj, enums):
    out = []
    for f, off in fixed_fields(fields):
        v = f"{obj}.{f['name']}"
        if f["type"] == "str":
            out.append(f"get_str({base} + {off}, {v}, {f['bytes']});")
        else:
            ctype = f["enum"] if "enum" in f else CTYPE[f["type"]]
            out.append(f"{v} = static_cast<{ctype}>({getter(f['type'], base, off)});")
    return out


def enum_checks(fields, base, enums, side_name):
    """Decoder range checks for enum-typed fields (a value past the list is malformed)."""
    out = []
    for f, off in fixed_fields(fields):
        if "enum" not in f:
            continue
        e = enums[f["enum"]]
        first = e.get("first", 0)
        last = first + len(e["values"]) - 1
        get = getter(f["type"], base, off)
        low = f"{get} < {first}u || " if first else ""  # unsigned: no lower check from 0
        out.append(f"if ({low}{get} > {last}u)")
        out.append(f"  return reject(why, ErrorCode::bad_field, kHeaderBytes + {off}, {get}, "
                   f"\"{side_name}: {f['name']} %u is not a {f['enum']}\", {get});")
    return out


def format_code(fields, obj, records, enums):
    out = []
    for f in fields:
        t = f["type"]
        n = f["name"]
        if n.startswith("reserved"):
            continue
        v = f"{obj}.{n}"
        if t in FIXED and "enum" in f:
            out.append(f'o.add(" {n}=%s", to_string({v}));')
        elif t in FIXED:
            if f.get("print") == "dec":
                out.append(f'o.add(" {n}=%u", static_cast<unsigned>({v}));')
            else:
                out.append(f'o.add(" {n}=0x%0{2 * FIXED[t]}x", static_cast<unsigned>({v}));')
        elif t == "str":
            out.append(f"o.add(\" {n}='%s'\", {v});")
        elif t == "bytes":
            if f.get("print") == "text":
                out.append(f"o.text(\" {n}=\", {v});")
            else:
                out.append(f'o.bytes(" {n}=", {v});')
        else:
            r = records[f["record"]]
            out.append(f'o.add(" {n}=[%u]", static_cast<unsigned>({v}.count));')
            out.append(f"for (uint32_t i = 0; i < {v}.count && i < kFormatEntries; ++i) {{")
            out.append(f"  const {r['name']} e = {v}.at(i);")
            out.append('  o.add(" {");')
            inner = []
            for rf in r["fields"]:
                if rf["name"].startswith("reserved"):
                    continue
                if rf.get("print") == "dec" or rf["type"] != "u32":
                    inner.append(f'o.add(" {rf["name"]}=%u", static_cast<unsigned>(e.{rf["name"]}));')
                else:
                    inner.append(f'o.add(" {rf["name"]}=0x%08x", static_cast<unsigned>(e.{rf["name"]}));')
            out += ["  " + s for s in inner]
            out.append('  o.add(" }");')
            out.append("}")
            out.append(f'if ({v}.count > kFormatEntries) o.add(" ...");')
    return out


def gen_header(d, enums, records):
    fr = d["frame"]
    L = []
    L.append("// Generated by wire/gen_wire.py from wire/packets.toml. Do not edit.")
    L.append("// The packet payloads of the host<->board wire protocol (docs/WIRE.md):")
    L.append("// one struct per request and reply, encode() to a whole frame, decode() from")
    L.append("// a parsed Frame (wire/frame.h) with every length and range checked.")
    L.append("#pragma once")
    L.append("")
    L.append("#include <cstdint>")
    L.append("")
    L.append("namespace wire {")
    L.append("")
    L.append(f"inline constexpr uint16_t kMagic = 0x{fr['magic']:04X};")
    L.append(f"inline constexpr uint8_t kVersion = {fr['version']};")
    L.append(f"inline constexpr uint32_t kHeaderBytes = {fr['header_bytes']};")
    L.append(f"inline constexpr uint32_t kCrcBytes = {fr['crc_bytes']};")
    L.append(f"inline constexpr uint32_t kMaxPayload = {fr['max_payload']};")
    L.append("inline constexpr uint32_t kMaxFrameBytes = kHeaderBytes + kMaxPayload + kCrcBytes;")
    L.append("")
    known = 0
    for fl in d["flag"]:
        L.append(f"// {fl['doc']}")
        L.append(f"inline constexpr uint8_t kFlag{camel(fl['name'])} = 1u << {fl['bit']};")
        known |= 1 << fl["bit"]
    L.append(f"inline constexpr uint8_t kFlagsKnown = 0x{known:02X};")
    L.append("")
    L.append("enum class Type : uint8_t {")
    for p in d["packet"]:
        L.append(f"  {snake(p['name'])} = {p['code']},  // {summary(p['doc'])}")
    L.append("};")
    L.append("bool is_known_type(uint8_t type);")
    L.append('const char* to_string(Type t);  // "READ32"; "?" for a value outside the list')
    L.append("// The type named name, in either case (\"read32\", \"WRITE_BATCH\"); false if none is.")
    L.append("bool type_from_name(const char* name, Type* out);")
    L.append("")
    for e in enums.values():
        base = "uint16_t" if e["name"] == "ErrorCode" else "uint32_t"
        L.append(f"// {e['doc']}")
        L.append(f"enum class {e['name']} : {base} {{")
        for i, v in enumerate(e["values"]):
            L.append(f"  {v['name']} = {e.get('first', 0) + i},  // {v['doc']}")
        L.append("};")
        L.append(f"const char* to_string({e['name']} v);")
        L.append("")
    L.append("// A variable-length byte field: a view into the frame when decoded, the")
    L.append("// caller's bytes when encoding.")
    L.append("struct Bytes {")
    L.append("  const uint8_t* data = nullptr;")
    L.append("  uint32_t size = 0;")
    L.append("};")
    L.append("")
    L.append("// A variable-length array of records, kept in wire format (little-endian,")
    L.append("// packed): decode gives a view into the frame; to encode, store() each")
    L.append("// record into a buffer of count * R::kBytes and point data at it.")
    L.append("template <class R>")
    L.append("struct Array {")
    L.append("  const uint8_t* data = nullptr;")
    L.append("  uint32_t count = 0;")
    L.append("  R at(uint32_t i) const { return R::load(data + i * R::kBytes); }")
    L.append("};")
    L.append("")
    for r in records.values():
        L.append(f"// {r['doc']}")
        L.append(f"struct {r['name']} {{")
        L.append(f"  static constexpr uint32_t kBytes = {r['bytes']};")
        L.extend(struct_members(r["fields"], records))
        L.append(f"  static {r['name']} load(const uint8_t* at);")
        L.append("  void store(uint8_t* at) const;")
        L.append("};")
        L.append("")
    L.append("struct Frame;")
    L.append("struct Fault;")
    L.append("")

    def emit(sname, fields, doc, type_expr):
        fixed, var, most = layout(fields, records)
        L.append(f"// {doc}")
        L.append(f"struct {sname} {{")
        if type_expr:
            L.append(f"  static constexpr Type kType = {type_expr};")
        L.append(f"  static constexpr uint32_t kFixedBytes = {fixed};")
        L.append(f"  static constexpr uint32_t kMaxBytes = {most};")
        L.extend(struct_members(fields, records))
        L.append("};")

    for p in d["packet"]:
        c = camel(p["name"])
        t = f"Type::{snake(p['name'])}"
        emit(f"{c}Request", p["request"], f"{p['name']} request. {p['doc']}", t)
        emit(f"{c}Reply", p["reply"], f"{p['name']} reply.", t)
        L.append("")
    emit("ErrorReply", d["error"]["fields"], d["error"]["doc"], None)
    L.append("")
    L.append("// encode(): the whole frame (header, payload, CRC) into out; returns its size,")
    L.append("// 0 when it does not fit out_bytes or a variable field exceeds its max. The")
    L.append("// reply flag is set for replies (and the error flag for ErrorReply); flags adds")
    L.append("// others (kFlagRetransmit).")
    L.append("// decode(): the payload of f into *out; false with *why when the frame's")
    L.append("// type, direction or length does not match or a field is out of range.")
    for p in d["packet"]:
        c = camel(p["name"])
        for side in ("Request", "Reply"):
            L.append(f"uint32_t encode(const {c}{side}& p, uint32_t seq, uint8_t flags, uint8_t* out, uint32_t out_bytes);")
            L.append(f"bool decode(const Frame& f, {c}{side}* out, Fault* why);")
    L.append("// An error reply to a request of type request_type (the raw byte, so a request")
    L.append("// of an unknown type can be answered).")
    L.append("uint32_t encode(const ErrorReply& p, uint8_t request_type, uint32_t seq, uint8_t flags, uint8_t* out,")
    L.append("                uint32_t out_bytes);")
    L.append("bool decode(const Frame& f, ErrorReply* out, Fault* why);")
    L.append("")
    L.append("// Checks the payload of a frame of a known type against its type and")
    L.append("// direction without decoding it into a struct (the length rule).")
    L.append("bool check_payload(const Frame& f, Fault* why);")
    L.append("// Appends ' name=value ...' for the frame's payload to out[len..out_bytes);")
    L.append("// returns the new length. format_frame (wire/frame.h) calls it.")
    L.append("uint32_t format_payload(const Frame& f, char* out, uint32_t len, uint32_t out_bytes);")
    L.append("")
    L.append("}  // namespace wire")
    return "\n".join(L) + "\n"


def gen_source(d, enums, records):
    L = []
    L.append("// Generated by wire/gen_wire.py from wire/packets.toml. Do not edit.")
    L.append("#include <strings.h>")
    L.append("")
    L.append("#include <cstring>")
    L.append("")
    L.append('#include "wire/frame.h"')
    L.append('#include "wire/packets.h"')
    L.append('#include "wire_codec.h"')
    L.append("")
    L.append("namespace wire {")
    L.append("")
    L.append("bool is_known_type(uint8_t type) {")
    L.append("  switch (type) {")
    for p in d["packet"]:
        L.append(f"    case {p['code']}:")
    L.append("      return true;")
    L.append("  }")
    L.append("  return false;")
    L.append("}")
    L.append("")
    L.append("const char* to_string(Type t) {")
    L.append("  switch (t) {")
    for p in d["packet"]:
        L.append(f'    case Type::{snake(p["name"])}: return "{p["name"]}";')
    L.append("  }")
    L.append('  return "?";')
    L.append("}")
    L.append("")
    L.append("bool type_from_name(const char* name, Type* out) {")
    L.append("  static constexpr struct {")
    L.append("    const char* name;")
    L.append("    Type type;")
    L.append("  } kNames[] = {")
    for p in d["packet"]:
        L.append(f'      {{"{p["name"]}", Type::{snake(p["name"])}}},')
    L.append("  };")
    L.append("  for (const auto& n : kNames) {")
    L.append("    if (strcasecmp(n.name, name) == 0) {")
    L.append("      *out = n.type;")
    L.append("      return true;")
    L.append("    }")
    L.append("  }")
    L.append("  return false;")
    L.append("}")
    L.append("")
    for e in enums.values():
        L.append(f"const char* to_string({e['name']} v) {{")
        L.append("  switch (v) {")
        for v in e["values"]:
            L.append(f'    case {e["name"]}::{v["name"]}: return "{v["name"]}";')
        L.append("  }")
        L.append('  return "?";')
        L.append("}")
        L.append("")
    for r in records.values():
        L.append(f"{r['name']} {r['name']}::load(const uint8_t* at) {{")
        L.append(f"  {r['name']} r;")
        L.extend(["  " + s for s in load_code(r["fields"], "at", "r", enums)])
        L.append("  return r;")
        L.append("}")
        L.append("")
        L.append(f"void {r['name']}::store(uint8_t* at) const {{")
        L.extend(["  " + s for s in store_code(r["fields"], "at", "(*this)")])
        L.append("}")
        L.append("")

    def emit(sname, fields, type_expr, flags_expr, side_name, check_dir, with_type_param=False):
        fixed, var, most = layout(fields, records)
        # encode
        pn = "p" if fields else "/*p*/"
        if with_type_param:
            L.append(f"uint32_t encode(const {sname}& {pn}, uint8_t request_type, uint32_t seq, uint8_t flags, uint8_t* out,")
            L.append("                uint32_t out_bytes) {")
        else:
            L.append(f"uint32_t encode(const {sname}& {pn}, uint32_t seq, uint8_t flags, uint8_t* out, uint32_t out_bytes) {{")
        L.append(f"  uint32_t payload = {fixed};")
        if var is not None:
            if var["type"] == "bytes":
                L.append(f"  if (p.{var['name']}.size > {var['max']}u) return 0;")
                L.append(f"  payload += p.{var['name']}.size;")
            else:
                rb = records[var["record"]]["bytes"]
                L.append(f"  if (p.{var['name']}.count > {var['max']}u) return 0;")
                L.append(f"  payload += p.{var['name']}.count * {rb}u;")
        L.append("  if (out_bytes < kHeaderBytes + payload + kCrcBytes) return 0;")
        if fixed:
            L.append("  uint8_t* b = out + kHeaderBytes;")
            L.extend(["  " + s for s in store_code(fields, "b", "p")])
        if var is not None:
            src = f"p.{var['name']}.data"
            n = f"p.{var['name']}.size" if var["type"] == "bytes" else f"p.{var['name']}.count * {records[var['record']]['bytes']}u"
            L.append(f"  if ({n} != 0) std::memcpy(out + kHeaderBytes + {fixed}, {src}, {n});")
        tx = "request_type" if with_type_param else f"static_cast<uint8_t>({type_expr})"
        L.append(f"  return seal_frame(out, {tx}, static_cast<uint8_t>(flags | {flags_expr}), seq, payload);")
        L.append("}")
        L.append("")
        # decode
        L.append(f"bool decode(const Frame& f, {sname}* out, Fault* why) {{")
        L.append(f"  if (!{check_dir}) return false;")
        if fields:
            L.append("  const uint8_t* b = f.payload;")
        L.extend(["  " + s for s in enum_checks(fields, "b", enums, side_name)])
        L.append(f"  {sname} p;")
        L.extend(["  " + s for s in load_code(fields, "b", "p", enums)])
        if var is not None:
            if var["type"] == "bytes":
                L.append(f"  p.{var['name']}.data = b + {fixed};")
                L.append(f"  p.{var['name']}.size = f.payload_bytes - {fixed}u;")
            else:
                rb = records[var["record"]]["bytes"]
                L.append(f"  p.{var['name']}.data = b + {fixed};")
                L.append(f"  p.{var['name']}.count = (f.payload_bytes - {fixed}u) / {rb}u;")
        L.append("  *out = p;")
        L.append("  return true;")
        L.append("}")
        L.append("")

    for p in d["packet"]:
        c = camel(p["name"])
        t = f"Type::{snake(p['name'])}"
        emit(f"{c}Request", p["request"], t, "0", f"{p['name']} request",
             f"expect(f, {t}, Direction::request, why)")
        emit(f"{c}Reply", p["reply"], t, "kFlagReply", f"{p['name']} reply",
             f"expect(f, {t}, Direction::reply, why)")
    emit("ErrorReply", d["error"]["fields"], None, "kFlagReply | kFlagError", "error reply",
         "expect_error(f, why)", with_type_param=True)

    # Length rules, one table.
    L.append("const Shape* shape_of(uint8_t type, Direction dir) {")
    L.append("  static constexpr Shape kShapes[][2] = {")
    for p in d["packet"]:
        row = []
        for side in ("request", "reply"):
            fixed, var, most = layout(p[side], records)
            unit = 0 if var is None else (1 if var["type"] == "bytes" else records[var["record"]]["bytes"])
            vmax = 0 if var is None else var["max"]
            row.append(f"{{{fixed}, {unit}, {vmax}}}")
        L.append(f"      {{{', '.join(row)}}},  // {p['name']}")
    L.append("  };")
    L.append("  switch (type) {")
    for i, p in enumerate(d["packet"]):
        L.append(f"    case {p['code']}: return &kShapes[{i}][dir == Direction::reply];")
    L.append("  }")
    L.append("  return nullptr;")
    L.append("}")
    L.append("")
    fixed, var, most = layout(d["error"]["fields"], records)
    L.append(f"const Shape kErrorShape = {{{fixed}, 1, {var['max'] if var else 0}}};")
    L.append("")

    L.append("uint32_t format_payload(const Frame& f, char* out, uint32_t len, uint32_t out_bytes) {")
    L.append("  Printer o{out, len, out_bytes};")
    L.append("  Fault why;")
    L.append("  if (f.is_error()) {")
    L.append("    ErrorReply p;")
    L.append("    if (!decode(f, &p, &why)) return o.fault(why);")
    L.extend(["    " + s for s in format_code(d["error"]["fields"], "p", records, enums)])
    L.append("    return o.len;")
    L.append("  }")
    L.append("  switch (f.type) {")
    for p in d["packet"]:
        c = camel(p["name"])
        L.append(f"    case {p['code']}:")
        L.append("      if (f.is_reply()) {")
        L.append(f"        {c}Reply p;")
        L.append("        if (!decode(f, &p, &why)) return o.fault(why);")
        body = format_code(p["reply"], "p", records, enums)
        L.extend(["        " + s for s in body])
        L.append("      } else {")
        L.append(f"        {c}Request p;")
        L.append("        if (!decode(f, &p, &why)) return o.fault(why);")
        body = format_code(p["request"], "p", records, enums)
        L.extend(["        " + s for s in body])
        L.append("      }")
        L.append("      return o.len;")
    L.append("  }")
    L.append("  return o.len;")
    L.append("}")
    L.append("")
    L.append("}  // namespace wire")
    return "\n".join(L) + "\n"


# --------------------------------------------------------------------------
# Markdown


def md_fields(fields, records, enums):
    L = ["| offset | field | type | meaning |", "|---:|---|---|---|"]
    off = 0
    for f in fields:
        t = f["type"]
        if t in FIXED:
            ty = t + (f" ({f['enum']})" if "enum" in f else "")
        elif t == "str":
            ty = f"char[{f['bytes']}]"
        elif t == "bytes":
            ty = f"u8[0..{f['max']}]"
        else:
            ty = f"{f['record']}[0..{f['max']}]"
        L.append(f"| {off} | `{f['name']}` | {ty} | {f['doc']} |")
        off += field_bytes(f, records)
    return L


def gen_doc(d, enums, records):
    fr = d["frame"]
    L = [f"# {d['title']}", "",
         "Generated by `wire/gen_wire.py` from `wire/packets.toml` (the one description",
         "the encoder, decoder and printer in `wire/` come from); edit the description and run",
         "`cmake --build build --target regen_wire_docs`.", ""]
    L.extend(["## Frames", "", fr["doc"].strip(), ""])
    L.extend(["| offset | field | type | value |", "|---:|---|---|---|",
          f"| 0 | magic | u16 | 0x{fr['magic']:04X} |",
          f"| 2 | version | u8 | {fr['version']} |",
          "| 3 | type | u8 | a packet code below |",
          "| 4 | flags | u8 | the bits below; others 0 |",
          "| 5 | reserved | u8 | 0 |",
          f"| 6 | payload length | u16 | 0..{fr['max_payload']} |",
          "| 8 | sequence number | u32 | see the rules |",
          "| 12 | payload | | per type and direction |",
          "| 12 + length | CRC-32 | u32 | over bytes 0 .. 12 + length - 1 |", ""])
    L.extend(["### Flags", "", "| bit | flag | meaning |", "|---:|---|---|"])
    for fl in d["flag"]:
        L.append(f"| {fl['bit']} | `{fl['name']}` | {fl['doc']} |")
    L.extend(["", "## Rules", "", d["rules"]["doc"].strip(), ""])
    L.extend(["## Packets", "", "| code | type | request payload | reply payload | what |", "|---:|---|---|---|---|"])

    def size(fields):
        fixed, var, most = layout(fields, records)
        return str(fixed) if var is None else f"{fixed}..{most}"
    for p in d["packet"]:
        L.append(f"| {p['code']} | {p['name']} | {size(p['request'])} | {size(p['reply'])} | {summary(p['doc'])}. |")
    L.append("")
    for p in d["packet"]:
        L.extend([f"### {p['name']} ({p['code']})", "", p["doc"], ""])
        for side in ("request", "reply"):
            L.append(f"{side.capitalize()} payload:" + (" empty." if not p[side] else ""))
            L.append("")
            if p[side]:
                L.extend(md_fields(p[side], records, enums))
                L.append("")
    L.extend(["## Error reply", "", d["error"]["doc"], ""])
    L.extend(md_fields(d["error"]["fields"], records, enums))
    L.append("")
    L.extend(["## Records", ""])
    for r in records.values():
        L.extend([f"### {r['name']} ({r['bytes']} bytes)", "", r["doc"], ""])
        L.extend(md_fields(r["fields"], records, enums))
        L.append("")
    L.extend(["## Value lists", ""])
    for e in enums.values():
        L.extend([f"### {e['name']}", "", e["doc"], "", "| value | name | meaning |", "|---:|---|---|"])
        for i, v in enumerate(e["values"]):
            L.append(f"| {e.get('first', 0) + i} | `{v['name']}` | {v['doc']} |")
        L.append("")
    return "\n".join(L).rstrip() + "\n"


def write_atomic(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or ".", prefix=".gen_wire.")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("description", help="wire/packets.toml")
    ap.add_argument("--include-dir", required=True, help="where wire/packets.h goes")
    ap.add_argument("--source", required=True, help="the generated packets.cpp")
    ap.add_argument("--doc", required=True, help="the generated WIRE.md")
    a = ap.parse_args()
    try:
        d, enums, records = load(a.description)
    except (DescriptionError, KeyError, tomllib.TOMLDecodeError) as e:
        print(f"gen_wire.py: {a.description}: {e}", file=sys.stderr)
        return 1
    write_atomic(os.path.join(a.include_dir, "wire", "packets.h"), gen_header(d, enums, records))
    write_atomic(a.source, gen_source(d, enums, records))
    write_atomic(a.doc, gen_doc(d, enums, records))
    return 0


if __name__ == "__main__":
    sys.exit(main())
