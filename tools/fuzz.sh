#!/usr/bin/env bash
# Fuzzing campaign: configures build-fuzz/ with clang (EMDAVID_FUZZ=ON: all
# project code instrumented for coverage, ASan + UBSan), builds the libFuzzer
# targets and runs each for SECONDS (default 120), one after the other,
# starting from its committed corpus (the CORPUS of emdavid_add_fuzz_target,
# listed in build-fuzz/fuzz_targets.tsv). New inputs that grow coverage are
# kept in build-fuzz/corpus/<target>/; crashes are copied to
# tests/fuzz/findings/<target>/ for review. A reviewed finding is fixed, then
# added to the corpus so the default suite replays it forever. Each run's
# log is build-fuzz/logs/<target>.log; a summary line per target (runs,
# coverage, findings) goes to stderr. JOBS sets the build's parallelism.
#   usage: tools/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
cd "$(dirname "$0")/.."
seconds=${1:-120}
if ! [[ $seconds =~ ^[0-9]+$ ]] || ((seconds < 1)); then
  echo "tools/fuzz.sh: SECONDS must be a whole number >= 1, got '$seconds' (see --help)" >&2
  exit 2
fi
shift || true
mkdir -p build-fuzz/logs
if ! CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DEMDAVID_FUZZ=ON -DEMDAVID_SANITIZE=ON -DEMDAVID_BENCH=OFF > build-fuzz/configure.log 2>&1; then
  echo "tools/fuzz.sh: configuring build-fuzz failed; see build-fuzz/configure.log" >&2
  exit 1
fi
declare -A corpus
while IFS=$'\t' read -r name dir; do corpus[$name]=$dir; done < build-fuzz/fuzz_targets.tsv
targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(cut -f1 build-fuzz/fuzz_targets.tsv)
fi
for t in "${targets[@]}"; do
  if [[ -z ${corpus[$t]:-} ]]; then
    echo "tools/fuzz.sh: no fuzz target '$t'; the targets are: ${!corpus[*]}" >&2
    exit 2
  fi
done
cmake --build build-fuzz -j"${JOBS:-$(nproc)}" --target "${targets[@]/%/_fuzz}"
status=0
for t in "${targets[@]}"; do
  bin=$(find build-fuzz -type f -name "${t}_fuzz" -perm -u+x | head -n1)
  work=build-fuzz/corpus/$t
  found=tests/fuzz/findings/$t
  log=build-fuzz/logs/$t.log
  mkdir -p "$work" "$found"
  echo "== $t: ${seconds}s from $(ls "${corpus[$t]}" | wc -l) corpus files (${corpus[$t]})" >&2
  result=ok
  # An input running for more than 10 s is a finding too (timeout-*): no
  # decoder here should take that long on a few KiB.
  if ! "$bin" -max_total_time="$seconds" -timeout=10 -artifact_prefix="$found/" -print_final_stats=1 \
       "$work" "${corpus[$t]}" > "$log" 2>&1; then
    result="FINDING(S) in $found: review, fix, then add them to the corpus"
    status=1
  fi
  last=$(grep -E '^#[0-9]+' "$log" | tail -n1 | sed -E 's/^#([0-9]+)[[:space:]]+[A-Z]+[[:space:]]+/\1 runs, /; s/ exec\/s.*//')
  echo "== $t: ${last:-no progress line}; kept $(ls "$work" | wc -l) new inputs; $result (log $log)" >&2
done
exit $status
