#!/usr/bin/env bash
# Footprint of the shared libraries an application loads: the stripped sizes
# of libGLESv1_CM.so.1 + libEGL.so.1 on this host (x86-64 until the ARM cross
# build of issue 5), built twice: as Release, and as the embedded target is
# configured (EMDAVID_SIZE_OPT: -Os, a section per function, --gc-sections).
# For the size build it also splits the code and data the linker kept by
# component (linker map), because the in-process back end links the emulated
# board (host_emu + emdavid_model) into libGLESv1_CM: on the target the board
# is hardware and only gles_api + ddi + links ship. JSON on stdout.
#
#   tools/footprint.sh [BUILD_ROOT]    default: build-footprint (two build dirs in it)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
root=${1:-$here/build-footprint}
jobs=${FOOTPRINT_JOBS:-2}
declare -A opts=([release]="" [size]="-DEMDAVID_SIZE_OPT=ON")
mkdir -p "$root"
for cfg in release size; do
  cmake -S "$here" -B "$root/$cfg" -DCMAKE_BUILD_TYPE=Release -DEMDAVID_TESTS=OFF -DEMDAVID_BENCH=OFF \
        ${opts[$cfg]} > "$root/$cfg.configure.log" 2>&1 || { cat "$root/$cfg.configure.log" >&2; exit 1; }
  cmake --build "$root/$cfg" --target emdavid_libgles emdavid_libegl -j"$jobs" > "$root/$cfg.build.log" 2>&1 ||
    { tail -30 "$root/$cfg.build.log" >&2; exit 1; }
  for lib in libGLESv1_CM.so.1 libEGL.so.1; do
    strip --strip-all -o "$root/$cfg/lib/$lib.stripped" "$root/$cfg/lib/$lib"
  done
done
python3 - "$root" <<'PY'
import json, os, re, sys
root = sys.argv[1]
def size(cfg, lib):
    return os.path.getsize(f"{root}/{cfg}/lib/{lib}.stripped")
out = {"arch": os.uname().machine, "goal_bytes": 250 * 1024}
for cfg, what in (("release", "Release (-O3)"), ("size", "EMDAVID_SIZE_OPT (-Os, function sections, --gc-sections)")):
    gles, egl = size(cfg, "libGLESv1_CM.so.1"), size(cfg, "libEGL.so.1")
    out[cfg] = {"config": what, "libGLESv1_CM.so.1": gles, "libEGL.so.1": egl, "total": gles + egl}
# Bytes of the input sections the linker kept in the file, per static library.
kept = {}
# An input section is " .name 0xADDR 0xSIZE object", or its name alone on a
# line when it is long, followed by "  0xADDR 0xSIZE object".
section = re.compile(r"^ (\.[\w.$@-]+)?\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+)$")
name_only = re.compile(r"^ (\.[\w.$@-]+)$")
current, pending = None, None
for line in open(f"{root}/size/lib/GLESv1_CM.map"):
    line = line.rstrip("\n")
    if line.startswith("Discarded input sections"):
        current = "discarded"
    elif line.startswith("Linker script and memory map"):
        current = "kept"
    if current != "kept":
        continue
    n = name_only.match(line)
    if n:
        pending = n.group(1)
        continue
    m = section.match(line)
    name, pending = (m.group(1) or pending) if m else None, None
    # Only what occupies the file: not debug info, not zero-filled data.
    if not m or not name or name.startswith((".debug", ".comment", ".note", ".gnu_debug", ".bss", ".tbss")):
        continue
    obj = m.group(3)
    lib = re.search(r"lib(\w+)\.a\(", obj)
    name = lib.group(1) if lib else ("libstdc++/libc/crt" if "/usr/" in obj else os.path.basename(obj))
    kept[name] = kept.get(name, 0) + int(m.group(2), 16)
board = sum(v for k, v in kept.items() if k in ("host_emu", "emdavid_model"))
driver = sum(v for k, v in kept.items() if k in ("emdavid_gl", "emdavid_gles", "ddi", "links"))
out["size"]["kept_bytes_by_component"] = dict(sorted(kept.items(), key=lambda kv: -kv[1]))
out["size"]["driver_bytes"] = driver
out["size"]["emulated_board_bytes"] = board
out["size"]["target_estimate_total"] = out["size"]["total"] - board
out["size"]["meets_goal_on_target"] = out["size"]["target_estimate_total"] <= out["goal_bytes"]
print(json.dumps(out, indent=2))
PY
