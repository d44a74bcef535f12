#!/usr/bin/env bash
# bisect_real_trace.sh BUILD OUT: the bisection on a real trace. flat_shaded
# (3 draws a frame) is traced for 2 frames; sve-verify compares simDavid with
# simDavid with draw 4 (frame 1's sphere) skipped on the test side
# (sve-replay --perturb-draw), so exactly frame 1 must differ and the
# bisection must name draw 4, a glDraw* call, and a pixel on the sphere.
set -euo pipefail
build=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
SVE_TRACE="$out/flat.svetrace" LD_LIBRARY_PATH="$build/sve/lib" EGL_PLATFORM=surfaceless GALLIUM_DRIVER=llvmpipe \
  "$build/sve/verify/sve-scenes" --scene flat_shaded --size 64x64 --frames 2
rc=0
"$build/sve/verify/sve-verify" "$out/flat.svetrace" --out "$out/verify" --replay "$build/sve/replay/sve-replay" \
  --test-target simdavid --reference-target simdavid --tolerance exact \
  --test-replay-arg=--perturb-draw --test-replay-arg=4 || rc=$?
[[ $rc == 1 ]] || { echo "sve-verify exit status $rc, expected 1 (a frame beyond tolerance)" >&2; exit 1; }
/usr/bin/env python3 - "$out/verify/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f0, f1 = r["frames"]
assert f0["within_tolerance"], "frame 0 has no perturbed draw and must be identical"
assert not f1["within_tolerance"], "frame 1 lost a draw and must differ"
b = f1["bisection"]
assert b["draw"] == 4, f"bisection found draw {b.get('draw')}, expected 4: {b['result']}"
assert "glDraw" in b["call"], b["call"]
assert b["first_pixel"] is not None and b["first_pixel"]["test"] != b["first_pixel"]["reference"]
print("bisection found draw 4:", b["call"], "first pixel", b["first_pixel"])
PY
