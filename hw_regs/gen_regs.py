#!/usr/bin/env python3
"""Register-map generator: one TOML description per device in, three views out.

  <dev>_regs.h        offsets, typed fields, enums, access, reset values
                      (driver and model; firmware-safe, no tables)
  <dev>_regs_table.h  the decode table the model and the tests walk
  <dev>.md            the reference page for docs/registers/

The generator is the only place that knows the description's schema, and it
refuses a description that could make the model and the driver disagree:
overlapping or out-of-range fields, overlapping or misaligned registers,
reset values or enums that do not fit their field.
"""
import argparse
import os
import sys
import tempfile
import tomllib

ACCESS = ("RO", "RW", "WO", "W1C")


class DescriptionError(Exception):
    pass


def fail(where, msg):
    raise DescriptionError(f"{where}: {msg}")


def need(where, d, keys):
    for k in keys:
        if k not in d:
            fail(where, f"has no '{k}'")


def check_fields(where, fields, enums):
    used = 0
    reset = 0
    for f in fields:
        need(f"{where}.{f.get('name', '?')}", f, ("name", "lsb", "width", "doc"))
        fw = f"{where}.{f['name']}"
        lsb, width = f["lsb"], f["width"]
        if width < 1 or lsb < 0 or lsb + width > 32:
            fail(fw, f"bits [{lsb + width - 1}:{lsb}] fall outside the 32-bit word")
        mask = ((1 << width) - 1) << lsb
        if used & mask:
            fail(fw, f"overlaps another field (mask 0x{mask:08X}, used 0x{used:08X})")
        used |= mask
        r = f.get("reset", 0)
        if r < 0 or r >= (1 << width):
            fail(fw, f"reset value {r} does not fit {width} bits")
        if "enum" in f:
            e = f["enum"]
            if e not in enums:
                fail(fw, f"unknown enum {e}")
            if len(enums[e]["values"]) > (1 << width):
                fail(fw, f"enum {e} has {len(enums[e]['values'])} values, more than {width} bits hold")
            if r >= len(enums[e]["values"]):
                fail(fw, f"reset value {r} is not a value of enum {e}")
        reset |= r << lsb
    return used, reset


def expand(desc):
    """Flatten plain registers, register arrays and counters into one list of
    instances with absolute offsets; arrays keep their template for the header."""
    enums = desc.get("enums", {})
    window = desc["device"]["window"]
    regs = []
    templates = []
    for r in desc.get("reg", []):
        regs.append(dict(r, kind="reg"))
    for a in desc.get("array", []):
        names = a.get("instance_names") or [str(i) for i in range(a["count"])]
        if len(names) != a["count"]:
            fail(a["name"], "instance_names does not match count")
        for t in a["reg"]:
            templates.append(dict(t, array=a))
            for i in range(a["count"]):
                regs.append(dict(t, kind="reg", name=f"{a['name']}{names[i]}_{t['name']}",
                                 offset=a["offset"] + i * a["stride"] + t["offset"], in_array=True))
    counters = []
    for c in desc.get("counter", []):
        if len(c["names"]) != len(c["docs"]):
            fail("counter", "names and docs differ in length")
        for i, (n, d) in enumerate(zip(c["names"], c["docs"])):
            base = c["offset"] + 8 * i
            counters.append((n, base, d))
            for half, off in (("LO", base), ("HI", base + 4)):
                regs.append({"kind": "reg", "name": f"{n}_{half}", "offset": off, "access": "RO",
                             "doc": f"{d} Bits {'31:0' if half == 'LO' else '63:32'}; reading LO latches HI.",
                             "fields": [{"name": "VALUE", "lsb": 0, "width": 32, "reset": 0, "doc": "Count."}],
                             "counter": n})
    seen = {}
    for r in regs:
        need(r.get("name", "register"), r, ("name", "offset", "access", "doc", "fields"))
        w = r["name"]
        if r.get("vb") and r["access"] != "RW":
            fail(w, f"vb = true needs access RW, not {r['access']}")
        if r["access"] not in ACCESS:
            fail(w, f"access {r['access']} is not one of {ACCESS}")
        off = r["offset"]
        if off % 4 or off < 0 or off + 4 > window:
            fail(w, f"offset 0x{off:X} is misaligned or outside the 0x{window:X}-byte window")
        if off in seen:
            fail(w, f"offset 0x{off:X} already used by {seen[off]}")
        seen[off] = w
        r["used"], r["reset"] = check_fields(w, r["fields"], enums)
        r["self_clear"] = sum(((1 << f["width"]) - 1) << f["lsb"] for f in r["fields"] if f.get("self_clear"))
    for t in templates:
        t["used"], t["reset"] = check_fields(t["array"]["name"] + "_" + t["name"], t["fields"], enums)
    words = []
    for wd in desc.get("word", []):
        wd = dict(wd)
        wd["used"], wd["reset"] = check_fields(wd["name"], wd["fields"], enums)
        words.append(wd)
    regs.sort(key=lambda r: r["offset"])
    # The device id is the reset value of the register field that reads it,
    # so the constant the driver compares against cannot drift from the map.
    dev = desc["device"]
    reg_name, field_name = dev["id_field"].split(".")
    by_name = {r["name"]: r for r in regs}
    if reg_name not in by_name or not any(f["name"] == field_name for f in by_name[reg_name]["fields"]):
        fail("device.id_field", f"{dev['id_field']} names no register field")
    dev["id"] = next(f.get("reset", 0) for f in by_name[reg_name]["fields"] if f["name"] == field_name)
    return enums, regs, templates, counters, words


def field_decl(f):
    t = f.get("enum", "uint32_t")
    return f"inline constexpr Field<{t}> {f['name']}{{{f['lsb']}, {f['width']}}};"


def gen_header(desc, enums, regs, templates, counters, words, src):
    dev = desc["device"]
    ns = dev["name"]
    o = [f"// Generated by hw_regs/gen_regs.py from {src}. Do not edit: change the description.",
         "#pragma once", "", "#include <cstdint>", "", '#include "hw_regs/field.h"', "",
         f"namespace hw::{ns} {{", "",
         f"inline constexpr uint32_t kWindowBytes = 0x{dev['window']:X};",
         f"inline constexpr uint32_t kDeviceId = 0x{dev['id']:X};", ""]
    for c in desc.get("constant", []):
        o.append(f"// {c['doc']}")
        o.append(f"inline constexpr uint32_t {c['name']} = {c['value']};")
    if desc.get("constant"):
        o.append("")
    for en, e in enums.items():
        o.append(f"// {e['doc']}")
        o.append(f"enum class {en} : uint32_t {{")
        o += [f"  {v} = {i}," for i, v in enumerate(e["values"])]
        o.append("};")
        o.append(f"inline constexpr uint32_t k{en}Count = {len(e['values'])};")
        o.append(f"constexpr const char* to_string({en} v) {{")
        o.append(f"  constexpr const char* kNames[] = {{{', '.join(chr(34) + v + chr(34) for v in e['values'])}}};")
        o.append(f"  const auto i = static_cast<uint32_t>(v);")
        o.append(f'  return i < k{en}Count ? kNames[i] : "?";')
        o.append("}")
        o.append("")
    for t in templates:
        a = t["array"]
        name = f"{a['name']}_{t['name']}"
        o.append(f"// {t['doc']} ({a['doc']})")
        o.append(f"namespace {name} {{")
        o.append(f"inline constexpr uint32_t kCount = {a['count']};")
        o.append(f"inline constexpr uint32_t kStride = 0x{a['stride']:X};")
        o.append(f"constexpr uint32_t offset(uint32_t i) {{ return 0x{a['offset'] + t['offset']:X}u + i * kStride; }}")
        o.append(f"inline constexpr uint32_t kReset = 0x{t['reset']:08X};")
        o.append(f"inline constexpr Access kAccess = Access::{t['access']};")
        o += [field_decl(f) for f in t["fields"]]
        o.append(f"}}  // namespace {name}")
        o.append("")
    for r in regs:
        if "counter" in r or r.get("in_array"):
            continue  # declared once above as an array template, or as Counter
        o.append(f"// {r['doc']}")
        o.append(f"namespace {r['name']} {{")
        o.append(f"inline constexpr uint32_t kOffset = 0x{r['offset']:03X};")
        o.append(f"inline constexpr uint32_t kReset = 0x{r['reset']:08X};")
        o.append(f"inline constexpr Access kAccess = Access::{r['access']};")
        o += [field_decl(f) for f in r["fields"]]
        o.append(f"}}  // namespace {r['name']}")
        o.append("")
    if counters:
        o.append("// 64-bit performance counters, LO word at offset_lo(c), HI word 4 bytes above.")
        o.append("enum class Counter : uint32_t {")
        o += [f"  {n} = {i}," for i, (n, _, _) in enumerate(counters)]
        o.append("};")
        o.append(f"inline constexpr uint32_t kCounterCount = {len(counters)};")
        o.append(f"constexpr uint32_t counter_offset_lo(Counter c) {{ return 0x{counters[0][1]:X}u + 8u * static_cast<uint32_t>(c); }}")
        o.append("constexpr const char* to_string(Counter c) {")
        o.append(f"  constexpr const char* kNames[] = {{{', '.join(chr(34) + n + chr(34) for n, _, _ in counters)}}};")
        o.append("  const auto i = static_cast<uint32_t>(c);")
        o.append('  return i < kCounterCount ? kNames[i] : "?";')
        o.append("}")
        o.append("")
    for w in words:
        o.append(f"// {w['doc']}")
        o.append(f"namespace {w['name']} {{")
        o.append(f"inline constexpr uint32_t kReset = 0x{w['reset']:08X};")
        o += [field_decl(f) for f in w["fields"]]
        o.append(f"}}  // namespace {w['name']}")
        o.append("")
    if "map" in desc:
        m = desc["map"]
        o.append("// Board address map.")
        o.append("namespace map {")
        o.append(f"inline constexpr uint32_t kGmemBase = 0x{m['gmem_base']:08X};")
        o.append(f"inline constexpr uint32_t kGmemDefaultBytes = 0x{m['gmem_default_bytes']:08X};")
        o.append(f"inline constexpr uint32_t kGmemMaxBytes = 0x{m['gmem_max_bytes']:08X};")
        for win in m["windows"]:
            o.append(f"inline constexpr uint32_t k{win['name'].capitalize()}Base = 0x{win['base']:08X};  // {win['doc']}")
        o.append(f"inline constexpr uint32_t kWindowCount = {len(m['windows'])};")
        o.append("}  // namespace map")
        o.append("")
    o.append(f"}}  // namespace hw::{ns}")
    return "\n".join(o) + "\n"


def gen_table(desc, enums, regs, counters, src):
    ns = desc["device"]["name"]
    o = [f"// Generated by hw_regs/gen_regs.py from {src}. Do not edit: change the description.",
         "// The decode table: every register instance of the window, in offset order.",
         "#pragma once", "", f'#include "hw_regs/{ns}_regs.h"', "", f"namespace hw::{ns} {{", "",
         "inline constexpr RegInfo kRegisters[] = {"]
    for r in regs:
        o.append(f'  {{"{r["name"]}", 0x{r["offset"]:03X}, Access::{r["access"]}, 0x{r["reset"]:08X}, '
                 f'0x{r["used"]:08X}, 0x{r["self_clear"]:08X}, {"true" if r.get("vb") else "false"}}},')
    o.append("};")
    o.append(f"inline constexpr uint32_t kRegisterCount = {len(regs)};")
    o.append("")
    o.append("")
    o.append(f"}}  // namespace hw::{ns}")
    return "\n".join(o) + "\n"


def bits(f):
    hi = f["lsb"] + f["width"] - 1
    return f"{hi}" if f["width"] == 1 else f"{hi}:{f['lsb']}"


def gen_doc(desc, enums, regs, words, src):
    dev = desc["device"]
    o = [f"# {dev['title']}", "",
         f"Generated from `hw_regs/{os.path.basename(src)}` by `hw_regs/gen_regs.py`; the build checks this page",
         "against the description (`ctest -R register_docs`), so edit the description, then run",
         "`cmake --build build --target regen_register_docs`.", "",
         f"Window size: 0x{dev['window']:X} bytes. Access: RO read-only, RW read/write, WO write-only (reads 0),",
         "W1C write 1 to clear. *VB* marks registers a STATE packet inside a vertex buffer may write.", ""]
    if "map" in desc:
        m = desc["map"]
        o += ["## Address map", "", "| base | size | what |", "|---|---|---|",
              f"| 0x{m['gmem_base']:08X} | {m['gmem_default_bytes'] >> 20} MiB default, up to 0x{m['gmem_max_bytes']:08X} bytes | graphics memory |"]
        o += [f"| 0x{w['base']:08X} | 0x{dev['window']:X} | {w['name']}: {w['doc']} |" for w in m["windows"]]
        o += ["", "Any other address is a bus error (unmapped); register accesses must be 4-byte aligned",
              "(misaligned); memory accesses past the configured size are out of range.", ""]
    o += ["## Registers", "", "| offset | name | access | reset | VB | description |", "|---|---|---|---|---|---|"]
    for r in regs:
        o.append(f"| 0x{r['offset']:03X} | {r['name']} | {r['access']} | 0x{r['reset']:08X} | "
                 f"{'yes' if r.get('vb') else ''} | {r['doc']} |")
    o.append("")
    shown = set()
    for r in regs:
        key = (tuple((f["name"], f["lsb"], f["width"]) for f in r["fields"]), r["doc"])
        if len(r["fields"]) == 1 and r["fields"][0]["width"] == 32:
            continue
        if key in shown:
            continue
        shown.add(key)
        o += [f"### {r['name']} (0x{r['offset']:03X})", "", r["doc"], "", "| bits | field | reset | description |",
              "|---|---|---|---|"]
        for f in r["fields"]:
            doc = f["doc"] + (f" Enum `{f['enum']}`." if "enum" in f else "") + (" Self-clearing." if f.get("self_clear") else "")
            o.append(f"| {bits(f)} | {f['name']} | {f.get('reset', 0)} | {doc} |")
        o.append("")
    if words:
        o += ["## Vertex-buffer packet words", ""]
        for w in words:
            o += [f"### {w['name']}", "", w["doc"], "", "| bits | field | value/reset | description |", "|---|---|---|---|"]
            o += [f"| {bits(f)} | {f['name']} | 0x{f.get('reset', 0):X} | {f['doc']} |" for f in w["fields"]]
            o.append("")
    if enums:
        o += ["## Enums", ""]
        for en, e in enums.items():
            o.append(f"- **{en}**: {e['doc']} " + ", ".join(f"{i} {v}" for i, v in enumerate(e["values"])))
        o.append("")
    return "\n".join(o)


def write_atomic(path, text):
    d = os.path.dirname(path) or "."
    os.makedirs(d, exist_ok=True)
    if os.path.exists(path):
        with open(path) as f:
            if f.read() == text:
                return  # keep the timestamp so dependants do not rebuild
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".gen_")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o644)  # mkstemp makes 0600; generated files are for everyone to read
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("description", help="device description (.toml)")
    ap.add_argument("--include-dir", required=True, help="where hw_regs/<dev>_regs*.h go")
    ap.add_argument("--doc", required=True, help="path of the generated Markdown page")
    a = ap.parse_args()
    with open(a.description, "rb") as f:
        desc = tomllib.load(f)
    src = "hw_regs/" + os.path.basename(a.description)
    try:
        enums, regs, templates, counters, words = expand(desc)
    except DescriptionError as e:
        print(f"{a.description}: {e}", file=sys.stderr)
        return 1
    ns = desc["device"]["name"]
    write_atomic(os.path.join(a.include_dir, "hw_regs", f"{ns}_regs.h"),
                 gen_header(desc, enums, regs, templates, counters, words, src))
    write_atomic(os.path.join(a.include_dir, "hw_regs", f"{ns}_regs_table.h"),
                 gen_table(desc, enums, regs, counters, src))
    write_atomic(a.doc, gen_doc(desc, enums, regs, words, a.description))
    return 0


if __name__ == "__main__":
    sys.exit(main())
