#!/usr/bin/env bash
# The libFuzzer flags of a target's options file (corpus/TARGET.options, the `[libfuzzer]`
# section's `key = value` lines as ClusterFuzzLite reads them; `#` starts a comment), one
# `-key=value` per line. Nothing for a file that does not exist. Shared by scripts/fuzz and the
# measuring tools, so that they run a target with the same flags.
# Usage: fuzz/tools/libfuzzer_flags.sh OPTIONS_FILE
set -euo pipefail
file=${1:?usage: libfuzzer_flags.sh OPTIONS_FILE}
[[ -f "$file" ]] || exit 0
while IFS= read -r line || [[ -n "$line" ]]; do
    line=${line%%#*}
    [[ "$line" =~ ^[[:space:]]*([a-z_]+)[[:space:]]*=[[:space:]]*([^[:space:]]+) ]] || continue
    printf -- '-%s=%s\n' "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}"
done <"$file"
