#!/bin/sh
# Whole-process start-up of zeroset: wall time (best of N runs) and max resident memory of
# `zeroset --help`, of small renders (PNG, EXR, the Blender EXR layout) and of an export, printed
# as the Markdown table rows of docs/bench.md ("Start-up").
#   tests/bench/startup.sh [ZEROSET_EXE] [RUNS]      (default build/zeroset, 10 runs)
# Run it on an idle machine (here: inside flock /tmp/zeroset-build.lock).
set -eu
exe=${1:-build/zeroset}
runs=${2:-10}
src=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# best wall seconds and the max RSS (KB) of that run, of "$@"
measure() {
    best=""; rss=""
    i=0
    while [ "$i" -lt "$runs" ]; do
        /usr/bin/time -f "%e %M" -o "$out/t" "$@" >/dev/null 2>&1
        read -r t m <"$out/t"
        if [ -z "$best" ] || [ "$(echo "$t < $best" | bc)" = 1 ]; then best=$t; rss=$m; fi
        i=$((i + 1))
    done
    echo "$best $rss"
}

row() {
    label=$1; shift
    set -- $(measure "$@")
    printf '| %s | %.0f ms | %.1f MB |\n' "$label" "$(echo "$1 * 1000" | bc)" "$(echo "$2 / 1024" | bc -l)"
}

echo "| command | wall (best of $runs) | max RSS |"
echo "|---|---|---|"
row '`zeroset --help`' "$exe" --help
row '`zeroset render scenes/sphere_plane.yaml` (160×120, PNG)' \
    "$exe" render "$src/scenes/sphere_plane.yaml" -o "$out/s.png" --width 160 --height 120 -q
row '`zeroset render scenes/sphere_plane.yaml` (its own size, PNG)' \
    "$exe" render "$src/scenes/sphere_plane.yaml" -o "$out/s.png" -q
row '`zeroset render scenes/sphere_plane.yaml` (160×120, EXR)' \
    "$exe" render "$src/scenes/sphere_plane.yaml" -o "$out/s.exr" --width 160 --height 120 -q
row '`zeroset render scenes/sphere_plane.yaml` (160×120, `--exr-layout blender`)' \
    "$exe" render "$src/scenes/sphere_plane.yaml" -o "$out/b.exr" --width 160 --height 120 -q \
    --exr-layout blender
row '`zeroset export scenes/sphere_plane.yaml` (.pov, no image)' \
    "$exe" export "$src/scenes/sphere_plane.yaml" -o "$out/s.pov"
