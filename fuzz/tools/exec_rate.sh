#!/usr/bin/env bash
# Executions per CPU second of a fuzz target over its corpus (each input once, -runs=0), with
# the start-up (loading and validating the whole mesh table, CAUTERY_FUZZ_PRELOAD=1) measured
# apart on one input and taken off. CPU time, not wall time, so that a shared machine does not skew it.
# Usage: fuzz/tools/exec_rate.sh TARGET [BINARY] [CORPUS_DIR]   (env is passed through, e.g.
# CAUTERY_FUZZ_MESHES=files or ASAN_OPTIONS=...)
set -euo pipefail
export CAUTERY_FUZZ_PRELOAD=1  # the mesh table is built before the first input
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
target=${1:?usage: exec_rate.sh TARGET [BINARY] [CORPUS_DIR]}
bin=${2:-$repo/build/fuzz/bin/fuzz_$target}
corpus=${3:-$repo/corpus/$target}
[[ -x "$bin" ]] || { echo "exec_rate: no $bin (build the fuzz preset)" >&2; exit 1; }

cpu() {  # command... -> "user+sys" seconds
    local f
    f=$(mktemp)
    /usr/bin/time -f "%U %S" -o "$f" "$@" >/dev/null 2>&1 || true
    tail -n 1 "$f" | awk '{print $1 + $2}'
    rm -f "$f"
}
one=$(find "$corpus" -type f -name "seed-*" -print -quit)
[[ -n "$one" ]] || one=$(find "$corpus" -type f -print -quit)
n=$(find "$corpus" -type f | wc -l)
# A directory with the single input, so both runs go through libFuzzer's corpus loading.
single=$(mktemp -d)
cp "$one" "$single/"
t1=$(cpu "$bin" -runs=0 "$single")
tn=$(cpu "$bin" -runs=0 "$corpus")
rm -rf "$single"
awk -v n="$n" -v t1="$t1" -v tn="$tn" -v t="$target" 'BEGIN {
    per = (tn - t1) / (n - 1);
    printf "%s: %d inputs, %.1f cpu s (start-up and first input %.1f s): %.2f ms per input, %.0f executions per cpu second\n",
        t, n, tn, t1, per * 1000, (per > 0 ? 1 / per : 0) }'
