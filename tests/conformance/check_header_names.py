#!/usr/bin/env python3
"""Fails when a header in one of --dirs has the name of a header the compiler
finds in its own search path (--system, the compiler's implicit include
directories).

Such a header is harmless only while its folder is never an include
directory: once it is (-I), every system header that includes the system one
by that name (<features.h> is included by almost all of glibc) gets ours.
tests/conformance once held a features.h; this keeps the folder usable as an
include directory.
"""
import argparse
import pathlib
import sys

HEADER_SUFFIXES = {".h", ".hh", ".hpp", ".hxx"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--system", nargs="+", required=True, help="the compiler's implicit include directories")
    ap.add_argument("--dirs", nargs="+", required=True, help="project folders whose headers are checked")
    args = ap.parse_args()
    system = [pathlib.Path(d) for d in args.system]
    clashes = []
    for d in map(pathlib.Path, args.dirs):
        if not d.is_dir():
            print(f"check_header_names: {d}: not a directory", file=sys.stderr)
            return 2
        for header in sorted(p for p in d.iterdir() if p.suffix in HEADER_SUFFIXES):
            clashes += [f"{header} has the name of {s / header.name}" for s in system if (s / header.name).exists()]
    for c in clashes:
        print(f"check_header_names: {c}: rename it (an -I of its folder would shadow the system header)",
              file=sys.stderr)
    return 1 if clashes else 0


if __name__ == "__main__":
    sys.exit(main())
