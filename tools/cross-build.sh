#!/usr/bin/env bash
# Cross build for the boards' ARM cores (armel: ARMv5TE soft-float) or 64-bit
# Arm (arm64), then the bit-exact check: every demo app runs under qemu-user
# and must write the same PNG frames as the native build's (tests/cross).
# Built for the target: the GLES/EGL libraries, driver, links, wire, the
# emulated board (host_emu + emdavid_model), the demo apps and host tools;
# not the test suite, benchmarks or sve/ (they need the build host's
# GoogleTest, Mesa, libpng, OpenEXR). docs/CROSS.md.
#
#   tools/cross-build.sh ARCH [--build DIR] [--reference NATIVE_DIR] [--frames N] [--size WxH]
#     ARCH        armel | arm64
#     --build     the cross tree (default build-cross-ARCH)
#     --reference a built native tree (e.g. build-test): run the comparison;
#                 without it, only the cross build
#   JOBS=N sets build/test parallelism (default: all cores).
set -euo pipefail
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }
here=$(cd "$(dirname "$0")/.." && pwd)
arch= build= reference= frames=2 size=256x256
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --build) build=${2:?--build needs a directory}; shift 2 ;;
    --reference) reference=${2:?--reference needs a directory}; shift 2 ;;
    --frames) frames=${2:?--frames needs a number}; shift 2 ;;
    --size) size=${2:?--size needs WxH}; shift 2 ;;
    -*) echo "cross-build.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) [[ -z $arch ]] || { echo "cross-build.sh: one ARCH only, got '$arch' and '$1'" >&2; exit 2; }
       arch=$1; shift ;;
  esac
done
case $arch in
  armel) triple=arm-linux-gnueabi ;;
  arm64) triple=aarch64-linux-gnu ;;
  '') usage >&2; exit 2 ;;
  *) echo "cross-build.sh: unknown ARCH '$arch' (armel or arm64)" >&2; exit 2 ;;
esac
# The target's libraries come from Debian's multiarch packages, installed by
# tools/setup-debian.sh; say which are missing rather than fail in cmake.
missing=()
for pkg in libdraco-dev libfmt-dev libusb-1.0-0-dev; do
  dpkg-query -W -f='${Status}' "$pkg:$arch" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg:$arch")
done
((${#missing[@]} == 0)) ||
  { echo "cross-build.sh: not installed: ${missing[*]} (as root: tools/setup-debian.sh$([[ $arch == armel ]] || echo " $arch"); docs/CROSS.md)" >&2
    exit 1; }
build=$(realpath -m "${build:-$here/build-cross-$arch}")
jobs=${JOBS:-$(nproc)}
ref_args=()
if [[ -n $reference ]]; then
  reference=$(realpath -m "$reference")
  [[ -f $reference/CMakeCache.txt ]] || { echo "cross-build.sh: --reference $reference is not a build tree" >&2; exit 2; }
  ref_args=(-DEMDAVID_CROSS_REFERENCE="$reference" -DEMDAVID_CROSS_FRAMES="$frames" -DEMDAVID_CROSS_SIZE="$size")
fi
mkdir -p "$build"
step() { echo "== cross $arch: $1 ($(date -u +%T))" >&2; }
start=$SECONDS
step "configure $build"
cmake -S "$here" -B "$build" -DCMAKE_TOOLCHAIN_FILE="$here/cmake/toolchains/$triple.cmake" \
      -DCMAKE_BUILD_TYPE=Release -DEMDAVID_WERROR=ON -DEMDAVID_TESTS=OFF -DEMDAVID_BENCH=OFF -DEMDAVID_SVE=OFF \
      "${ref_args[@]}" > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
step "build (-j$jobs, log: $build/build.log)"
cmake --build "$build" -j"$jobs" > "$build/build.log" 2>&1 || { grep -E -A5 'error|Error' "$build/build.log" | head -60 >&2; exit 1; }
built=$SECONDS
if [[ -n $reference ]]; then
  IFS=';' read -r -a targets < "$build/tests/cross/reference_targets.txt"
  step "reference targets in $reference: ${targets[*]}"
  cmake --build "$reference" -j"$jobs" --target "${targets[@]}" > "$build/reference-build.log" 2>&1 ||
    { grep -E -A5 'error|Error' "$build/reference-build.log" | head -60 >&2; exit 1; }
  step "demo apps and libm under qemu vs $reference, $frames frames at $size"
  ctest --test-dir "$build" -L cross -j"$jobs" --output-on-failure --no-tests=error
fi
echo "== cross $arch: done, build $((built - start)) s, comparison $((SECONDS - built)) s" >&2
