#!/usr/bin/env bash
# The suite's fuzz run of one target (ctest: fuzz_<target>), the same on every run and machine:
# the deterministic driver (tests/fuzz/driver.cpp) runs the target's regression inputs, its
# committed corpus and its seeds, then RUNS mutations from SEED, and records the hash of every
# input it ran in BUILD/fuzz-hashes/TARGET.txt. A failing input is written to
# BUILD/fuzz-artifacts/TARGET/ and fails the test.
#   tests/fuzz/run.sh BUILD TARGET RUNS [SEED] [--dry-run]
# Open-ended, coverage-guided exploration is tests/fuzz/campaign.sh.
set -euo pipefail
build=$1 target=$2 runs=$3 seed=${4:-1} dry=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
seeds=$build/fuzz-seeds
[ -d "$seeds/$target" ] || python3 "$here/seeds.py" "$seeds"
artifacts=$build/fuzz-artifacts/$target
mkdir -p "$artifacts" "$build/fuzz-hashes"
# Leaks are findings; LeakSanitizer runs in the driver after every batch of inputs. An allocation
# over 2 GiB is a finding too (deterministic, unlike an RSS limit).
export ASAN_OPTIONS=${ZEROSET_FUZZ_ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:max_allocation_size_mb=2048:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Symbolised reports (llvm-16, installed by .ci/setup.sh).
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/bin/llvm-symbolizer-16 ]; then
    export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-16
fi
dict=()
[ -f "$here/dict/$target.dict" ] && dict=(--dict "$here/dict/$target.dict")
hash=$build/fuzz-hashes/$target.txt
[ -n "$dry" ] && hash=$build/fuzz-hashes/$target.dry.txt
exec "$build/tests/fuzz/${target}_replay" --runs "$runs" --seed "$seed" --max-len 65536 \
    "${dict[@]}" --artifacts "$artifacts" --hash-out "$hash" --timeout 60 $dry \
    "$here/regressions/$target" "$here/corpus/$target" "$seeds/$target"
