#!/usr/bin/env python3
"""ABI checks of the built libGLESv1_CM.so.1 and libEGL.so.1 (readelf/nm):

- each exports exactly the names of gles_api/entry_points.list that belong to
  it (libGLESv1_CM also the one private table libEGL reaches the EGL code by),
  nothing else: no C++ symbol, no driver or model internals;
- SONAMEs libGLESv1_CM.so.1 and libEGL.so.1, both linked -Bsymbolic;
- libEGL needs libGLESv1_CM.so.1 and finds it beside itself ($ORIGIN).
Prints the Khronos names Mesa's libraries export that ours do not yet (for
information: programs that call them cannot run on ours yet).
"""
import argparse
import re
import subprocess
import sys


def dynamic_symbols(lib):
    out = subprocess.run(["nm", "-D", "--defined-only", lib], capture_output=True, text=True, check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def dynamic_section(lib):
    return subprocess.run(["readelf", "-d", lib], capture_output=True, text=True, check=True).stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--list", required=True)
    ap.add_argument("--gles", required=True)
    ap.add_argument("--egl", required=True)
    ap.add_argument("--mesa-gles")
    ap.add_argument("--mesa-egl")
    args = ap.parse_args()

    names = set()
    for line in open(args.list):
        line = line.split("#", 1)[0].strip()
        if line and "=" not in line:  # alias lines are eglGetProcAddress rows, not exports
            names.add(line)
    want_gl = {n for n in names if n.startswith("gl")}
    want_egl = {n for n in names if n.startswith("egl")}
    errors = []
    gles, egl = dynamic_symbols(args.gles), dynamic_symbols(args.egl)
    private = {s for s in gles if re.fullmatch(r"emdavid_egl_impl_[0-9a-f]{12}", s)}
    if len(private) != 1:
        errors.append(f"libGLESv1_CM: expected one private EGL table, found {sorted(private)}")
    for lib, have, want in (("libGLESv1_CM", gles - private, want_gl), ("libEGL", egl, want_egl)):
        if have - want:
            errors.append(f"{lib} exports names not in the list: {sorted(have - want)[:20]}")
        if want - have:
            errors.append(f"{lib} lacks listed names: {sorted(want - have)[:20]}")

    for lib, soname in ((args.gles, "libGLESv1_CM.so.1"), (args.egl, "libEGL.so.1")):
        d = dynamic_section(lib)
        if f"Library soname: [{soname}]" not in d:
            errors.append(f"{lib}: SONAME is not {soname}")
        if "SYMBOLIC" not in d:
            errors.append(f"{lib}: not linked -Bsymbolic (DF_SYMBOLIC missing)")
    d = dynamic_section(args.egl)
    if "Shared library: [libGLESv1_CM.so.1]" not in d:
        errors.append("libEGL.so.1 does not need libGLESv1_CM.so.1")
    if not re.search(r"R(UN)?PATH\)\s+Library r(un)?path: \[\$ORIGIN", d):
        errors.append("libEGL.so.1 does not look for libGLESv1_CM beside itself ($ORIGIN first)")

    for lib, mine in ((args.mesa_gles, gles), (args.mesa_egl, egl)):
        if lib:
            lacking = sorted(dynamic_symbols(lib) - mine)
            print(f"{lib}: {len(lacking)} exported names ours lack yet: {' '.join(lacking)}")
    for e in errors:
        print("FAIL:", e)
    print(f"libGLESv1_CM: {len(gles - private)} gl* names; libEGL: {len(egl)} egl* names")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
