#!/usr/bin/env bash
# An open-ended, coverage-guided fuzz campaign of one target with libFuzzer (the suite's fuzz runs
# are deterministic and bounded instead: tests/fuzz/run.sh).
#   tests/fuzz/campaign.sh TARGET SECONDS [BUILD]     (BUILD: the sanitizer build, build-asan)
# It starts from the committed corpus, the regressions and the seeds, runs libFuzzer in fork mode
# (it goes on past a finding) from a random seed, and then:
#  - writes every finding to tests/fuzz/open/TARGET-<kind>-<sha1> (crash, timeout, leak, oom):
#    the developer's queue (tests/fuzz/open/README.md); a fixed finding moves to
#    tests/fuzz/regressions/TARGET/ with a unit test;
#  - merges the inputs that reached new coverage into tests/fuzz/corpus/TARGET/ (committed, so the
#    suite replays them), except for fuzz_scene_pov, whose inputs derive from POV-Ray's sample
#    scenes (AGPL): its corpus stays in BUILD/fuzz-campaign/;
#  - appends a line (date, commit, target, seconds, executions, coverage, corpus, findings) to
#    docs/fuzz/campaigns.csv, from which tests/fuzz/campaign_table.py writes docs/fuzzing.md's table.
set -euo pipefail
target=$1 seconds=$2 build=${3:-build-asan}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "$build" && pwd)
exe=$build/tests/fuzz/$target
[ -x "$exe" ] || { echo "no $exe: build with bash .ci/setup.sh sanitize first" >&2; exit 2; }
work=$build/fuzz-campaign/$target
seeds=$build/fuzz-seeds
[ -d "$seeds/$target" ] || python3 "$here/seeds.py" "$seeds"
rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
for d in "$here/corpus/$target" "$here/regressions/$target" "$seeds/$target"; do
    [ -d "$d" ] && find "$d" -type f ! -name README.md -exec cp -t "$work/corpus" {} +
done
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:max_allocation_size_mb=2048
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
[ -x /usr/bin/llvm-symbolizer-16 ] && export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-16
dict=()
[ -f "$here/dict/$target.dict" ] && dict=(-dict="$here/dict/$target.dict")
seed=$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')
# The commit the campaign tests: the checkout's at its start ("+" when the tree has changes).
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$root" diff --quiet HEAD -- core importers exporters validate cli tests/fuzz/*.cpp 2>/dev/null ||
    commit="$commit+"
echo "== $target: $seconds s from seed $seed (log: $work/log.txt)"
set +e
(cd "$work" && "$exe" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -seed="$seed" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$work/artifacts/" "${dict[@]}" corpus > log.txt 2>&1)
set -e
# The last progress line: "#EXECS: cov: C ft: F corp: N ...".
last=$(grep -E '^#[0-9]+: cov:' "$work/log.txt" | tail -1 || true)
execs=$(echo "$last" | sed -nE 's/^#([0-9]+):.*/\1/p')
cov=$(echo "$last" | sed -nE 's/.* cov: ([0-9]+).*/\1/p')
ft=$(echo "$last" | sed -nE 's/.* ft: ([0-9]+).*/\1/p')
findings=0
mkdir -p "$here/open"
for f in "$work"/artifacts/*; do
    [ -f "$f" ] || continue
    kind=$(basename "$f" | sed -E 's/^(crash|timeout|leak|oom|slow-unit)-.*/\1/')
    sum=$(sha1sum "$f" | cut -c1-12)
    cp "$f" "$here/open/$target-$kind-$sum"
    findings=$((findings + 1))
    echo "   finding: tests/fuzz/open/$target-$kind-$sum"
done
# The new coverage into the committed corpus (or the campaign's own, for fuzz_scene_pov).
keep=$here/corpus/$target
[ "$target" = fuzz_scene_pov ] && keep=$build/fuzz-campaign-corpus/$target
mkdir -p "$keep"
before=$(find "$keep" -type f | wc -l)
"$exe" -merge=1 "${dict[@]}" "$keep" "$work/corpus" > "$work/merge.txt" 2>&1 || true
after=$(find "$keep" -type f | wc -l)
mkdir -p "$root/docs/fuzz"
csv=$root/docs/fuzz/campaigns.csv
[ -f "$csv" ] || echo "date,commit,target,seconds,executions,coverage_edges,features,corpus,findings" > "$csv"
echo "$(date -u +%F),$commit,$target,$seconds,${execs:-0},${cov:-0},${ft:-0},$after,$findings" >> "$csv"
echo "== $target: ${execs:-?} executions, cov ${cov:-?} edges, ft ${ft:-?} features," \
     "corpus $before -> $after files, $findings finding(s)"
[ "$findings" -eq 0 ]
