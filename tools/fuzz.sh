#!/usr/bin/env bash
# Fuzzing campaign: builds every libFuzzer target with clang (ASan + UBSan +
# -fsanitize=fuzzer) in build-fuzz/ and runs each for SECONDS (default 120),
# starting from its committed corpus tests/fuzz/corpus/<target>/. New inputs
# that grow coverage are kept in build-fuzz/corpus/<target>/; crashes are
# copied to tests/fuzz/findings/<target>/ for review. A reviewed finding is
# fixed, then added to the corpus so the default suite replays it forever.
#   usage: tools/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
cd "$(dirname "$0")/.."
seconds=${1:-120}
if ! [[ $seconds =~ ^[0-9]+$ ]] || ((seconds < 1)); then
  echo "tools/fuzz.sh: SECONDS must be a whole number >= 1, got '$seconds' (see --help)" >&2
  exit 2
fi
shift || true
mkdir -p build-fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DEMDAVID_FUZZ=ON -DEMDAVID_SANITIZE=ON -DEMDAVID_BENCH=OFF > build-fuzz/configure.log
targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(ls tests/fuzz/corpus)
fi
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/%/_fuzz}"
status=0
for t in "${targets[@]}"; do
  bin=$(find build-fuzz -type f -name "${t}_fuzz" -perm -u+x | head -n1)
  work=build-fuzz/corpus/$t
  found=tests/fuzz/findings/$t
  mkdir -p "$work" "$found"
  echo "== $t: ${seconds}s from $(ls tests/fuzz/corpus/$t | wc -l) corpus files" >&2
  if ! "$bin" -max_total_time="$seconds" -artifact_prefix="$found/" -print_final_stats=1 \
       "$work" "tests/fuzz/corpus/$t"; then
    echo "== $t: finding(s) in $found — review, fix, then add them to the corpus" >&2
    status=1
  fi
done
exit $status
