#!/usr/bin/env bash
# Runs one fuzz target for a bounded time on its seeds, its saved corpus and its regression inputs;
# fails (non-zero) on any finding, which libFuzzer writes to BUILD/fuzz-artifacts/.
#   tests/fuzz/run.sh BUILD TARGET SECONDS
set -euo pipefail
build=$1 target=$2 seconds=$3
here=$(cd "$(dirname "$0")" && pwd)
seeds=$build/fuzz-seeds
[ -d "$seeds/$target" ] || python3 "$here/seeds.py" "$seeds"
corpus=$build/fuzz-corpus/$target
artifacts=$build/fuzz-artifacts/$target
mkdir -p "$corpus" "$artifacts"
regressions=()
[ -d "$here/regressions/$target" ] && regressions=("$here/regressions/$target")
# Every saved regression input first, once each: a finding that came back fails at once.
if ((${#regressions[@]})); then
    "$build/tests/fuzz/$target" -runs=0 "${regressions[@]}" 2>&1 | tail -3
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "$seeds/$target"
