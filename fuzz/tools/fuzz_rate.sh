#!/usr/bin/env bash
# Executions per CPU second of a fuzz target while it fuzzes, as a campaign runs it: the flags of
# corpus/TARGET.options (what scripts/fuzz and ClusterFuzzLite pass), a fresh empty output
# directory, and a copy of corpus/TARGET as the seeds (loaded, then mutated), for RUNS executions
# (libFuzzer's -runs, the corpus load included) from -seed=SEED. The start-up (the mesh table, one
# run on an empty directory) is measured apart and taken off. CPU time, not wall time, so that a
# shared machine skews it less; run it a few times, old and new binaries alternating, for an A/B.
# Usage: fuzz/tools/fuzz_rate.sh TARGET [BINARY] [RUNS] [SEED] [-- LIBFUZZER_ARGS...]
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
target=${1:?usage: fuzz_rate.sh TARGET [BINARY] [RUNS] [SEED] [-- LIBFUZZER_ARGS...]}
shift
bin=$repo/build/fuzz/bin/fuzz_$target
runs=20000
seed=1
for var in bin runs seed; do
    (($#)) && [[ "$1" != "--" ]] || break
    printf -v "$var" '%s' "$1"
    shift
done
[[ "${1:-}" == "--" ]] && shift
[[ -x "$bin" ]] || { echo "fuzz_rate: no $bin (build the fuzz preset)" >&2; exit 1; }
[[ "$runs" =~ ^[1-9][0-9]*$ && "$seed" =~ ^[0-9]+$ ]] || { echo "fuzz_rate: RUNS and SEED are counts" >&2; exit 2; }

mapfile -t opts < <("$repo/fuzz/tools/libfuzzer_flags.sh" "$repo/corpus/$target.options")
[[ -f "$repo/corpus/$target.dict" ]] && opts+=("-dict=$repo/corpus/$target.dict")

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/out" "$work/empty"
cp -r "$repo/corpus/$target" "$work/seeds"

cpu() {  # log command... -> "user+sys" seconds; the command's output goes to log
    local log=$1 f
    shift
    f=$(mktemp)
    /usr/bin/time -f "%U %S" -o "$f" "$@" >"$log" 2>&1 || { echo "fuzz_rate: $* failed (see $log)" >&2; cat "$log" >&2; exit 1; }
    tail -n 1 "$f" | awk '{print $1 + $2}'
    rm -f "$f"
}
t1=$(cpu "$work/start.log" "$bin" -runs=1 -seed="$seed" "${opts[@]}" "$@" "$work/empty")
tn=$(cpu "$work/run.log" "$bin" -runs="$runs" -seed="$seed" "${opts[@]}" "$@" "$work/out" "$work/seeds")
done_runs=$(grep -oE 'Done [0-9]+ runs' "$work/run.log" | awk '{print $2}')
awk -v t="$target" -v r="${done_runs:-0}" -v t1="$t1" -v tn="$tn" -v f="${opts[*]} $*" 'BEGIN {
    c = tn - t1;
    printf "%s: %d runs (%s), %.2f cpu s, start-up %.2f s: %.0f executions per cpu second\n",
        t, r, f, tn, t1, (c > 0 ? r / c : 0) }'
