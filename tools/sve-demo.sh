#!/usr/bin/env bash
# sve-demo.sh [OUT] [--build DIR] [--size WxH] [--frames N] [--scenes "A B ..."] [--no-build]
#
# The simulation and verification environment in one command (docs/VERIFICATION.md):
# for each demo scene (flat_shaded gouraud textured lit_mesh) it
#   1. traces the scene program (sve-scenes, linked like any GLES 1.1 program)
#      under the tracer shim (BUILD/sve/lib) running on Mesa -> OUT/<scene>/trace.svetrace
#      and its text form (sve-dump) -> OUT/<scene>/trace.txt;
#   2. replays it on simDavid with the post-T&L geometry trace and the din
#      memory traces -> OUT/<scene>/simdavid/ (frames PNG + EXR, geometry.txt,
#      memory.{texture,color,depth}.din);
#   3. verifies emDavid against that replay (sve-verify) -> OUT/<scene>/verify/
#      (report.md, report.json, heat maps; bisection of any frame beyond tolerance);
#   4. runs cachesim on the memory traces with emDavid's cache geometry (8 KiB,
#      32 B lines, 2 ways, LRU; write-back, write-allocate) -> OUT/<scene>/cachesim.{txt,json};
# and writes OUT/index.md + OUT/index.json. OUT defaults to out/sve, BUILD to build.
# Builds the tools it needs first (cmake --build BUILD --target ...) unless --no-build.
# Exit status: 0 everything written and every scene within tolerance; 1 written,
# some scene beyond tolerance; 2 a stage failed (its log is named).
set -euo pipefail

out=out/sve build=build size=640x480 frames=3 build_tools=1
scenes="flat_shaded gouraud textured lit_mesh"
while (($#)); do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --no-build) build_tools=0; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "sve-demo: unknown option $1 (--help)" >&2; exit 2 ;;
    *) out=$1; shift ;;
  esac
done
say() { echo "sve-demo: $*" >&2; }
fail() { say "$*"; exit 2; }

[[ -d $build ]] || fail "no build directory '$build' (configure first: cmake -S . -B $build -DCMAKE_BUILD_TYPE=Release)"
if ((build_tools)); then
  say "building the tools in $build"
  cmake --build "$build" -j"$(nproc)" --target sve-scenes sve_tracer_gles sve_tracer_egl sve-dump sve-replay \
    sve-verify cachesim_cli emdavid_libgles emdavid_libegl >"$build/sve-demo-build.log" 2>&1 ||
    fail "build failed; see $build/sve-demo-build.log"
fi
tool() {
  local p="$build/$1"
  [[ -x $p ]] || fail "missing $p (build it, or drop --no-build)"
  echo "$p"
}
scenes_bin=$(tool sve/verify/sve-scenes)
dump_bin=$(tool sve/trace/sve-dump)
replay_bin=$(tool sve/replay/sve-replay)
verify_bin=$(tool sve/verify/sve-verify)
cachesim_bin=$(tool cachesim/cachesim)
[[ -e $build/sve/lib/libGLESv1_CM.so.1 && -e $build/sve/lib/libEGL.so.1 ]] || fail "missing the tracer shim in $build/sve/lib"

mkdir -p "$out"
# One line per scene for the index: name, verify exit status.
results=()
for scene in $scenes; do
  d="$out/$scene"
  mkdir -p "$d"
  say "$scene: tracing ${size}, $frames frames (on Mesa, through the shim)"
  SVE_TRACE="$d/trace.svetrace.tmp" LD_LIBRARY_PATH="$build/sve/lib" EGL_PLATFORM=surfaceless GALLIUM_DRIVER=llvmpipe \
    "$scenes_bin" --scene "$scene" --size "$size" --frames "$frames" >"$d/trace.log" 2>&1 ||
    fail "$scene: tracing failed; see $d/trace.log"
  mv -f "$d/trace.svetrace.tmp" "$d/trace.svetrace"
  "$dump_bin" "$d/trace.svetrace" >"$d/trace.txt.tmp" 2>>"$d/trace.log" || fail "$scene: sve-dump failed; see $d/trace.log"
  mv -f "$d/trace.txt.tmp" "$d/trace.txt"

  say "$scene: replaying on simDavid (geometry and memory traces)"
  mkdir -p "$d/simdavid"
  "$replay_bin" "$d/trace.svetrace" --target simdavid --out "$d/simdavid" --exr --json "$d/simdavid/replay.json" \
    --geometry-trace "$d/simdavid/geometry.txt" --memory-trace "$d/simdavid/memory" >"$d/simdavid/replay.log" 2>&1 ||
    fail "$scene: sve-replay on simdavid failed; see $d/simdavid/replay.log"

  say "$scene: verifying emDavid against simDavid"
  rc=0
  "$verify_bin" "$d/trace.svetrace" --out "$d/verify" --reference-dir "$d/simdavid" --replay "$replay_bin" \
    >"$d/verify.log" 2>&1 || rc=$?
  ((rc <= 1)) || fail "$scene: sve-verify failed (status $rc); see $d/verify.log"
  results+=("$scene $rc")

  say "$scene: cachesim on the memory traces"
  # emDavid's reset geometry for all three caches (hw_regs/emdavid.toml CACHE_n_CFG), comparable with its own counters.
  geometry="size=8k,line=32,assoc=2,repl=lru,write=back,alloc=always"
  "$cachesim_bin" run --quiet --cache "texture:$geometry" --cache "color:$geometry" --cache "depth:$geometry" \
    --json "$d/cachesim.json.tmp" texture="$d/simdavid/memory.texture.din" color="$d/simdavid/memory.color.din" \
    depth="$d/simdavid/memory.depth.din" >"$d/cachesim.txt.tmp" 2>"$d/cachesim.log" ||
    fail "$scene: cachesim failed; see $d/cachesim.log"
  mv -f "$d/cachesim.json.tmp" "$d/cachesim.json"
  mv -f "$d/cachesim.txt.tmp" "$d/cachesim.txt"
done

# The index, from what the stages wrote (the reports are the source of truth).
/usr/bin/env python3 - "$out" "$size" "$frames" "${results[@]}" <<'PY'
import json, os, sys
out, size, frames, results = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
index = {"size": size, "frames": frames, "scenes": []}
md = ["# SVE demo", "", f"Demo scenes at {size}, {frames} frames each: traced on Mesa through the tracer shim, "
      "replayed on simDavid (geometry + memory traces), emDavid verified against simDavid, cachesim on the memory "
      "traces (8 KiB, 32 B lines, 2-way LRU, write-back + allocate; emDavid's cache geometry).", "",
      "| scene | trace | simDavid frames | geometry trace | memory traces | verification | worst PSNR RGB (dB) | cachesim |",
      "|---|---|---|---|---|---|---:|---|"]
for line in results:
    scene, rc = line.split()
    d = os.path.join(out, scene)
    rel = lambda p: os.path.relpath(p, out)
    report = json.load(open(os.path.join(d, "verify", "report.json")))
    replay = json.load(open(os.path.join(d, "simdavid", "replay.json")))
    psnrs = [f["metrics"]["psnr_rgb"] for f in report["frames"]]
    worst = min((p for p in psnrs if p is not None), default=None)
    din = [rel(os.path.join(d, "simdavid", f"memory.{s}.din")) for s in ("texture", "color", "depth")]
    entry = {"scene": scene, "trace": rel(os.path.join(d, "trace.svetrace")), "trace_text": rel(os.path.join(d, "trace.txt")),
             "simdavid_frames": [rel(os.path.join(d, "simdavid", f["png"])) for f in replay["frames"]],
             "geometry_trace": rel(os.path.join(d, "simdavid", "geometry.txt")), "memory_traces": din,
             "verify_report": rel(os.path.join(d, "verify", "report.md")), "within_tolerance": report["frames_ok"],
             "counters_ok": report["counters_ok"], "worst_psnr_rgb": worst,
             "cachesim": rel(os.path.join(d, "cachesim.txt")), "cachesim_json": rel(os.path.join(d, "cachesim.json")),
             "simdavid_speed": replay.get("speed")}
    index["scenes"].append(entry)
    verdict = ("within tolerance" if report["frames_ok"] else "**beyond tolerance**") + \
              ("" if report["counters_ok"] else ", counters beyond their rules")
    md.append(f"| {scene} | [{entry['trace']}]({entry['trace']}) ([text]({entry['trace_text']})) | "
              f"{len(entry['simdavid_frames'])} PNG + EXR | [geometry.txt]({entry['geometry_trace']}) | "
              + " ".join(f"[{os.path.basename(p)}]({p})" for p in din) +
              f" | [{verdict}]({entry['verify_report']}) | {'identical' if worst is None else f'{worst:.2f}'} | "
              f"[text]({entry['cachesim']}) [json]({entry['cachesim_json']}) |")
for name, text in (("index.json", json.dumps(index, indent=2) + "\n"), ("index.md", "\n".join(md) + "\n")):
    tmp = os.path.join(out, name + ".tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(out, name))
PY
say "index in $out/index.md"
for r in "${results[@]}"; do [[ ${r##* } == 0 ]] || exit 1; done
exit 0
