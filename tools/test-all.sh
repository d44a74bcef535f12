#!/usr/bin/env bash
# The whole test suite: a warnings-as-errors Release build with every ctest
# case (units, corpus replays, integration), then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer. Build trees: build-test/ and
# build-asan/. Prints ctest's summary for each; exits non-zero on any failure.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  echo "usage: tools/test-all.sh   (JOBS=N to set build/test parallelism; default: all cores)"
  exit 0
fi
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
run_suite() {
  local dir=$1; shift
  cmake -S . -B "$dir" -DEMDAVID_WERROR=ON "$@" > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; return 1; }
  cmake --build "$dir" -j"$jobs"
  ctest --test-dir "$dir" -j"$jobs" --output-on-failure --timeout 900
}
mkdir -p build-test build-asan
echo "== Release build, full suite" >&2
run_suite build-test -DCMAKE_BUILD_TYPE=Release
echo "== ASan + UBSan build, full suite" >&2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEMDAVID_SANITIZE=ON -DEMDAVID_BENCH=OFF
