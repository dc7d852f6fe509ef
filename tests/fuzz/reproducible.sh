#!/usr/bin/env bash
# The suite's fuzz inputs are the same on every run (ctest: fuzz_inputs_reproducible). For each
# target, the hash the suite's run recorded (BUILD/fuzz-hashes/TARGET.txt) is compared with a dry
# run (inputs generated and hashed, the target not run) made under other conditions: the seed
# files written anew in reverse order into another folder on another file system (tmpfs, which
# lists a folder newest first, where ext4 and overlayfs list by name hash), another working
# directory, another locale and time zone, address-space randomisation off. Any difference fails.
#   tests/fuzz/reproducible.sh BUILD RUNS_FILE
# RUNS_FILE: lines "TARGET RUNS", the mutation counts the suite uses.
set -euo pipefail
build=$(cd "$1" && pwd) runsFile=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d -p /dev/shm 2>/dev/null || mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
while read -r target runs; do
    [ -n "$target" ] || continue
    recorded=$build/fuzz-hashes/$target.txt
    if [ ! -f "$recorded" ]; then
        echo "$target: no recorded run (run its fuzz test first)"; status=1; continue
    fi
    # Another build folder whose seeds are the same bytes written in the opposite order.
    other=$work/$target
    mkdir -p "$other/fuzz-seeds/$target" "$other/tests/fuzz" "$other/cwd"
    ls -r "$build/fuzz-seeds/$target" | while read -r f; do
        cp "$build/fuzz-seeds/$target/$f" "$other/fuzz-seeds/$target/$f"
    done
    ln -s "$build/tests/fuzz/${target}_replay" "$other/tests/fuzz/${target}_replay"
    (cd "$other/cwd" && LC_ALL=C TZ=Pacific/Kiritimati setarch "$(uname -m)" -R \
        bash "$here/run.sh" "$other" "$target" "$runs" 1 --dry-run > /dev/null)
    a=$(sed 's/.*hash //' "$recorded")
    b=$(sed 's/.*hash //' "$other/fuzz-hashes/$target.dry.txt")
    if [ "$a" = "$b" ]; then
        echo "$target: same inputs ($(cat "$recorded"))"
    else
        echo "$target: DIFFERENT inputs: the suite ran $a, the second run $b"; status=1
    fi
done < "$runsFile"
exit $status
