#!/usr/bin/env bash
# Footprint of what an application loads and of the apps themselves: the
# stripped sizes (and `size` text/data/bss) of libGLESv1_CM.so.1, libEGL.so.1
# and each demo app, for the build host or a cross target, built twice: as
# Release, and as the embedded target is configured (EMDAVID_SIZE_OPT: -Os, a
# section per function and object, --gc-sections). From the link maps it
# splits what the linker kept: libGLESv1_CM of the size build by component
# (the in-process back end links the emulated board, host_emu +
# emdavid_model, into it; on a board the emulator is the hardware), and each
# app into Draco's decoder, the compiled-in assets, the app's own code, the
# runtime and the dynamic linking tables. A third build measures what ships
# on the board: the size build with EMDAVID_LINK_INPROC=OFF (gles_api + ddi +
# links + wire, no emulator), its two libraries and the `size` totals of
# those static libraries. JSON on stdout, progress on stderr.
#
#   tools/footprint.sh [--arch native|armel|arm64] [BUILD_ROOT]
#     default BUILD_ROOT: build-footprint (native) or build-footprint-ARCH;
#     three build trees in it (release/, size/, target/). FOOTPRINT_JOBS=N (default 2).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
arch=native root=
while (($#)); do
  case $1 in
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --arch) arch=${2:?--arch needs native, armel or arm64}; shift 2 ;;
    -*) echo "footprint.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) root=$1; shift ;;
  esac
done
case $arch in
  native) triple= ; cross=() ;;
  armel) triple=arm-linux-gnueabi ;;
  arm64) triple=aarch64-linux-gnu ;;
  *) echo "footprint.sh: unknown --arch '$arch' (native, armel or arm64)" >&2; exit 2 ;;
esac
if [[ -n $triple ]]; then
  # As tools/cross-build.sh configures a cross tree: no host-only parts.
  cross=(-DCMAKE_TOOLCHAIN_FILE="$here/cmake/toolchains/$triple.cmake" -DEMDAVID_SVE=OFF)
  strip=$triple-strip size=$triple-size
  root=${root:-$here/build-footprint-$arch}
else
  strip=strip size=size
  root=${root:-$here/build-footprint}
fi
jobs=${FOOTPRINT_JOBS:-2}
# target: the size build as it ships on the board's CPU, without the
# in-process board (EMDAVID_LINK_INPROC=OFF) and without apps or tools.
declare -A opts=([release]="" [size]="-DEMDAVID_SIZE_OPT=ON"
                 [target]="-DEMDAVID_SIZE_OPT=ON -DEMDAVID_LINK_INPROC=OFF -DEMDAVID_PROGRAMS=OFF")
mkdir -p "$root"
for cfg in release size target; do
  echo "footprint: $arch $cfg: configure + build in $root/$cfg ($(date -u +%T))" >&2
  # Every executable's link map goes to maps/ (GNU ld: -Map=DIR/ writes
  # DIR/<output>.map), so the apps are split by component like the library.
  mkdir -p "$root/$cfg/maps"
  cmake -S "$here" -B "$root/$cfg" -G "Unix Makefiles" -DCMAKE_BUILD_TYPE=Release \
        -DEMDAVID_TESTS=OFF -DEMDAVID_BENCH=OFF -DCMAKE_EXE_LINKER_FLAGS="-Wl,-Map=$root/$cfg/maps/" \
        "${cross[@]}" ${opts[$cfg]} > "$root/$cfg.configure.log" 2>&1 || { cat "$root/$cfg.configure.log" >&2; exit 1; }
  # The two libraries, and the demo apps (apps/: its directory target, which
  # builds what they link) where the configuration has them; not the CLIs.
  { cmake --build "$root/$cfg" -j"$jobs" --target emdavid_libgles emdavid_libegl &&
    { [[ ! -d $root/$cfg/apps ]] || make -C "$root/$cfg/apps" -j"$jobs"; }; } > "$root/$cfg.build.log" 2>&1 ||
    { tail -30 "$root/$cfg.build.log" >&2; exit 1; }
  rm -rf "$root/$cfg/stripped" && mkdir -p "$root/$cfg/stripped"
  for f in "$root/$cfg"/lib/libGLESv1_CM.so.1 "$root/$cfg"/lib/libEGL.so.1 "$root/$cfg"/apps/emdavid-*; do
    [[ -x $f || $f == *.so.1 ]] && "$strip" --strip-all -o "$root/$cfg/stripped/$(basename "$f")" "$f"
  done
done
python3 - "$root" "$arch" "$size" <<'PY'
import glob, json, os, re, subprocess, sys
root, arch, size_tool = sys.argv[1:]

def berkeley(*files):
    """text/data/bss of each file (`size` Berkeley format); for an archive, the total of its members."""
    out = subprocess.run([size_tool, "-t", *files], capture_output=True, text=True, check=True).stdout
    t, d, b = (int(x) for x in out.strip().splitlines()[-1].split()[:3])
    return {"text": t, "data": d, "bss": b}

def stripped(cfg):
    files = sorted(glob.glob(f"{root}/{cfg}/stripped/*"))
    return {os.path.basename(f): {"file_bytes": os.path.getsize(f), **berkeley(f)} for f in files}

out = {"arch": arch if arch != "native" else os.uname().machine, "goal_bytes": 250 * 1024}
for cfg, what in (("release", "Release (-O3)"), ("size", "EMDAVID_SIZE_OPT (-Os, function sections, --gc-sections)"),
                  ("target", "EMDAVID_SIZE_OPT, EMDAVID_LINK_INPROC=OFF: what ships on the board's CPU")):
    files = stripped(cfg)
    libs = {k: v for k, v in files.items() if k.startswith("lib")}
    out[cfg] = {"config": what, "libraries": libs, "apps": {k: v for k, v in files.items() if k not in libs},
                "libraries_total_bytes": sum(v["file_bytes"] for v in libs.values())}
# The target-side static libraries as compiled (every object, before the
# link keeps what is reached): GL, EGL, driver, links, wire.
target_archives = {"emdavid_gl": "gles_api", "emdavid_gles": "gles_api", "ddi": "ddi", "links": "links",
                   "emdavid_wire": "wire"}
out["target"]["static_libraries"] = {
    name: berkeley(f"{root}/target/{folder}/lib{name}.a") for name, folder in target_archives.items()}
# The bytes the linker kept, from a GNU ld link map: every input section that
# occupies the file (not debug info, not zero-filled data), with the object
# it came from ("libX.a(member.o)" or a path). Sections the linker makes for
# dynamic linking (symbol tables, PLT, GOT, relocations) name the first
# object of the link, Scrt1.o or crti.o: they are counted on their own.
section = re.compile(r"^ (\.[\w.$@-]+)?\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+)$")
name_only = re.compile(r"^ (\.[\w.$@-]+)$")  # a long name, its address/size/object on the next line
unloaded = (".debug", ".comment", ".note", ".gnu_debug", ".bss", ".tbss", ".ARM.attributes")
dynamic = (".interp", ".hash", ".gnu.hash", ".dynsym", ".dynstr", ".gnu.version", ".rel.", ".rela.", ".plt",
           ".got", ".dynamic")
DYNAMIC = "dynamic linking tables (symbols, PLT, GOT, relocations)"
RUNTIME = "libstdc++/libc/crt"

def kept_sections(map_path):
    current, pending = None, None
    for line in open(map_path):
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
        if m and name and not name.startswith(unloaded):
            yield name, m.group(3), int(m.group(2), 16)

def by_component(map_path, component):
    """Kept bytes per component(section, object), largest first."""
    kept = {}
    for name, obj, n in kept_sections(map_path):
        c = DYNAMIC if name.startswith(dynamic) else component(obj)
        kept[c] = kept.get(c, 0) + n
    return dict(sorted(kept.items(), key=lambda kv: -kv[1]))

def library_of(obj):
    """The static library an object came from, the C/C++ runtime, or the object file."""
    lib = re.search(r"lib([\w+-]+)\.a\(", obj)
    return lib.group(1) if lib else (RUNTIME if obj.startswith("/usr/") else os.path.basename(obj))

# libGLESv1_CM of the size build, per static library: what the emulated board
# (the in-process back end) and the target-side code take.
kept = by_component(f"{root}/size/lib/GLESv1_CM.map", library_of)
board = sum(v for k, v in kept.items() if k in ("host_emu", "emdavid_model", "cachesim"))
driver = sum(v for k, v in kept.items() if k in target_archives)
gles = out["size"]["libraries"]["libGLESv1_CM.so.1"]["file_bytes"]
egl = out["size"]["libraries"]["libEGL.so.1"]["file_bytes"]
out["size"]["kept_bytes_by_component"] = kept
out["size"]["driver_bytes"] = driver
out["size"]["emulated_board_bytes"] = board
out["size"]["estimate_without_board"] = gles + egl - board
out["target"]["kept_bytes_by_component"] = by_component(f"{root}/target/lib/GLESv1_CM.map", library_of)

# Each app: Draco's decoder (libdraco.a), the compiled-in assets (the objects
# of the generated asset sources, asset_<name>.cpp in libemdavid_scenes.a),
# the app's own code (its scene, the frame loop and PNG writer, CRC-32), the
# C/C++ runtime and the dynamic linking tables; the GL itself is in the
# shared libraries above.
ASSET_OBJECT = re.compile(r"\(asset_\w+\.cpp\.o\)$")

def app_component(obj):
    lib = library_of(obj)
    if lib == "draco":
        return "draco_decoder"
    if ASSET_OBJECT.search(obj):
        return "assets"
    return "runtime" if lib == RUNTIME else "app"

for cfg in ("release", "size"):
    for app, sizes in out[cfg]["apps"].items():
        parts = by_component(f"{root}/{cfg}/maps/{app}.map", app_component)
        parts["dynamic_linking"] = parts.pop(DYNAMIC, 0)
        # The rest of the file: ELF and program headers and alignment, less
        # what the linker saved by merging strings and .eh_frame CIEs (the map
        # lists input sizes); a few KB either way. More means the map was
        # read wrong, and the split with it.
        kept = sum(parts.values())
        parts["headers_padding_less_merging"] = sizes["file_bytes"] - kept
        if abs(parts["headers_padding_less_merging"]) > 16384:
            sys.exit(f"footprint: {root}/{cfg}/maps/{app}.map accounts for {kept} B of the {sizes['file_bytes']} B "
                     f"stripped {app}: the link map parser missed or double-counted sections")
        sizes["kept_bytes"] = parts
        sizes["by_library"] = by_component(f"{root}/{cfg}/maps/{app}.map", library_of)
out["target"]["meets_goal"] = out["target"]["libraries_total_bytes"] <= out["goal_bytes"]
print(json.dumps(out, indent=2))
PY
