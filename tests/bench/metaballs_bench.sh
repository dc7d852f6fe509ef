#!/bin/sh
# Metaball scaling bench: N POV-Ray-kernel points at constant density in a cube whose
# side grows as N^(1/3), camera distance scaled with it, 640x480, one ray per pixel plus shadows.
# Usage: tests/bench/metaballs_bench.sh [ZEROSET] [COUNTS...]   (default 10 1000 100000)
# Prints: components, render seconds (as zeroset reports), total wall seconds (with loading,
# generating and the BVH build), camera-ray hits.
set -e
ZS=${1:-./zeroset}
[ $# -gt 0 ] && shift
COUNTS=${*:-10 1000 100000}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
printf "| components | render s | total wall s | hits |\n|---|---|---|---|\n"
for N in $COUNTS; do
    S=$(awk -v n="$N" 'BEGIN { printf "%.4f", 8 * exp(log(n / 100000) / 3) }')
    C=$(awk -v s="$S" 'BEGIN { printf "%.4f, %.4f, %.4f", 2.25 * s, 2 * s, -3.25 * s }')
    cat > "$TMP/b.yaml" <<YAML
zeroset: 1
settings: { width: 640, height: 480 }
camera: { location: [$C], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-20, 40, -30] } ]
objects:
  - blob:
      kernel: pov
      threshold: 0.6
      generate: { count: $N, seed: 2026, box: [[-$S, -$S, -$S], [$S, $S, $S]], radius: [0.25, 0.45], strength: 1 }
YAML
    T0=$(date +%s.%N)
    "$ZS" render "$TMP/b.yaml" -o "$TMP/b.png" > "$TMP/log" 2>&1
    R=$(sed -n 's/.* in \([0-9.]*\) s on.*/\1/p' "$TMP/log")
    H=$(sed -n 's/.*reflection; \([0-9]*\) hits.*/\1/p' "$TMP/log")
    T1=$(date +%s.%N)
    printf '| %s | %s | %s | %s |\n' "$N" "$R" "$(awk -v a="$T0" -v b="$T1" 'BEGIN { printf "%.2f", b - a }')" "$H"
done
