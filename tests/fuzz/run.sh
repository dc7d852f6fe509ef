#!/usr/bin/env bash
# Runs one fuzz target on its seeds, its saved corpus and its regression inputs; fails (non-zero)
# on any finding, which libFuzzer writes to BUILD/fuzz-artifacts/<target>/.
#   tests/fuzz/run.sh BUILD TARGET SECONDS [RUNS]
# With RUNS (what ctest does): exactly RUNS mutations from seed 1, so that CI takes nearly the
# path a run here takes (not exactly: two runs of one binary differ by a few coverage edges);
# SECONDS then only caps it. Without RUNS: a campaign of SECONDS from a random seed.
# The seeds go in by name order through -seed_inputs: libFuzzer orders a directory's files as
# the file system lists them (ext4 and overlayfs differ), so the same seed gave different runs in
# CI and here.
set -euo pipefail
build=$1 target=$2 seconds=$3 runs=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
exe=$build/tests/fuzz/$target
seeds=$build/fuzz-seeds
[ -d "$seeds/$target" ] || python3 "$here/seeds.py" "$seeds"
corpus=$build/fuzz-corpus/$target
artifacts=$build/fuzz-artifacts/$target
mkdir -p "$corpus" "$artifacts"
# Leaks count as findings here (the suite runs without LeakSanitizer: .ci/setup.sh).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Symbolised reports (llvm-16, installed by .ci/setup.sh); without it ASan retries a missing
# symbolizer on every frame.
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/bin/llvm-symbolizer-16 ]; then
    export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-16
fi
# Every saved regression input first, once each: a finding that came back fails at once.
if [ -d "$here/regressions/$target" ]; then
    if ! out=$("$exe" -runs=0 -artifact_prefix="$artifacts/" "$here/regressions/$target" 2>&1); then
        echo "$out" | grep -v '^    #' | tail -20
        echo "== a saved regression input of $target fails again"
        exit 1
    fi
fi
if [ -n "$runs" ]; then
    # A fresh corpus each time: the outcome depends on the code only.
    rm -rf "$corpus" && mkdir -p "$corpus"
    budget=(-seed=1 -runs="$runs" -max_total_time="$seconds")
else
    budget=(-max_total_time="$seconds")
fi
list=$build/fuzz-seeds/$target.list
find "$seeds/$target" -type f | LC_ALL=C sort | paste -sd, > "$list"
exec "$exe" "${budget[@]}" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" -seed_inputs=@"$list" "$corpus"
