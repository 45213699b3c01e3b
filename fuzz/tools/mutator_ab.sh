#!/usr/bin/env bash
# The structure-aware mutator against libFuzzer's own, on one target: the same binary, the same
# seed corpus (corpus/TARGET/seed-*), the same wall time, run side by side (one process each, so
# that a shared machine slows both alike), then each run's cov/ft, corpus and CPU time. Modes:
# `struct` (the custom mutator and crossover), `struct-nocross` (-cross_over=0) and `bytes`
# (CAUTERY_FUZZ_MUTATOR=bytes). Usage: fuzz/tools/mutator_ab.sh TARGET SECONDS [BINARY] [MODES...]
# (default binary: build/fuzz-nosan/bin/fuzz_TARGET; default modes: struct bytes). Work files
# in fuzz-out/ab-TARGET/.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
target=${1:?usage: mutator_ab.sh TARGET SECONDS [BINARY] [MODES...]}
seconds=${2:?usage: mutator_ab.sh TARGET SECONDS [BINARY] [MODES...]}
bin=${3:-$repo/build/fuzz-nosan/bin/fuzz_$target}
shift $(($# < 3 ? $# : 3))
modes=("$@")
((${#modes[@]})) || modes=(struct bytes)
[[ -x "$bin" ]] || { echo "mutator_ab: no $bin" >&2; exit 1; }
out="$repo/fuzz-out/ab-$target"
rm -rf "$out"

mapfile -t opts < <("$repo/fuzz/tools/libfuzzer_flags.sh" "$repo/corpus/$target.options")

pids=()
for m in "${modes[@]}"; do
    mkdir -p "$out/$m/corpus"
    cp "$repo"/corpus/"$target"/seed-* "$out/$m/corpus/"
    env_m=()
    extra=()
    case "$m" in
        struct) ;;
        struct-nocross) extra=(-cross_over=0) ;;
        bytes) env_m=(CAUTERY_FUZZ_MUTATOR=bytes) ;;
        *) echo "mutator_ab: unknown mode $m" >&2; exit 2 ;;
    esac
    (cd "$out/$m" && env "${env_m[@]}" /usr/bin/time -f "%U %S" -o cpu.txt "$bin" "${opts[@]}" \
        "${extra[@]}" -seed=1 -max_total_time="$seconds" -print_final_stats=1 \
        -artifact_prefix="$out/$m/" corpus >log.txt 2>&1) &
    pids+=($!)
done
for p in "${pids[@]}"; do wait "$p" || true; done

printf '%-15s %10s %8s %8s %8s %8s %9s %10s\n' mode executions cpu_s exec/cpu cov ft corpus crashes
for m in "${modes[@]}"; do
    d="$out/$m"
    last=$(grep -E '^#[0-9]+.*cov: ' "$d/log.txt" | tail -n 1)
    execs=$(grep -E 'stat::number_of_executed_units' "$d/log.txt" | awk '{print $2}')
    read -r u s <"$d/cpu.txt"
    cov=$(sed -E 's/.*cov: ([0-9]+).*/\1/' <<<"$last")
    ft=$(sed -E 's/.*ft: ([0-9]+).*/\1/' <<<"$last")
    n=$(find "$d/corpus" -type f | wc -l)
    crashes=$(find "$d" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'timeout-*' | wc -l)
    awk -v m="$m" -v e="${execs:-0}" -v u="$u" -v s="$s" -v c="$cov" -v f="$ft" -v n="$n" -v k="$crashes" \
        'BEGIN { t = u + s; printf "%-15s %10d %8.0f %8.0f %8d %8d %9d %10d\n", m, e, t, (t > 0 ? e / t : 0), c, f, n, k }'
done
